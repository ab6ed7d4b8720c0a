#pragma once
// Helpers for symmetric positive-definite matrices (covariances, information
// matrices). Covariances are kept symmetric explicitly, and a factorisation
// that fails is reported where it happens rather than producing NaN later.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string_view>

#include "infosched/errors.hpp"

namespace infosched {

// (A + A') / 2.
template <typename Derived>
typename Derived::PlainObject symmetrised(const Eigen::MatrixBase<Derived>& a) {
  return (0.5 * (a + a.transpose())).eval();
}

// True if every entry is finite.
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& a) {
  return a.allFinite();
}

// Cholesky factorisation of a symmetric positive-definite matrix; throws
// NotPositiveDefiniteError naming `what` if the matrix has non-finite entries,
// is not symmetric to a relative tolerance of 1e-9, or is not positive definite.
template <typename Matrix>
Eigen::LLT<typename Matrix::PlainObject> checked_cholesky(const Matrix& a,
                                                           std::string_view what);

// Like checked_cholesky but only answers the question.
template <typename Matrix>
bool is_symmetric_positive_definite(const Matrix& a, double symmetry_tolerance = 1e-9);

// Repairs a covariance that rounding has pushed slightly out of the cone:
// symmetrises it and lifts eigenvalues below `min_eigenvalue` to that value.
// Throws NotPositiveDefiniteError if it has non-finite entries.
template <typename Matrix>
typename Matrix::PlainObject repaired_covariance(const Matrix& a, double min_eigenvalue,
                                                  std::string_view what);

}  // namespace infosched

#include "infosched/math/spd_impl.hpp"
