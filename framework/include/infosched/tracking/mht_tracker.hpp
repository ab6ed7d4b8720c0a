#pragma once
// The belief state: a multiple-hypothesis tracker over association hypotheses,
// each holding range-parameterised Gaussian-mixture tracks updated by the UKF
// (SPEC section 2). Measurements are processed one at a time, in time order.
//
// For each measurement and parent hypothesis the children are: it came from
// tracked target i (prior rate P_D / T_scan times the track's predictive
// density), from a new target (birth rate times the uniform density over the
// measurement space), or it is a false alarm (the receiver's false-alarm rate
// times the same uniform density). Probabilities are normalised in log space;
// the best K are kept and those below a ratio of the best dropped.

#include <vector>

#include "infosched/sim/estimator.hpp"
#include "infosched/tracking/track.hpp"
#include "infosched/tracking/tracker_options.hpp"

namespace infosched {

struct TrackEstimate {
  int id = 0;
  StateVector mean;
  StateMatrix covariance;
};

class MhtTracker final : public Estimator {
 public:
  // Throws ParameterError if the options are invalid.
  explicit MhtTracker(TrackerOptions options);

  void update(const Measurement& m, const SensorModel& sensor,
              double false_alarm_rate_hz) override;

  BeliefView belief(double t) const override;

  // The most probable hypothesis' tracks predicted to t (mixture moments).
  std::vector<TrackEstimate> estimates(double t) const;
  // Probability of the most probable hypothesis.
  double best_probability() const;

  const std::vector<Hypothesis>& hypotheses() const { return hypotheses_; }
  double time_s() const { return time_s_; }

 private:
  TrackPtr predicted(const TrackPtr& track, double t) const;
  void prune_hypotheses();
  void remove_dead_tracks(double t);

  TrackerOptions options_;
  UnscentedTransform ut_;
  std::vector<Hypothesis> hypotheses_;
  double time_s_ = 0.0;
  int next_id_ = 0;
};

}  // namespace infosched
