#include "infosched/app/live_loop.hpp"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "infosched/errors.hpp"
#include "infosched/sim/decide.hpp"
#include "infosched/sim/truth.hpp"

namespace infosched::app {

namespace {

using nlohmann::json;
// Replies keep their keys in the order written: type and line first.
using Reply = nlohmann::ordered_json;

// A static or scripted platform reported away from where the config has it
// (up to rounding of printed digits).
double position_tolerance_m(const Vector2& p) { return std::max(1e-3, 1e-9 * p.norm()); }

template <typename Named>
int index_by_name(const std::vector<Named>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

template <typename Named>
std::string names_of(const std::vector<Named>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item.name;
  return out;
}

const json& field(const json& m, const char* key) {
  const auto it = m.find(key);
  if (it == m.end()) throw ParameterError(std::string("missing \"") + key + "\"");
  return *it;
}

double number(const json& m, const char* key) {
  const json& v = field(m, key);
  if (!v.is_number()) throw ParameterError(std::string("\"") + key + "\" must be a number, got " + v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw ParameterError(std::string("\"") + key + "\" must be finite");
  return x;
}

std::string text(const json& m, const char* key) {
  const json& v = field(m, key);
  if (!v.is_string()) throw ParameterError(std::string("\"") + key + "\" must be a string, got " + v.dump());
  return v.get<std::string>();
}

// An array of `size` finite numbers (any size when size < 0).
std::vector<double> numbers(const json& m, const char* key, int size) {
  const json& v = field(m, key);
  const std::string what = std::string("\"") + key + "\" must be an array of " +
                           (size >= 0 ? std::to_string(size) + " " : "") + "finite numbers, got ";
  if (!v.is_array() || (size >= 0 && v.size() != static_cast<std::size_t>(size))) throw ParameterError(what + v.dump());
  std::vector<double> out;
  for (const json& x : v) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) throw ParameterError(what + v.dump());
    out.push_back(x.get<double>());
  }
  return out;
}

Vector2 vector2(const json& m, const char* key) {
  const std::vector<double> v = numbers(m, key, 2);
  return {v[0], v[1]};
}

Reply to_json(const Vector2& v) { return Reply::array({v.x(), v.y()}); }

Reply to_json(const SensorSetting& s) {
  Reply out = Reply::array();
  for (int i = 0; i < s.size(); ++i) out.push_back(s[i]);
  return out;
}

std::string error_reply(std::size_t line, const std::string& message) {
  return Reply{{"type", "error"}, {"line", line}, {"message", message}}.dump();
}

}  // namespace

LiveLoop::LiveLoop(const LoadedExperiment& experiment, const LiveLoopOptions& options)
    : experiment_(experiment),
      policy_(options.policy.empty() ? &experiment.policies.at(0)
                                     : &find_policy(experiment.policies, options.policy, experiment.config.file)),
      options_(options),
      tracker_(experiment.config.tracker) {
  if (!(options.reorder_window_s >= 0.0) || !std::isfinite(options.reorder_window_s)) {
    throw ParameterError("the reorder window must be a finite number of seconds >= 0");
  }
  for (const auto& p : experiment.scenario.platforms) motions_.push_back(p.motion);
}

const std::string& LiveLoop::policy_name() const { return policy_->name; }

std::string LiveLoop::handle(std::string_view line, std::size_t line_number,
                             const std::function<void(std::string_view)>& journal) {
  json message;
  try {
    message = json::parse(line);
  } catch (const json::parse_error& e) {
    return error_reply(line_number, std::string("not JSON: ") + e.what());
  }
  const auto accept = [&] {
    if (journal) journal(line);
  };
  try {
    if (!message.is_object()) throw ParameterError("expected an object, got " + message.dump());
    const std::string type = text(message, "type");
    if (type != "measurement" && type != "platform" && type != "decide" && type != "tracks") {
      throw ParameterError("unknown type '" + type + "'; allowed: measurement, platform, decide, tracks");
    }
    const double t = number(message, "time_s");
    check_time(t);
    std::string reply;
    if (type == "measurement") {
      reply = on_measurement(message, t, accept);
    } else if (type == "platform") {
      reply = on_platform(message, t, accept);
    } else if (type == "decide") {
      reply = on_decide(t, line_number, accept);
    } else {
      reply = on_tracks(t, line_number, accept);
    }
    return reply;
  } catch (const Error& e) {
    return error_reply(line_number, e.what());
  } catch (const json::exception& e) {
    return error_reply(line_number, e.what());
  }
}

void LiveLoop::check_time(double t) const {
  if (t < 0.0) throw ParameterError("time_s must be >= 0 (a loop starts at 0), got " + std::to_string(t));
  if (t < applied_until_s_) {
    std::ostringstream why;
    why.precision(12);
    why << "time_s " << t << " is earlier than " << applied_until_s_ << " s, which the loop has already processed"
        << " (reorder window " << options_.reorder_window_s << " s)";
    throw ParameterError(why.str());
  }
}

std::string LiveLoop::on_measurement(const json& message, double t, const std::function<void()>& accept) {
  const Scenario& scenario = experiment_.scenario;
  const std::string platform_name = text(message, "platform");
  Measurement m;
  m.time_s = t;
  m.platform = index_by_name(scenario.platforms, platform_name);
  if (m.platform < 0) {
    throw ParameterError("no platform named '" + platform_name + "'; platforms: " + names_of(scenario.platforms));
  }
  const PlatformSpec& platform = scenario.platforms[static_cast<std::size_t>(m.platform)];
  const std::string sensor_name = text(message, "sensor");
  m.sensor = index_by_name(platform.sensors, sensor_name);
  if (m.sensor < 0) {
    throw ParameterError("platform '" + platform.name + "' has no sensor '" + sensor_name +
                         "'; its sensors: " + names_of(platform.sensors));
  }
  const SensorInstance& sensor = platform.sensors[static_cast<std::size_t>(m.sensor)];
  const auto specs = sensor.model->settings();
  const std::vector<double> setting =
      message.contains("setting") ? numbers(message, "setting", static_cast<int>(specs.size())) : std::vector<double>{};
  if (setting.size() != specs.size()) {
    throw ParameterError("sensor '" + sensor_name + "' takes " + std::to_string(specs.size()) + " setting value(s)");
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (setting[i] < specs[i].min || setting[i] > specs[i].max) {
      std::ostringstream why;
      why << "setting " << specs[i].name << " must be in [" << specs[i].min << ", " << specs[i].max << "], got "
          << setting[i];
      throw ParameterError(why.str());
    }
    m.setting.push_back(setting[i]);
  }
  m.pose = motions_[static_cast<std::size_t>(m.platform)].pose(t);
  if (message.contains("position")) {
    const Vector2 reported = vector2(message, "position");
    if (!platform.motion.controllable() && (reported - m.pose.position).norm() > position_tolerance_m(reported)) {
      std::ostringstream why;
      why.precision(10);
      why << "platform '" << platform.name << "' is at (" << m.pose.position.x() << ", " << m.pose.position.y()
          << ") m at this time in the config; the measurement puts it at (" << reported.x() << ", " << reported.y()
          << ")";
      throw ParameterError(why.str());
    }
    m.pose.position = reported;
  }
  m.pose.time_s = t;
  const int d = sensor.model->measurement_dimension();
  const std::vector<double> value = numbers(message, "value", d);
  const MeasurementSpace space = sensor.model->measurement_space(m.pose, m.setting);
  m.value.resize(d);
  for (int k = 0; k < d; ++k) {
    // A non-angle may exceed the noise-free support by noise, by at most one
    // more support width (as in a measurement log).
    const auto& support = space.components[static_cast<std::size_t>(k)];
    const double slack = support.is_angle ? 1e-9 : support.max - support.min;
    if (value[k] < support.min - slack || value[k] > support.max + slack) {
      std::ostringstream why;
      why << "value[" << k << "] " << value[k] << " is outside what sensor '" << sensor_name
          << "' can measure from here, [" << support.min << ", " << support.max << "]";
      throw ParameterError(why.str());
    }
    m.value[k] = value[k];
  }
  m.origin = -1;
  accept();
  held_.emplace(t, Pending{m, 0});
  latest_s_ = std::max(latest_s_, t);
  apply_until(latest_s_ - options_.reorder_window_s);
  return {};
}

std::string LiveLoop::on_platform(const json& message, double t, const std::function<void()>& accept) {
  const Scenario& scenario = experiment_.scenario;
  const std::string name = text(message, "name");
  const int p = index_by_name(scenario.platforms, name);
  if (p < 0) throw ParameterError("no platform named '" + name + "'; platforms: " + names_of(scenario.platforms));
  const Vector2 position = vector2(message, "position");
  const Vector2 velocity = vector2(message, "velocity");
  const PlatformMotion& configured = scenario.platforms[static_cast<std::size_t>(p)].motion;
  if (!configured.controllable()) {
    const Vector2 there = configured.pose(t).position;
    if ((position - there).norm() > position_tolerance_m(there)) {
      std::ostringstream why;
      why.precision(10);
      why << "platform '" << name << "' is "
          << (configured.kind() == PlatformMotion::Kind::kStatic ? "static" : "scripted") << " at (" << there.x()
          << ", " << there.y() << ") m at this time in the config; the telemetry puts it at (" << position.x() << ", "
          << position.y() << ")";
      throw ParameterError(why.str());
    }
    accept();
    return {};
  }
  accept();
  // Where it is now and how it flies on, until the next decision.
  PlatformMotion flown = PlatformMotion::controlled(position, configured.max_speed_mps());
  flown.command_velocity(t, velocity);
  motions_[static_cast<std::size_t>(p)] = std::move(flown);
  latest_s_ = std::max(latest_s_, t);
  apply_until(latest_s_ - options_.reorder_window_s);
  return {};
}

std::string LiveLoop::on_decide(double t, std::size_t line, const std::function<void()>& accept) {
  accept();
  apply_until(t);
  applied_until_s_ = t;
  latest_s_ = std::max(latest_s_, t);
  const auto started = std::chrono::steady_clock::now();
  const Truth keys(experiment_.config.experiment.seed, options_.realisation, {});
  auto rng = keys.generator(Stream::kSearch, decisions_);
  DecisionOutcome outcome = decide(experiment_.scenario, motions_, *policy_, &tracker_, t, current_, plan_, rng);
  ++decisions_;
  plan_ = std::move(outcome.plan);
  for (std::size_t p = 0; p < motions_.size(); ++p) {
    if (motions_[p].controllable()) motions_[p].command_velocity(t, outcome.action[p].velocity);
  }
  current_ = outcome.action;
  const double latency_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
  Reply actions = Reply::array();
  for (std::size_t p = 0; p < current_.size(); ++p) {
    const PlatformSpec& platform = experiment_.scenario.platforms[p];
    const PlatformAction& a = current_[p];
    actions.push_back({{"platform", platform.name},
                       {"sensor", platform.sensors[static_cast<std::size_t>(a.sensor)].name},
                       {"setting", to_json(a.setting)},
                       {"velocity", to_json(a.velocity)}});
  }
  Reply reply{{"type", "actions"}, {"line", line}, {"time_s", t}, {"actions", actions}, {"latency_us", latency_us}};
  if (outcome.stand_off_corrections > 0) reply["stand_off_corrections"] = outcome.stand_off_corrections;
  return reply.dump();
}

std::string LiveLoop::on_tracks(double t, std::size_t line, const std::function<void()>& accept) {
  accept();
  apply_until(t);
  applied_until_s_ = t;
  latest_s_ = std::max(latest_s_, t);
  Reply tracks = Reply::array();
  for (const TrackEstimate& e : tracker_.estimates(t)) {
    Reply covariance = Reply::array();
    for (int i = 0; i < kStateDim; ++i)
      for (int j = 0; j < kStateDim; ++j) covariance.push_back(e.covariance(i, j));
    tracks.push_back({{"id", e.id},
                      {"mean", Reply::array({e.mean[0], e.mean[1], e.mean[2], e.mean[3]})},
                      {"covariance", covariance},
                      {"existence", e.existence}});
  }
  return Reply{{"type", "tracks"}, {"line", line}, {"time_s", t}, {"tracks", tracks}}.dump();
}

void LiveLoop::apply_until(double t) {
  while (!held_.empty() && held_.begin()->first <= t) {
    const Measurement m = held_.begin()->second.measurement;
    held_.erase(held_.begin());
    const SensorInstance& sensor = experiment_.scenario.platforms[static_cast<std::size_t>(m.platform)]
                                       .sensors[static_cast<std::size_t>(m.sensor)];
    tracker_.update(m, *sensor.model, sensor.false_alarm_rate_hz);
    applied_until_s_ = std::max(applied_until_s_, m.time_s);
    ++applied_;
  }
}

}  // namespace infosched::app
