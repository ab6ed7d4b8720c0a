// infosched.Reward, Sensor, Platform, Belief, rewards() and best(): a reward
// scored in process on a belief given as numpy arrays, for many joint actions
// in one call. The arithmetic is the C++ API's (Reward::evaluate on a
// BeliefView and a plan per joint action), and the belief is normalised and
// predicted as `infosched reward` does, so the numbers equal the CLI's.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "infosched/app/loaded_experiment.hpp"
#include "infosched/belief/target_share.hpp"
#include "infosched/math/random.hpp"
#include "infosched/belief/belief_view.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/policy/reward_objective.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/action_space.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/sensing/ukf_update.hpp"

namespace py = pybind11;

namespace infosched::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IntArray = py::array_t<long long, py::array::c_style | py::array::forcecast>;

// Tolerance on weights and probabilities that must sum to one (as the
// reward-case reader): rounding, not a different belief.
constexpr double kSumTolerance = 1e-6;

// Plugins stay loaded for the life of the process: the objects made from them
// may outlive any Python reference to the registry.
PluginRegistry& registry() {
  static auto* r = new PluginRegistry(app::default_registry());
  return *r;
}

ParameterValue to_value(const ParameterSpec& spec, const py::handle& v) {
  switch (spec.type) {
    case ParameterType::kReal: return v.cast<double>();
    case ParameterType::kInteger: return static_cast<std::int64_t>(v.cast<long long>());
    case ParameterType::kBoolean: return v.cast<bool>();
    case ParameterType::kString: return v.cast<std::string>();
    case ParameterType::kRealList: return v.cast<std::vector<double>>();
  }
  return {};
}

// The plugin `name` of `kind` with `params` validated against its schema.
template <typename Make>
auto make_plugin(PluginKind kind, const std::string& name, const py::dict& params, Make make) {
  const PluginInfo plugin = registry().resolve(kind, name);
  std::map<std::string, ParameterValue> given;
  for (const auto& [key, value] : params) {
    const std::string k = key.template cast<std::string>();
    const ParameterSpec* spec = find_parameter(plugin.descriptor->parameters, k);
    if (spec == nullptr) {
      std::string known;
      for (const auto& s : plugin.descriptor->parameters) known += (known.empty() ? "" : ", ") + s.name;
      throw ParameterError(std::string(to_string(kind)) + " '" + name + "': unknown parameter '" + k +
                           "' (known: " + (known.empty() ? "none" : known) + ")");
    }
    try {
      given[k] = to_value(*spec, value);
    } catch (const py::cast_error&) {
      throw ParameterError(std::string(to_string(kind)) + " '" + name + "': parameter '" + k + "' must be " +
                           spec->allowed());
    }
  }
  return make(plugin, ParameterSet::resolve(plugin.descriptor->parameters, given));
}

struct PySensor {
  std::string name;
  std::shared_ptr<const SensorModel> model;
};

struct PyPlatform {
  Vector2 position = Vector2::Zero();
  std::vector<PySensor> sensors;
};

struct PyReward {
  std::string name;
  std::shared_ptr<Reward> reward;
};

struct PySearch {
  std::string name;
  std::shared_ptr<ActionSearch> search;
};

// A belief in the form the rewards see it, from flat component arrays.
struct PyBelief {
  BeliefView view;
};

[[noreturn]] void bad(const std::string& what) { throw py::value_error(what); }

