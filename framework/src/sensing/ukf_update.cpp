#include "infosched/sensing/ukf_update.hpp"

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/math/unscented_transform.hpp"
#include "infosched/model/constant_velocity.hpp"

namespace infosched {

GaussianComponent predict_component(const GaussianComponent& c, double q, double tau_s) {
  if (tau_s <= 0.0) return c;
  const StateMatrix f = cv_transition(tau_s);
  GaussianComponent out;
  out.weight = c.weight;
  out.mean = f * c.mean;
  out.covariance = symmetrised(StateMatrix(f * c.covariance * f.transpose() + cv_process_noise(q, tau_s)));
  return out;
}

UkfUpdate ukf_update(const GaussianComponent& prior, const MeasurementVector& z,
                     const SensorModel& sensor, const PlatformPose& pose,
                     const SensorSetting& setting, const UnscentedTransform& ut) {
  const auto measure = [&](const StateVector& x) { return sensor.measure(x, pose, setting); };
  const auto residual = [&](const MeasurementVector& a, const MeasurementVector& b) {
    return sensor.residual(a, b);
  };
  const UnscentedPrediction pred = ut.predict(prior.mean, prior.covariance, measure, residual);
  const MeasurementMatrix s =
      symmetrised(MeasurementMatrix(pred.covariance + sensor.noise_covariance(prior.mean, pose, setting)));
  const auto llt = checked_cholesky(s, "innovation covariance");
  const MeasurementVector innovation = sensor.residual(z, pred.mean);
  // Gain K = C S^-1, via the factorisation.
  const Eigen::Matrix<double, kStateDim, Eigen::Dynamic, 0, kStateDim, kMaxMeasurementDim> gain =
      llt.solve(pred.cross_covariance.transpose()).transpose();
  UkfUpdate out;
  out.posterior.weight = prior.weight;
  out.posterior.mean = prior.mean + gain * innovation;
  StateMatrix p = prior.covariance - gain * s * gain.transpose();
  p = symmetrised(p);
  if (!is_symmetric_positive_definite(p)) {
    p = repaired_covariance(p, 1e-9 * std::max(1.0, p.diagonal().maxCoeff()), "posterior covariance");
  }
  out.posterior.covariance = p;
  out.log_likelihood = log_normal_density(innovation, llt);
  if (!out.posterior.mean.allFinite()) throw NumericalError("UKF update produced a non-finite mean");
  return out;
}

UkfUpdate ukf_update(const GaussianComponent& prior, const MeasurementVector& z, const SensorModel& sensor,
                     const PlatformPose& pose, const SensorSetting& setting) {
  static const UnscentedTransform default_transform;
  return ukf_update(prior, z, sensor, pose, setting, default_transform);
}

}  // namespace infosched
