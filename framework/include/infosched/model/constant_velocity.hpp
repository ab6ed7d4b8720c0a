#pragma once
// The constant-velocity target model over an arbitrary interval tau (paper §II):
//   F(tau) = I2 (x) [[1, tau], [0, 1]]
//   Q(tau) = q I2 (x) [[tau^3/3, tau^2/2], [tau^2/2, tau]]   (q in m^2/s^3)
// Functions of tau because measurements arrive at irregular instants.

#include "infosched/math/types.hpp"

namespace infosched {

StateMatrix cv_transition(double tau_s);
StateMatrix cv_process_noise(double q, double tau_s);

}  // namespace infosched
