#pragma once
// One measurement's pass through the tracker, as named stages
// (MultiBernoulliMixtureTracker::update runs them in order):
//
//   1. the context: the measurement's space, pulse rate and beam reading, the
//      track it may start and the rate of the explanations other than a
//      tracked target;
//   2. the shared tentative tracks: each one's rate of having produced it
//      (the same in every hypothesis: they are shared objects);
//   3. the birth: the new track's existence, branching or shared;
//   4. the children: per parent hypothesis, one child per confirmed track that
//      may have produced it and one where none did;
//   5. the shared tentative tracks take it with its probability over all
//      children (the track-oriented multi-Bernoulli approximation);
//   6. a parent's two children where one confirmed track is the only
//      candidate become one.
//
// Each distinct track is advanced through the silent interval and updated by
// the measurement once, whichever hypotheses hold it.

#include <optional>
#include <unordered_map>
#include <vector>

#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched {

class MultiBernoulliMixtureTracker::MeasurementStep {
 public:
  MeasurementStep(MultiBernoulliMixtureTracker& tracker, const Measurement& m, const SensorModel& sensor,
                  double false_alarm_rate_hz);

  // A track's update by the measurement (null track: it cannot have produced
  // it, or the gate spared it).
  struct Detected {
    TrackPtr track;
    double log_likelihood = -std::numeric_limits<double>::infinity();
    double log_position = -std::numeric_limits<double>::infinity();  // of the position alone (no timing factor)
  };
  struct Tentative {
    TrackPtr prior;
    const Detected* detection;
    double rate;  // r * pulse rate * likelihood, relative to the uniform density
  };
  // Stage 2: the shared tentative tracks that may have produced it, and the
  // total rate of the explanations other than a confirmed track.
  struct SharedTentative {
    std::vector<Tentative> tracks;
    double unexplained_total = 0.0;
  };
  SharedTentative shared_tentative(const std::vector<Hypothesis>& parents);

  // Stage 3: the new track, held by the children where no confirmed track
  // produced it (branching) or shared by every hypothesis (tentative).
  struct Birth {
    double existence_unexplained = 0.0;
    bool tentative = false;
    TrackPtr branching;
  };
  Birth birth(const SharedTentative& shared);

  // Stage 4.
  struct Children {
    std::vector<Hypothesis> hypotheses;
    std::vector<bool> unexplained;  // per child: no confirmed track produced it
    // A parent whose only explanations are one confirmed track and no track:
    // its two children, and the track's place in them.
    struct Uncontested {
      std::size_t track_child, unexplained_child, track;
    };
    std::vector<Uncontested> uncontested;
  };
  Children children(const std::vector<Hypothesis>& parents, const SharedTentative& shared, const Birth& birth);

  // Stage 5.
  void share_tentative(Children& children, const SharedTentative& shared, const Birth& birth);
  // Stage 6.
  void merge_uncontested(Children& children);

  // The hypotheses as predicted to the measurement, where nothing can
  // explain it.
  void keep_prediction(std::vector<Hypothesis>& hypotheses);
  // The same without the tracks that end, as in a child that did not take
  // it: for a cluster none of whose tracks may have produced it.
  void predict_untouched(std::vector<Hypothesis>& hypotheses);

  // Whether a track of the hypotheses may have produced the measurement:
  // one whose child would not fall below the hypothesis ratio of the
  // unexplained one (without the tentative tracks' share of it).
  bool may_have_produced(const std::vector<Hypothesis>& hypotheses);
  // The ids of the tracks that may have produced the measurement in the
  // hypotheses kept: those holding its update, its new track, and the
  // tentative tracks that took at least the hypothesis ratio of it.
  std::vector<int> competitors(const std::vector<Hypothesis>& kept) const;

 private:
  const Advanced& advance_once(const TrackPtr& t);
  const Detected& detect_once(const TrackPtr& t);
  // A tentative track that produced the measurement with probability p: one
  // Bernoulli, the mixture of its update (weight p) and of itself had the
  // measurement come from elsewhere.
  TrackPtr absorb(const TrackPtr& prior, const Detected& detection, double p);
  // A parent's tracks after the silent interval since the last measurement,
  // without those that end, and the parent's weight times that interval's
  // likelihood.
  std::vector<TrackPtr> surviving(const Hypothesis& parent, double& log_parent);
  // The measurement's new track: the same density and id wherever it is held.
  TrackPtr new_track(double existence);

  MultiBernoulliMixtureTracker& tracker_;
  const TrackerOptions& options_;
  const Measurement& m_;
  const SensorModel& sensor_;
  double false_alarm_rate_hz_;
  double log_uniform_;
  double pulse_rate_;
  // Of measurements like this one from targets not yet tracked (per second,
  // relative to the uniform density): birth_rate_at.
  double birth_rate_hz_;
  // The measurement as the emitter extension reads it (its arrival time
  // against each track's beam).
  EmitterOrigin::Reading emitter_reading_;
  std::optional<GaussianMixture> birth_density_;
  int birth_id_ = -1;
  double unexplained_rate_;
  // Rate (per second, per receiver) of the explanations other than a
  // confirmed track: a new target or a false alarm.
  double base_rate_;
  double log_unexplained_;
  double log_gate_;
  bool gating_;
  double log_gated_below_;
  // A bearing's receiver, for the exact update of components that hold it.
  std::optional<BearingGeometry> bearing_;
  // Hypotheses share tracks: each distinct track is advanced and updated once.
  std::unordered_map<const Track*, Advanced> advanced_;
  std::unordered_map<const Track*, Detected> detected_;
  std::vector<int> tentative_takers_;
};

}  // namespace infosched
