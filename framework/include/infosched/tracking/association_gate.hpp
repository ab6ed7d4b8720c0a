#pragma once
// Gating: a cheap first-order estimate of how well a track explains a
// measurement, so the tracker can skip the split-and-UKF update of tracks
// that plainly could not have produced it (a bearing of one target against
// the tracks of the others, a false alarm against every track).
//
// The estimate is log sum_c w_c P_D,c N(z; h(m_c), H_c P_c H_c' + R_c): the
// detection likelihood with each component linearised at its mean. It is
// only offered where linearising is accurate: every component's measurement
// spread s^2 = tr(R^-1 H P H') must be at most `max_spread_sq`, the
// threshold below which the tracker would not split it either (there h
// changes by no more than a few noise standard deviations across the
// component, so the first-order likelihood is close to the UKF's).

#include <optional>

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

// Empty when some component is too wide, or the sensor cannot linearise at a
// component's mean (degenerate geometry, a non-finite value): the caller then
// updates the track in full. -infinity when no component can be detected.
std::optional<double> linearised_log_detection(const GaussianMixture& density, const MeasurementVector& z,
                                               const SensorModel& sensor, const PlatformPose& pose,
                                               const SensorSetting& setting, double max_spread_sq);

}  // namespace infosched
