#include "infosched/math/unscented_transform.hpp"

#include <cmath>

namespace infosched {

std::string UnscentedParameters::validate() const {
  if (!(alpha > 0.0)) return "unscented alpha must be > 0, got " + std::to_string(alpha);
  if (!(kappa > -kStateDim)) return "unscented kappa must be > -4, got " + std::to_string(kappa);
  if (!std::isfinite(beta)) return "unscented beta must be finite";
  return {};
}

UnscentedTransform::UnscentedTransform(UnscentedParameters parameters) : parameters_(parameters) {
  const std::string problem = parameters_.validate();
  if (!problem.empty()) throw ParameterError(problem);
  const double n = kStateDim;
  lambda_ = parameters_.alpha * parameters_.alpha * (n + parameters_.kappa) - n;
  mean_weight0_ = lambda_ / (n + lambda_);
  covariance_weight0_ =
      mean_weight0_ + 1.0 - parameters_.alpha * parameters_.alpha + parameters_.beta;
  weight_ = 1.0 / (2.0 * (n + lambda_));
}

std::array<StateVector, UnscentedTransform::kPoints> UnscentedTransform::sigma_points(
    const StateVector& mean, const StateMatrix& covariance) const {
  const auto llt = checked_cholesky(covariance, "unscented transform covariance");
  const StateMatrix root = std::sqrt(kStateDim + lambda_) * StateMatrix(llt.matrixL());
  std::array<StateVector, kPoints> points;
  points[0] = mean;
  for (int i = 0; i < kStateDim; ++i) {
    points[1 + i] = mean + root.col(i);
    points[1 + kStateDim + i] = mean - root.col(i);
  }
  return points;
}

}  // namespace infosched
