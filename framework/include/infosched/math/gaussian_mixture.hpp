#pragma once
// A weighted sum of Gaussians over the target state: the density of one
// target under one association hypothesis.

#include <cstddef>
#include <vector>

#include "infosched/math/types.hpp"

namespace infosched {

struct GaussianComponent {
  double weight = 1.0;
  StateVector mean = StateVector::Zero();
  StateMatrix covariance = StateMatrix::Identity();
};

class GaussianMixture {
 public:
  GaussianMixture() = default;
  explicit GaussianMixture(std::vector<GaussianComponent> components);

  const std::vector<GaussianComponent>& components() const { return components_; }
  std::vector<GaussianComponent>& components() { return components_; }
  std::size_t size() const { return components_.size(); }
  bool empty() const { return components_.empty(); }
  void add(GaussianComponent component) { components_.push_back(std::move(component)); }

  double total_weight() const;

  // Scales the weights to sum to one. Throws NumericalError if the mixture is
  // empty or the weights are negative, non-finite or sum to zero.
  void normalise();

  // Mean and covariance of the mixture (law of total covariance). The
  // weights need not be normalised. Throws NumericalError if empty.
  StateVector mean() const;
  StateMatrix covariance() const;

  // Removes components whose normalised weight is below `min_weight`; always
  // keeps the heaviest component. Renormalises.
  void prune(double min_weight);

  // Greedy merge: repeatedly takes the heaviest remaining component and merges
  // into it (moment-matched) every component whose mean lies within squared
  // Mahalanobis distance `max_distance_sq` under the heaviest one's covariance.
  void merge(double max_distance_sq);

  // Keeps the `max_components` heaviest components and renormalises.
  void cap(std::size_t max_components);

  // Reduces to at most `max_components` without losing spread (West's
  // reduction): repeatedly merges the lightest component, moment-matched,
  // into the component whose mean is nearest to it in its own Mahalanobis
  // distance. Total weight, mean and covariance of the mixture are kept.
  void reduce(std::size_t max_components);

  // log of the mixture density at x (log-sum-exp over components).
  double log_density(const StateVector& x) const;

 private:
  std::vector<GaussianComponent> components_;
};

}  // namespace infosched