PyBelief make_belief(const Array& weights, const Array& means, const Array& covariances,
                     std::optional<IntArray> target, std::optional<IntArray> hypothesis,
                     std::optional<Array> hypothesis_probabilities, std::optional<Array> existence) {
  if (means.ndim() != 2 || means.shape(1) != kStateDim) bad("means must have shape (n, 4): [x, vx, y, vy] per component");
  const auto n = static_cast<std::size_t>(means.shape(0));
  if (n == 0) bad("give at least one component");
  if (weights.ndim() != 1 || static_cast<std::size_t>(weights.shape(0)) != n) {
    bad("weights must have shape (n,), one per row of means");
  }
  if (covariances.ndim() != 3 || static_cast<std::size_t>(covariances.shape(0)) != n || covariances.shape(1) != 4 ||
      covariances.shape(2) != 4) {
    bad("covariances must have shape (n, 4, 4)");
  }
  const auto index_column = [&](const std::optional<IntArray>& a, const char* what) {
    std::vector<long long> out(n, 0);
    if (!a) return out;
    if (a->ndim() != 1 || static_cast<std::size_t>(a->shape(0)) != n) bad(std::string(what) + " must have shape (n,)");
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = a->at(static_cast<py::ssize_t>(i));
      if (out[i] < 0) bad(std::string(what) + " indices must be >= 0");
    }
    return out;
  };
  const std::vector<long long> tgt = index_column(target, "target"), hyp = index_column(hypothesis, "hypothesis");
  const long long hypotheses = *std::max_element(hyp.begin(), hyp.end()) + 1;
  std::vector<double> probability(static_cast<std::size_t>(hypotheses), hypotheses == 1 ? 1.0 : 0.0);
  if (hypothesis_probabilities) {
    if (hypothesis_probabilities->ndim() != 1 || hypothesis_probabilities->shape(0) != hypotheses) {
      bad("hypothesis_probabilities must have one entry per hypothesis (" + std::to_string(hypotheses) + ")");
    }
    for (long long h = 0; h < hypotheses; ++h) probability[static_cast<std::size_t>(h)] = hypothesis_probabilities->at(h);
  } else if (hypotheses > 1) {
    bad("give hypothesis_probabilities for more than one hypothesis");
  }
  double total = 0.0;
  for (const double p : probability) {
    if (!(p >= 0.0 && p <= 1.0)) bad("hypothesis probabilities must be in [0, 1]");
    total += p;
  }
  if (std::abs(total - 1.0) > kSumTolerance) bad("hypothesis probabilities must sum to 1, got " + std::to_string(total));
  std::vector<double> exist(n, 1.0);
  if (existence) {
    if (existence->ndim() != 1 || static_cast<std::size_t>(existence->shape(0)) != n) {
      bad("existence must have shape (n,): the existence of each component's target");
    }
    for (std::size_t i = 0; i < n; ++i) {
      exist[i] = existence->at(static_cast<py::ssize_t>(i));
      if (!(exist[i] >= 0.0 && exist[i] <= 1.0)) bad("existence must be in [0, 1]");
    }
  }
  // Per (hypothesis, target): the component weights sum to 1 and one
  // existence; per hypothesis the expected number of targets.
  std::map<std::pair<long long, long long>, double> target_weight, target_existence;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights.at(static_cast<py::ssize_t>(i));
    if (!(w >= 0.0) || !std::isfinite(w)) bad("weights must be finite and >= 0 (component " + std::to_string(i) + ")");
    const auto key = std::pair{hyp[i], tgt[i]};
    target_weight[key] += w;
    const auto [it, fresh] = target_existence.emplace(key, exist[i]);
    if (!fresh && it->second != exist[i]) bad("components of one target must share its existence");
  }
  std::vector<double> expected_targets(probability.size(), 0.0);
  for (const auto& [key, w] : target_weight) {
    if (std::abs(w - 1.0) > kSumTolerance) {
      bad("the weights of target " + std::to_string(key.second) + " in hypothesis " + std::to_string(key.first) +
          " must sum to 1, got " + std::to_string(w));
    }
    expected_targets[static_cast<std::size_t>(key.first)] += target_existence[key];
  }
  PyBelief b;
  b.view.hypothesis_probabilities = probability;
  for (std::size_t i = 0; i < n; ++i) {
    BeliefComponent c;
    for (int r = 0; r < kStateDim; ++r) {
      c.mean[r] = means.at(static_cast<py::ssize_t>(i), r);
      for (int k = 0; k < kStateDim; ++k) c.covariance(r, k) = covariances.at(static_cast<py::ssize_t>(i), r, k);
    }
    if (!c.mean.allFinite() || !c.covariance.allFinite()) bad("component " + std::to_string(i) + ": NaN or infinite value");
    if ((c.covariance - c.covariance.transpose()).cwiseAbs().maxCoeff() >
        1e-9 * std::max(1.0, c.covariance.cwiseAbs().maxCoeff())) {
      bad("covariance of component " + std::to_string(i) + " is not symmetric");
    }
    if (Eigen::LLT<StateMatrix>(c.covariance).info() != Eigen::Success) {
      bad("covariance of component " + std::to_string(i) + " is not positive definite");
    }
    const auto h = static_cast<std::size_t>(hyp[i]);
    const double e = exist[i];
    c.weight = weights.at(static_cast<py::ssize_t>(i)) * target_share(probability[h], e, expected_targets[h]);
    c.hypothesis = static_cast<int>(hyp[i]);
    c.target = static_cast<int>(tgt[i]);
    c.existence = e;
    b.view.components.push_back(c);
  }
  return b;
}

