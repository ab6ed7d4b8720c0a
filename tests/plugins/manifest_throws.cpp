// A library whose plugin list cannot be built.
#include <stdexcept>

#include "infosched/plugin/manifest.hpp"

static std::vector<infosched::PluginDescriptor> plugins() {
  throw std::runtime_error("plugin list exploded");
}
INFOSCHED_PLUGIN_LIBRARY(plugins)
