#include "infosched/app/live_loop.hpp"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "infosched/errors.hpp"
#include "infosched/sim/decide.hpp"
#include "infosched/sim/scenario_names.hpp"
#include "infosched/sim/truth.hpp"

namespace infosched::app {

namespace {

using nlohmann::json;
// Replies keep their keys in the order written: type and line first.
using Reply = nlohmann::ordered_json;

void check_finite(double x, const std::string& what) {
  if (!std::isfinite(x)) throw ParameterError(what + " must be finite");
}

std::string placed(const Vector2& p) {
  std::ostringstream out;
  out.precision(10);
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

// The JSON side: fields of a message.
const json& field(const json& m, const char* key) {
  const auto it = m.find(key);
  if (it == m.end()) throw ParameterError(std::string("missing \"") + key + "\"");
  return *it;
}

double number(const json& m, const char* key) {
  const json& v = field(m, key);
  if (!v.is_number()) throw ParameterError(std::string("\"") + key + "\" must be a number, got " + v.dump());
  const double x = v.get<double>();
  check_finite(x, std::string("\"") + key + "\"");
  return x;
}

std::string text(const json& m, const char* key) {
  const json& v = field(m, key);
  if (!v.is_string()) throw ParameterError(std::string("\"") + key + "\" must be a string, got " + v.dump());
  return v.get<std::string>();
}

// An array of `size` finite numbers (any size when size < 0).
std::vector<double> numbers(const json& m, const char* key, int size = -1) {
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

const Scenario& LiveLoop::scenario() const { return experiment_.scenario; }

void LiveLoop::check_time(double t) const {
  check_finite(t, "time_s");
  if (t < 0.0) throw ParameterError("time_s must be >= 0 (a loop starts at 0), got " + std::to_string(t));
  if (t < processed_s_) {
    std::ostringstream why;
    why.precision(12);
    why << "time_s " << t << " is earlier than " << processed_s_ << " s, which the loop has already processed"
        << " (reorder window " << options_.reorder_window_s << " s)";
    throw ParameterError(why.str());
  }
}

void LiveLoop::measurement(const MeasurementInput& input, const Accept& accept) {
  check_time(input.time_s);
  const Scenario& scenario = experiment_.scenario;
  Measurement m;
  m.time_s = input.time_s;
  m.platform = index_by_name(scenario.platforms, input.platform);
  if (m.platform < 0) {
    throw ParameterError("no platform named '" + input.platform + "'; platforms: " + names_of(scenario.platforms));
  }
  const PlatformSpec& platform = scenario.platforms[static_cast<std::size_t>(m.platform)];
  m.sensor = index_by_name(platform.sensors, input.sensor);
  if (m.sensor < 0) {
    throw ParameterError("platform '" + platform.name + "' has no sensor '" + input.sensor +
                         "'; its sensors: " + names_of(platform.sensors));
  }
  const SensorInstance& sensor = platform.sensors[static_cast<std::size_t>(m.sensor)];
  const auto specs = sensor.model->settings();
  if (input.setting.size() != specs.size()) {
    throw ParameterError("sensor '" + input.sensor + "' takes " + std::to_string(specs.size()) +
                         " setting value(s), got " + std::to_string(input.setting.size()));
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const double v = input.setting[i];
    if (!(v >= specs[i].min && v <= specs[i].max)) {
      std::ostringstream why;
      why << "setting " << specs[i].name << " must be in [" << specs[i].min << ", " << specs[i].max << "], got " << v;
      throw ParameterError(why.str());
    }
    m.setting.push_back(v);
  }
  m.pose = motions_[static_cast<std::size_t>(m.platform)].pose(m.time_s);
  if (input.position) {
    const Vector2& reported = *input.position;
    check_finite(reported.x(), "position");
    check_finite(reported.y(), "position");
    if (!platform.motion.controllable() && (reported - m.pose.position).norm() > position_tolerance_m(reported)) {
      throw ParameterError("platform '" + platform.name + "' is at " + placed(m.pose.position) +
                           " m at this time in the config; the measurement puts it at " + placed(reported));
    }
    m.pose.position = reported;
  }
  m.pose.time_s = m.time_s;
  const int d = sensor.model->measurement_dimension();
  if (input.value.size() != static_cast<std::size_t>(d)) {
    throw ParameterError("sensor '" + input.sensor + "' measures " + std::to_string(d) + " value(s), got " +
                         std::to_string(input.value.size()));
  }
  const MeasurementSpace space = sensor.model->measurement_space(m.pose, m.setting);
  m.value.resize(d);
  for (int k = 0; k < d; ++k) {
    const double v = input.value[static_cast<std::size_t>(k)];
    check_finite(v, "value");
    // A non-angle may exceed the noise-free support by noise, by at most one
    // more support width (as in a measurement log).
    const auto& support = space.components[static_cast<std::size_t>(k)];
    const double slack = support.is_angle ? 1e-9 : support.max - support.min;
    if (v < support.min - slack || v > support.max + slack) {
      std::ostringstream why;
      why << "value[" << k << "] " << v << " is outside what sensor '" << input.sensor << "' can measure from here, ["
          << support.min << ", " << support.max << "]";
      throw ParameterError(why.str());
    }
    m.value[k] = v;
  }
  m.origin = -1;
  if (accept) accept();
  held_.emplace(m.time_s, m);
  reached(m.time_s);
}

void LiveLoop::platform(const TelemetryInput& input, const Accept& accept) {
  check_time(input.time_s);
  const Scenario& scenario = experiment_.scenario;
  const int p = index_by_name(scenario.platforms, input.platform);
  if (p < 0)
    throw ParameterError("no platform named '" + input.platform + "'; platforms: " + names_of(scenario.platforms));
  for (double x : {input.position.x(), input.position.y(), input.velocity.x(), input.velocity.y()}) {
    check_finite(x, "position and velocity");
  }
  const PlatformMotion& configured = scenario.platforms[static_cast<std::size_t>(p)].motion;
  if (!configured.controllable()) {
    const Vector2 there = configured.pose(input.time_s).position;
    if ((input.position - there).norm() > position_tolerance_m(there)) {
      throw ParameterError("platform '" + input.platform + "' is " +
                           (configured.kind() == PlatformMotion::Kind::kStatic ? "static" : "scripted") + " at " +
                           placed(there) + " m at this time in the config; the telemetry puts it at " +
                           placed(input.position));
    }
    if (accept) accept();
    reached(input.time_s);
    return;
  }
  if (accept) accept();
  // Where it is now and how it flies on, until the next decision.
  PlatformMotion flown = PlatformMotion::controlled(input.position, configured.max_speed_mps());
  flown.command_velocity(input.time_s, input.velocity);
  motions_[static_cast<std::size_t>(p)] = std::move(flown);
  reached(input.time_s);
}

LiveDecision LiveLoop::decide(double t, const Accept& accept) {
  check_time(t);
  if (accept) accept();
  take_until(t);
  processed_s_ = t;
  reached(t);
  const auto started = std::chrono::steady_clock::now();
  const Truth keys(experiment_.config.experiment.seed, options_.realisation, {});
  auto rng = keys.generator(Stream::kSearch, decisions_);
  DecisionOutcome outcome =
      infosched::decide(experiment_.scenario, motions_, *policy_, &tracker_, t, current_, plan_, rng, true);
  ++decisions_;
  plan_ = std::move(outcome.plan);
  for (std::size_t p = 0; p < motions_.size(); ++p) {
    if (!motions_[p].controllable()) continue;
    // Only the path from now on: nothing earlier can come in any more, and
    // a loop that runs for days must not keep every command it gave.
    PlatformMotion flown = PlatformMotion::controlled(motions_[p].pose(t).position, motions_[p].max_speed_mps());
    flown.command_velocity(t, outcome.action[p].velocity);
    motions_[p] = std::move(flown);
  }
  current_ = outcome.action;
  LiveDecision out;
  out.time_s = t;
  out.latency_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
  out.stand_off_corrections = outcome.stand_off_corrections;
  out.budget_cut = outcome.budget_cut;
  for (std::size_t p = 0; p < current_.size(); ++p) {
    const PlatformSpec& platform = experiment_.scenario.platforms[p];
    const PlatformAction& a = current_[p];
    PlatformDecision d;
    d.platform = platform.name;
    d.sensor = platform.sensors[static_cast<std::size_t>(a.sensor)].name;
    for (int i = 0; i < a.setting.size(); ++i) d.setting.push_back(a.setting[i]);
    d.velocity = a.velocity;
    out.actions.push_back(std::move(d));
  }
  return out;
}

std::vector<TrackEstimate> LiveLoop::tracks(double t, const Accept& accept) {
  check_time(t);
  if (accept) accept();
  take_until(t);
  processed_s_ = t;
  reached(t);
  return tracker_.estimates(t);
}

void LiveLoop::reached(double t) {
  latest_s_ = std::max(latest_s_, t);
  take_until(latest_s_ - options_.reorder_window_s);
}

void LiveLoop::take_until(double t) {
  while (!held_.empty() && held_.begin()->first <= t) {
    const Measurement m = held_.begin()->second;
    held_.erase(held_.begin());
    const SensorInstance& sensor = experiment_.scenario.platforms[static_cast<std::size_t>(m.platform)]
                                       .sensors[static_cast<std::size_t>(m.sensor)];
    tracker_.update(m, *sensor.model, sensor.false_alarm_rate_hz);
    processed_s_ = std::max(processed_s_, m.time_s);
    ++taken_;
  }
}

std::string LiveLoop::handle(std::string_view line, std::size_t line_number,
                             const std::function<void(std::string_view)>& journal) {
  json message;
  try {
    message = json::parse(line);
  } catch (const json::parse_error& e) {
    return error_reply(line_number, std::string("not JSON: ") + e.what());
  }
  const Accept accept = [&] {
    if (journal) journal(line);
  };
  try {
    if (!message.is_object()) throw ParameterError("expected an object, got " + message.dump());
    const std::string type = text(message, "type");
    if (type != "measurement" && type != "platform" && type != "decide" && type != "tracks") {
      throw ParameterError("unknown type '" + type + "'; allowed: measurement, platform, decide, tracks");
    }
    const double t = number(message, "time_s");
    if (type == "measurement") {
      MeasurementInput input;
      input.time_s = t;
      input.platform = text(message, "platform");
      input.sensor = text(message, "sensor");
      if (message.contains("setting")) input.setting = numbers(message, "setting");
      input.value = numbers(message, "value");
      if (message.contains("position")) input.position = vector2(message, "position");
      measurement(input, accept);
      return {};
    }
    if (type == "platform") {
      TelemetryInput input;
      input.time_s = t;
      input.platform = text(message, "name");
      input.position = vector2(message, "position");
      input.velocity = vector2(message, "velocity");
      platform(input, accept);
      return {};
    }
    if (type == "decide") {
      const LiveDecision d = decide(t, accept);
      Reply actions = Reply::array();
      for (const PlatformDecision& a : d.actions) {
        actions.push_back({{"platform", a.platform},
                           {"sensor", a.sensor},
                           {"setting", a.setting},
                           {"velocity", to_json(a.velocity)}});
      }
      Reply reply{{"type", "actions"},  {"line", line_number},        {"time_s", t},
                  {"actions", actions}, {"latency_us", d.latency_us}, {"budget_cut", d.budget_cut}};
      if (d.stand_off_corrections > 0) reply["stand_off_corrections"] = d.stand_off_corrections;
      return reply.dump();
    }
    Reply tracks_out = Reply::array();
    for (const TrackEstimate& e : tracks(t, accept)) {
      Reply covariance = Reply::array();
      for (int i = 0; i < kStateDim; ++i)
        for (int j = 0; j < kStateDim; ++j) covariance.push_back(e.covariance(i, j));
      tracks_out.push_back({{"id", e.id},
                            {"mean", Reply::array({e.mean[0], e.mean[1], e.mean[2], e.mean[3]})},
                            {"covariance", covariance},
                            {"existence", e.existence}});
    }
    return Reply{{"type", "tracks"}, {"line", line_number}, {"time_s", t}, {"tracks", tracks_out}}.dump();
  } catch (const Error& e) {
    return error_reply(line_number, e.what());
  } catch (const json::exception& e) {
    return error_reply(line_number, e.what());
  }
}

}  // namespace infosched::app
