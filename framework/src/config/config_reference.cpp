#include "infosched/config/config_reference.hpp"

#include "infosched/metrics/metric_option_keys.hpp"
#include "infosched/tracking/tracker_option_keys.hpp"

namespace infosched {

std::string core_config_reference() {
  return "`tracker` (all optional; `initial_tracks` below):\n\n" + option_table("tracker", tracker_option_keys()) +
         "\n`metrics` (all optional; `windows` below):\n\n" + option_table("metrics", metric_option_keys());
}

}  // namespace infosched
