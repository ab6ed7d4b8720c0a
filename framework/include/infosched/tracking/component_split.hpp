#pragma once
// Splitting a Gaussian component before its update where the measurement is
// strongly nonlinear across it (a wide component at short range, across
// which a bearing curves), so each piece is updated accurately by the UKF
// (in the spirit of Raitoharju et al.'s binomial Gaussian mixture filter).
//
// Nonlinearity along a direction e (a whitened unit direction u mapped by the
// covariance's Cholesky factor, e = L u) is the second difference of the
// measurement, h(m + e) + h(m - e) - 2 h(m) (with the sensor's residual), in
// noise standard deviations: to second order u' H u with H the Hessian of the
// whitened measurement in the component's coordinates, found by finite
// differences (14 evaluations). eta is the largest |eigenvalue| of H (of any
// measurement component), the direction its eigenvector (a bearing's
// curvature is in the mixed range/cross-range term, off the axes). A
// component whose eta exceeds
// the threshold is split in three along that direction, with the
// moment-preserving split of N(0, 1): weights 0.2252, 0.5496, 0.2252, means
// -1.0575, 0, 1.0575, variance 1 - 2 * 0.2252 * 1.0575^2; the pieces are
// tested again, up to max_pieces in all.

#include <string>
#include <vector>

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

struct SplitOptions {
  double nonlinearity_threshold = 3.0;  // eta above which a component is split; 0: never split
  int max_pieces = 9;  // at most this many pieces per component
  // A component gets max_pieces times its share of its track's weight, at
  // least 3 (one split): split_for_weight. false: max_pieces for every one.
  bool pieces_by_weight = true;
  // Ranges: tracker_option_keys.hpp (the split section).
};

// The options for a component holding `share` of its track's weight: with
// pieces_by_weight, its max_pieces is options.max_pieces * share, at least 3
// (one split) and at most options.max_pieces; else options unchanged. Where a bearing curves across a whole track,
// every one of its (up to 24) components is wide, and splitting each into
// 9 pieces spent 3x the time of one split with the tracking figures equal
// within Monte Carlo error; it is the heavy, wide component (a new track at
// short range) whose posterior needs the most pieces.
SplitOptions split_for_weight(const SplitOptions& options, double share);

// The largest eta over the tried directions, and the direction (e = L u).
struct Nonlinearity {
  double eta = 0.0;
  StateVector direction = StateVector::Zero();
};
// Throws what the sensor throws for the mean itself (DegenerateGeometryError);
// a trial point at the receiver counts as infinitely nonlinear. When every
// Hessian's Frobenius norm (a bound on its largest |eigenvalue|) is at most
// `at_most`, eta is that bound, with no direction: the eigenvectors are only
// worth computing for a component that may be split.
Nonlinearity measurement_nonlinearity(const GaussianComponent& c, const SensorModel& sensor,
                                      const PlatformPose& pose, const SensorSetting& setting,
                                      double at_most = 0.0);

// The component's measurement spread to first order, in noise variances:
// s^2 = tr(R^-1 H P H'). A cheap gate before measurement_nonlinearity: where
// the noise is small against the scale over which h curves (bearings: 1 rad;
// TDOA: the range), eta is about s^2 times that ratio, so s^2 <= threshold
// means eta < threshold and the component is left whole.
double linear_spread_sq(const GaussianComponent& c, const SensorModel& sensor, const PlatformPose& pose,
                        const SensorSetting& setting);

// The pieces of `c` (weights summing to c.weight; mean and covariance of the
// pieces' mixture equal c's). Just {c} when splitting is off or not needed.
std::vector<GaussianComponent> split_for_update(const GaussianComponent& c, const SensorModel& sensor,
                                                const PlatformPose& pose, const SensorSetting& setting,
                                                const SplitOptions& options);

}  // namespace infosched
