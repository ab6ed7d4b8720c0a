#pragma once
// Closed forms of the expected information divergence between the posterior
// after a linear-Gaussian measurement and the prior (paper §III). With
// Psi = R^-1/2 H P H' R^-1/2 (formed symmetrically):
//   E[I_alpha] = 1/(2(1-alpha)) log(|alpha Psi + I| / |Psi + I|^alpha)
//              + 1/2 tr(I - (alpha Psi + I)^-1)
//   E[KL]      = 1/2 log|I + Psi|          (the alpha -> 1 limit)
// Measurement dimensions up to kMaxStackedDim (stacked joint measurements);
// nothing here allocates.

#include <cmath>

#include <Eigen/Core>

#include "infosched/math/types.hpp"

namespace infosched {

inline constexpr int kMaxStackedDim = 8;

using StackedMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStackedDim, kMaxStackedDim>;
using StackedJacobian = Eigen::Matrix<double, Eigen::Dynamic, kStateDim, 0, kMaxStackedDim, kStateDim>;

// Psi = R^-1/2 H P H' R^-1/2 for block-diagonal R given by its per-row
// standard deviations scaled (sqrt of the diagonal of R when R is diagonal):
// each row of H is divided by its noise std first. `h_whitened` = R^-1/2 H.
StackedMatrix psi_from_whitened(const StackedJacobian& h_whitened, const StateMatrix& p);

// Expected Renyi divergence of order alpha in (0, 1) for information matrix Psi.
double expected_renyi(const StackedMatrix& psi, double alpha);
// Expected Kullback-Leibler divergence (mutual information).
double expected_kl(const StackedMatrix& psi);

// Scalar measurement forms (psi >= 0).
double expected_renyi(double psi, double alpha);
double expected_kl(double psi);

// R^-1/2 H for one sensor: H premultiplied by the inverse Cholesky factor of R,
// appended to `out` at row `row`. Returns the number of rows added. Throws
// NotPositiveDefiniteError if R is not SPD.
int append_whitened(const MeasurementJacobian& h, const MeasurementMatrix& r, double information_scale,
                    StackedJacobian& out, int row);

}  // namespace infosched