// The belief predicted over lookahead_s with q, as `infosched reward` does.
BeliefView predicted(const PyBelief& b, double lookahead_s, double process_noise) {
  if (!(lookahead_s >= 0.0)) bad("lookahead_s must be >= 0");
  if (!(process_noise >= 0.0)) bad("process_noise must be >= 0");
  BeliefView view = b.view;
  view.time_s = lookahead_s;
  for (auto& c : view.components) {
    GaussianComponent g;
    g.weight = c.weight;
    g.mean = c.mean;
    g.covariance = c.covariance;
    const GaussianComponent p = predict_component(g, process_noise, lookahead_s);
    c.mean = p.mean;
    c.covariance = p.covariance;
  }
  return view;
}

// One joint action per row: sensor (N, P) indices, velocity (N, P, 2),
// settings (N, P, S) (NaN or missing: the sensor's default).
std::vector<std::vector<PlannedMeasurement>> plans(const std::vector<PyPlatform>& platforms, const IntArray& sensor,
                                                   const std::optional<Array>& velocity,
                                                   const std::optional<Array>& settings, double lookahead_s) {
  const auto p = static_cast<py::ssize_t>(platforms.size());
  if (p == 0) bad("give at least one platform");
  if (sensor.ndim() != 2 || sensor.shape(1) != p) bad("sensor must have shape (N, " + std::to_string(p) + "): a sensor index per platform");
  const py::ssize_t n = sensor.shape(0);
  if (velocity && (velocity->ndim() != 3 || velocity->shape(0) != n || velocity->shape(1) != p || velocity->shape(2) != 2)) {
    bad("velocity must have shape (N, " + std::to_string(p) + ", 2)");
  }
  if (settings && (settings->ndim() != 3 || settings->shape(0) != n || settings->shape(1) != p)) {
    bad("settings must have shape (N, " + std::to_string(p) + ", S)");
  }
  std::vector<std::vector<PlannedMeasurement>> out(static_cast<std::size_t>(n));
  for (py::ssize_t a = 0; a < n; ++a) {
    for (py::ssize_t j = 0; j < p; ++j) {
      const PyPlatform& platform = platforms[static_cast<std::size_t>(j)];
      const long long s = sensor.at(a, j);
      if (s < 0) continue;  // this platform takes no measurement in this action
      if (s >= static_cast<long long>(platform.sensors.size())) {
        bad("action " + std::to_string(a) + ": platform " + std::to_string(j) + " has no sensor " + std::to_string(s));
      }
      PlannedMeasurement m;
      m.platform = static_cast<int>(j);
      m.sensor = static_cast<int>(s);
      m.model = platform.sensors[static_cast<std::size_t>(s)].model.get();
      const auto specs = m.model->settings();
      for (std::size_t k = 0; k < specs.size(); ++k) {
        double v = specs[k].default_value;
        if (settings && static_cast<py::ssize_t>(k) < settings->shape(2) && !std::isnan(settings->at(a, j, k))) {
          v = settings->at(a, j, static_cast<py::ssize_t>(k));
          if (v < specs[k].min || v > specs[k].max) {
            bad("action " + std::to_string(a) + ": " + specs[k].name + " = " + std::to_string(v) + " is outside [" +
                std::to_string(specs[k].min) + ", " + std::to_string(specs[k].max) + "]");
          }
        }
        m.setting.push_back(v);
      }
      const Vector2 v = velocity ? Vector2(velocity->at(a, j, 0), velocity->at(a, j, 1)) : Vector2::Zero();
      if (!v.allFinite()) bad("action " + std::to_string(a) + ": velocity is not finite");
      m.pose.velocity = v;
      m.pose.position = platform.position + v * lookahead_s;
      m.pose.time_s = lookahead_s;
      out[static_cast<std::size_t>(a)].push_back(m);
    }
  }
  return out;
}

