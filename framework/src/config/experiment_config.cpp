#include "infosched/config/experiment_config.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "config/config_node.hpp"
#include "config/shared_readers.hpp"
#include "infosched/config/entry_option_keys.hpp"
#include "infosched/config/experiment_option_keys.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/metrics/metric_option_keys.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/tracking/tracker_option_keys.hpp"
#include "infosched/util/suggest.hpp"

namespace infosched {

using config::ConfigNode;
using config::read_mixture;
using config::read_plugin_reference;

namespace {

std::string unique_name(const ConfigNode& owner, std::set<std::string>& seen,
                        const std::string& what) {
  const ConfigNode name_node = owner.require("name");
  std::string name = name_node.as_string();
  if (name.empty()) name_node.fail(what + " name must not be empty");
  if (!seen.insert(name).second) name_node.fail("another " + what + " is already named '" + name + "'");
  return name;
}

Vector2 read_point(const ConfigNode& node) {
  const auto v = node.as_real_list();
  if (v.size() != 2) node.fail("expected a point [x, y] in m, got " + std::to_string(v.size()) + " numbers");
  return {v[0], v[1]};
}

PlatformMotion read_motion(const ConfigNode& node) {
  node.expect_map();
  const ConfigNode type_node = node.require("type");
  const std::string type = type_node.as_string();
  try {
    if (type == "static") {
      node.allow_keys({"type", "position"});
      return PlatformMotion::fixed_at(read_point(node.require("position")));
    }
    MotionEntry entry;
    if (type == "waypoints") {
      read_options(node, waypoints_motion_keys(), "", entry, {"type", "waypoints"});
      std::vector<Vector2> points;
      const ConfigNode list = node.require("waypoints");
      for (const auto& item : list.items()) points.push_back(read_point(item));
      if (points.size() < 2) list.fail("a scripted path needs at least two waypoints");
      return PlatformMotion::waypoints(std::move(points), entry.speed_mps);
    }
    if (type == "controlled") {
      read_options(node, controlled_motion_keys(), "", entry, {"type", "position"});
      return PlatformMotion::controlled(read_point(node.require("position")), entry.max_speed_mps);
    }
  } catch (const ParameterError& e) {
    node.fail(e.what());
  }
  const std::vector<std::string> kinds{"static", "waypoints", "controlled"};
  const std::string hint = closest_match(type, kinds);
  type_node.fail("unknown motion type '" + type + "'" +
                 (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                 "; allowed: static, waypoints, controlled");
}

// The scenario's scalars (experiment_option_keys) and targets; its
// platforms are read beside it.
void read_scenario(const ConfigNode& node, const std::filesystem::path& base, ExperimentConfig& cfg) {
  read_options(node, experiment_option_keys(), "scenario", cfg, {"targets"});
  Scenario& sc = cfg.scenario;
  const double scan = cfg.scan_period_s;
  std::set<std::string> names;
  const ConfigNode targets = node.require("targets");
  for (const auto& t : targets.items()) {
    t.expect_map();
    TargetInstance tc;
    tc.spec.scan_period_s = scan;
    if (auto file = t.get("trajectory_file")) {
      if (t.get("process_noise_q")) t.require("process_noise_q").fail("a target from a trajectory file has no process noise");
      if (t.get("initial_state")) t.require("initial_state").fail("give initial_state or trajectory_file, not both");
      std::filesystem::path path = file->as_string();
      if (path.is_relative()) path = base / path;
      tc.spec.table = std::make_shared<const TabulatedTrajectory>(TabulatedTrajectory::read_csv(path));
      tc.spec.initial_state = tc.spec.table->state(tc.spec.table->start_s());
      tc.spec.appear_s = tc.spec.table->start_s();
      tc.spec.disappear_s = tc.spec.table->end_s();
    } else {
      const ConfigNode state = t.require("initial_state");
      const auto v = state.as_real_list();
      if (v.size() != 4) state.fail("expected [x, vx, y, vy] (m, m/s), got " + std::to_string(v.size()) + " numbers");
      tc.spec.initial_state << v[0], v[1], v[2], v[3];
    }
    read_options(t, target_option_keys(), "", tc.spec, {"name", "initial_state", "trajectory_file"});
    tc.name = unique_name(t, names, "target");
    if (tc.spec.disappear_s <= tc.spec.appear_s) t.require("disappear_s").fail("must be later than appear_s");
    sc.targets.push_back(std::move(tc));
  }
}

ArrivalModel read_arrival(const ConfigNode& node) {
  node.expect_map();
  const std::string type = node.require("type").as_string();
  ArrivalModel a;
  if (type == "scan") {
    node.allow_keys({"type"});
    return a;
  }
  if (type != "fixed_rate") node.require("type").fail("unknown arrival type '" + type + "'; allowed: scan, fixed_rate");
  read_options(node, fixed_rate_arrival_keys(), "", a, {"type"});
  a.fixed_rate = true;
  if (a.jitter_s >= 0.5 * a.period_s) node.require("jitter_s").fail("must be less than half of period_s");
  return a;
}


TrackerOptions read_tracker(const std::optional<ConfigNode>& node, double scan_period_s) {
  TrackerOptions t;
  t.model.pulse_rate_hz = 1.0 / scan_period_s;
  if (!node) return t;
  // Every scalar option from its one declaration (tracker_option_keys);
  // what relates two options, and the initial tracks, here.
  const auto& keys = tracker_option_keys();
  const std::vector<std::string> sections = sections_of(keys);
  std::vector<std::string> others = sections;
  others.push_back("initial_tracks");
  read_options(*node, keys, "", t, others);
  for (const auto& section : sections) {
    if (auto s = node->get(section)) read_options(*s, keys, section, t);
  }
  if (t.model.birth.max_range_m <= t.model.birth.min_range_m) {  // only a given birth can do this
    const ConfigNode birth = node->require("birth");
    birth.get("max_range_m").value_or(birth.get("min_range_m").value_or(birth)).fail("must be greater than min_range_m");
  }
  if (t.existence_report_threshold < t.budgets.existence_prune_threshold) {
    node->get("existence_report_threshold")
        .value_or(node->get("existence_prune_threshold").value_or(*node))
        .fail("existence_report_threshold must be at least existence_prune_threshold (" +
              std::to_string(t.budgets.existence_prune_threshold) + ")");
  }
  if (!(t.max_beam_rate() > t.min_beam_rate())) {  // only a given scan_timing can do this
    const ConfigNode timing = node->require("scan_timing");
    timing.get("min_period_s").value_or(timing.get("max_period_s").value_or(timing))
        .fail("the scan periods allowed must run from min_period_s up to a longer max_period_s (here " +
              std::to_string(2.0 * kPi / t.max_beam_rate()) + " s to " + std::to_string(2.0 * kPi / t.min_beam_rate()) +
              " s; 0 for either: from the scan period)");
  }
  if (auto undetected = node->get("undetected"); undetected && !t.undetected.validate().empty()) {
    // The key the message names, else the section.
    const std::string problem = t.undetected.validate();
    std::optional<ConfigNode> at;
    for (const char* key : {"x_max_m", "y_max_m", "cell_m", "expected_targets", "appearance_rate_hz"}) {
      if (!at && problem.find(std::string(key)) != std::string::npos) at = undetected->get(key);
    }
    at.value_or(*undetected).fail(problem);
  }
  if (auto tracks = node->get("initial_tracks")) {
    for (const auto& track : tracks->items()) t.model.initial_tracks.push_back(read_mixture(track));
  }
  return t;
}

MetricOptions read_metrics(const std::optional<ConfigNode>& node) {
  MetricOptions m;
  if (!node) return m;
  read_options(*node, metric_option_keys(), "", m, {"windows"});
  if (auto windows = node->get("windows")) {
    std::set<std::string> names{"all"};
    for (const auto& w : windows->items()) {
      ComparisonWindow cw;
      read_options(w, window_option_keys(), "", cw, {"name"});
      cw.name = unique_name(w, names, "window");
      if (cw.to_s <= cw.from_s) w.require("to_s").fail("must be later than from_s");
      m.windows.push_back(cw);
    }
  }
  return m;
}

PlatformChoices read_choices(const std::optional<ConfigNode>& node, const PlatformSpec& platform) {
  PlatformChoices choices;
  std::vector<std::string> sensor_names;
  for (const auto& s : platform.sensors) sensor_names.push_back(s.name);
  std::vector<int> chosen;
  if (node && node->get("sensors")) {
    for (const auto& item : node->require("sensors").items()) {
      const std::string name = item.as_string();
      const auto it = std::find(sensor_names.begin(), sensor_names.end(), name);
      if (it == sensor_names.end()) {
        const std::string hint = closest_match(name, sensor_names);
        item.fail("platform '" + platform.name + "' has no sensor '" + name + "'" +
                  (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; it has: " + join(sensor_names));
      }
      const int index = static_cast<int>(it - sensor_names.begin());
      if (std::find(chosen.begin(), chosen.end(), index) != chosen.end()) item.fail("sensor listed twice");
      chosen.push_back(index);
    }
    if (chosen.empty()) node->require("sensors").fail("list at least one sensor");
  } else {
    for (std::size_t i = 0; i < platform.sensors.size(); ++i) chosen.push_back(static_cast<int>(i));
  }
  const std::optional<ConfigNode> settings = node ? node->get("settings") : std::nullopt;
  if (settings) {
    settings->expect_map();
    for (const auto& [sensor_name, unused] : settings->entries()) {
      const auto it = std::find(sensor_names.begin(), sensor_names.end(), sensor_name);
      if (it == sensor_names.end() ||
          std::find(chosen.begin(), chosen.end(), static_cast<int>(it - sensor_names.begin())) == chosen.end()) {
        unused.fail("settings for '" + sensor_name + "', which is not among this policy's sensors of platform '" +
                    platform.name + "'");
      }
    }
  }
  for (const int index : chosen) {
    const SensorInstance& sensor = platform.sensors[static_cast<std::size_t>(index)];
    const std::optional<ConfigNode> own = settings ? settings->get(sensor.name) : std::nullopt;
    std::vector<SensorSetting> combos =
        config::setting_combinations(own, sensor.model->settings(), "sensor '" + sensor.name + "'");
    choices.sensors.push_back(SensorChoice{index, std::move(combos)});
  }
  if (node) {
    if (auto v = node->get("velocities")) {
      VelocityGridEntry grid;
      read_options(*v, velocity_grid_keys(), "", grid);
      if (!platform.motion.controllable()) {
        v->fail("platform '" + platform.name + "' is not velocity-controlled (motion type 'controlled')");
      }
      choices.directions = static_cast<int>(grid.directions);
      choices.speeds = static_cast<int>(grid.speeds);
      choices.continuous_velocity = grid.continuous;
    }
  }
  return choices;
}

PolicyConfig read_policy(const ConfigNode& p, std::set<std::string>& names,
                         const std::vector<PlatformSpec>& platforms, PluginRegistry& registry,
                         const std::filesystem::path& base) {
  PolicyConfig policy;
  read_options(p, policy_option_keys(), "", policy, {"name", "reward", "search", "actions"});
  policy.name = unique_name(p, names, "policy");
  if (auto reward = p.get("reward")) {
    policy.reward = read_plugin_reference(*reward, PluginKind::kReward, registry, base);
  }
  policy.search = read_plugin_reference(p.require("search"), PluginKind::kSearch, registry, base);
  std::vector<std::optional<ConfigNode>> per_platform(platforms.size());
  if (auto actions = p.get("actions")) {
    for (const auto& a : actions->items()) {
      a.expect_map();
      a.allow_keys({"platform", "sensors", "settings", "velocities"});
      const ConfigNode name_node = a.require("platform");
      const std::string name = name_node.as_string();
      std::vector<std::string> platform_names;
      for (const auto& pc : platforms) platform_names.push_back(pc.name);
      const auto it = std::find(platform_names.begin(), platform_names.end(), name);
      if (it == platform_names.end()) {
        const std::string hint = closest_match(name, platform_names);
        name_node.fail("no platform named '" + name + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                       "; platforms: " + join(platform_names));
      }
      auto& slot = per_platform[static_cast<std::size_t>(it - platform_names.begin())];
      if (slot) name_node.fail("actions for platform '" + name + "' given twice");
      slot = a;
    }
  }
  for (std::size_t i = 0; i < platforms.size(); ++i) {
    policy.platforms.push_back(read_choices(per_platform[i], platforms[i]));
  }
  return policy;
}

// A new track from a receiver starts with existence at most
// birth_rate / (birth_rate + false_alarm_rate); below the prune threshold it
// is removed at once, and the receiver can start nothing.
void check_births_survive_clutter(const ConfigNode& s, const SensorInstance& sc, const TrackerOptions& tracker) {
  const TrackerModel& model = tracker.model;
  const double prune = tracker.budgets.existence_prune_threshold;
  if (!(model.birth_rate_hz > 0.0 && sc.false_alarm_rate_hz > 0.0 && sc.model->initiates_tracks())) return;
  const double start = model.birth_rate_hz / (model.birth_rate_hz + sc.false_alarm_rate_hz);
  if (start >= prune) return;
  std::ostringstream why;
  why << "with tracker.birth.rate_hz " << model.birth_rate_hz << " against " << sc.false_alarm_rate_hz
      << " false alarms per second, a new track from this sensor starts with existence at most " << start
      << ", below tracker.existence_prune_threshold " << prune
      << ", and is removed at once: nothing it sees would be tracked. Raise birth.rate_hz to at least "
      << prune * sc.false_alarm_rate_hz / (1.0 - prune) << ", or lower existence_prune_threshold";
  s.require("false_alarm_rate_hz").fail(why.str());
}

// The platforms and their sensors, into cfg.scenario.platforms and
// cfg.sensor_plugins (the tracker options already read).
void read_platforms(const ConfigNode& root, PluginRegistry& registry, const std::filesystem::path& base,
                    ExperimentConfig& cfg) {
  const ConfigNode platforms = root.require("platforms");
  std::set<std::string> platform_names;
  const auto platform_items = platforms.items();
  if (platform_items.empty()) platforms.fail("at least one platform is required");
  for (const auto& p : platform_items) {
    p.expect_map();
    p.allow_keys({"name", "motion", "sensors"});
    PlatformSpec platform;
    std::vector<PluginReference> plugins;
    platform.name = unique_name(p, platform_names, "platform");
    platform.motion = read_motion(p.require("motion"));
    const ConfigNode sensors = p.require("sensors");
    const auto sensor_items = sensors.items();
    if (sensor_items.empty()) sensors.fail("a platform needs at least one sensor");
    std::set<std::string> sensor_names;
    for (const auto& s : sensor_items) {
      SensorInstance sc;
      read_options(s, sensor_entry_keys(), "", sc, {"name", "plugin", "params", "arrival"});
      const PluginReference plugin = read_plugin_reference(s, PluginKind::kSensor, registry, base, true);
      if (auto arrival = s.get("arrival")) sc.arrival = read_arrival(*arrival);
      sc.name = s.get("name") ? s.require("name").as_string() : plugin.plugin.descriptor->name;
      if (!sensor_names.insert(sc.name).second) {
        (s.get("name") ? s.require("name") : s.require("plugin"))
            .fail("platform '" + platform.name + "' already has a sensor named '" + sc.name +
                  "'; give each a distinct `name`");
      }
      try {
        sc.model = PluginRegistry::create_sensor(plugin.plugin, plugin.parameters);
      } catch (const PluginError& e) {
        throw ConfigError(plugin.where, e.what());
      }
      if (sc.false_alarm_rate_hz > 0.0) {
        // False alarms are uniform over the sensor's measurement space: the
        // tracker's clutter density is 1 / its volume, which must exist.
        SensorSetting defaults;
        for (const auto& spec : sc.model->settings()) defaults.push_back(spec.default_value);
        const double volume = sc.model->measurement_space(platform.motion.pose(0.0), defaults).volume();
        if (!(std::isfinite(volume) && volume > 0.0)) {
          s.require("false_alarm_rate_hz")
              .fail("sensor plugin '" + plugin.plugin.descriptor->name + "' declares a measurement space of volume " +
                    std::to_string(volume) +
                    "; false alarms are drawn uniformly over it, so they need a finite, positive volume (use 0 "
                    "false alarms for this sensor, or fix its measurement_space())");
        }
      }
      check_births_survive_clutter(s, sc, cfg.tracker);
      platform.sensors.push_back(std::move(sc));
      plugins.push_back(plugin);
    }
    cfg.scenario.platforms.push_back(std::move(platform));
    cfg.sensor_plugins.push_back(std::move(plugins));
  }
}

ExperimentConfig read(const ConfigNode& root, const std::filesystem::path& file, PluginRegistry& registry) {
  ExperimentConfig cfg;
  cfg.file = file;
  const auto base =
      file.has_parent_path() ? std::filesystem::absolute(file).parent_path() : std::filesystem::current_path();
  root.allow_keys(
      {"description", "experiment", "plugin_paths", "scenario", "tracker", "metrics", "platforms", "policies"});
  cfg.description = root.string("description", "");

  const ConfigNode exp = root.require("experiment");
  read_options(exp, experiment_option_keys(), "experiment", cfg, {"name", "output_dir"});
  cfg.experiment.name = exp.require("name").as_string();
  if (cfg.experiment.name.empty() || cfg.experiment.name.find_first_of("/\\ ") != std::string::npos) {
    exp.require("name").fail("must be a non-empty name without '/', '\\' or spaces");
  }
  cfg.experiment.output_dir = exp.get("output_dir") ? std::filesystem::path(exp.require("output_dir").as_string())
                                                    : std::filesystem::path("results") / cfg.experiment.name;

  if (auto paths = root.get("plugin_paths")) {
    for (const auto& item : paths->items()) {
      std::filesystem::path p = item.as_string();
      if (p.is_relative()) p = base / p;
      std::error_code ec;
      if (!std::filesystem::exists(p, ec)) item.fail("no such file or directory: " + p.string());
      try {
        if (std::filesystem::is_directory(p, ec)) {
          const auto before = registry.load_problems().size();
          registry.add_directory(p);
          if (registry.load_problems().size() > before) item.fail(registry.load_problems().back());
        } else {
          registry.add_library(p);
        }
      } catch (const PluginError& e) {
        item.fail(e.what());
      }
      cfg.plugin_paths.push_back(p);
    }
  }

  read_scenario(root.require("scenario"), base, cfg);
  cfg.tracker = read_tracker(root.get("tracker"), cfg.scan_period_s);
  cfg.metrics = read_metrics(root.get("metrics"));

  read_platforms(root, registry, base, cfg);
  // A fixed-rate receiver sees each target once per period.
  for (const auto& platform : cfg.scenario.platforms) {
    std::vector<double> rates;
    for (const auto& sensor : platform.sensors) rates.push_back(sensor.arrival.fixed_rate ? 1.0 / sensor.arrival.period_s : 0.0);
    cfg.tracker.model.receiver_pulse_rate_hz.push_back(std::move(rates));
  }

  const ConfigNode policies = root.require("policies");
  std::set<std::string> policy_names;
  const auto policy_items = policies.items();
  if (policy_items.empty()) policies.fail("at least one policy is required");
  // The span of the scenario (platforms' and targets' starting points), for
  // a stand-off no platform could keep.
  Eigen::AlignedBox2d span;
  for (const auto& platform : cfg.scenario.platforms) span.extend(platform.motion.pose(0.0).position);
  for (const auto& target : cfg.scenario.targets) {
    span.extend(Vector2(target.spec.initial_state[kX], target.spec.initial_state[kY]));
  }
  for (const auto& p : policy_items) {
    cfg.policies.push_back(read_policy(p, policy_names, cfg.scenario.platforms, registry, base));
    const PolicyConfig& policy = cfg.policies.back();
    if (policy.undetected_weight > 0.0 && !cfg.tracker.undetected.enabled()) {
      p.require("undetected_weight").fail("needs the tracker's undetected intensity: give tracker.undetected a "
                                          "region (x_min_m < x_max_m, y_min_m < y_max_m)");
    }
    if (policy.undetected_weight > 0.0 && !policy.reward) {
      p.require("undetected_weight").fail("needs a reward (this policy has none)");
    }
    if (policy.stand_off_m <= 0.0) continue;
    bool steers = false;
    for (std::size_t i = 0; i < cfg.scenario.platforms.size(); ++i) {
      steers = steers || (cfg.scenario.platforms[i].motion.controllable() && policy.platforms[i].directions > 0);
    }
    if (!steers) {
      p.require("stand_off_m").fail("this policy steers no platform (give a controlled platform `velocities` "
                                    "under `actions`); a stand-off applies to velocity-controlled platforms");
    }
    const double diagonal = span.isEmpty() ? 0.0 : span.diagonal().norm();
    if (policy.stand_off_m >= diagonal) {
      p.require("stand_off_m").fail("must be less than the scenario's extent (" + std::to_string(diagonal) +
                                    " m across the platforms' and targets' starting points), or no platform "
                                    "could keep it");
    }
  }
  return cfg;
}

template <typename Create>
auto try_create(const PluginReference& ref, Create create) {
  try {
    return create(ref.plugin, ref.parameters);
  } catch (const PluginError& e) {
    throw ConfigError(ref.where, e.what());
  }
}

}  // namespace

// yaml-cpp may still throw on odd input (a mapping used as a key, say); report
// it like every other config error.
template <typename Read>
ExperimentConfig guarded(const std::string& name, Read read_config) {
  try {
    return read_config();
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceLocation{name, e.mark.line + 1, e.mark.column + 1, ""},
                      "unsupported YAML here: " + e.msg);
  }
}

ExperimentConfig load_experiment_config(const std::filesystem::path& file,
                                        PluginRegistry& registry) {
  return guarded(file.string(), [&] { return read(ConfigNode::load_file(file), file, registry); });
}

ExperimentConfig load_experiment_config_from_string(const std::string& text,
                                                    const std::string& name,
                                                    PluginRegistry& registry) {
  return guarded(name, [&] {
    return read(ConfigNode::load_string(text, name), std::filesystem::path(name), registry);
  });
}

void instantiate_plugins(const ExperimentConfig& config) { build_policies(config); }

namespace {

// A search that plans ahead differentiates the reward's closed form along the
// plan and steers platforms with continuous velocities: say so at the search
// if the policy gives it neither.
void check_planning_policy(const ExperimentConfig& config, const PolicyConfig& pc, const Policy& p) {
  const std::string search = "search plugin '" + pc.search.plugin.descriptor->name + "' plans ahead";
  if (!p.reward) {
    throw ConfigError(pc.search.where, search + " on the policy's reward; give the policy a `reward` (renyi or kl)");
  }
  const auto form = p.reward->divergence_form();
  const std::string reward = pc.reward->plugin.descriptor->name;
  if (!form) {
    throw ConfigError(pc.search.where, search + " by differentiating the reward's closed form; reward plugin '" +
                                           reward + "' has none (use renyi or kl)");
  }
  if (!form->separable) {
    throw ConfigError(pc.search.where, search + " with separable rewards only; reward plugin '" + reward +
                                           "' is in mode joint (use mode: separable)");
  }
  bool steers = false;
  for (std::size_t i = 0; i < config.scenario.platforms.size(); ++i) {
    steers = steers || (config.scenario.platforms[i].motion.controllable() && pc.platforms[i].continuous_velocity);
  }
  if (!steers) {
    throw ConfigError(pc.search.where, search + " for velocity-controlled platforms with continuous velocities; "
                                                "this policy has none (give a platform of motion type 'controlled' "
                                                "`velocities: {directions: .., speeds: .., continuous: true}`)");
  }
}

}  // namespace

std::vector<Policy> build_policies(const ExperimentConfig& config) {
  std::vector<Policy> out;
  for (const auto& pc : config.policies) {
    Policy p;
    p.name = pc.name;
    p.lookahead_s = pc.lookahead_s;
    p.stand_off_m = pc.stand_off_m;
    p.undetected_weight = pc.undetected_weight;
    p.decision_budget.evaluations = pc.decision_budget_evaluations;
    p.decision_budget.wall_ms = pc.decision_budget_ms;
    p.platforms = pc.platforms;
    if (pc.reward) p.reward = try_create(*pc.reward, &PluginRegistry::create_reward);
    p.search = try_create(pc.search, &PluginRegistry::create_search);
    if (p.search->capabilities().plans_ahead) check_planning_policy(config, pc, p);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace infosched
