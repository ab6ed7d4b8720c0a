#include "infosched/plugin/plugin_descriptor.hpp"

namespace infosched {

std::string_view to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::kSensor: return "sensor";
    case PluginKind::kReward: return "reward";
    case PluginKind::kSearch: return "search";
  }
  return "unknown";
}

}  // namespace infosched
