#pragma once
// A live loop of a config's tracker and one of its policies, as `infosched
// serve` and the Python `Scheduler` run it (docs/serve.md). Its scenario's
// platforms and sensors are the config's; there is no simulated truth. What
// it decides is what the simulated loop decides from the same inputs: the
// decision is sim/decide.hpp's, its random stream keyed as a run's (seed,
// realisation, decision count), and the controlled platforms fly the
// velocities it chooses until telemetry says where they are.
//
// Inputs come as calls (measurement, platform, decide, tracks) or as JSON
// Lines (handle), one object per line with a `type` of the same names. A bad
// input throws ParameterError (handle: an `error` reply naming its line)
// before it changes anything. Measurements may arrive out of order within
// the reorder window: they are held until the stream has moved that far past
// them, and taken in time order.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "infosched/app/loaded_experiment.hpp"
#include "infosched/model/platform_motion.hpp"
#include "infosched/search/platform_action.hpp"
#include "infosched/sensing/measurement.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched::app {

struct LiveLoopOptions {
  std::string policy;             // empty: the config's first policy
  std::uint64_t realisation = 0;  // keys the decisions' random stream, as a run's realisation
  double reorder_window_s = 0.0;  // measurements may come this much late
};

// A detection or false alarm, as a row of a measurement log.
struct MeasurementInput {
  double time_s = 0.0;
  std::string platform;
  std::string sensor;
  std::vector<double> setting;  // the sensor's settings' values, in order
  std::vector<double> value;
  // Where the platform was; unset: where the loop has it.
  std::optional<Vector2> position;
};

// Telemetry: where a platform is and how it flies.
struct TelemetryInput {
  double time_s = 0.0;
  std::string platform;
  Vector2 position = Vector2::Zero();
  Vector2 velocity = Vector2::Zero();
};

struct PlatformDecision {
  std::string platform;
  std::string sensor;
  std::vector<double> setting;
  Vector2 velocity = Vector2::Zero();
};

struct LiveDecision {
  double time_s = 0.0;
  std::vector<PlatformDecision> actions;  // one per platform, in config order
  double latency_us = 0.0;
  int stand_off_corrections = 0;
  // The policy's decision budget stopped the search short: the action is the
  // best it had evaluated.
  bool budget_cut = false;
};

class LiveLoop {
 public:
  // Called with each accepted input before it changes anything.
  using Accept = std::function<void()>;

  // `experiment` must outlive the loop. Throws ConfigError for an unknown
  // policy, ParameterError for a negative window.
  LiveLoop(const LoadedExperiment& experiment, const LiveLoopOptions& options);

  void measurement(const MeasurementInput& input, const Accept& accept = {});
  void platform(const TelemetryInput& input, const Accept& accept = {});
  // Takes every held measurement at or before t first; nothing earlier than
  // t is accepted after.
  LiveDecision decide(double t, const Accept& accept = {});
  std::vector<TrackEstimate> tracks(double t, const Accept& accept = {});

  // One JSON line (number `line_number`, from 1): handed to `journal` once
  // accepted, before it changes anything. Returns the reply line (without
  // the newline), or an empty string where none is due.
  std::string handle(std::string_view line, std::size_t line_number,
                     const std::function<void(std::string_view)>& journal = {});

  const std::string& policy_name() const;
  const Scenario& scenario() const;
  std::size_t decisions() const { return decisions_; }
  std::size_t measurements_taken() const { return taken_; }

 private:
  void check_time(double t) const;
  // Takes the held measurements at or before t, in time order.
  void take_until(double t);
  void reached(double t);

  const LoadedExperiment& experiment_;
  const Policy* policy_;
  LiveLoopOptions options_;
  MultiBernoulliMixtureTracker tracker_;
  std::vector<PlatformMotion> motions_;
  JointAction current_;
  std::vector<double> plan_;
  std::multimap<double, Measurement> held_;
  double processed_s_ = 0.0;  // nothing before this can still be taken
  double latest_s_ = 0.0;     // the latest time the stream has reached
  std::size_t decisions_ = 0;
  std::size_t taken_ = 0;
};

}  // namespace infosched::app
