#pragma once
// The true trajectory of one target: constant velocity from an initial state,
// optionally driven by process noise, present between appear and disappear
// times. With process noise the trajectory is drawn once on a fixed grid (the
// state at each knot follows F x + w) and is piecewise constant-velocity
// between knots, so the state at any time is exact and repeatable.

#include <limits>
#include <memory>
#include <vector>

#include "infosched/math/random.hpp"
#include "infosched/math/types.hpp"
#include "infosched/model/tabulated_trajectory.hpp"

namespace infosched {

struct TargetSpec {
  StateVector initial_state = StateVector::Zero();  // at appear_s
  double appear_s = 0.0;
  double disappear_s = std::numeric_limits<double>::infinity();
  double process_noise_q = 0.0;  // truth's q (m^2/s^3); 0: straight line
  double scan_period_s = 2.0;    // emitter beam rotation period
  // Set: the truth follows this table (initial_state and process noise unused).
  std::shared_ptr<const TabulatedTrajectory> table;
};

class TargetTrajectory {
 public:
  // Draws the trajectory up to `until_s` with knots every `step_s`, using
  // `rng` for the process noise (unused if q = 0).
  TargetTrajectory(const TargetSpec& spec, double until_s, double step_s, RandomGenerator& rng);

  const TargetSpec& spec() const { return spec_; }
  bool present(double t) const { return t >= spec_.appear_s && t <= spec_.disappear_s; }

  // The state at time t (t >= appear_s; extrapolated beyond until_s).
  StateVector state(double t) const;

 private:
  TargetSpec spec_;
  double step_s_;
  std::vector<StateVector> knots_;  // at appear_s + k * step_s
};

}  // namespace infosched
