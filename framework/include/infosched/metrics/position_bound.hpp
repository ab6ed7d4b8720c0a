#pragma once
// The posterior Cramer-Rao bound on a target's position, evaluated along its
// true trajectory with the pulses actually received (times, receivers,
// sensors, settings). Information recursion (Tichavsky et al. 1998):
//   J_k^- = (Q + F J_{k-1}^-1 F')^-1,   J_k = J_k^- + P_D H' R^-1 H,
// with H the sensor's Jacobian at the true state. A receiver's missed
// detections and false alarms enter through the information reduction
// factor P_D q (Niu, Willett & Bar-Shalom 2001): q (origin_uncertainty.hpp)
// is the share of a detection's information left when it may be a false
// alarm, for the tracker's model in which an emitter's pulses arrive at the
// receiver at their rate (1 / scan_period_s, or 1 / arrival period) at
// unknown times. An estimator that knows when each pulse is due sets aside
// every false alarm at another time: its bound has q = 1. The tracker learns
// that from the bearings' arrival times (TrackerOptions::scan_timing), so with
// scan_timing on, a bearing at an emitter-scan receiver counts whole.
// Other targets' measurements are not counted as confusers: the bound stays
// a lower bound, slightly optimistic where targets are close.
// Q is the truth's own process noise (TargetSpec::process_noise_q): the bound
// holds for targets that move as the truth does.
//
// Where the recursion starts is where the tracker's information starts:
// - a target matched to one of the tracker's initial tracks (TrackerOptions::
//   initial_tracks, at t = 0; matched to the targets present then by smallest
//   Mahalanobis distance, one to one) starts at t = 0 from that track's
//   covariance (of the whole mixture);
// - any other target starts at its first detected pulse, from the covariance
//   of the sensor's birth density for the noise-free measurement, if the
//   tracker has birth on (birth_rate_hz > 0); with birth off it has no bound.
//
// This is the bound conditional on each realisation's own trajectory and
// measurement schedule; summaries average it over realisations
// (docs/outputs.md says why that, and not the information-averaged bound).

#include <vector>

#include "infosched/sim/engine.hpp"
#include "infosched/sim/scenario.hpp"
#include "infosched/sim/truth.hpp"
#include "infosched/tracking/tracker_options.hpp"

namespace infosched {

// For each of `times` and each target: the bound on E||position error||^2
// (trace of the position block of J^-1), or NaN before the recursion starts
// or when the target is absent. Indexed [time][target].
std::vector<std::vector<double>> position_bound_mse(const Scenario& scenario, const Truth& truth,
                                                    const std::vector<PulseRecord>& pulses,
                                                    const std::vector<double>& times,
                                                    const TrackerOptions& tracker);

// The target each initial track starts the bound of (-1: none), by the rule
// above. Indexed like tracker.initial_tracks.
std::vector<int> match_initial_tracks(const Truth& truth, const TrackerOptions& tracker);

}  // namespace infosched
