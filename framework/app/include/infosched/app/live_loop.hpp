#pragma once
// A live loop of a config's tracker and one of its policies, as
// `infosched serve` runs it (docs/serve.md): JSON Lines in, one object per
// line, and a reply line for those that ask. Its scenario's platforms and
// sensors are the config's; there is no simulated truth. What it decides is
// what the simulated loop decides from the same inputs: the decision is
// sim/decide.hpp's, its random stream keyed as a run's (seed, realisation,
// decision count), and the controlled platforms fly the velocities it
// chooses until telemetry says where they are.
//
// Inputs (`type`):
//   measurement  time_s, platform, sensor, setting (the sensor's settings'
//                values, in order; may be left out where it has none),
//                value; optionally position (else where the loop has the
//                platform)
//   platform     time_s, name, position, velocity: telemetry, as flown
//   decide       time_s -> `actions`: each platform's sensor, setting and
//                velocity, and the decision's latency
//   tracks       time_s -> `tracks`: each reported track's id, mean,
//                covariance (row-major, state [x, vx, y, vy]) and existence
// A bad line gets an `error` reply naming it and the loop goes on; what
// was accepted before is kept. Every reply carries the request's line
// number. Measurements may arrive out of order within the reorder window:
// they are held until the stream has moved that far past them, and applied
// in time order.

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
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

class LiveLoop {
 public:
  // `experiment` must outlive the loop. Throws ConfigError for an unknown
  // policy.
  LiveLoop(const LoadedExperiment& experiment, const LiveLoopOptions& options);

  // Handles one input line (number `line_number`, from 1). A line that is
  // accepted is handed to `journal` before it changes anything. Returns the
  // reply line (without the newline), or an empty string where none is due.
  std::string handle(std::string_view line, std::size_t line_number,
                     const std::function<void(std::string_view)>& journal = {});

  const std::string& policy_name() const;
  std::size_t decisions() const { return decisions_; }
  std::size_t measurements_applied() const { return applied_; }

 private:
  struct Pending {
    Measurement measurement;
    std::size_t line = 0;
  };
  // Each returns the reply, or throws ParameterError with the message of an
  // error reply (before anything is changed).
  std::string on_measurement(const nlohmann::json& message, double t, const std::function<void()>& accept);
  std::string on_platform(const nlohmann::json& message, double t, const std::function<void()>& accept);
  std::string on_decide(double t, std::size_t line, const std::function<void()>& accept);
  std::string on_tracks(double t, std::size_t line, const std::function<void()>& accept);
  // Applies the held measurements at or before t, in time order.
  void apply_until(double t);
  void check_time(double t) const;

  const LoadedExperiment& experiment_;
  const Policy* policy_;
  LiveLoopOptions options_;
  MultiBernoulliMixtureTracker tracker_;
  std::vector<PlatformMotion> motions_;
  JointAction current_;
  std::vector<double> plan_;
  std::multimap<double, Pending> held_;
  double applied_until_s_ = 0.0;  // nothing before this can still be taken
  double latest_s_ = 0.0;         // the latest time the stream has reached
  std::size_t decisions_ = 0;
  std::size_t applied_ = 0;
};

}  // namespace infosched::app
