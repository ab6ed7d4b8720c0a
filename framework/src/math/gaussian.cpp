#include "infosched/math/gaussian.hpp"

#include <cmath>

#include "infosched/math/angles.hpp"
#include "infosched/math/spd.hpp"

namespace infosched {

namespace {
template <typename Vec, typename Factor>
double log_density_from_factor(const Vec& r, const Factor& llt) {
  const typename Vec::PlainObject white = llt.matrixL().solve(r);
  const double log_det = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  const double d = static_cast<double>(r.size());
  return -0.5 * (white.squaredNorm() + log_det + d * std::log(2.0 * kPi));
}

template <typename Vec, typename Mat>
double log_density_impl(const Vec& r, const Mat& covariance, std::string_view what) {
  return log_density_from_factor(r, checked_cholesky(covariance, what));
}
}  // namespace

double Gaussian::log_density(const StateVector& x) const {
  return log_density_impl(StateVector(x - mean), covariance, "Gaussian covariance");
}

double log_normal_density(const MeasurementVector& residual, const MeasurementMatrix& covariance) {
  return log_density_impl(residual, covariance, "measurement covariance");
}

double log_normal_density(const MeasurementVector& residual, const Eigen::LLT<MeasurementMatrix>& factor) {
  return log_density_from_factor(residual, factor);
}

double log_normal_density(const Vector2& residual, const Matrix2& covariance) {
  return log_density_impl(residual, covariance, "position covariance");
}

}  // namespace infosched
