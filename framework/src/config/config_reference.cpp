#include "infosched/config/config_reference.hpp"

#include <utility>
#include <vector>

#include "infosched/config/entry_option_keys.hpp"
#include "infosched/config/experiment_option_keys.hpp"
#include "infosched/metrics/metric_option_keys.hpp"
#include "infosched/tracking/tracker_option_keys.hpp"

namespace infosched {

std::string core_config_reference() {
  // (what the table covers, the table), in the order of a config file.
  const std::vector<std::pair<std::string, std::string>> sections{
      {"`experiment` (`name` is required, `output_dir` defaults to `results/<name>`) and `scenario` (`targets` below)",
       option_table("", experiment_option_keys())},
      {"Each of `scenario.targets` (`name` is required and unique; `initial_state` [x, vx, y, vy] at appear_s, or "
       "`trajectory_file`)",
       option_table("scenario.targets[]", target_option_keys())},
      {"A platform's `motion`: `{type: static, position: [x, y]}`; `{type: waypoints, waypoints: [[x, y], ...]}` "
       "(at least two) with",
       option_table("platforms[].motion", waypoints_motion_keys())},
      {"or `{type: controlled, position: [x, y]}` with", option_table("platforms[].motion", controlled_motion_keys())},
      {"Each of a platform's `sensors` (`plugin` is required; `name` defaults to the plugin's; `params` are the "
       "plugin's, see `infosched plugins describe`)",
       option_table("platforms[].sensors[]", sensor_entry_keys())},
      {"A sensor's `arrival` is `{type: scan}` (the default: the emitter's scan) or `{type: fixed_rate}` with",
       option_table("platforms[].sensors[].arrival", fixed_rate_arrival_keys())},
      {"Each of `policies` (`name` and `search` are required; `reward` and `actions` optional)",
       option_table("policies[]", policy_option_keys())},
      {"The `velocities` of an `actions` entry (controlled platforms only)",
       option_table("policies[].actions[].velocities", velocity_grid_keys())},
      {"`tracker` (all optional; `initial_tracks` below)", option_table("tracker", tracker_option_keys())},
      {"`metrics` (all optional)", option_table("metrics", metric_option_keys())},
      {"Each of `metrics.windows` (`name` is required and unique, not `all`)",
       option_table("metrics.windows[]", window_option_keys())},
  };
  std::string out;
  for (const auto& [what, table] : sections) out += (out.empty() ? "" : "\n") + what + ":\n\n" + table;
  return out;
}

}  // namespace infosched
