#include "infosched/config/config_reference.hpp"

#include "infosched/config/experiment_option_keys.hpp"
#include "infosched/metrics/metric_option_keys.hpp"
#include "infosched/tracking/tracker_option_keys.hpp"

namespace infosched {

std::string core_config_reference() {
  return "`experiment` (`name` is required, `output_dir` defaults to `results/<name>`) and `scenario` (`targets` "
         "below):\n\n" +
         option_table("", experiment_option_keys()) +
         "\n`tracker` (all optional; `initial_tracks` below):\n\n" + option_table("tracker", tracker_option_keys()) +
         "\n`metrics` (all optional; `windows` below):\n\n" + option_table("metrics", metric_option_keys());
}

}  // namespace infosched
