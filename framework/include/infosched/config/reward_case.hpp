#pragma once
// A reward case (`infosched reward CASE`): a belief at a decision time, the
// platforms and their sensors, a reward and candidate joint actions, read
// from JSON (or YAML) as strictly as the experiment config: an unknown key
// (with "did you mean"), a wrong type, a non-finite number or a value out of
// range is a ConfigError naming the file, line, column and key path.
// Format: docs/config.md, "infosched reward CASE.json".

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "infosched/plugin/plugin_registry.hpp"
#include "infosched/belief/belief_view.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

struct RewardCase {
  struct Platform {
    Vector2 position = Vector2::Zero();
    double max_speed_mps = 0.0;  // for a velocity grid in action_spaces; 0: none given
    std::vector<std::string> sensor_names;  // the plugins' names
    std::vector<std::shared_ptr<const SensorModel>> sensors;
  };
  std::shared_ptr<Reward> reward;
  double lookahead_s = 0.0;
  double process_noise = 0.0;
  // Predicted to lookahead_s; weights P(theta) w e / sum(e) (belief_view.hpp).
  BeliefView belief;
  std::vector<Platform> platforms;
  // One plan per joint action, from `actions` or the product of
  // `action_spaces` (the last platform varying fastest); a platform that
  // takes no measurement in a joint action has no entry in its plan. The
  // models point into `platforms`.
  std::vector<std::vector<PlannedMeasurement>> actions;
  std::uint64_t seed = 1;
  std::size_t top_k = 0;  // 0: no ranking in the output
};

// Plugins are resolved in `registry` (library paths relative to the file).
RewardCase load_reward_case(const std::filesystem::path& file, PluginRegistry& registry);

}  // namespace infosched
