// A well-formed plugin library compiled at -O0 (tests/plugins/CMakeLists.txt):
// the loader must record it, and `plugins list` / `check` must say so.
#include "test_searches.hpp"

namespace {

std::vector<infosched::PluginDescriptor> plugins() {
  return {infosched::search_plugin<test_plugins::FirstActionSearch>(
      "unoptimised_demo", "1.0.0", "The first action of every platform, from a library built at -O0", {})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
