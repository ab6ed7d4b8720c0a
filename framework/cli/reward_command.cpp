// `infosched reward CASE.json`: evaluate a reward on a given belief for a list
// of candidate joint actions, JSON in and out (debugging and cross-checking).
// The belief is given at the decision time and predicted over lookahead_s with
// the CV model of q = process_noise; each platform moves to position + v T.

#include <Eigen/Cholesky>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "infosched/errors.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/plugin/plugin_registry.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/tracking/ukf_update.hpp"

namespace infosched::cli {

namespace {

using nlohmann::json;

// A JSON value with the key path that leads to it, for messages.
struct Node {
  const json& value;
  std::string path;
  std::string file;

  [[noreturn]] void fail(const std::string& problem) const {
    throw ConfigError(SourceLocation{file, 0, 0, path}, problem);
  }
  Node at(const std::string& key) const {
    if (!value.is_object()) fail("expected an object");
    if (!value.contains(key)) Node{value, path.empty() ? key : path + "." + key, file}.fail("missing required key");
    return Node{value.at(key), path.empty() ? key : path + "." + key, file};
  }
  bool has(const std::string& key) const { return value.is_object() && value.contains(key); }
  Node item(std::size_t i) const { return Node{value.at(i), path + "[" + std::to_string(i) + "]", file}; }
  std::size_t size(const char* what) const {
    if (!value.is_array()) fail(std::string("expected a list of ") + what);
    return value.size();
  }
  double number() const {
    if (!value.is_number()) fail("expected a number, got " + value.dump());
    return value.get<double>();
  }
  std::vector<double> numbers(std::size_t n) const {
    if (!value.is_array() || value.size() != n) fail("expected a list of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(item(i).number());
    return out;
  }
};

ParameterSet parameters(const Node& node, const PluginDescriptor& d) {
  std::map<std::string, ParameterValue> given;
  if (node.has("params")) {
    const Node params = node.at("params");
    if (!params.value.is_object()) params.fail("expected an object of parameters");
    for (const auto& [key, v] : params.value.items()) {
      const ParameterSpec* spec = find_parameter(d.parameters, key);
      if (v.is_boolean()) {
        given[key] = v.get<bool>();
      } else if (v.is_number_integer() && !(spec && spec->type == ParameterType::kReal)) {
        given[key] = v.get<std::int64_t>();
      } else if (v.is_number()) {
        given[key] = v.get<double>();
      } else if (v.is_string()) {
        given[key] = v.get<std::string>();
      } else if (v.is_array()) {
        given[key] = v.get<std::vector<double>>();
      } else {
        Node{v, params.path + "." + key, node.file}.fail("unsupported parameter value " + v.dump());
      }
    }
  }
  try {
    return ParameterSet::resolve(d.parameters, given);
  } catch (const ParameterError& e) {
    node.fail(e.what());
  }
}

int evaluate_case(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(SourceLocation{file, 0, 0, ""}, "cannot be read");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ConfigError(SourceLocation{file, 0, 0, ""}, std::string("invalid JSON: ") + e.what());
  }
  const Node root{doc, "", file};
  if (!doc.is_object()) root.fail("the top level must be an object");
  PluginRegistry registry = default_registry();

  const Node reward_node = root.at("reward");
  PluginInfo reward_plugin;
  try {
    reward_plugin = registry.resolve(PluginKind::kReward, reward_node.at("plugin").value.get<std::string>());
  } catch (const PluginError& e) {
    reward_node.at("plugin").fail(e.what());
  }
  const auto reward = PluginRegistry::create_reward(reward_plugin, parameters(reward_node, *reward_plugin.descriptor));
  const double lookahead = root.at("lookahead_s").number();
  const double q = root.has("process_noise") ? root.at("process_noise").number() : 0.0;
  if (lookahead < 0.0) root.at("lookahead_s").fail("must be >= 0");

