#include "infosched/model/target_trajectory.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/model/constant_velocity.hpp"

namespace infosched {

TargetTrajectory::TargetTrajectory(const TargetSpec& spec, double until_s, double step_s,
                                   RandomGenerator& rng)
    : spec_(spec), step_s_(step_s) {
  if (spec_.table) return;
  if (!spec_.initial_state.allFinite()) throw ParameterError("target initial state is not finite");
  if (!(step_s_ > 0.0)) throw ParameterError("truth step must be > 0");
  knots_.push_back(spec_.initial_state);
  if (spec_.process_noise_q <= 0.0) return;
  const StateMatrix f = cv_transition(step_s_);
  const StateMatrix l = StateMatrix(cv_process_noise(spec_.process_noise_q, step_s_).llt().matrixL());
  const double end = std::min(until_s, spec_.disappear_s);
  for (double t = spec_.appear_s; t < end; t += step_s_) {
    StateVector w;
    for (int i = 0; i < kStateDim; ++i) w[i] = standard_normal(rng);
    knots_.push_back(f * knots_.back() + l * w);
  }
}

StateVector TargetTrajectory::state(double t) const {
  if (spec_.table) return spec_.table->state(t);
  const double since = std::max(0.0, t - spec_.appear_s);
  const auto k = std::min(knots_.size() - 1, static_cast<std::size_t>(std::floor(since / step_s_)));
  const double tau = since - static_cast<double>(k) * step_s_;
  return cv_transition(tau) * knots_[k];
}

}  // namespace infosched
