#include "infosched/reward/expected_divergence.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/spd.hpp"

namespace infosched {

StackedMatrix psi_from_whitened(const StackedJacobian& hw, const StateMatrix& p) {
  StackedMatrix psi = hw * p * hw.transpose();
  return symmetrised(psi);
}

double expected_renyi(const StackedMatrix& psi, double alpha) {
  const int d = static_cast<int>(psi.rows());
  const StackedMatrix a = alpha * psi + StackedMatrix::Identity(d, d);
  const StackedMatrix b = psi + StackedMatrix::Identity(d, d);
  const Eigen::LLT<StackedMatrix> la(a), lb(b);
  if (la.info() != Eigen::Success || lb.info() != Eigen::Success) {
    throw NotPositiveDefiniteError("expected divergence: I + Psi is not positive definite");
  }
  const double log_det_a = 2.0 * la.matrixLLT().diagonal().array().log().sum();
  const double log_det_b = 2.0 * lb.matrixLLT().diagonal().array().log().sum();
  const StackedMatrix a_inv = la.solve(StackedMatrix::Identity(d, d));
  return (log_det_a - alpha * log_det_b) / (2.0 * (1.0 - alpha)) + 0.5 * (d - a_inv.trace());
}

double expected_kl(const StackedMatrix& psi) {
  const int d = static_cast<int>(psi.rows());
  const Eigen::LLT<StackedMatrix> l(psi + StackedMatrix::Identity(d, d));
  if (l.info() != Eigen::Success) throw NotPositiveDefiniteError("expected divergence: I + Psi is not positive definite");
  return l.matrixLLT().diagonal().array().log().sum();
}

double expected_renyi(double psi, double alpha) { return expected_renyi_of(psi, alpha); }

double expected_kl(double psi) { return expected_kl_of(psi); }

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