py::array_t<double> rewards(const PyReward& reward, const PyBelief& belief, const std::vector<PyPlatform>& platforms,
                            const IntArray& sensor, const std::optional<Array>& velocity,
                            const std::optional<Array>& settings, double lookahead_s, double process_noise,
                            std::uint64_t seed) {
  const BeliefView view = predicted(belief, lookahead_s, process_noise);
  const auto all = plans(platforms, sensor, velocity, settings, lookahead_s);
  py::array_t<double> out(static_cast<py::ssize_t>(all.size()));
  auto values = out.mutable_unchecked<1>();
  {
    py::gil_scoped_release released;
    auto rng = make_keyed_generator(seed);
    for (std::size_t a = 0; a < all.size(); ++a) {
      values(static_cast<py::ssize_t>(a)) = all[a].empty() ? 0.0 : reward.reward->evaluate(view, all[a], rng).value;
    }
  }
  return out;
}

// The product of per-platform action lists, as (sensor, velocity, settings)
// arrays; each space is {"sensor": (m,), "velocity": (m, 2), "settings": (m, S)}.
struct Product {
  IntArray sensor;
  Array velocity, settings;
  std::vector<std::size_t> sizes;  // each platform's number of actions
};

Product product(const std::vector<py::dict>& spaces) {
  std::vector<IntArray> sensors;
  std::vector<Array> velocities, settings;
  std::size_t total = 1, width = 0;
  for (std::size_t j = 0; j < spaces.size(); ++j) {
    const py::dict& s = spaces[j];
    if (!s.contains("sensor")) bad("action space " + std::to_string(j) + ": give 'sensor' (an index per action)");
    IntArray sensor = s["sensor"].cast<IntArray>();
    if (sensor.ndim() != 1 || sensor.shape(0) == 0) bad("action space " + std::to_string(j) + ": 'sensor' must have shape (m,), m >= 1");
    const py::ssize_t m = sensor.shape(0);
    Array velocity = s.contains("velocity") ? s["velocity"].cast<Array>() : Array(std::vector<py::ssize_t>{m, 2});
    if (!s.contains("velocity")) std::fill(velocity.mutable_data(), velocity.mutable_data() + 2 * m, 0.0);
    if (velocity.ndim() != 2 || velocity.shape(0) != m || velocity.shape(1) != 2) {
      bad("action space " + std::to_string(j) + ": 'velocity' must have shape (m, 2)");
    }
    Array setting = s.contains("settings") ? s["settings"].cast<Array>() : Array(std::vector<py::ssize_t>{m, 0});
    if (setting.ndim() != 2 || setting.shape(0) != m) bad("action space " + std::to_string(j) + ": 'settings' must have shape (m, S)");
    width = std::max(width, static_cast<std::size_t>(setting.shape(1)));
    total *= static_cast<std::size_t>(m);
    if (total > 10'000'000) bad("the product of the action spaces has more than 10^7 joint actions");
    sensors.push_back(sensor);
    velocities.push_back(velocity);
    settings.push_back(setting);
  }
  const auto p = static_cast<py::ssize_t>(spaces.size()), n = static_cast<py::ssize_t>(total),
             w = static_cast<py::ssize_t>(width);
  Product out{IntArray({n, p}), Array({n, p, py::ssize_t{2}}), Array({n, p, w}), {}};
  for (const auto& sensor : sensors) out.sizes.push_back(static_cast<std::size_t>(sensor.shape(0)));
  auto so = out.sensor.mutable_unchecked<2>();
  auto vo = out.velocity.mutable_unchecked<3>();
  auto to = out.settings.mutable_unchecked<3>();
  for (py::ssize_t a = 0; a < n; ++a) {
    py::ssize_t rest = a;
    for (py::ssize_t j = p - 1; j >= 0; --j) {  // the last platform varies fastest
      const py::ssize_t m = sensors[static_cast<std::size_t>(j)].shape(0), i = rest % m;
      rest /= m;
      so(a, j) = sensors[static_cast<std::size_t>(j)].at(i);
      vo(a, j, 0) = velocities[static_cast<std::size_t>(j)].at(i, 0);
      vo(a, j, 1) = velocities[static_cast<std::size_t>(j)].at(i, 1);
      const Array& st = settings[static_cast<std::size_t>(j)];
      for (py::ssize_t k = 0; k < w; ++k) to(a, j, k) = k < st.shape(1) ? st.at(i, k) : std::nan("");
    }
  }
  return out;
}

