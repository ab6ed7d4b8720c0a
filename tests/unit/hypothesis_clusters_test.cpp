// The belief as independent clusters (tracking/hypothesis_clusters.hpp): the
// best of a product against brute force, a split of an exact product back
// into its factors, and a clustered tracker against the plain one where no
// measurement can come from both clusters.

#include "infosched/tracking/hypothesis_clusters.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/math/log_sum_exp.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "support/position_measurement.hpp"

namespace infosched {
namespace {

using test_support::position_at;

TrackPtr track(int id, double x) {
  auto t = std::make_shared<Track>();
  t->id = id;
  t->density = GaussianMixture({GaussianComponent{1.0, StateVector(x, 0.0, 0.0, 0.0), StateMatrix::Identity()}});
  return t;
}

// n hypotheses of random weight (normalised, best first), each holding one
// version of track `id` (or none, in the last).
HypothesisCluster random_cluster(int id, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> weight(-5.0, 0.0);
  HypothesisCluster c;
  for (int i = 0; i < n; ++i) {
    Hypothesis h{weight(rng), {}};
    if (i + 1 < n) h.tracks.push_back(track(id, 100.0 * id + i));
    c.hypotheses.push_back(std::move(h));
  }
  std::vector<double> logs;
  for (const Hypothesis& h : c.hypotheses) logs.push_back(h.log_weight);
  const double total = log_sum_exp(logs);
  for (Hypothesis& h : c.hypotheses) h.log_weight -= total;
  std::sort(c.hypotheses.begin(), c.hypotheses.end(),
            [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
  return c;
}

TEST(HypothesisClusters, TheBestOfAProductAreThoseOfTheWholeProduct) {
  std::mt19937 rng(3);
  const std::vector<HypothesisCluster> clusters = {random_cluster(1, 4, rng), random_cluster(2, 3, rng),
                                                   random_cluster(3, 5, rng)};
  std::vector<double> all;
  for (const auto& a : clusters[0].hypotheses) {
    for (const auto& b : clusters[1].hypotheses) {
      for (const auto& c : clusters[2].hypotheses) all.push_back(a.log_weight + b.log_weight + c.log_weight);
    }
  }
  std::sort(all.rbegin(), all.rend());
  const std::size_t k = 17;
  const std::vector<Hypothesis> best = best_of_product(clusters, k);
  ASSERT_EQ(best.size(), k);
  const double kept = log_sum_exp(std::vector<double>(all.begin(), all.begin() + k));
  for (std::size_t i = 0; i < k; ++i) EXPECT_NEAR(best[i].log_weight, all[i] - kept, 1e-12) << i;
  // The whole product, normalised, is the product of the normalised parts.
  const std::vector<Hypothesis> whole = best_of_product(clusters, 1000);
  ASSERT_EQ(whole.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_NEAR(whole[i].log_weight, all[i], 1e-12);
  EXPECT_EQ(best_of_product({}, 5).size(), 1u);
}

TEST(HypothesisClusters, AnExactProductSplitsIntoItsFactors) {
  std::mt19937 rng(5);
  const std::vector<HypothesisCluster> factors = {random_cluster(1, 3, rng), random_cluster(2, 4, rng)};
  HypothesisCluster product = joined(factors, 1000);
  product.competitions = {Competition{9.0, {1, 7}}, Competition{2.0, {1, 2}}};  // the second is old
  std::vector<HypothesisCluster> parts = split(product, 5.0);
  ASSERT_EQ(parts.size(), 2u);
  if (parts[0].hypotheses.front().tracks.empty() || parts[0].hypotheses.size() != 3) std::swap(parts[0], parts[1]);
  for (std::size_t f = 0; f < 2; ++f) {
    ASSERT_EQ(parts[f].hypotheses.size(), factors[f].hypotheses.size());
    for (std::size_t h = 0; h < factors[f].hypotheses.size(); ++h) {
      EXPECT_NEAR(parts[f].hypotheses[h].log_weight, factors[f].hypotheses[h].log_weight, 1e-12);
      EXPECT_EQ(parts[f].hypotheses[h].tracks, factors[f].hypotheses[h].tracks);
    }
  }
  // The recent competition went with track 1's part.
  ASSERT_EQ(parts[0].competitions.size(), 1u);
  EXPECT_EQ(parts[0].competitions[0].ids, (std::vector<int>{1, 7}));

  // Tracks that competed within the window stay together.
  EXPECT_EQ(split(product, 1.0).size(), 1u);
}

// Two targets 10 km apart under a 10 m position sensor: no measurement of one
// can come from the other's tracks, so the clustered tracker's product is the
// plain tracker's mixture when both keep every hypothesis.
TEST(HypothesisClusters, AClusteredTrackerEqualsThePlainOneWhereNoMeasurementIsShared) {
  const conformance::LinearPositionSensor sensor(10.0);
  TrackerOptions o;
  o.model.birth_rate_hz = 0.01;
  o.model.pulse_rate_hz = 0.5;
  o.budgets.max_hypotheses = 100000;
  o.budgets.hypothesis_ratio = 1e-100;  // keeps every hypothesis here, and still tells the clusters apart
  o.merge.hypothesis_distance = 0.0;
  o.association.tentative = AssociationUpdate::kBranch;
  o.association.uncontested = AssociationUpdate::kBranch;
  MultiBernoulliMixtureTracker plain(o);
  o.association.clusters = true;
  MultiBernoulliMixtureTracker clustered(o);
  const std::vector<Measurement> stream = {
      position_at(0.0, 0.0, 0.0),     position_at(0.5, 10000.0, 0.0), position_at(1.0, 3.0, -2.0),
      position_at(1.5, 10004.0, 1.0), position_at(2.0, 40.0, 0.0),    position_at(2.5, 10001.0, 5.0),
      position_at(3.0, 1.0, 2.0),     position_at(3.5, 9960.0, 10.0),
  };
  for (const Measurement& m : stream) {
    plain.update(m, sensor, 0.2);
    clustered.update(m, sensor, 0.2);
  }
  EXPECT_EQ(plain.cluster_count(), 1u);
  EXPECT_EQ(clustered.cluster_count(), 2u);
  // Each hypothesis as its weight and the existence-weighted mean x of its
  // tracks (no two hypotheses here share both).
  const auto summary = [](const std::vector<Hypothesis>& hypotheses) {
    std::vector<std::pair<double, double>> out;
    for (const Hypothesis& h : hypotheses) {
      double x = 0.0;
      for (const TrackPtr& t : h.tracks) x += t->existence * t->density.mean()[kX];
      out.emplace_back(h.log_weight, x);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto a = summary(plain.hypotheses());
  const auto b = summary(clustered.hypotheses());
  ASSERT_GT(a.size(), 16u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].first, b[i].first, 1e-12) << i;
    EXPECT_NEAR(a[i].second, b[i].second, 1e-9 * std::max(1.0, std::abs(a[i].second))) << i;
  }
}

}  // namespace
}  // namespace infosched
