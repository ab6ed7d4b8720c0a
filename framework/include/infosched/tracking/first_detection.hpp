#pragma once
// How likely a measurement is to be a first detection: the density, at the
// measured value z, of the detections a receiver makes of the targets not
// yet detected,
//   sum_c lambda_c P_D(c) N(z; h(c), H_c P_c H_c' + R_c),
// with each cell of the undetected intensity taken as a Gaussian
// (UndetectedDensity::cell_mean, cell_covariance) and the measurement
// linearised at its centre. In a Poisson multi-Bernoulli mixture this,
// times the receiver's pulse rate, is the weight of "a new target" against
// a false alarm and the tracked targets: it is large where many targets may
// still hide and falls as the receivers sweep the region, so a bearing
// through a region not yet searched starts a track of its own rather than
// feeding a track it happens to cross.
// Approximation: a cell is as wide as it is, so the linearisation is coarse
// for a cell near the receiver; a cell the sensor cannot linearise at (the
// receiver inside it) counts as spread uniformly over the measurement space.

#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/tracking/undetected_density.hpp"

namespace infosched {

// Expected first detections per unit of the measurement space at z (a
// density: its integral over the space is sum_c lambda_c P_D(c)).
// `velocity_std_mps`: the undetected targets' velocity spread per axis.
double first_detection_density(const UndetectedDensity& undetected, double velocity_std_mps, const MeasurementVector& z,
                               const SensorModel& sensor, const PlatformPose& pose, const SensorSetting& setting);

}  // namespace infosched