py::dict best(const PyReward& reward, const PyBelief& belief, const std::vector<PyPlatform>& platforms,
              const std::vector<py::dict>& action_spaces, int k, double lookahead_s, double process_noise,
              std::uint64_t seed) {
  if (action_spaces.size() != platforms.size()) bad("give one action space per platform");
  if (k < 1) bad("k must be >= 1");
  const Product joint = product(action_spaces);
  const py::array_t<double> values =
      rewards(reward, belief, platforms, joint.sensor, joint.velocity, joint.settings, lookahead_s, process_noise, seed);
  const auto n = static_cast<std::size_t>(values.shape(0));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  const std::size_t top = std::min<std::size_t>(n, static_cast<std::size_t>(k));
  const double* v = values.data();
  // Highest first; ties keep the enumeration order, so the result is stable.
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(top), order.end(),
                    [v](std::size_t a, std::size_t b) { return v[a] > v[b] || (v[a] == v[b] && a < b); });
  py::array_t<long long> index(static_cast<py::ssize_t>(top));
  py::array_t<double> best_values(static_cast<py::ssize_t>(top));
  const auto p = static_cast<py::ssize_t>(platforms.size());
  py::array_t<long long> choice({static_cast<py::ssize_t>(top), p});
  for (std::size_t i = 0; i < top; ++i) {
    index.mutable_at(static_cast<py::ssize_t>(i)) = static_cast<long long>(order[i]);
    best_values.mutable_at(static_cast<py::ssize_t>(i)) = v[order[i]];
    // The index into each platform's space.
    std::size_t rest = order[i];
    for (py::ssize_t j = p - 1; j >= 0; --j) {
      const std::size_t m = joint.sizes[static_cast<std::size_t>(j)];
      choice.mutable_at(static_cast<py::ssize_t>(i), j) = static_cast<long long>(rest % m);
      rest /= m;
    }
  }
  py::dict out;
  out["rewards"] = best_values;
  out["joint_index"] = index;
  out["choice"] = choice;
  out["evaluated"] = n;
  return out;
}

// One platform's space for a search plugin: {sensors: [i] (default [0]),
// settings: {i: [[v, ...], ...]} (each a value per declared setting; default
// the sensor's defaults), velocities (m, 2) (default standing still),
// max_speed_mps (> 0: also the whole disk, for continuous searches)}.
PlatformActionSpace search_space(const py::dict& s, const PyPlatform& platform, std::size_t j) {
  const std::string where = "action space " + std::to_string(j) + ": ";
  std::vector<long long> sensors{0};
  if (s.contains("sensors")) sensors = s["sensors"].cast<std::vector<long long>>();
  if (sensors.empty()) bad(where + "give at least one sensor index");
  const py::dict settings = s.contains("settings") ? s["settings"].cast<py::dict>() : py::dict();
  std::vector<SensorChoice> choices;
  for (const long long i : sensors) {
    if (i < 0 || i >= static_cast<long long>(platform.sensors.size())) bad(where + "no sensor " + std::to_string(i));
    const auto specs = platform.sensors[static_cast<std::size_t>(i)].model->settings();
    SensorChoice choice{static_cast<int>(i), {}};
    if (settings.contains(py::int_(i))) {
      for (const auto& values : settings[py::int_(i)].cast<std::vector<std::vector<double>>>()) {
        if (values.size() != specs.size()) {
          bad(where + "sensor " + std::to_string(i) + " has " + std::to_string(specs.size()) + " settings, got " +
              std::to_string(values.size()) + " values");
        }
        SensorSetting setting;
        for (std::size_t k = 0; k < values.size(); ++k) {
          if (values[k] < specs[k].min || values[k] > specs[k].max) bad(where + specs[k].name + " out of its range");
          setting.push_back(values[k]);
        }
        choice.settings.push_back(setting);
      }
    } else {
      SensorSetting defaults;
      for (const auto& spec : specs) defaults.push_back(spec.default_value);
      choice.settings.push_back(defaults);
    }
    if (choice.settings.empty()) bad(where + "give at least one setting of sensor " + std::to_string(i));
    choices.push_back(std::move(choice));
  }
  std::vector<Vector2> velocities{Vector2::Zero()};
  if (s.contains("velocities")) {
    const Array v = s["velocities"].cast<Array>();
    if (v.ndim() != 2 || v.shape(1) != 2 || v.shape(0) == 0) bad(where + "velocities must have shape (m, 2), m >= 1");
    velocities.clear();
    for (py::ssize_t k = 0; k < v.shape(0); ++k) velocities.emplace_back(v.at(k, 0), v.at(k, 1));
  }
  const double max_speed = s.contains("max_speed_mps") ? s["max_speed_mps"].cast<double>() : 0.0;
  try {
    return PlatformActionSpace(std::move(choices), std::move(velocities), max_speed);
  } catch (const ParameterError& e) {
    bad(where + e.what());
  }
}

