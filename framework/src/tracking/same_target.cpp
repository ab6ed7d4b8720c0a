#include "infosched/tracking/same_target.hpp"

#include <Eigen/Cholesky>

namespace infosched {

std::vector<int> same_target_counterparts(const std::vector<TrackPtr>& reported, const std::vector<TrackPtr>& held) {
  std::vector<int> counterpart(reported.size(), -1);
  std::vector<bool> taken(held.size(), false);
  for (std::size_t r = 0; r < reported.size(); ++r) {
    for (std::size_t k = 0; k < held.size(); ++k) {
      if (!taken[k] && held[k]->id == reported[r]->id) {
        counterpart[r] = static_cast<int>(k);
        taken[k] = true;
        break;
      }
    }
  }
  for (std::size_t r = 0; r < reported.size(); ++r) {
    if (counterpart[r] >= 0) continue;
    const StateVector mean = reported[r]->density.mean();
    const StateMatrix covariance = reported[r]->density.covariance();
    double nearest = kChiSquare4Point999;
    for (std::size_t k = 0; k < held.size(); ++k) {
      if (taken[k]) continue;
      const StateVector e = held[k]->density.mean() - mean;
      const Eigen::LDLT<StateMatrix> sum(covariance + held[k]->density.covariance());
      if (sum.info() != Eigen::Success) continue;
      const double d2 = e.dot(sum.solve(e));
      if (d2 < nearest) {
        nearest = d2;
        counterpart[r] = static_cast<int>(k);
      }
    }
    if (counterpart[r] >= 0) taken[static_cast<std::size_t>(counterpart[r])] = true;
  }
  return counterpart;
}

}  // namespace infosched
