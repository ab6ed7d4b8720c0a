#pragma once
// The belief state: a multi-Bernoulli mixture (MBM) tracker. A hypothesis is
// one association history; under it every potential target is a Bernoulli
// track (existence probability r, range-parameterised Gaussian-mixture
// density updated by the UKF). Measurements are processed one at a
// time, in time order; docs/architecture.md ("The tracker") gives the model.
//
// Between measurements every track meets a silent interval (no detection from
// it at any known receiver): survival and missed detections lower its
// existence and weight its hypothesis (silent_interval.hpp). For a
// measurement of receiver j and each parent hypothesis the children are:
//  - it came from confirmed track i: weight r_i * pulse_rate_j * sum_a w_a P_D,a N(z; ...),
//    the track then exists (r = 1) with the updated density;
//  - it did not come from a confirmed track: weight (birth_rate + fa_j) / V_j
//    plus the tentative tracks' rates r_i * pulse_rate_j * likelihood_i.
// Tentative tracks (existence never yet at the report threshold; with
// association.tentative_until_beam, or beam not yet fitted) are one
// multi-Bernoulli shared by every hypothesis: once per measurement each takes
// it with probability P(no confirmed track) x its share of that rate
// (existence p + (1 - p) r, density the mixture of its update and itself), and
// the measurement's new track, existence P(no confirmed track) x birth_rate
// over that rate, joins every hypothesis (a false alarm or a new target, in
// one track). A new track confirmed from the start (no clutter) joins the
// "not from a confirmed track" children instead. With tentative_update
// "branch" every track branches as a confirmed one does.
// The best K hypotheses are kept and those below a ratio of the best dropped;
// tracks whose existence falls below a threshold are removed. With
// association.clusters the hypotheses are those of independent clusters of
// tracks, K each (hypothesis_clusters.hpp): a measurement is taken in the
// cluster of the tracks that may have produced it, joined first where they
// are in several.
//
// The tracker knows a receiver from its first measurement: a platform's last
// reported position, sensor and setting stand for it until its next
// measurement. A log holds exactly that, so a replay of a measurement log
// gives the same belief as the closed loop that recorded it.

#include <cstdint>
#include <optional>
#include <vector>

#include "infosched/tracking/emitter_origin.hpp"
#include "infosched/tracking/estimator.hpp"
#include "infosched/tracking/hypothesis_clusters.hpp"
#include "infosched/tracking/mixture_update.hpp"
#include "infosched/tracking/track.hpp"
#include "infosched/tracking/track_report.hpp"
#include "infosched/tracking/tracker_counts.hpp"
#include "infosched/tracking/tracker_options.hpp"

namespace infosched {

// (The tracker lends its component update to the emitter extension's
// take-back: EmitterOrigin::Filter.)
class MultiBernoulliMixtureTracker final : public Estimator, private EmitterOrigin::Filter {
 public:
  // Throws ParameterError if the options are invalid.
  explicit MultiBernoulliMixtureTracker(TrackerOptions options);

  void update(const Measurement& m, const SensorModel& sensor, double false_alarm_rate_hz) override;

  BeliefView belief(double t) const override;

  // The tracks of the most probable hypothesis at t (after the silent
  // interval to t) whose existence, marginalised over the hypotheses, reaches
  // the report threshold, each at its mean over the hypotheses that agree
  // with it and that mean's spread over all of them. A target keeps the
  // label (TrackEstimate::id) it was last reported under while a track id
  // that held it then still holds a tenth of its weight (track_report.hpp).
  std::vector<TrackEstimate> estimates(double t) const;
  // Probability of the most probable hypothesis.
  double best_probability() const;

  // The joint hypotheses: with clusters, the K most probable of their
  // product.
  const std::vector<Hypothesis>& hypotheses() const;
  // How many independent clusters the belief is held in (1 without
  // association.clusters).
  std::size_t cluster_count() const { return clusters_.size(); }
  double time_s() const { return time_s_; }
  // What the tracker did since construction (tracker_counts.hpp).
  const TrackerCounts& counts() const { return counts_; }
  // The targets not yet detected, at the last measurement's time (no cells
  // unless options.undetected has a region).
  const UndetectedDensity& undetected() const { return undetected_; }