  BeliefView belief;
  belief.time_s = lookahead;
  const Node hypotheses = root.at("belief").at("hypotheses");
  for (std::size_t h = 0; h < hypotheses.size("hypotheses"); ++h) {
    const Node hyp = hypotheses.item(h);
    const double p = hyp.at("probability").number();
    if (p < 0.0 || p > 1.0) hyp.at("probability").fail("must be in [0, 1]");
    belief.hypothesis_probabilities.push_back(p);
    const Node targets = hyp.at("targets");
    const std::size_t r = targets.size("targets");
    for (std::size_t i = 0; i < r; ++i) {
      const Node components = targets.item(i).at("components");
      for (std::size_t a = 0; a < components.size("components"); ++a) {
        const Node c = components.item(a);
        GaussianComponent g;
        g.weight = c.at("weight").number();
        if (g.weight < 0.0) c.at("weight").fail("must be >= 0");
        const auto mean = c.at("mean").numbers(4);
        g.mean << mean[0], mean[1], mean[2], mean[3];
        const Node cov = c.at("covariance");
        if (cov.size("rows") != 4) cov.fail("expected a 4x4 matrix");
        for (std::size_t row = 0; row < 4; ++row) {
          const auto values = cov.item(row).numbers(4);
          for (std::size_t col = 0; col < 4; ++col) g.covariance(static_cast<int>(row), static_cast<int>(col)) = values[col];
        }
        if (!is_symmetric_positive_definite(g.covariance)) cov.fail("must be symmetric positive definite");
        const GaussianComponent predicted = predict_component(g, q, lookahead);
        belief.components.push_back({p * g.weight / static_cast<double>(r), predicted.mean, predicted.covariance,
                                     static_cast<int>(h), static_cast<int>(i)});
      }
    }
  }

  struct Platform {
    Vector2 position;
    std::vector<std::shared_ptr<SensorModel>> sensors;
  };
  std::vector<Platform> platforms;
  const Node platform_nodes = root.at("platforms");
  for (std::size_t j = 0; j < platform_nodes.size("platforms"); ++j) {
    const Node pn = platform_nodes.item(j);
    const auto position = pn.at("position").numbers(2);
    Platform platform{{position[0], position[1]}, {}};
    const Node sensors = pn.at("sensors");
    for (std::size_t s = 0; s < sensors.size("sensors"); ++s) {
      const Node sn = sensors.item(s);
      PluginInfo plugin;
      try {
        plugin = registry.resolve(PluginKind::kSensor, sn.at("plugin").value.get<std::string>());
        platform.sensors.push_back(PluginRegistry::create_sensor(plugin, parameters(sn, *plugin.descriptor)));
      } catch (const PluginError& e) {
        sn.fail(e.what());
      }
    }
    if (platform.sensors.empty()) sensors.fail("a platform needs at least one sensor");
    platforms.push_back(std::move(platform));
  }

  json rewards = json::array(), errors = json::array();
  const Node actions = root.at("actions");
  auto rng = make_keyed_generator(root.has("seed") ? static_cast<std::uint64_t>(root.at("seed").number()) : 1);
  for (std::size_t k = 0; k < actions.size("joint actions"); ++k) {
    const Node joint = actions.item(k);
    if (joint.size("platform actions") != platforms.size()) {
      joint.fail("expected one entry per platform (" + std::to_string(platforms.size()) + ")");
    }
    std::vector<PlannedMeasurement> plan;
    for (std::size_t j = 0; j < platforms.size(); ++j) {
      const Node a = joint.item(j);
      PlannedMeasurement m;
      m.platform = static_cast<int>(j);
      const double sensor_index = a.has("sensor") ? a.at("sensor").number() : 0.0;
      if (sensor_index < 0 || sensor_index >= static_cast<double>(platforms[j].sensors.size()) ||
          sensor_index != std::floor(sensor_index)) {
        a.at("sensor").fail("must be an index below " + std::to_string(platforms[j].sensors.size()));
      }
      m.sensor = static_cast<int>(sensor_index);
      m.model = platforms[j].sensors[static_cast<std::size_t>(m.sensor)].get();
      for (const auto& spec : m.model->settings()) {
        double v = spec.default_value;
        if (a.has("setting") && a.at("setting").has(spec.name)) v = a.at("setting").at(spec.name).number();
        if (v < spec.min || v > spec.max) a.at("setting").at(spec.name).fail("outside [" + std::to_string(spec.min) + ", " + std::to_string(spec.max) + "]");
        m.setting.push_back(v);
      }
      const auto v = a.has("velocity") ? a.at("velocity").numbers(2) : std::vector<double>{0.0, 0.0};
      m.pose.velocity = {v[0], v[1]};
      m.pose.position = platforms[j].position + m.pose.velocity * lookahead;
      m.pose.time_s = lookahead;
      plan.push_back(m);
    }
    const RewardEstimate e = reward->evaluate(belief, plan, rng);
    rewards.push_back(e.value);
    errors.push_back(e.std_error);
  }
  std::cout << json{{"rewards", rewards}, {"std_errors", errors}}.dump(2) << "\n";
  return 0;
}

}  // namespace

void add_reward_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("reward", "evaluate a reward on a belief for candidate actions (JSON in and out)");
  auto file = std::make_shared<std::string>();
  cmd->add_option("CASE", *file, "case file (JSON); see docs/outputs.md")->required();
  cmd->callback([&selected, file] { selected = [file] { return evaluate_case(*file); }; });
}

}  // namespace infosched::cli
