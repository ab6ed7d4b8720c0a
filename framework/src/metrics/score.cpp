#include "infosched/metrics/score.hpp"

#include <Eigen/LU>
#include <cmath>

#include "infosched/metrics/assignment.hpp"

namespace infosched {

BinMetrics score_estimates(const Truth& truth, double t, const std::vector<TrackEstimate>& estimates,
                           const MetricOptions& metrics) {
  BinMetrics b;
  std::vector<Vector2> truth_positions;
  std::vector<StateVector> truth_states;
  for (const auto& target : truth.targets()) {
    if (!target.present(t)) continue;
    truth_states.push_back(target.state(t));
    truth_positions.push_back(position_of(truth_states.back()));
  }
  std::vector<Vector2> estimate_positions;
  for (const auto& e : estimates) estimate_positions.push_back(position_of(e.mean));
  b.cardinality = static_cast<double>(estimates.size());
  b.true_cardinality = static_cast<double>(truth_positions.size());
  b.ospa_m = ospa_distance(truth_positions, estimate_positions, metrics.ospa_cutoff_m, metrics.ospa_order);
  const auto assigned = assign_estimates(truth_positions, estimate_positions, metrics.ospa_cutoff_m);
  for (std::size_t i = 0; i < assigned.size(); ++i) {
    if (assigned[i] < 0) continue;
    const TrackEstimate& e = estimates[static_cast<std::size_t>(assigned[i])];
    const StateVector error = e.mean - truth_states[i];
    b.squared_error_m2 += error[kX] * error[kX] + error[kY] * error[kY];
    ++b.assigned;
    const double nees = error.dot(e.covariance.inverse() * error);
    if (std::isfinite(nees)) {
      b.nees += nees;
      ++b.nees_count;
    }
  }
  return b;
}

}  // namespace infosched
