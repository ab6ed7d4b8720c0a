#pragma once
// The scalar keys of the config's list entries, declared once like the
// blocks' keys (experiment_option_keys.hpp): a target, a platform's motion, a
// sensor entry and its arrival, a policy and its velocity grid, a metric
// window. The reader, its range checks and docs/config.md's tables come from
// these; what is not a scalar (names, states, waypoints, plugins) is read
// beside them.

#include <cstdint>
#include <vector>

#include "infosched/config/experiment_config.hpp"
#include "infosched/parameters/option_keys.hpp"

namespace infosched {

// The one scalar of a scripted (`waypoints`) or a `controlled` motion.
struct MotionEntry {
  double speed_mps = 0.0;
  double max_speed_mps = 0.0;
};

// `actions[].velocities` of a policy, as the config spells it.
struct VelocityGridEntry {
  std::int64_t directions = 8;
  std::int64_t speeds = 1;
  bool continuous = false;
};

const std::vector<OptionKey<TargetSpec>>& target_option_keys();
const std::vector<OptionKey<MotionEntry>>& waypoints_motion_keys();
const std::vector<OptionKey<MotionEntry>>& controlled_motion_keys();
const std::vector<OptionKey<SensorInstance>>& sensor_entry_keys();
const std::vector<OptionKey<ArrivalModel>>& fixed_rate_arrival_keys();
const std::vector<OptionKey<PolicyConfig>>& policy_option_keys();
const std::vector<OptionKey<VelocityGridEntry>>& velocity_grid_keys();
const std::vector<OptionKey<ComparisonWindow>>& window_option_keys();

}  // namespace infosched
