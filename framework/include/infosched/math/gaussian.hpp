#pragma once
// Multivariate normal densities.

#include <Eigen/Cholesky>

#include "infosched/math/types.hpp"

namespace infosched {

// A Gaussian over the 4-D target state.
struct Gaussian {
  StateVector mean = StateVector::Zero();
  StateMatrix covariance = StateMatrix::Identity();

  // log N(x; mean, covariance). Throws NotPositiveDefiniteError if the
  // covariance is not symmetric positive definite.
  double log_density(const StateVector& x) const;
};

// log N(residual; 0, covariance) for a measurement-sized residual. Throws
// NotPositiveDefiniteError if the covariance is not SPD.
double log_normal_density(const MeasurementVector& residual, const MeasurementMatrix& covariance);
// The same from the covariance's Cholesky factorisation, where the caller
// has one already (the UKF update's innovation covariance): the same bits.
double log_normal_density(const MeasurementVector& residual, const Eigen::LLT<MeasurementMatrix>& factor);

// log N(r; 0, S) for a 2-D residual (position marginals).
double log_normal_density(const Vector2& residual, const Matrix2& covariance);

}  // namespace infosched
