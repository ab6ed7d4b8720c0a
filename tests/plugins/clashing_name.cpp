// A search plugin named like a built-in one ("fixed").
#include "test_searches.hpp"

static std::vector<infosched::PluginDescriptor> plugins() {
  return {infosched::search_plugin<test_plugins::FirstActionSearch>("fixed", "1.0.0",
                                                                     "impostor", {})};
}
INFOSCHED_PLUGIN_LIBRARY(plugins)
