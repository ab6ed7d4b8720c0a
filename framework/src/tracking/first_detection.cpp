#include "infosched/tracking/first_detection.hpp"

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/math/spd.hpp"

namespace infosched {

double first_detection_density(const UndetectedDensity& undetected, double velocity_std_mps, const MeasurementVector& z,
                               const SensorModel& sensor, const PlatformPose& pose, const SensorSetting& setting) {
  const double uniform = 1.0 / sensor.measurement_space(pose, setting).volume();
  double density = 0.0;
  for (std::size_t c = 0; c < undetected.cells(); ++c) {
    const double expected = undetected.expected()[c];
    if (!(expected > 0.0)) continue;
    const StateVector mean = undetected.cell_mean(c);
    double pd = 0.0;
    try {
      pd = sensor.detection_probability(mean, pose, setting);
    } catch (const NumericalError&) {
      continue;  // a target at the receiver cannot be detected there
    }
    if (!(pd > 0.0)) continue;
    double likelihood = uniform;
    try {
      const MeasurementJacobian h = sensor.jacobian(mean, pose, setting);
      const MeasurementMatrix spread = h * undetected.cell_covariance(c, velocity_std_mps) * h.transpose() +
                                       sensor.noise_covariance(mean, pose, setting);
      const MeasurementVector innovation = sensor.residual(z, sensor.measure(mean, pose, setting));
      const double linearised = std::exp(log_normal_density(innovation, symmetrised(spread)));
      if (std::isfinite(linearised)) likelihood = linearised;
    } catch (const NumericalError&) {
      // The receiver is in the cell, or the geometry is degenerate there.
    }
    density += expected * pd * likelihood;
  }
  return density;
}

}  // namespace infosched
