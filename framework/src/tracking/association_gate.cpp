#include "infosched/tracking/association_gate.hpp"

#include <cmath>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/math/log_sum_exp.hpp"
#include "infosched/math/spd.hpp"

namespace infosched {

std::optional<double> linearised_log_detection(const GaussianMixture& density, const MeasurementVector& z,
                                               const SensorModel& sensor, const PlatformPose& pose,
                                               const SensorSetting& setting, double max_spread_sq) {
  std::vector<double> terms;
  terms.reserve(density.size());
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
      terms.push_back(term);
    }
  } catch (const NumericalError&) {
    return std::nullopt;
  }
  return log_sum_exp(terms);
}

}  // namespace infosched
