#include "infosched/metrics/assignment.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "infosched/errors.hpp"

namespace infosched {

namespace {

// Minimises sum over i of cost(i, pick[i]) with pick injective, rows <= cols.
// Exhaustive over permutations of the columns for small sizes.
std::vector<int> best_injection(const std::vector<std::vector<double>>& cost, std::size_t cols) {
  const std::size_t rows = cost.size();
  std::vector<int> best(rows, -1);
  if (rows == 0) return best;
  if (cols <= 8) {
    std::vector<int> perm(cols);
    std::iota(perm.begin(), perm.end(), 0);
    double best_cost = std::numeric_limits<double>::infinity();
    do {
      double c = 0.0;
      for (std::size_t i = 0; i < rows; ++i) c += cost[i][static_cast<std::size_t>(perm[i])];
      if (c < best_cost) {
        best_cost = c;
        std::copy(perm.begin(), perm.begin() + static_cast<std::ptrdiff_t>(rows), best.begin());
      }
      // Only the first `rows` entries matter: skip permutations of the tail.
      std::reverse(perm.begin() + static_cast<std::ptrdiff_t>(rows), perm.end());
    } while (std::next_permutation(perm.begin(), perm.end()));
    return best;
  }
  std::vector<bool> used(cols, false);
  for (std::size_t i = 0; i < rows; ++i) {
    int pick = -1;
    for (std::size_t j = 0; j < cols; ++j) {
      if (!used[j] && (pick < 0 || cost[i][j] < cost[i][static_cast<std::size_t>(pick)])) pick = static_cast<int>(j);
    }
    best[i] = pick;
    used[static_cast<std::size_t>(pick)] = true;
  }
  return best;
}

}  // namespace

std::vector<int> assign_estimates(std::span<const Vector2> truth, std::span<const Vector2> estimates,
                                  double cutoff_m, double order) {
  std::vector<int> out(truth.size(), -1);
  if (truth.empty() || estimates.empty()) return out;
  const bool truth_rows = truth.size() <= estimates.size();
  const auto rows = truth_rows ? truth : estimates;
  const auto cols = truth_rows ? estimates : truth;
  std::vector<std::vector<double>> cost(rows.size(), std::vector<double>(cols.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < cols.size(); ++j) cost[i][j] = std::pow(std::min((rows[i] - cols[j]).norm(), cutoff_m), order);
  const auto pick = best_injection(cost, cols.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto j = static_cast<std::size_t>(pick[i]);
    if ((rows[i] - cols[j]).norm() >= cutoff_m) continue;
    if (truth_rows) {
      out[i] = static_cast<int>(j);
    } else {
      out[j] = static_cast<int>(i);
    }
  }
  return out;
}

std::vector<int> assign_states(std::span<const StateVector> truth, std::span<const StateEstimate> estimates,
                               double cutoff_m) {
  std::vector<int> out(truth.size(), -1);
  if (truth.empty() || estimates.empty()) return out;
  const bool truth_rows = truth.size() <= estimates.size();
  const std::size_t rows = truth_rows ? truth.size() : estimates.size();
  const std::size_t cols = truth_rows ? estimates.size() : truth.size();
  // NEES of each pair within the cut-off (infinite otherwise); a pair that
  // cannot be made costs more than every allowed pair together, so the most
  // pairs come first and the NEES decides among them.
  std::vector<std::vector<double>> nees(truth.size(), std::vector<double>(estimates.size()));
  double allowed_total = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    for (std::size_t j = 0; j < estimates.size(); ++j) {
      const StateVector e = truth[i] - estimates[j].mean;
      double v = std::numeric_limits<double>::infinity();
      if (position_of(e).norm() < cutoff_m) {
        const Eigen::LDLT<StateMatrix> ldlt(estimates[j].covariance);
        if (ldlt.info() == Eigen::Success) v = e.dot(ldlt.solve(e));
        if (!std::isfinite(v) || v < 0.0) v = std::numeric_limits<double>::infinity();
      }
      nees[i][j] = v;
      if (std::isfinite(v)) allowed_total += v;
    }
  }
  const double unpaired = 2.0 * allowed_total + 1.0;
  std::vector<std::vector<double>> cost(rows, std::vector<double>(cols));
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const double v = truth_rows ? nees[r][c] : nees[c][r];
      cost[r][c] = std::isfinite(v) ? v : unpaired;
    }
  }
  const auto pick = best_injection(cost, cols);
  for (std::size_t r = 0; r < rows; ++r) {
    const auto c = static_cast<std::size_t>(pick[r]);
    if (cost[r][c] >= unpaired) continue;
    if (truth_rows) {
      out[r] = static_cast<int>(c);
    } else {
      out[c] = static_cast<int>(r);
    }
  }
  return out;
}

double ospa_distance(std::span<const Vector2> a, std::span<const Vector2> b, double cutoff_m,
                     double order) {
  if (!(cutoff_m > 0.0) || !(order >= 1.0)) throw ParameterError("OSPA needs cutoff > 0 and order >= 1");
  if (a.empty() && b.empty()) return 0.0;
  if (a.empty() || b.empty()) return cutoff_m;
  const auto small = a.size() <= b.size() ? a : b;
  const auto large = a.size() <= b.size() ? b : a;
  std::vector<std::vector<double>> cost(small.size(), std::vector<double>(large.size()));
  for (std::size_t i = 0; i < small.size(); ++i)
    for (std::size_t j = 0; j < large.size(); ++j) cost[i][j] = std::pow(std::min((small[i] - large[j]).norm(), cutoff_m), order);
  const auto pick = best_injection(cost, large.size());
  double total = 0.0;
  for (std::size_t i = 0; i < small.size(); ++i) total += cost[i][static_cast<std::size_t>(pick[i])];
  total += std::pow(cutoff_m, order) * static_cast<double>(large.size() - small.size());
  return std::pow(total / static_cast<double>(large.size()), 1.0 / order);
}

Gospa gospa(std::span<const Vector2> truth, std::span<const Vector2> estimates, double cutoff_m, double order) {
  if (!(cutoff_m > 0.0) || !(order >= 1.0)) throw ParameterError("GOSPA needs cutoff > 0 and order >= 1");
  Gospa g;
  const auto assigned = assign_estimates(truth, estimates, cutoff_m, order);
  int pairs = 0;
  for (std::size_t i = 0; i < assigned.size(); ++i) {
    if (assigned[i] < 0) continue;
    g.localisation += std::pow((truth[i] - estimates[static_cast<std::size_t>(assigned[i])]).norm(), order);
    ++pairs;
  }
  g.missed = static_cast<int>(truth.size()) - pairs;
  g.false_tracks = static_cast<int>(estimates.size()) - pairs;
  const double total = g.localisation + 0.5 * std::pow(cutoff_m, order) * (g.missed + g.false_tracks);
  g.distance_m = std::pow(total, 1.0 / order);
  return g;
}

}  // namespace infosched
