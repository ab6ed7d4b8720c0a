#include "infosched/tracking/association_gate.hpp"

#include <cmath>
#include <limits>

#include "infosched/errors.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/math/spd.hpp"

namespace infosched {

std::optional<double> linearised_log_detection(const GaussianMixture& density, const MeasurementVector& z,
                                               const SensorModel& sensor, const PlatformPose& pose,
                                               const SensorSetting& setting, double max_spread_sq) {
  double top = -std::numeric_limits<double>::infinity();
  double sum = 0.0;  // sum of exp(term - top)
  try {
    for (const GaussianComponent& c : density.components()) {
      if (c.weight <= 0.0) continue;
      const MeasurementJacobian h = sensor.jacobian(c.mean, pose, setting);
      const MeasurementMatrix r = sensor.noise_covariance(c.mean, pose, setting);
      const MeasurementMatrix spread = h * c.covariance * h.transpose();
      const auto noise = checked_cholesky(r, "measurement noise");
      if (!(noise.solve(spread).trace() <= max_spread_sq)) return std::nullopt;
      const double pd = sensor.detection_probability(c.mean, pose, setting);
      if (pd <= 0.0) continue;
      const MeasurementVector innovation = sensor.residual(z, sensor.measure(c.mean, pose, setting));
      const double term = std::log(c.weight) + std::log(pd) +
                          log_normal_density(innovation, symmetrised(MeasurementMatrix(spread + r)));
      if (!std::isfinite(term)) return std::nullopt;
      if (term > top) {
        sum = sum * std::exp(top - term) + 1.0;
        top = term;
      } else {
        sum += std::exp(term - top);
      }
    }
  } catch (const NumericalError&) {
    return std::nullopt;
  }
  return std::isfinite(top) ? top + std::log(sum) : top;
}

}  // namespace infosched
