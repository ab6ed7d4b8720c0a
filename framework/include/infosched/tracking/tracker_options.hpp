#pragma once
// Settings of the multi-Bernoulli mixture tracker (paper §III, extended with
// track existence: docs/architecture.md, "The tracker").

#include <string>
#include <vector>

#include "infosched/math/gaussian_mixture.hpp"

#include "infosched/math/unscented_transform.hpp"
#include "infosched/sensing/birth_options.hpp"
#include "infosched/tracking/component_split.hpp"
#include "infosched/tracking/ray_bearing_update.hpp"
#include "infosched/tracking/scan_timing.hpp"
#include "infosched/tracking/undetected_density.hpp"

namespace infosched {

// How an association is taken: as a mixture within the hypothesis (the
// marginal over whether the track produced the measurement) or as a
// hypothesis of its own.
enum class AssociationUpdate { kMarginal, kBranch };

// What the tracker assumes of the world: how targets move, appear, live and
// reach the receivers, and what is known at t = 0. The config's tracker block
// sets it, the scenario fills what it knows (the pulse rates of fixed-rate
// receivers, the scan period's pulse rate).
struct TrackerModel {
  double process_noise_q = 1.0;  // q of the CV model (m^2/s^3)
  BirthOptions birth;            // range parameterisation of new targets
  // Prior rate (per second, per receiver) of measurements from targets not yet
  // tracked; with the false-alarm rate it sets a new track's existence
  // probability, birth_rate / (birth_rate + false_alarm_rate).
  double birth_rate_hz = 0.01;
  // Expected pulse rate of a target at a receiver (1 / T_scan), unless the
  // receiver has its own in receiver_pulse_rate_hz.
  double pulse_rate_hz = 0.5;
  // [platform][sensor]: a receiver's own pulse rate (a fixed-rate receiver:
  // 1 / period); missing or 0: pulse_rate_hz.
  std::vector<std::vector<double>> receiver_pulse_rate_hz;
  // Mean lifetime of a target (s): it survives an interval tau with
  // probability exp(-tau / target_lifetime_s).
  double target_lifetime_s = 300.0;
  // Targets known at t = 0 (each a mixture, existence 1), besides or instead
  // of birth (birth_rate_hz = 0 switches birth off).
  std::vector<GaussianMixture> initial_tracks;

  // The pulse rate the tracker assumes at receiver (platform, sensor).
  double pulse_rate_at(int platform, int sensor) const;
  // Whether receiver (platform, sensor) samples at its own fixed rate.
  bool fixed_rate_at(int platform, int sensor) const;
};

// How much the tracker keeps.
struct TrackerBudgets {
  int max_hypotheses = 10;         // K
  double hypothesis_ratio = 1e-3;  // drop hypotheses below this ratio of the best
  int max_components = 24;         // per track
  double component_prune_weight = 1e-4;
  // Tracks whose existence falls below this are removed.
  double existence_prune_threshold = 1e-3;
  // A track unobserved this long is removed whatever its existence (a safety
  // net for tracks no receiver can see).
  double death_after_s = 10.0;
};

// How a measurement's associations become hypotheses (the hypothesis builder).
struct AssociationOptions {
  // Gating (association_gate.hpp): a track is not updated with a measurement
  // when its first-order detection likelihood, existence and pulse rate put
  // the child below gate_margin x hypothesis_ratio of its unexplained sibling
  // (the child the hypothesis ratio would drop, with this much to spare).
  // 0: every track is updated with every measurement.
  double gate_margin = 1e-6;
  // How a measurement updates tentative tracks. kMarginal: they are one
  // multi-Bernoulli every hypothesis shares, each track taking a measurement
  // with its probability over all hypotheses (no hypothesis per tentative
  // association, as in the track-oriented multi-Bernoulli filter), so false
  // alarms' tracks do not fill the hypothesis budget. kBranch: a hypothesis
  // per association, as for confirmed tracks.
  AssociationUpdate tentative = AssociationUpdate::kMarginal;
  // Whether a track stays tentative, whatever its existence, until its
  // emitter's beam is fitted (scan_timing): young tracks whose range is
  // still open then share the measurements they may have produced instead of
  // branching a hypothesis per association, and their mixtures sort out
  // which crossing of bearings is the target. A track that never fits a beam
  // stays tentative.
  bool tentative_until_beam = false;
  // How a confirmed track takes a measurement that no other confirmed track
  // of its hypothesis may have produced (and that cannot start a confirmed
  // track). kMarginal: the hypothesis does not branch; the track becomes the
  // mixture of its update and itself, weighted by the probability that it
  // produced the measurement (exact for the hypothesis). kBranch: a
  // hypothesis each, the track updated in one and not in the other.
  AssociationUpdate uncontested = AssociationUpdate::kMarginal;
  // Whether the belief is held as independent clusters of tracks, each with
  // its own max_hypotheses (hypothesis_clusters.hpp), rather than as one
  // mixture of joint hypotheses. Tracks that have not competed for a
  // measurement within cluster_window_s fall in different clusters.
  bool clusters = false;
  double cluster_window_s = 10.0;
};

// What the tracker merges after an update (hypothesis management and
// mixture reduction).
struct MergeOptions {
  // Hypotheses with the same tracks, each version of a track within this
  // squared Mahalanobis distance of the heavier hypothesis' (and existence
  // within hypothesis_existence), become one before the K best are kept
  // (hypothesis_merge.hpp); 0: no merging.
  double hypothesis_distance = 1.0;
  double hypothesis_existence = 0.1;
  // Components within this squared Mahalanobis distance (in the heavier
  // one's covariance) are merged after each update; 0: no merging.
  double component_distance = 2.0;
};

// The belief handed to the rewards: none lighter than min_weight (of a total
// of 1), none of a track whose existence is below min_existence, and each
// target merged down to its share of max_components
// (tracking/belief_reduction.hpp; at least one component per target).
struct BeliefExportOptions {
  int max_components = 96;
  double min_weight = 1e-3;
  double min_existence = 0.05;
};

struct TrackerOptions {
  TrackerModel model;
  TrackerBudgets budgets;
  // Each stage's own, in the order a measurement meets them: the component
  // update (the unscented transform; components split before an update where
  // the measurement is strongly nonlinear across them, component_split.hpp;
  // instead, a component whose spread holds the receiver of a bearing updated
  // along the rays from it, ray_bearing_update.hpp), the bearing's arrival
  // time against its track's beam (scan_timing.hpp; not at fixed-rate
  // receivers, whose sampling times say nothing of the beam), the
  // associations, the merging, and the report.
  UnscentedParameters unscented;
  SplitOptions split;
  RayUpdateOptions ray_update;
  ScanTimingOptions scan_timing;
  AssociationOptions association;
  MergeOptions merge;
  // Tracks with an existence probability at least this are reported. A track
  // whose existence has never reached it is tentative.
  double existence_report_threshold = 0.5;
  BeliefExportOptions belief;
  // The intensity of targets not yet detected (undetected_density.hpp),
  // exported with the belief for rewards that value finding them; no region:
  // none is kept.
  UndetectedOptions undetected;

  // The beam rates (rad/s) scan_timing allows, from its periods or the
  // nominal one.
  double min_beam_rate() const;
  double max_beam_rate() const;

  // Empty if valid, else a message naming the option (as the config spells
  // it, e.g. "belief.max_components") and what it allows.
  std::string validate() const;
};

}  // namespace infosched
