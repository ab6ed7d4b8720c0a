#include "infosched/config/reward_case.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "config/config_node.hpp"
#include "config/shared_readers.hpp"
#include "infosched/belief/target_share.hpp"
#include "infosched/policy/policy.hpp"
#include "infosched/sensing/ukf_update.hpp"

namespace infosched {

using config::ConfigNode;

namespace {

// Tolerance on probabilities and weights that must sum to one: rounding in a
// file written with a few digits, not a different belief.
constexpr double kSumTolerance = 1e-6;
// Joint actions an action_spaces product may hold (memory, not a model limit).
constexpr std::size_t kMaxJointActions = 10'000'000;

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
        b.weight = c.weight * target_share(p, existence[i], expected_targets);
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
    node.allow_keys({"position", "max_speed_mps", "sensors"});
    const ConfigNode position = node.require("position");
    const auto xy = position.as_real_list();
    if (xy.size() != 2) position.fail("expected [x, y] in metres");
    RewardCase::Platform platform;
    platform.position = {xy[0], xy[1]};
    platform.max_speed_mps = node.real("max_speed_mps", 0.0, 0.0, 1e6);
    const ConfigNode sensors = node.require("sensors");
    for (const auto& s : sensors.items()) {
      const PluginReference ref = config::read_plugin_reference(s, PluginKind::kSensor, registry, base);
      try {
        platform.sensors.push_back(PluginRegistry::create_sensor(ref.plugin, ref.parameters));
        platform.sensor_names.push_back(ref.plugin.descriptor->name);
      } catch (const PluginError& e) {
        s.fail(e.what());
      }
    }
    if (platform.sensors.empty()) sensors.fail("a platform needs at least one sensor");
    out.platforms.push_back(std::move(platform));
  }
}

// A platform's measurement at the end of the look-ahead: sensor `sensor`
// with `setting`, the platform moved at `velocity`.
PlannedMeasurement planned(const RewardCase& c, std::size_t j, int sensor, SensorSetting setting, Vector2 velocity) {
  PlannedMeasurement m;
  m.platform = static_cast<int>(j);
  m.sensor = sensor;
  m.model = c.platforms[j].sensors[static_cast<std::size_t>(sensor)].get();
  m.setting = setting;
  m.pose.velocity = velocity;
  m.pose.position = c.platforms[j].position + velocity * c.lookahead_s;
  m.pose.time_s = c.lookahead_s;
  return m;
}

PlannedMeasurement read_platform_action(const ConfigNode& a, const RewardCase& c, std::size_t j) {
  a.expect_map();
  a.allow_keys({"sensor", "setting", "velocity"});
  const RewardCase::Platform& platform = c.platforms[j];
  const int sensor = static_cast<int>(a.integer("sensor", 0, 0, static_cast<std::int64_t>(platform.sensors.size()) - 1));
  const auto specs = platform.sensors[static_cast<std::size_t>(sensor)]->settings();
  const auto setting = a.get("setting");
  if (setting) config::check_setting_names(*setting, specs, "sensor " + std::to_string(sensor));
  SensorSetting values;
  for (const auto& spec : specs) {
    values.push_back(setting ? setting->real(spec.name, spec.default_value, spec.min, spec.max) : spec.default_value);
  }
  Vector2 velocity = Vector2::Zero();
  if (const auto v = a.get("velocity")) {
    const auto xy = v->as_real_list();
    if (xy.size() != 2) v->fail("expected [vx, vy] in m/s");
    velocity = {xy[0], xy[1]};
  }
  return planned(c, j, sensor, values, velocity);
}

