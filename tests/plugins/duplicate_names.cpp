// Two search plugins with one name in one library.
#include "test_searches.hpp"

static std::vector<infosched::PluginDescriptor> plugins() {
  using test_plugins::FirstActionSearch;
  return {infosched::search_plugin<FirstActionSearch>("twin", "1.0.0", "first twin", {}),
          infosched::search_plugin<FirstActionSearch>("twin", "1.0.0", "second twin", {})};
}
INFOSCHED_PLUGIN_LIBRARY(plugins)
