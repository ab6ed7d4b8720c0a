#include "infosched/reward/expected_divergence.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/spd.hpp"

namespace infosched {

StackedMatrix psi_from_whitened(const StackedJacobian& hw, const StateMatrix& p) {
  StackedMatrix psi = hw * p * hw.transpose();
  return symmetrised(psi);
}

namespace {

// Psi's eigenvalues, each > -1 (I + Psi positive definite). I + alpha Psi
// and I + Psi share Psi's eigenvectors, so both divergences are sums of their
// scalar forms over the eigenvalues, where log1p keeps the digits of a small
// Psi (the log of a Cholesky factor's diagonal near 1 loses them).
Eigen::VectorXd information_eigenvalues(const StackedMatrix& psi) {
  if (psi.rows() == 0) return {};
  const Eigen::VectorXd lambda = psi.selfadjointView<Eigen::Lower>().eigenvalues();
  if (!lambda.allFinite() || !(lambda.minCoeff() > -1.0)) {
    throw NotPositiveDefiniteError("expected divergence: I + Psi is not positive definite");
  }
  return lambda;
}

}  // namespace

double expected_renyi(const StackedMatrix& psi, double alpha) {
  double total = 0.0;
  for (const double lambda : information_eigenvalues(psi)) total += expected_renyi(lambda, alpha);
  return total;
}

double expected_kl(const StackedMatrix& psi) {
  double total = 0.0;
  for (const double lambda : information_eigenvalues(psi)) total += expected_kl(lambda);
  return total;
}

double expected_renyi(double psi, double alpha) {
  const double a = alpha * psi;
  return (std::log1p(a) - alpha * std::log1p(psi)) / (2.0 * (1.0 - alpha)) + 0.5 * a / (1.0 + a);
}

double expected_kl(double psi) { return 0.5 * std::log1p(psi); }

int append_whitened(const MeasurementJacobian& h, const MeasurementMatrix& r, double scale,
                    StackedJacobian& out, int row) {
  const int d = static_cast<int>(h.rows());
  if (row + d > kMaxStackedDim) {
    throw ParameterError("joint reward: more than " + std::to_string(kMaxStackedDim) +
                         " stacked measurement components");
  }
  const auto llt = checked_cholesky(r, "measurement noise covariance");
  // Whitening by L^-1 (R = L L'): (L^-1 H)' (L^-1 H) = H' R^-1 H.
  out.middleRows(row, d) = std::sqrt(scale) * llt.matrixL().solve(h);
  return d;
}

}  // namespace infosched
