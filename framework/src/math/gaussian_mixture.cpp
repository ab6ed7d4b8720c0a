#include "infosched/math/gaussian_mixture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "infosched/errors.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/math/log_sum_exp.hpp"
#include "infosched/math/spd.hpp"

namespace infosched {

GaussianMixture::GaussianMixture(std::vector<GaussianComponent> components)
    : components_(std::move(components)) {}

double GaussianMixture::total_weight() const {
  double w = 0.0;
  for (const auto& c : components_) w += c.weight;
  return w;
}

void GaussianMixture::normalise() {
  if (components_.empty()) throw NumericalError("cannot normalise an empty Gaussian mixture");
  for (const auto& c : components_) {
    if (!std::isfinite(c.weight) || c.weight < 0.0) {
      throw NumericalError("Gaussian mixture has a negative or non-finite weight");
    }
  }
  const double total = total_weight();
  if (!(total > 0.0)) throw NumericalError("Gaussian mixture weights sum to zero");
  for (auto& c : components_) c.weight /= total;
}

StateVector GaussianMixture::mean() const {
  if (components_.empty()) throw NumericalError("mean of an empty Gaussian mixture");
  StateVector m = StateVector::Zero();
  for (const auto& c : components_) m += c.weight * c.mean;
  return m / total_weight();
}

StateMatrix GaussianMixture::covariance() const {
  const StateVector m = mean();
  StateMatrix p = StateMatrix::Zero();
  for (const auto& c : components_) {
    const StateVector d = c.mean - m;
    p += c.weight * (c.covariance + d * d.transpose());
  }
  return symmetrised(StateMatrix(p / total_weight()));
}

void GaussianMixture::prune(double min_weight) {
  if (components_.empty()) return;
  normalise();
  const auto heaviest = std::max_element(
      components_.begin(), components_.end(),
      [](const auto& a, const auto& b) { return a.weight < b.weight; });
  const GaussianComponent keep = *heaviest;
  std::erase_if(components_, [&](const auto& c) { return c.weight < min_weight; });
  if (components_.empty()) components_.push_back(keep);
  normalise();
}

void GaussianMixture::merge(double max_distance_sq) {
  if (components_.size() < 2) return;
  std::vector<GaussianComponent> remaining = std::move(components_);
  std::sort(remaining.begin(), remaining.end(),
            [](const auto& a, const auto& b) { return a.weight > b.weight; });
  std::vector<GaussianComponent> merged;
  std::vector<bool> used(remaining.size(), false);
  for (std::size_t i = 0; i < remaining.size(); ++i) {
    if (used[i]) continue;
    const auto llt = checked_cholesky(remaining[i].covariance, "mixture component covariance");
    std::vector<std::size_t> group;
    for (std::size_t j = i; j < remaining.size(); ++j) {
      if (used[j]) continue;
      const StateVector d = remaining[j].mean - remaining[i].mean;
      if (j == i || llt.matrixL().solve(d).squaredNorm() <= max_distance_sq) {
        group.push_back(j);
        used[j] = true;
      }
    }
    GaussianComponent out;
    out.weight = 0.0;
    out.mean.setZero();
    for (std::size_t j : group) {
      out.weight += remaining[j].weight;
      out.mean += remaining[j].weight * remaining[j].mean;
    }
    out.mean /= out.weight;
    out.covariance.setZero();
    for (std::size_t j : group) {
      const StateVector d = remaining[j].mean - out.mean;
      out.covariance += remaining[j].weight * (remaining[j].covariance + d * d.transpose());
    }
    out.covariance = symmetrised(StateMatrix(out.covariance / out.weight));
    merged.push_back(out);
  }
  components_ = std::move(merged);
}

void GaussianMixture::cap(std::size_t max_components) {
  if (components_.size() <= max_components) return;
  std::sort(components_.begin(), components_.end(),
            [](const auto& a, const auto& b) { return a.weight > b.weight; });
  components_.resize(std::max<std::size_t>(1, max_components));
  normalise();
}

void GaussianMixture::reduce(std::size_t max_components) {
  max_components = std::max<std::size_t>(1, max_components);
  while (components_.size() > max_components) {
    const auto lightest = static_cast<std::size_t>(
        std::min_element(components_.begin(), components_.end(),
                         [](const auto& a, const auto& b) { return a.weight < b.weight; }) -
        components_.begin());
    const GaussianComponent& l = components_[lightest];
    const auto llt = checked_cholesky(l.covariance, "mixture component covariance");
    std::size_t nearest = lightest == 0 ? 1 : 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < components_.size(); ++j) {
      if (j == lightest) continue;
      const double d = llt.matrixL().solve(StateVector(components_[j].mean - l.mean)).squaredNorm();
      if (d < best) {
        best = d;
        nearest = j;
      }
    }
    GaussianComponent& n = components_[nearest];
    const double w = n.weight + l.weight;
    const StateVector mean = (n.weight * n.mean + l.weight * l.mean) / w;
    const StateVector dn = n.mean - mean, dl = l.mean - mean;
    n.covariance = symmetrised(StateMatrix((n.weight * (n.covariance + dn * dn.transpose()) +
                                            l.weight * (l.covariance + dl * dl.transpose())) / w));
    n.mean = mean;
    n.weight = w;
    components_.erase(components_.begin() + static_cast<std::ptrdiff_t>(lightest));
  }
}

double GaussianMixture::log_density(const StateVector& x) const {
  if (components_.empty()) return -std::numeric_limits<double>::infinity();
  std::vector<double> terms;
  terms.reserve(components_.size());
  for (const auto& c : components_) {
    terms.push_back(std::log(c.weight) + Gaussian{c.mean, c.covariance}.log_density(x));
  }
  return log_sum_exp(terms);
}

}  // namespace infosched
