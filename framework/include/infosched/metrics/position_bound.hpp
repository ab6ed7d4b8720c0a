#pragma once
// The posterior Cramer-Rao bound on a target's position, evaluated along its
// true trajectory with the pulses actually received (times, receivers,
// sensors, settings). Information recursion (SPEC; Tichavsky et al. 1998):
//   J_k^- = (Q + F J_{k-1}^-1 F')^-1,   J_k = J_k^- + P_D H' R^-1 H,
// with H the sensor's Jacobian at the true state. P_D < 1 enters through the
// information reduction factor P_D (false alarms are not accounted for, which
// makes the bound optimistic, i.e. still a lower bound). The recursion starts
// at the target's first detected pulse, with the information of the sensor's
// birth density from the noise-free measurement. Q is the truth's own process
// noise (TargetSpec::process_noise_q): the bound holds for targets that move
// as the truth does.

#include <vector>

#include "infosched/sensing/birth_options.hpp"
#include "infosched/sim/engine.hpp"
#include "infosched/sim/scenario.hpp"
#include "infosched/sim/truth.hpp"

namespace infosched {

// For each of `times` and each target: the bound on E||position error||^2
// (trace of the position block of J^-1), or NaN before the recursion starts
// or when the target is absent. Indexed [time][target].
std::vector<std::vector<double>> position_bound_mse(const Scenario& scenario, const Truth& truth,
                                                    const std::vector<PulseRecord>& pulses,
                                                    const std::vector<double>& times,
                                                    const BirthOptions& birth);

}  // namespace infosched
