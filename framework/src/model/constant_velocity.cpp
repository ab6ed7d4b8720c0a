#include "infosched/model/constant_velocity.hpp"

namespace infosched {

StateMatrix cv_transition(double tau) {
  StateMatrix f = StateMatrix::Identity();
  f(kX, kVx) = tau;
  f(kY, kVy) = tau;
  return f;
}

StateMatrix cv_process_noise(double q, double tau) {
  StateMatrix m = StateMatrix::Zero();
  const double t2 = tau * tau, t3 = t2 * tau;
  for (int base : {kX, kY}) {
    m(base, base) = q * t3 / 3.0;
    m(base, base + 1) = m(base + 1, base) = q * t2 / 2.0;
    m(base + 1, base + 1) = q * tau;
  }
  return m;
}

}  // namespace infosched