 private:
  struct Receiver {
    int platform = -1;
    int sensor = 0;
    const SensorModel* model = nullptr;  // owned by the scenario, outlives the run
    SensorSetting setting;
    PlatformPose pose;
    // From its last two reports (a measurement's pose may not carry one),
    // and how much it has lately changed between reports.
    Vector2 velocity = Vector2::Zero();
    double velocity_change_mps = 0.0;
    int reports = 0;
    double pulse_rate_hz = 0.0;
  };
  struct Advanced {
    TrackPtr track;
    double log_likelihood = 0.0;  // of the silent interval
  };
  // One measurement's update as named stages (measurement_step.hpp).
  class MeasurementStep;

  // A bearing's receiver, for the exact update of components that hold it
  // (options.ray_update); none where that is off or the sensor is no bearing.
  std::optional<BearingGeometry> ray_receiver(const Measurement& m, const SensorModel& sensor) const;
  // The component update chain: the density's components updated by one
  // measurement. `bearing`: the receiver's, for the exact update of
  // components that hold it (options.ray_update).
  MixtureUpdate update_components(const GaussianMixture& density, const Measurement& m, const SensorModel& sensor,
                                  const std::optional<BearingGeometry>& bearing);
  // EmitterOrigin::Filter: the same, with the measurement's own receiver.
  MixtureUpdate update_density(const GaussianMixture& density, const Measurement& m,
                               const SensorModel& sensor) override;
  // The track predicted to t through a silent interval of the known receivers.
  Advanced advance(const TrackPtr& track, double t) const;
  // Normalised and sorted, similar ones merged, the K best above the ratio kept.
  void prune_hypotheses(std::vector<Hypothesis>& hypotheses);
  // The cluster that takes the measurement: every cluster with a track that
  // may have produced it, joined; the others are predicted to it.
  HypothesisCluster taking_cluster(MeasurementStep& step);
  // Normalised, pruned, merged and reduced as after every update.
  void tidy(GaussianMixture& density) const override;
  bool is_tentative(const Track& track) const;
  // Whether a track whose existence reaches the report threshold becomes
  // confirmed now: always, or with association.tentative_until_beam once its
  // beam is fitted.
  bool may_confirm(const Track& track) const;
  void remember_receiver(const Measurement& m, const SensorModel& sensor);
  // Lambda(x): the rate at which the known receivers detect a target at x
  // (the sum of pulse rate x P_D).
  double detection_rate_at(const StateVector& x) const;
  // The same for a component (at from_s) of a track whose beam is known
  // (scan_timing.missed_pulses): the rate of the receivers it cannot time,
  // and the pulses of those it can that the interval (from_s, to_s] judges
  // missed, appended to `pulses`.
  double detections_between(const Track& track, const GaussianComponent& component, double from_s, double to_s,
                            std::vector<MissedPulse>& pulses) const;
  // detection_rate_at each of the undetected density's cells.
  std::vector<double> undetected_detection_rates() const;
  // The rate (per second, as if spread uniformly over the measurement
  // space) of measurements like m from targets not yet tracked: the birth
  // rate, plus, with options.undetected.births, the undetected intensity's
  // first detections at m (first_detection.hpp) times the receiver's pulse
  // rate and the space's volume.
  double birth_rate_at(const Measurement& m, const SensorModel& sensor) const;
  // The undetected density predicted to t, as view.undetected.
  void add_undetected(BeliefView& view, double t) const;

  TrackerOptions options_;
  UnscentedTransform ut_;
  EmitterOrigin emitter_;
  bool marginal_tentative_ = true;    // TrackerOptions::association.tentative
  bool marginal_uncontested_ = true;  // TrackerOptions::association.uncontested
  std::vector<HypothesisCluster> clusters_;  // one without association.clusters
  std::vector<Hypothesis> joint_;            // with clusters: the K best of their product
  std::vector<Receiver> receivers_;
  UndetectedDensity undetected_;
  double time_s_ = 0.0;
  int next_id_ = 0;
  TrackerCounts counts_;
  // Remembers the labels reported. Mutable: naming what estimates() reports
  // does not change the belief.
  mutable TrackReport report_;
};

}  // namespace infosched
