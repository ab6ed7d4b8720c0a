#pragma once
// Fixed-size Eigen types for the hot paths. Target state is [x, vx, y, vy]
// (m, m/s); measurements have one or two components, stored with a fixed
// maximum size so that no measurement operation allocates.

#include <Eigen/Core>

namespace infosched {

inline constexpr int kStateDim = 4;
inline constexpr int kMaxMeasurementDim = 2;

using StateVector = Eigen::Matrix<double, kStateDim, 1>;
using StateMatrix = Eigen::Matrix<double, kStateDim, kStateDim>;
using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

using MeasurementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMeasurementDim, 1>;
using MeasurementMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeasurementDim,
                  kMaxMeasurementDim>;
// d x 4 Jacobian of a measurement with respect to the target state.
using MeasurementJacobian =
    Eigen::Matrix<double, Eigen::Dynamic, kStateDim, 0, kMaxMeasurementDim, kStateDim>;

// Indices of the position and velocity components in a StateVector.
inline constexpr int kX = 0;
inline constexpr int kVx = 1;
inline constexpr int kY = 2;
inline constexpr int kVy = 3;

inline Vector2 position_of(const StateVector& x) { return {x[kX], x[kY]}; }
inline Vector2 velocity_of(const StateVector& x) { return {x[kVx], x[kVy]}; }

}  // namespace infosched
