#include "infosched/metrics/score.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "infosched/metrics/assignment.hpp"

namespace infosched {

BinMetrics score_estimates(const Truth& truth, double t, const std::vector<TrackEstimate>& estimates,
                           const MetricOptions& metrics) {
  BinMetrics b;
  std::vector<Vector2> truth_positions;
  std::vector<StateVector> truth_states;
  std::vector<std::size_t> target_index;
  for (std::size_t i = 0; i < truth.targets().size(); ++i) {
    const auto& target = truth.targets()[i];
    if (!target.present(t)) continue;
    truth_states.push_back(target.state(t));
    truth_positions.push_back(position_of(truth_states.back()));
    target_index.push_back(i);
  }
  b.assigned_track.assign(truth.targets().size(), -1);
  b.target_squared_error_m2.assign(truth.targets().size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<Vector2> estimate_positions;
  for (const auto& e : estimates) estimate_positions.push_back(position_of(e.mean));
  b.cardinality = static_cast<double>(estimates.size());
  b.true_cardinality = static_cast<double>(truth_positions.size());
  b.ospa_m = ospa_distance(truth_positions, estimate_positions, metrics.ospa_cutoff_m, metrics.ospa_order);
  const Gospa g = gospa(truth_positions, estimate_positions, metrics.ospa_cutoff_m, metrics.ospa_order);
  b.gospa_m = g.distance_m;
  b.gospa_localisation = g.localisation;
  b.gospa_missed = g.missed;
  b.gospa_false = g.false_tracks;
  // Position errors (RMS, paired MSE) on the position assignment, as GOSPA.
  const auto assigned = assign_estimates(truth_positions, estimate_positions, metrics.ospa_cutoff_m);
  for (std::size_t i = 0; i < assigned.size(); ++i) {
    if (assigned[i] < 0) continue;
    const TrackEstimate& e = estimates[static_cast<std::size_t>(assigned[i])];
    const StateVector error = e.mean - truth_states[i];
    b.target_squared_error_m2[target_index[i]] = error[kX] * error[kX] + error[kY] * error[kY];
    b.squared_error_m2 += b.target_squared_error_m2[target_index[i]];
    ++b.assigned;
  }
  // NEES and track identity: the same targets and estimates as the position
  // assignment, re-paired on the whole state. Where two targets cross, the
  // positions alone pair a track with the target whose velocity it does not
  // carry, and a consistent tracker would show a NEES in the thousands and a
  // label switch it did not make.
  std::vector<std::size_t> paired_truth, paired_estimate;
  for (std::size_t i = 0; i < assigned.size(); ++i) {
    if (assigned[i] < 0) continue;
    paired_truth.push_back(i);
    paired_estimate.push_back(static_cast<std::size_t>(assigned[i]));
  }
  std::vector<StateVector> sub_truth;
  std::vector<StateEstimate> sub_estimates;
  for (std::size_t i : paired_truth) sub_truth.push_back(truth_states[i]);
  for (std::size_t j : paired_estimate) sub_estimates.push_back({estimates[j].mean, estimates[j].covariance});
  const auto same_target = assign_states(sub_truth, sub_estimates, metrics.ospa_cutoff_m);
  for (std::size_t k = 0; k < same_target.size(); ++k) {
    if (same_target[k] < 0) continue;
    const std::size_t i = paired_truth[k];
    const TrackEstimate& e = estimates[paired_estimate[static_cast<std::size_t>(same_target[k])]];
    b.assigned_track[target_index[i]] = e.id;
    const StateVector error = e.mean - truth_states[i];
    // A covariance that is not one has no NEES: counted, never averaged.
    const Eigen::LLT<StateMatrix> factor(e.covariance);
    const double nees = factor.info() == Eigen::Success ? error.dot(factor.solve(error))
                                                        : std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(nees) && nees >= 0.0) {
      b.nees += nees;
      ++b.nees_count;
    } else {
      ++b.nees_refused;
    }
  }
  return b;
}

void add_position_bound(const std::vector<std::vector<double>>& bound, std::vector<BinMetrics>& bins) {
  for (std::size_t k = 0; k < bound.size(); ++k) {
    BinMetrics& b = bins[k];
    for (std::size_t i = 0; i < bound[k].size(); ++i) {
      const double v = bound[k][i];
      if (std::isnan(v)) continue;
      b.bound_m2 += v;
      ++b.bound_count;
      if (i < b.target_squared_error_m2.size() && !std::isnan(b.target_squared_error_m2[i])) {
        b.paired_squared_error_m2 += b.target_squared_error_m2[i];
        b.paired_bound_m2 += v;
        ++b.paired_count;
      }
    }
  }
}

void count_track_continuity(const Truth& truth, const std::vector<double>& times, PolicyEvaluation& run) {
  run.track_breaks = run.label_switches = 0;
  if (run.bins.empty()) return;
  std::vector<int> last(truth.targets().size(), -1);
  for (std::size_t k = 0; k < run.bins.size(); ++k) {
    for (std::size_t i = 0; i < last.size(); ++i) {
      const int now = truth.targets()[i].present(times[k]) ? run.bins[k].assigned_track[i] : -1;
      if (truth.targets()[i].present(times[k]) && last[i] >= 0) {
        if (now < 0) ++run.track_breaks;
        if (now >= 0 && now != last[i]) ++run.label_switches;
      }
      last[i] = now;
    }
  }
}

void time_to_first_track(const Truth& truth, const std::vector<double>& times, PolicyEvaluation& run) {
  run.first_track_delay_s.clear();
  for (std::size_t i = 0; i < truth.targets().size(); ++i) {
    const auto& target = truth.targets()[i];
    const double appear = target.spec().appear_s;
    // Only targets that appear after the start and are there at some metric time.
    if (!(appear > 0.0) || std::none_of(times.begin(), times.end(), [&](double t) { return target.present(t); }))
      continue;
    double delay = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < run.bins.size() && k < times.size(); ++k) {
      if (target.present(times[k]) && run.bins[k].assigned_track[i] >= 0) {
        delay = times[k] - appear;
        break;
      }
    }
    run.first_track_delay_s.push_back(delay);
  }
}

}  // namespace infosched