py::dict run_search(const PySearch& search, const PyReward& reward, const PyBelief& belief,
                    const std::vector<PyPlatform>& platforms, const std::vector<py::dict>& action_spaces,
                    double lookahead_s, double process_noise, std::uint64_t seed) {
  if (action_spaces.size() != platforms.size()) bad("give one action space per platform");
  const BeliefView view = predicted(belief, lookahead_s, process_noise);
  std::vector<PlatformActionSpace> spaces;
  std::vector<PlatformAtDecision> at(platforms.size());
  for (std::size_t j = 0; j < platforms.size(); ++j) {
    spaces.push_back(search_space(action_spaces[j], platforms[j], j));
    at[j].now.position = platforms[j].position;
    at[j].controlled = true;
    at[j].scripted_future = at[j].now;
    for (const auto& sensor : platforms[j].sensors) at[j].sensors.push_back(sensor.model.get());
  }
  const ActionSpace space(std::move(spaces));
  DecisionContext context;
  context.belief = &view;
  context.reward = reward.reward.get();
  context.platforms = at;
  context.step_s = lookahead_s;
  SearchResult result;
  double value = 0.0;
  {
    py::gil_scoped_release released;
    auto reward_rng = make_keyed_generator(seed, 1);
    auto search_rng = make_keyed_generator(seed, 2);
    const RewardObjective objective(*reward.reward, view, at, lookahead_s, reward_rng, &context);
    result = search.search->search(objective, space, {}, search_rng);
    value = result.reward ? *result.reward : objective.evaluate(result.action);
  }
  py::list actions;
  for (const auto& a : result.action) {
    std::vector<double> setting;
    for (int k = 0; k < a.setting.size(); ++k) setting.push_back(a.setting[k]);
    actions.append(py::dict(py::arg("sensor") = a.sensor, py::arg("setting") = setting,
                            py::arg("velocity") = std::vector<double>{a.velocity.x(), a.velocity.y()}));
  }
  return py::dict(py::arg("actions") = actions, py::arg("reward") = value, py::arg("evaluations") = result.evaluations);
}

}  // namespace

