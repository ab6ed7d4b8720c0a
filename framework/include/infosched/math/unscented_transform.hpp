#pragma once
// The unscented transform of a 4-D Gaussian through a measurement function.
// Angle-aware: the predicted mean is formed as reference + sum of weighted
// residuals, with the residual function supplied by the sensor, so bearings
// near +-pi average correctly.

#include <array>

#include "infosched/math/spd.hpp"
#include "infosched/math/types.hpp"

namespace infosched {

struct UnscentedParameters {
  double alpha = 1.0;  // spread of the sigma points
  double beta = 0.0;   // prior knowledge of the distribution (2 is optimal for Gaussians)
  double kappa = 1.0;  // secondary scaling; with n = 4 this gives a centre weight of 0.2

  // Empty if valid, else a message naming the field and the constraint.
  std::string validate() const;
};

// Predicted measurement of a Gaussian: mean, covariance (without measurement
// noise) and state-measurement cross-covariance.
struct UnscentedPrediction {
  MeasurementVector mean;
  MeasurementMatrix covariance;
  Eigen::Matrix<double, kStateDim, Eigen::Dynamic, 0, kStateDim, kMaxMeasurementDim>
      cross_covariance;
};

class UnscentedTransform {
 public:
  static constexpr int kPoints = 2 * kStateDim + 1;

  explicit UnscentedTransform(UnscentedParameters parameters = {});

  // Sigma points of N(mean, covariance). Throws NotPositiveDefiniteError if the
  // covariance is not SPD.
  std::array<StateVector, kPoints> sigma_points(const StateVector& mean,
                                                const StateMatrix& covariance) const;

  double mean_weight(int i) const { return i == 0 ? mean_weight0_ : weight_; }
  double covariance_weight(int i) const { return i == 0 ? covariance_weight0_ : weight_; }

  // Propagates N(mean, covariance) through `measure(state) -> MeasurementVector`;
  // `residual(a, b) -> MeasurementVector` is a - b in measurement space (with
  // wrapping for angles).
  template <typename MeasureFn, typename ResidualFn>
  UnscentedPrediction predict(const StateVector& mean, const StateMatrix& covariance,
                              MeasureFn&& measure, ResidualFn&& residual) const {
    const auto points = sigma_points(mean, covariance);
    std::array<MeasurementVector, kPoints> z;
    for (int i = 0; i < kPoints; ++i) z[i] = measure(points[i]);
    const MeasurementVector reference = z[0];
    MeasurementVector offset = MeasurementVector::Zero(reference.size());
    for (int i = 0; i < kPoints; ++i) offset += mean_weight(i) * residual(z[i], reference);
    UnscentedPrediction out;
    out.mean = reference + offset;
    const int d = static_cast<int>(reference.size());
    out.covariance = MeasurementMatrix::Zero(d, d);
    out.cross_covariance.setZero(kStateDim, d);
    for (int i = 0; i < kPoints; ++i) {
      const MeasurementVector dz = residual(z[i], out.mean);
      const StateVector dx = points[i] - mean;
      out.covariance += covariance_weight(i) * dz * dz.transpose();
      out.cross_covariance += covariance_weight(i) * dx * dz.transpose();
    }
    out.covariance = symmetrised(out.covariance);
    return out;
  }

 private:
  UnscentedParameters parameters_;
  double lambda_;
  double mean_weight0_;
  double covariance_weight0_;
  double weight_;
};

}  // namespace infosched
