#include "infosched/tracking/track_report.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "infosched/errors.hpp"
#include "infosched/math/log_sum_exp.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/tracking/same_target.hpp"

namespace infosched {

namespace {

// A label beyond every track id, for a target whose own id is taken.
constexpr int kPrivateLabelBase = 1 << 30;

// A reported track's counterpart in one hypothesis: weight P(h) r_h, moments.
struct Held {
  double weight;
  StateVector mean;
  StateMatrix covariance;
};

// The mean over the counterparts inside the best track's own gate (the best
// track itself among them, so their weight is positive), and that mean's
// expected squared error over all of them, with their total weight.
std::pair<StateVector, StateMatrix> agreeing_moments(const Track& best, const std::vector<Held>& held,
                                                     double total_weight) {
  const StateVector best_mean = best.density.mean();
  const Eigen::LDLT<StateMatrix> best_covariance(best.density.covariance());
  StateVector mean = StateVector::Zero();
  double gated_weight = 0.0;
  for (const Held& c : held) {
    const StateVector d = c.mean - best_mean;
    if (!(d.dot(best_covariance.solve(d)) <= kChiSquare4Point999)) continue;
    mean += c.weight * c.mean;
    gated_weight += c.weight;
  }
  mean /= gated_weight;
  StateMatrix spread = StateMatrix::Zero();
  for (const Held& c : held) {
    const StateVector offset = c.mean - mean;
    spread += c.weight * (c.covariance + offset * offset.transpose());
  }
  return {mean, symmetrised(StateMatrix(spread / total_weight))};
}

}  // namespace

TrackReport::TrackReport(double existence_threshold) : existence_threshold_(existence_threshold) {
  if (!(existence_threshold > 0.0 && existence_threshold <= 1.0)) {
    throw ParameterError("track report: existence threshold must be in (0, 1], got " +
                         std::to_string(existence_threshold));
  }
}

std::vector<TrackEstimate> TrackReport::report(const std::vector<double>& log_weights,
                                               const std::vector<std::vector<TrackPtr>>& tracks) {
  std::vector<TrackEstimate> out;
  if (log_weights.empty()) return out;
  std::size_t best = 0;
  for (std::size_t h = 1; h < log_weights.size(); ++h) {
    if (log_weights[h] > log_weights[best]) best = h;
  }
  const double log_total = log_sum_exp(log_weights);
  const std::vector<TrackPtr>& reported = tracks[best];
  std::vector<std::vector<Held>> held(reported.size());
  std::vector<double> existence(reported.size(), 0.0);
  std::vector<std::map<int, double>> id_weights(reported.size());  // counterparts' ids and their weights
  for (std::size_t h = 0; h < log_weights.size(); ++h) {
    const double probability = std::exp(log_weights[h] - log_total);
    const std::vector<int> counterpart = same_target_counterparts(reported, tracks[h]);
    for (std::size_t r = 0; r < reported.size(); ++r) {
      if (counterpart[r] < 0) continue;
      const Track& track = *tracks[h][static_cast<std::size_t>(counterpart[r])];
      const double w = probability * track.existence;
      held[r].push_back({w, track.density.mean(), track.density.covariance()});
      existence[r] += w;
      id_weights[r][track.id] += w;
    }
  }
  std::set<int> own_ids, taken;
  for (const auto& r : reported) own_ids.insert(r->id);
  for (std::size_t r = 0; r < reported.size(); ++r) {
    if (existence[r] < existence_threshold_) continue;
    const int own = reported[r]->id;
    std::vector<int> holders;  // ascending ids
    for (const auto& [id, w] : id_weights[r]) {
      if (w >= 0.1 * existence[r]) holders.push_back(id);
    }
    int label = -1;
    for (const int id : holders) {
      const auto it = label_of_id_.find(id);
      if (it != label_of_id_.end() && taken.count(it->second) == 0) {
        label = it->second;
        break;
      }
    }
    for (std::size_t k = 0; label < 0 && k < holders.size(); ++k) {
      const int id = holders[k];
      if (taken.count(id) == 0 && (id == own || own_ids.count(id) == 0)) label = id;
    }
    if (label < 0) label = taken.count(own) == 0 ? own : kPrivateLabelBase + own;
    taken.insert(label);
    for (const int id : holders) label_of_id_[id] = label;
    const auto [mean, covariance] = agreeing_moments(*reported[r], held[r], existence[r]);
    out.push_back(TrackEstimate{label, mean, covariance, existence[r]});
  }
  return out;
}

}  // namespace infosched
