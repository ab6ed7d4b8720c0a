#pragma once
// Template definitions for spd.hpp.

#include <Eigen/Eigenvalues>
#include <string>

namespace infosched::detail {
[[noreturn]] void throw_not_pd(std::string_view what, std::string_view reason);
}

namespace infosched {

template <typename Matrix>
bool is_symmetric_positive_definite(const Matrix& a, double symmetry_tolerance) {
  if (a.rows() != a.cols() || !a.allFinite()) return false;
  const double scale = std::max(1e-300, a.cwiseAbs().maxCoeff());
  if ((a - a.transpose()).cwiseAbs().maxCoeff() > symmetry_tolerance * scale) return false;
  Eigen::LLT<typename Matrix::PlainObject> llt(a);
  return llt.info() == Eigen::Success;
}

template <typename Matrix>
Eigen::LLT<typename Matrix::PlainObject> checked_cholesky(const Matrix& a,
                                                           std::string_view what) {
  if (a.rows() != a.cols()) detail::throw_not_pd(what, "matrix is not square");
  if (!a.allFinite()) detail::throw_not_pd(what, "matrix has non-finite entries");
  const double scale = std::max(1e-300, a.cwiseAbs().maxCoeff());
  if ((a - a.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    detail::throw_not_pd(what, "matrix is not symmetric");
  }
  Eigen::LLT<typename Matrix::PlainObject> llt(a);
  if (llt.info() != Eigen::Success) detail::throw_not_pd(what, "matrix is not positive definite");
  return llt;
}

template <typename Matrix>
typename Matrix::PlainObject repaired_covariance(const Matrix& a, double min_eigenvalue,
                                                  std::string_view what) {
  if (!a.allFinite()) detail::throw_not_pd(what, "matrix has non-finite entries");
  typename Matrix::PlainObject s = symmetrised(a);
  Eigen::SelfAdjointEigenSolver<typename Matrix::PlainObject> eig(s);
  if (eig.eigenvalues().minCoeff() >= min_eigenvalue) return s;
  auto values = eig.eigenvalues().cwiseMax(min_eigenvalue).eval();
  typename Matrix::PlainObject r =
      eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose();
  return symmetrised(r);
}

}  // namespace infosched
