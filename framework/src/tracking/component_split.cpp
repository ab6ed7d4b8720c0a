#include "infosched/tracking/component_split.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "infosched/errors.hpp"
#include "infosched/math/spd.hpp"

namespace infosched {

namespace {
constexpr double kSideWeight = 0.2252246249;
constexpr double kCentreWeight = 1.0 - 2.0 * kSideWeight;
constexpr double kSideMean = 1.0575154615;
constexpr double kSplitVariance = 1.0 - 2.0 * kSideWeight * kSideMean * kSideMean;
}  // namespace

SplitOptions split_for_weight(const SplitOptions& options, double share) {
  SplitOptions out = options;
  if (!options.pieces_by_weight) return out;
  const double allowed = std::floor(static_cast<double>(options.max_pieces) * std::clamp(share, 0.0, 1.0));
  out.max_pieces = std::min(options.max_pieces, std::max(3, static_cast<int>(allowed)));
  return out;
}

Nonlinearity measurement_nonlinearity(const GaussianComponent& c, const SensorModel& sensor,
                                      const PlatformPose& pose, const SensorSetting& setting, double at_most) {
  const MeasurementVector h0 = sensor.measure(c.mean, pose, setting);
  const auto noise = checked_cholesky(sensor.noise_covariance(c.mean, pose, setting), "measurement noise");
  const auto llt = checked_cholesky(c.covariance, "component covariance");
  const StateMatrix l = llt.matrixL();
  const int d = static_cast<int>(h0.size());
  // Whitened offsets w(u) = R^-1/2 (h(m + L u) - h(m)) at u = +-e_i and
  // e_i + e_j: 14 evaluations give the whitened Hessian of each measurement
  // component in the component's own coordinates.
  const auto offset = [&](const StateVector& u) -> MeasurementVector {
    return noise.matrixL().solve(sensor.residual(sensor.measure(c.mean + l * u, pose, setting), h0));
  };
  std::array<MeasurementVector, kStateDim> plus, minus;
  std::array<StateMatrix, kMaxMeasurementDim> hessian{};
  try {
    for (int i = 0; i < kStateDim; ++i) {
      plus[i] = offset(StateVector::Unit(i));
      minus[i] = offset(-StateVector::Unit(i));
    }
    for (int k = 0; k < d; ++k) {
      for (int i = 0; i < kStateDim; ++i) hessian[k](i, i) = plus[i][k] + minus[i][k];
    }
    for (int i = 0; i < kStateDim; ++i) {
      for (int j = i + 1; j < kStateDim; ++j) {
        const MeasurementVector both = offset(StateVector::Unit(i) + StateVector::Unit(j));
        for (int k = 0; k < d; ++k) hessian[k](i, j) = hessian[k](j, i) = both[k] - plus[i][k] - plus[j][k];
      }
    }
  } catch (const DegenerateGeometryError&) {
    // A trial point at the receiver: as nonlinear as it gets; split along the
    // widest axis.
    Eigen::Index widest = 0;
    l.colwise().norm().maxCoeff(&widest);
    return Nonlinearity{std::numeric_limits<double>::infinity(), l.col(widest)};
  }
  // Along a whitened unit direction u the second difference is u' H u: its
  // largest magnitude is H's largest |eigenvalue|, along its eigenvector.
  double bound = 0.0;
  for (int k = 0; k < d; ++k) bound = std::max(bound, hessian[k].norm());
  if (bound <= at_most) return Nonlinearity{bound, StateVector::Zero()};
  Nonlinearity best;
  for (int k = 0; k < d; ++k) {
    const Eigen::SelfAdjointEigenSolver<StateMatrix> eigen(hessian[k]);
    for (int i = 0; i < kStateDim; ++i) {
      const double eta = std::abs(eigen.eigenvalues()[i]);
      if (eta > best.eta) best = Nonlinearity{eta, l * eigen.eigenvectors().col(i)};
    }
  }
  return best;
}

double linear_spread_sq(const GaussianComponent& c, const SensorModel& sensor, const PlatformPose& pose,
                        const SensorSetting& setting) {
  const MeasurementJacobian h = sensor.jacobian(c.mean, pose, setting);
  const MeasurementMatrix s = h * c.covariance * h.transpose();
  const auto noise = checked_cholesky(sensor.noise_covariance(c.mean, pose, setting), "measurement noise");
  return noise.solve(s).trace();
}

std::vector<GaussianComponent> split_for_update(const GaussianComponent& c, const SensorModel& sensor,
                                                const PlatformPose& pose, const SensorSetting& setting,
                                                const SplitOptions& options) {
  if (options.nonlinearity_threshold <= 0.0 || options.max_pieces < 3) return {c};
  // Most components need no split: decided before any queue is made.
  if (linear_spread_sq(c, sensor, pose, setting) <= options.nonlinearity_threshold) return {c};
  std::vector<GaussianComponent> done;
  std::vector<GaussianComponent> pending{c};  // a queue: pieces from `next` on wait
  std::size_t next = 0;
  while (next < pending.size()) {
    const bool first = next == 0;  // c, whose spread was tested above
    GaussianComponent piece = std::move(pending[next++]);
    const std::size_t waiting = pending.size() - next;
    // Each split adds two pieces.
    if (done.size() + waiting + 3 > static_cast<std::size_t>(options.max_pieces)) {
      done.push_back(std::move(piece));
      continue;
    }
    if (!first && linear_spread_sq(piece, sensor, pose, setting) <= options.nonlinearity_threshold) {
      done.push_back(std::move(piece));
      continue;
    }
    const Nonlinearity n =
        measurement_nonlinearity(piece, sensor, pose, setting, options.nonlinearity_threshold);
    if (!(n.eta > options.nonlinearity_threshold)) {
      done.push_back(std::move(piece));
      continue;
    }
    GaussianComponent shrunk = piece;
    shrunk.covariance = symmetrised(StateMatrix(
        piece.covariance - (1.0 - kSplitVariance) * n.direction * n.direction.transpose()));
    for (const double side : {-1.0, 0.0, 1.0}) {
      GaussianComponent p = shrunk;
      p.weight = piece.weight * (side == 0.0 ? kCentreWeight : kSideWeight);
      p.mean = piece.mean + side * kSideMean * n.direction;
      pending.push_back(std::move(p));
    }
  }
  return done;
}

}  // namespace infosched
