#include "infosched/config/reward_case.hpp"

#include <cmath>
#include <string>

#include "config/config_node.hpp"
#include "config/shared_readers.hpp"
#include "infosched/tracking/ukf_update.hpp"

namespace infosched {

using config::ConfigNode;

namespace {

// Tolerance on probabilities and weights that must sum to one: rounding in a
// file written with a few digits, not a different belief.
constexpr double kSumTolerance = 1e-6;

void read_belief(const ConfigNode& root, RewardCase& out) {
  const ConfigNode belief = root.require("belief");
  belief.expect_map();
  belief.allow_keys({"hypotheses"});
  const ConfigNode hypotheses = belief.require("hypotheses");
  const auto hypothesis_nodes = hypotheses.items();
  if (hypothesis_nodes.empty()) hypotheses.fail("give at least one hypothesis");
  out.belief.time_s = out.lookahead_s;
  double total = 0.0;
  for (std::size_t h = 0; h < hypothesis_nodes.size(); ++h) {
    const ConfigNode& hyp = hypothesis_nodes[h];
    hyp.expect_map();
    hyp.allow_keys({"probability", "targets"});
    const double p = hyp.required_real("probability", 0.0, 1.0);
    total += p;
    out.belief.hypothesis_probabilities.push_back(p);
    const auto targets = hyp.require("targets").items();
    double expected_targets = 0.0;
    std::vector<double> existence;
    for (const auto& target : targets) {
      target.expect_map();
      existence.push_back(target.real("existence", 1.0, 0.0, 1.0));
      expected_targets += existence.back();
    }
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const ConfigNode& target = targets[i];
      target.allow_keys({"components", "existence"});
      const ConfigNode components = target.require("components");
      const GaussianMixture mixture(config::read_components(components));
      const double weights = mixture.total_weight();
      if (std::abs(weights - 1.0) > kSumTolerance) {
        components.fail("the weights must sum to 1 (got " + std::to_string(weights) + ")");
      }
      for (const auto& c : mixture.components()) {
        const GaussianComponent predicted = predict_component(c, out.process_noise, out.lookahead_s);
        BeliefComponent b;
        b.weight = expected_targets > 0.0 ? p * c.weight * existence[i] / expected_targets : 0.0;
        b.mean = predicted.mean;
        b.covariance = predicted.covariance;
        b.hypothesis = static_cast<int>(h);
        b.target = static_cast<int>(i);
        b.existence = existence[i];
        out.belief.components.push_back(b);
      }
    }
  }
  if (std::abs(total - 1.0) > kSumTolerance) {
    hypotheses.fail("the hypothesis probabilities must sum to 1 (got " + std::to_string(total) + ")");
  }
}

void read_platforms(const ConfigNode& root, PluginRegistry& registry, const std::filesystem::path& base,
                    RewardCase& out) {
  const ConfigNode platforms = root.require("platforms");
  const auto nodes = platforms.items();
  if (nodes.empty()) platforms.fail("give at least one platform");
  for (const auto& node : nodes) {
    node.expect_map();
    node.allow_keys({"position", "sensors"});
    const ConfigNode position = node.require("position");
    const auto xy = position.as_real_list();
    if (xy.size() != 2) position.fail("expected [x, y] in metres");
    RewardCase::Platform platform;
    platform.position = {xy[0], xy[1]};
    const ConfigNode sensors = node.require("sensors");
    for (const auto& s : sensors.items()) {
      const PluginReference ref = config::read_plugin_reference(s, PluginKind::kSensor, registry, base);
      try {
        platform.sensors.push_back(PluginRegistry::create_sensor(ref.plugin, ref.parameters));
      } catch (const PluginError& e) {
        s.fail(e.what());
      }
    }
    if (platform.sensors.empty()) sensors.fail("a platform needs at least one sensor");
    out.platforms.push_back(std::move(platform));
  }
}

PlannedMeasurement read_platform_action(const ConfigNode& a, const RewardCase& c, std::size_t j) {
  a.expect_map();
  a.allow_keys({"sensor", "setting", "velocity"});
  const RewardCase::Platform& platform = c.platforms[j];
  PlannedMeasurement m;
  m.platform = static_cast<int>(j);
  m.sensor = static_cast<int>(a.integer("sensor", 0, 0, static_cast<std::int64_t>(platform.sensors.size()) - 1));
  m.model = platform.sensors[static_cast<std::size_t>(m.sensor)].get();
  const auto specs = m.model->settings();
  const auto setting = a.get("setting");
  if (setting) config::check_setting_names(*setting, specs, "sensor " + std::to_string(m.sensor));
  for (const auto& spec : specs) {
    m.setting.push_back(setting ? setting->real(spec.name, spec.default_value, spec.min, spec.max)
                                : spec.default_value);
  }
  Vector2 velocity = Vector2::Zero();
  if (const auto v = a.get("velocity")) {
    const auto xy = v->as_real_list();
    if (xy.size() != 2) v->fail("expected [vx, vy] in m/s");
    velocity = {xy[0], xy[1]};
  }
  m.pose.velocity = velocity;
  m.pose.position = platform.position + velocity * c.lookahead_s;
  m.pose.time_s = c.lookahead_s;
  return m;
}

}  // namespace

RewardCase load_reward_case(const std::filesystem::path& file, PluginRegistry& registry) {
  const ConfigNode root = ConfigNode::load_file(file);
  root.allow_keys({"reward", "lookahead_s", "process_noise", "belief", "platforms", "actions", "seed"});
  const std::filesystem::path base = file.parent_path();
  RewardCase out;
  const PluginReference reward = config::read_plugin_reference(root.require("reward"), PluginKind::kReward,
                                                               registry, base);
  try {
    out.reward = PluginRegistry::create_reward(reward.plugin, reward.parameters);
  } catch (const PluginError& e) {
    root.require("reward").fail(e.what());
  }
  out.lookahead_s = root.required_real("lookahead_s", 0.0);
  out.process_noise = root.real("process_noise", 0.0, 0.0);
  out.seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0));
  read_belief(root, out);
  read_platforms(root, registry, base, out);
  const ConfigNode actions = root.require("actions");
  const auto joint_actions = actions.items();
  if (joint_actions.empty()) actions.fail("give at least one joint action");
  for (const auto& joint : joint_actions) {
    const auto per_platform = joint.items();
    if (per_platform.size() != out.platforms.size()) {
      joint.fail("expected one entry per platform (" + std::to_string(out.platforms.size()) + "), got " +
                 std::to_string(per_platform.size()));
    }
    std::vector<PlannedMeasurement> plan;
    for (std::size_t j = 0; j < per_platform.size(); ++j) plan.push_back(read_platform_action(per_platform[j], out, j));
    out.actions.push_back(std::move(plan));
  }
  return out;
}

}  // namespace infosched