// One platform's choices: null (it takes no measurement), or {sensors: [i],
// settings: {plugin: {setting: values}}, velocities: [[vx, vy], ...] or
// {directions, speeds} (needs the platform's max_speed_mps)}; the product of
// sensor settings and velocities. nullopt stands for no measurement.
std::vector<std::optional<PlannedMeasurement>> read_platform_space(const ConfigNode& s, const RewardCase& c,
                                                                    std::size_t j) {
  if (s.is_null()) return {std::nullopt};
  s.expect_map();
  s.allow_keys({"sensors", "settings", "velocities"});
  const RewardCase::Platform& platform = c.platforms[j];
  std::vector<std::int64_t> sensors{0};
  if (auto list = s.get("sensors")) {
    sensors.clear();
    for (const auto& item : list->items()) {
      const auto i = item.as_integer();
      if (i < 0 || i >= static_cast<std::int64_t>(platform.sensors.size())) {
        item.fail("platform " + std::to_string(j) + " has sensors 0 to " + std::to_string(platform.sensors.size() - 1));
      }
      sensors.push_back(i);
    }
    if (sensors.empty()) list->fail("give at least one sensor index (or null for a platform that takes no measurement)");
  }
  const auto settings = s.get("settings");
  if (settings) {
    settings->expect_map();
    std::vector<std::string> allowed = platform.sensor_names;
    settings->allow_keys(allowed);
  }
  std::vector<Vector2> velocities{Vector2::Zero()};
  if (auto v = s.get("velocities")) {
    if (v->is_map()) {
      v->allow_keys({"directions", "speeds"});
      if (!(platform.max_speed_mps > 0.0)) v->fail("a velocity grid needs the platform's max_speed_mps");
      velocities = velocity_grid(static_cast<int>(v->integer("directions", 8, 1, 1000)),
                                 static_cast<int>(v->integer("speeds", 1, 1, 1000)), platform.max_speed_mps);
      velocities.insert(velocities.begin(), Vector2::Zero());  // standing still is a choice too
    } else {
      velocities.clear();
      for (const auto& item : v->items()) {
        const auto xy = item.as_real_list();
        if (xy.size() != 2) item.fail("expected [vx, vy] in m/s");
        velocities.emplace_back(xy[0], xy[1]);
      }
      if (velocities.empty()) v->fail("give at least one velocity");
    }
  }
  std::vector<std::optional<PlannedMeasurement>> out;
  for (const auto sensor : sensors) {
    const std::string& name = platform.sensor_names[static_cast<std::size_t>(sensor)];
    const std::optional<ConfigNode> own = settings ? settings->get(name) : std::nullopt;
    const std::vector<SensorSetting> combos = config::setting_combinations(
        own, platform.sensors[static_cast<std::size_t>(sensor)]->settings(), "sensor '" + name + "'");
    for (const auto& setting : combos) {
      for (const auto& velocity : velocities) out.emplace_back(planned(c, j, static_cast<int>(sensor), setting, velocity));
    }
  }
  return out;
}

}  // namespace

RewardCase load_reward_case(const std::filesystem::path& file, PluginRegistry& registry) {
  const ConfigNode root = ConfigNode::load_file(file);
  root.allow_keys({"reward", "lookahead_s", "process_noise", "belief", "platforms", "actions", "action_spaces",
                   "top_k", "seed"});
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
  const auto actions = root.get("actions"), spaces = root.get("action_spaces");
  if (actions && spaces) spaces->fail("give actions or action_spaces, not both");
  if (!actions && !spaces) {
    SourceLocation where = root.where();
    where.key_path = "actions";
    throw ConfigError(where, "missing required key 'actions' (a list of joint actions), or give action_spaces (one "
                             "per platform; every joint action of their product is scored)");
  }
  if (actions) {
    const auto joint_actions = actions->items();
    if (joint_actions.empty()) actions->fail("give at least one joint action");
    for (const auto& joint : joint_actions) {
      const auto per_platform = joint.items();
      if (per_platform.size() != out.platforms.size()) {
        joint.fail("expected one entry per platform (" + std::to_string(out.platforms.size()) + "), got " +
                   std::to_string(per_platform.size()));
      }
      std::vector<PlannedMeasurement> plan;
      for (std::size_t j = 0; j < per_platform.size(); ++j) {
        if (per_platform[j].is_null()) continue;  // it takes no measurement
        plan.push_back(read_platform_action(per_platform[j], out, j));
      }
      out.actions.push_back(std::move(plan));
    }
  } else {
    const auto per_platform = spaces->items();
    if (per_platform.size() != out.platforms.size()) {
      spaces->fail("expected one action space per platform (" + std::to_string(out.platforms.size()) + "), got " +
                   std::to_string(per_platform.size()));
    }
    std::vector<std::vector<std::optional<PlannedMeasurement>>> choices;
    std::size_t total = 1;
    for (std::size_t j = 0; j < per_platform.size(); ++j) {
      choices.push_back(read_platform_space(per_platform[j], out, j));
      total *= choices.back().size();
      if (total > kMaxJointActions) {
        spaces->fail("the product of the action spaces has more than " + std::to_string(kMaxJointActions) +
                     " joint actions");
      }
    }
    for (std::size_t a = 0; a < total; ++a) {
      std::vector<PlannedMeasurement> plan;
      std::size_t rest = a, stride = total;
      for (std::size_t j = 0; j < choices.size(); ++j) {  // the last platform varies fastest
        stride /= choices[j].size();
        const auto& choice = choices[j][rest / stride];
        rest %= stride;
        if (choice) plan.push_back(*choice);
      }
      out.actions.push_back(std::move(plan));
    }
  }
  out.top_k = static_cast<std::size_t>(root.integer("top_k", 0, 0, 1000000));
  return out;
}

}  // namespace infosched
