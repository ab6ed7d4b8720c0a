// The bounded belief: each (hypothesis, target) merged to its share of the
// cap, its weight, mean and covariance kept (against the moments computed
// here), its tags kept, and the total bounded.

#include <gtest/gtest.h>

#include <map>

#include "infosched/math/random.hpp"
#include "infosched/tracking/belief_reduction.hpp"

namespace infosched {
namespace {

struct Moments {
  double weight = 0.0;
  StateVector mean = StateVector::Zero();
  StateMatrix second = StateMatrix::Zero();  // sum w (P + m m')
};

std::map<std::pair<int, int>, Moments> moments(const BeliefView& view) {
  std::map<std::pair<int, int>, Moments> out;
  for (const auto& c : view.components) {
    Moments& m = out[{c.hypothesis, c.target}];
    m.weight += c.weight;
    m.mean += c.weight * c.mean;
    m.second += c.weight * (c.covariance + c.mean * c.mean.transpose());
  }
  return out;
}

TEST(BeliefReduction, KeepsEachTargetsMomentsAndBoundsTheSize) {
  auto rng = make_keyed_generator(5);
  BeliefView view;
  view.hypothesis_probabilities = {0.7, 0.3};
  // (hypothesis, target, components): 40 + 20 + 6 + 1 = 67 components.
  const int groups[][3] = {{0, 0, 40}, {0, 1, 20}, {1, 0, 6}, {1, 1, 1}};
  for (const auto& g : groups) {
    for (int i = 0; i < g[2]; ++i) {
      BeliefComponent c;
      c.hypothesis = g[0];
      c.target = g[1];
      c.existence = 0.5 + 0.1 * g[1];
      c.weight = 0.01 + uniform01(rng);
      c.mean << 1000 * uniform01(rng), 5, 1000 * uniform01(rng), -3;
      c.covariance = StateMatrix::Identity() * (50.0 + 400.0 * uniform01(rng));
      view.components.push_back(c);
    }
  }
  const auto before = moments(view);
  BeliefView reduced = view;
  reduce_belief(reduced, 20);
  EXPECT_LE(reduced.components.size(), 20u);
  const auto after = moments(reduced);
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [key, m] : before) {
    const Moments& r = after.at(key);
    EXPECT_NEAR(r.weight, m.weight, 1e-12 * m.weight);
    EXPECT_LT((r.mean - m.mean).norm(), 1e-9 * m.mean.norm());
    EXPECT_LT((r.second - m.second).norm(), 1e-9 * m.second.norm());
  }
  std::map<std::pair<int, int>, int> counts;
  for (const auto& c : reduced.components) {
    ++counts[{c.hypothesis, c.target}];
    EXPECT_DOUBLE_EQ(c.existence, 0.5 + 0.1 * c.target);
  }
  // Shares in proportion to size: 40 and 20 of 67 get 11 and 5; the one of 1 keeps it.
  EXPECT_EQ((counts[{0, 0}]), 11);
  EXPECT_EQ((counts[{0, 1}]), 5);
  EXPECT_EQ((counts[{1, 1}]), 1);
  // Small enough already, or no cap: unchanged.
  BeliefView same = view;
  reduce_belief(same, 67);
  EXPECT_EQ(same.components.size(), 67u);
  reduce_belief(same, 0);
  EXPECT_EQ(same.components.size(), 67u);
}

}  // namespace
}  // namespace infosched
