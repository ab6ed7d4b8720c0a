#include "infosched/tracking/tracker_option_keys.hpp"

namespace infosched {

namespace {

using Key = OptionKey<TrackerOptions>;
using Real = Parameter<double>;
using Integer = Parameter<std::int64_t>;

template <typename T, typename Field>
Key key(std::string section, Parameter<T> parameter, Field field) {
  return bind_option<TrackerOptions>(std::move(section), std::move(parameter), field);
}
template <typename Enum, typename Field>
Key key(std::string section, Parameter<std::string> parameter, Field field,
        std::vector<std::pair<std::string, Enum>> names) {
  return bind_enum_option<TrackerOptions>(std::move(section), std::move(parameter), field, std::move(names));
}

const std::vector<std::pair<std::string, AssociationUpdate>> kAssociationUpdates = {
    {"marginal", AssociationUpdate::kMarginal}, {"branch", AssociationUpdate::kBranch}};

std::vector<Key> declare() {
  return {
      key(
          "", Real("process_noise_q", "m^2/s^3", "q of the constant-velocity model").at_least(0.0),
          [](auto& o) -> auto& { return o.model.process_noise_q; }),
      key(
          "birth",
          Integer("components", "", "N_r: components of the range-parameterised birth (paper §III)")
              .at_least(1)
              .at_most(1000),
          [](auto& o) -> auto& { return o.model.birth.components; }),
      key(
          "birth", Real("min_range_m", "m", "r_min of the birth").greater_than(0.0),
          [](auto& o) -> auto& { return o.model.birth.min_range_m; }),
      key(
          "birth", Real("max_range_m", "m", "r_max of the birth; greater than min_range_m").greater_than(0.0),
          [](auto& o) -> auto& { return o.model.birth.max_range_m; }),
      key(
          "birth", Real("velocity_std_mps", "m/s", "velocity std per axis of a new track").greater_than(0.0),
          [](auto& o) -> auto& { return o.model.birth.velocity_std_mps; }),
      key(
          "birth",
          Real("rate_hz", "1/s",
               "prior rate of measurements from untracked targets, per receiver; a new track starts with existence "
               "rate_hz / (rate_hz + false-alarm rate); 0: no birth")
              .at_least(0.0),
          [](auto& o) -> auto& { return o.model.birth_rate_hz; }),
      key(
          "", Integer("max_hypotheses", "", "K: hypotheses kept").at_least(1).at_most(100000),
          [](auto& o) -> auto& { return o.budgets.max_hypotheses; }),
      key(
          "",
          Real("hypothesis_merge_distance", "",
               "merge hypotheses with the same tracks whose versions of each track are this close (squared "
               "Mahalanobis distance of the means in the heavier one's covariance) before keeping the K best; 0: no "
               "merging")
              .at_least(0.0),
          [](auto& o) -> auto& { return o.merge.hypothesis_distance; }),
      key(
          "",
          Real("hypothesis_merge_existence", "", "... and whose existences differ by at most this")
              .at_least(0.0)
              .at_most(1.0),
          [](auto& o) -> auto& { return o.merge.hypothesis_existence; }),
      key(
          "", Real("hypothesis_ratio", "", "drop hypotheses below this ratio of the best").at_least(0.0).less_than(1.0),
          [](auto& o) -> auto& { return o.budgets.hypothesis_ratio; }),
      key(
          "", Real("component_prune_weight", "", "drop components lighter than this").at_least(0.0).less_than(1.0),
          [](auto& o) -> auto& { return o.budgets.component_prune_weight; }),
      key(
          "",
          Real("component_merge_distance", "",
               "merge components this close after each update (squared Mahalanobis distance in the heavier one's "
               "covariance); 0: no merging")
              .at_least(0.0),
          [](auto& o) -> auto& { return o.merge.component_distance; }),
      key(
          "", Integer("max_components", "", "components per track").at_least(1).at_most(100000),
          [](auto& o) -> auto& { return o.budgets.max_components; }),
      key(
          "",
          Real("death_after_s", "s", "a track unobserved this long is removed whatever its existence")
              .greater_than(0.0),
          [](auto& o) -> auto& { return o.budgets.death_after_s; }),
      key(
          "",
          Real("target_lifetime_s", "s", "mean target lifetime: survival over tau is exp(-tau / lifetime)")
              .greater_than(0.0),
          [](auto& o) -> auto& { return o.model.target_lifetime_s; }),
      key(
          "",
          Real("existence_report_threshold", "",
               "report tracks whose existence (marginalised over hypotheses) reaches this; at least "
               "existence_prune_threshold")
              .greater_than(0.0)
              .at_most(1.0),
          [](auto& o) -> auto& { return o.existence_report_threshold; }),
      key(
          "",
          Parameter<std::string>("tentative_update",
                                 "how a measurement updates tracks whose existence has never reached "
                                 "existence_report_threshold: marginal (one Bernoulli per track absorbs the chance the "
                                 "measurement came from it; no hypotheses) or branch (a hypothesis per association)"),
          [](auto& o) -> auto& { return o.association.tentative; }, kAssociationUpdates),
      key(
          "",
          Parameter<bool>("tentative_until_beam",
                          "with tentative_update marginal: a track stays tentative until its emitter's beam is "
                          "fitted, whatever its existence (young tracks share measurements instead of branching)"),
          [](auto& o) -> auto& { return o.association.tentative_until_beam; }),
      key(
          "",
          Parameter<std::string>("uncontested_update",
                                 "how a confirmed track takes a measurement no other confirmed track of its hypothesis "
                                 "may have produced: marginal (the track becomes the mixture of its update and itself, "
                                 "weighted by the probability it produced it; no hypotheses) or branch (a hypothesis "
                                 "each)"),
          [](auto& o) -> auto& { return o.association.uncontested; }, kAssociationUpdates),
      key(
          "",
          Real("existence_prune_threshold", "", "remove tracks whose existence falls below this")
              .greater_than(0.0)
              .at_most(0.5),
          [](auto& o) -> auto& { return o.budgets.existence_prune_threshold; }),
      key(
          "",
          Real("gate_margin", "",
               "skip updating a track whose first-order likelihood puts its child below gate_margin x "
               "hypothesis_ratio of the unexplained one; 0: update every track")
              .at_least(0.0)
              .at_most(1.0),
          [](auto& o) -> auto& { return o.association.gate_margin; }),
      key(
          "",
          Parameter<bool>("clusters",
                          "hold the belief as independent clusters of tracks, each with its own max_hypotheses: "
                          "tracks that have not competed for a measurement within cluster_window_s fall apart"),
          [](auto& o) -> auto& { return o.association.clusters; }),
      key(
          "",
          Real("cluster_window_s", "s",
               "with clusters: how long two tracks that competed for a measurement stay in one")
              .greater_than(0.0),
          [](auto& o) -> auto& { return o.association.cluster_window_s; }),
      key(
          "split",
          Real("nonlinearity_threshold", "",
               "split a component before an update where the measurement's second-order term exceeds this many "
               "noise std (largest over directions); 0: never split")
              .at_least(0.0)
              .at_most(1e6),
          [](auto& o) -> auto& { return o.split.nonlinearity_threshold; }),
      key(
          "split",
          Integer("max_pieces", "", "at most this many pieces per component (3 per split)").at_least(1).at_most(1000),
          [](auto& o) -> auto& { return o.split.max_pieces; }),
      key(
          "split",
          Parameter<bool>("pieces_by_weight",
                          "a component gets max_pieces x its share of the track's weight, at least 3"),
          [](auto& o) -> auto& { return o.split.pieces_by_weight; }),
      key(
          "ray_update",
          Parameter<bool>("enabled",
                          "update a component whose position spread holds a bearing's receiver along the rays from "
                          "the receiver, instead of splitting it for the unscented update (sensors that declare a "
                          "bearing geometry)"),
          [](auto& o) -> auto& { return o.ray_update.enabled; }),
      key(
          "ray_update",
          Real("curvature_at_least", "",
               "a component takes the ray update where 1 / (d^2 sigma) is at least this (d: the receiver's "
               "Mahalanobis distance from its position, sigma: the bearing's noise in rad); 0: by "
               "receiver_within_std alone")
              .at_least(0.0)
              .at_most(1e6),
          [](auto& o) -> auto& { return o.ray_update.curvature_at_least; }),
      key(
          "ray_update",
          Real("receiver_within_std", "",
               "at most this Mahalanobis distance between the receiver and a component's position for the ray update")
              .greater_than(0.0)
              .at_most(100.0),
          [](auto& o) -> auto& { return o.ray_update.receiver_within_std; }),
      key(
          "ray_update", Integer("rays", "", "Gauss-Hermite rays over the posterior's angle").at_least(2).at_most(200),
          [](auto& o) -> auto& { return o.ray_update.rays; }),
      key(
          "scan_timing",
          Parameter<bool>(
              "enabled",
              "weigh where a bearing came from by its arrival time against the beam its track has learnt "
              "(emitter-scan receivers with a bearing geometry; the state is still updated from the bearing "
              "alone)"),
          [](auto& o) -> auto& { return o.scan_timing.enabled; }),
      key(
          "scan_timing",
          Real("min_period_s", "s", "the emitters' scan periods are at least this; 0: 2/3 of the scan period")
              .at_least(0.0),
          [](auto& o) -> auto& { return o.scan_timing.min_period_s; }),
      key(
          "scan_timing", Real("max_period_s", "s", "... and at most this; 0: 3/2 of the scan period").at_least(0.0),
          [](auto& o) -> auto& { return o.scan_timing.max_period_s; }),
      key(
          "scan_timing",
          Integer("lock_after", "", "bearings a track takes before its beam is fitted")
              .at_least(3)
              .at_most(BeamEstimate::kMaxPending),
          [](auto& o) -> auto& { return o.scan_timing.lock_after; }),
      key(
          "scan_timing",
          Integer("fit_may_leave_out", "",
                  "bearings of those kept that the beam's fit may leave out (false alarms, a close emitter's "
                  "pulses): the largest subset that fits")
              .at_least(0)
              .at_most(BeamEstimate::kMaxPending - 3),
          [](auto& o) -> auto& { return o.scan_timing.fit_may_leave_out; }),
      key(
          "scan_timing",
          Real("outlier_share", "", "chance that a pulse does not follow its track's fitted beam")
              .greater_than(0.0)
              .at_most(1.0),
          [](auto& o) -> auto& { return o.scan_timing.outlier_share; }),
      key(
          "scan_timing",
          Real("lock_margin", "", "a beam is taken when every other rate fits worse by this chi-square")
              .greater_than(0.0),
          [](auto& o) -> auto& { return o.scan_timing.lock_margin; }),
      key(
          "scan_timing",
          Parameter<bool>("take_back",
                          "when a track's beam is fitted, run the track again without the bearings it took that "
                          "arrived off the beam, and without its first one if that is more likely a false alarm"),
          [](auto& o) -> auto& { return o.scan_timing.take_back; }),
      key(
          "scan_timing",
          Parameter<bool>("missed_pulses",
                          "once a track's beam is fitted, a pulse due at a receiver (the beam passing it) and not "
                          "heard counts as missed, 1 - P_D, instead of Poisson arrivals at the pulse rate"),
          [](auto& o) -> auto& { return o.scan_timing.missed_pulses; }),
      key(
          "belief",
          Integer("max_components", "",
                  "the rewards see about this many components: each target merged down to its share")
              .at_least(1)
              .at_most(1000000),
          [](auto& o) -> auto& { return o.belief.max_components; }),
      key(
          "belief",
          Real("min_weight", "", "and none lighter than this (weights sum to 1)").at_least(0.0).less_than(1.0),
          [](auto& o) -> auto& { return o.belief.min_weight; }),
      key(
          "belief", Real("min_existence", "", "tracks below this existence are left out").at_least(0.0).less_than(1.0),
          [](auto& o) -> auto& { return o.belief.min_existence; }),
      key(
          "undetected", Real("x_min_m", "m", "the region where targets not yet detected are looked for: its least x"),
          [](auto& o) -> auto& { return o.undetected.x_min_m; }),
      key(
          "undetected", Real("x_max_m", "m", "... its greatest x; at most x_min_m: no undetected intensity"),
          [](auto& o) -> auto& { return o.undetected.x_max_m; }),
      key(
          "undetected", Real("y_min_m", "m", "... its least y"), [](auto& o) -> auto& { return o.undetected.y_min_m; }),
      key(
          "undetected", Real("y_max_m", "m", "... its greatest y"),
          [](auto& o) -> auto& { return o.undetected.y_max_m; }),
      key(
          "undetected",
          Real("cell_m", "m", "side of the intensity's square cells (at most 10000 cells)").greater_than(0.0),
          [](auto& o) -> auto& { return o.undetected.cell_m; }),
      key(
          "undetected",
          Real("expected_targets", "", "targets in the region not yet detected at t = 0, uniform over it")
              .at_least(0.0),
          [](auto& o) -> auto& { return o.undetected.expected_targets; }),
      key(
          "undetected",
          Real("appearance_rate_hz", "1/s", "targets appearing per second in the region, uniform over it")
              .at_least(0.0),
          [](auto& o) -> auto& { return o.undetected.appearance_rate_hz; }),
      key(
          "undetected",
          Parameter<bool>("births",
                          "a measurement's weight of being a new target adds the intensity's expected first "
                          "detections at it to birth.rate_hz's (Poisson multi-Bernoulli births); needs the region"),
          [](auto& o) -> auto& { return o.undetected.births; }),
      key(
          "unscented", Real("alpha", "", "spread of the sigma points").greater_than(0.0),
          [](auto& o) -> auto& { return o.unscented.alpha; }),
      key(
          "unscented", Real("beta", "", "prior knowledge of the distribution (2 is optimal for Gaussians)"),
          [](auto& o) -> auto& { return o.unscented.beta; }),
      key(
          "unscented", Real("kappa", "", "secondary scaling; n + kappa must be > 0 (n = 4)").greater_than(-4.0),
          [](auto& o) -> auto& { return o.unscented.kappa; }),
  };
}

}  // namespace

const std::vector<OptionKey<TrackerOptions>>& tracker_option_keys() { return declared_once<&declare>(); }

}  // namespace infosched