void bind_evaluation(py::module_& m) {
  py::class_<PySensor>(m, "Sensor", "A sensor plugin with its parameters, e.g. Sensor('aoa', sigma_deg=1).")
      .def(py::init([](const std::string& plugin, const py::kwargs& params) {
             return make_plugin(PluginKind::kSensor, plugin, params, [&](const PluginInfo& info, const ParameterSet& p) {
               return PySensor{plugin, PluginRegistry::create_sensor(info, p)};
             });
           }),
           py::arg("plugin"))
      .def_readonly("plugin", &PySensor::name)
      .def_property_readonly("settings", [](const PySensor& s) {
        py::list out;
        for (const auto& spec : s.model->settings()) out.append(py::dict(py::arg("name") = spec.name, py::arg("min") = spec.min,
                                                                         py::arg("max") = spec.max,
                                                                         py::arg("default") = spec.default_value));
        return out;
      });
  py::class_<PyPlatform>(m, "Platform", "A platform at `position` [x, y] (m) with its sensors.")
      .def(py::init([](const std::vector<double>& position, std::vector<PySensor> sensors) {
             if (position.size() != 2 || !std::isfinite(position[0]) || !std::isfinite(position[1])) {
               bad("position must be [x, y], finite, in metres");
             }
             if (sensors.empty()) bad("a platform needs at least one sensor");
             return PyPlatform{Vector2(position[0], position[1]), std::move(sensors)};
           }),
           py::arg("position"), py::arg("sensors"));
  py::class_<PyReward>(m, "Reward", "A reward plugin with its parameters, e.g. Reward('renyi', alpha=0.5).")
      .def(py::init([](const std::string& plugin, const py::kwargs& params) {
             return make_plugin(PluginKind::kReward, plugin, params, [&](const PluginInfo& info, const ParameterSet& p) {
               return PyReward{plugin, PluginRegistry::create_reward(info, p)};
             });
           }),
           py::arg("plugin"))
      .def_readonly("plugin", &PyReward::name);
  py::class_<PySearch>(m, "Search", "A search plugin with its parameters, e.g. Search('coordinate', passes=3).")
      .def(py::init([](const std::string& plugin, const py::kwargs& params) {
             return make_plugin(PluginKind::kSearch, plugin, params, [&](const PluginInfo& info, const ParameterSet& p) {
               return PySearch{plugin, PluginRegistry::create_search(info, p)};
             });
           }),
           py::arg("plugin"))
      .def_readonly("plugin", &PySearch::name);
  py::class_<PyBelief>(m, "Belief",
                       "A belief from component arrays: weights (n,), means (n, 4) [x, vx, y, vy], covariances\n"
                       "(n, 4, 4) SPD; target (n,) and hypothesis (n,) indices (default 0), hypothesis_probabilities\n"
                       "(H,) summing to 1, existence (n,) of each component's target (default 1). A target's\n"
                       "weights sum to 1 in each hypothesis. The rewards see weight P(h) w e / sum(e) per\n"
                       "component (docs/config.md, 'infosched reward'), as the CLI.")
      .def(py::init(&make_belief), py::arg("weights"), py::arg("means"), py::arg("covariances"),
           py::arg("target") = py::none(), py::arg("hypothesis") = py::none(),
           py::arg("hypothesis_probabilities") = py::none(), py::arg("existence") = py::none())
      .def_property_readonly("components", [](const PyBelief& b) { return b.view.components.size(); })
      .def_property_readonly("weights", [](const PyBelief& b) {
        std::vector<double> w;
        for (const auto& c : b.view.components) w.push_back(c.weight);
        return w;
      });
  m.def("rewards", &rewards, py::arg("reward"), py::arg("belief"), py::arg("platforms"), py::arg("sensor"),
        py::arg("velocity") = py::none(), py::arg("settings") = py::none(), py::arg("lookahead_s") = 0.0,
        py::arg("process_noise") = 0.0, py::arg("seed") = 1,
        "The reward of each joint action: sensor (N, P) sensor indices (-1: the platform takes no\n"
        "measurement), velocity (N, P, 2) m/s (default 0), settings (N, P, S) (NaN: the sensor's\n"
        "default). The belief is predicted over lookahead_s with process_noise q and each platform\n"
        "placed at position + velocity * lookahead_s, as `infosched reward`. Normalisation: the\n"
        "reward's own (a separable reward is the mean over the planned sensors). Returns (N,).");
  m.def("search", &run_search, py::arg("search"), py::arg("reward"), py::arg("belief"), py::arg("platforms"),
        py::arg("action_spaces"), py::arg("lookahead_s") = 0.0, py::arg("process_noise") = 0.0, py::arg("seed") = 1,
        "The joint action a search plugin chooses, as in a run's decision: each action space is\n"
        "{sensors: [i] (default [0]), settings: {i: [[value per setting], ...]} (default the\n"
        "sensor's), velocities (m, 2) (default standing still), max_speed_mps (> 0 also offers the\n"
        "disk |v| <= max_speed_mps to continuous searches such as nlopt)}. Returns {actions: per\n"
        "platform {sensor, setting, velocity}, reward, evaluations}.");
  m.def("best", &best, py::arg("reward"), py::arg("belief"), py::arg("platforms"), py::arg("action_spaces"),
        py::arg("k") = 1, py::arg("lookahead_s") = 0.0, py::arg("process_noise") = 0.0, py::arg("seed") = 1,
        "The k best joint actions of the product of per-platform action spaces, each a dict\n"
        "{sensor (m,), velocity (m, 2), settings (m, S)}: every joint action is scored (exhaustive),\n"
        "highest first, ties in enumeration order (the last platform varies fastest). Returns\n"
        "{rewards (k,), choice (k, P): the index into each platform's space, joint_index (k,),\n"
        "evaluated}.");
}

}  // namespace infosched::python
