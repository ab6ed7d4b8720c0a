// A measurement that one confirmed track alone may have produced
// (TrackerOptions::association.uncontested "marginal"): the track takes it as the
// mixture of its update and itself instead of branching a hypothesis each.
// That is exact: the one hypothesis holds the same existence and density as
// the two branches together. A measurement two tracks contest still branches.

#include <gtest/gtest.h>

#include <cmath>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "support/gaussian_track.hpp"
#include "support/known_targets.hpp"
#include "support/position_measurement.hpp"

namespace infosched {
namespace {

using conformance::LinearPositionSensor;
using test_support::known_targets;
using test_support::position_at;

// A 20 m target at rest with unit velocity variance.
GaussianMixture target_at(double x, double y) { return test_support::gaussian_track(0, x, y, 20.0)->density; }

// Over hypotheses: the probability that track `id` exists, and the mean and
// covariance of its density given that, as one mixture.
struct Marginal {
  double existence = 0.0;
  StateVector mean = StateVector::Zero();
  StateMatrix covariance = StateMatrix::Zero();
};

Marginal marginal_of(const MultiBernoulliMixtureTracker& tracker, int id) {
  std::vector<std::pair<double, const Track*>> held;
  Marginal out;
  for (const auto& h : tracker.hypotheses()) {
    for (const auto& t : h.tracks) {
      if (t->id != id) continue;
      const double w = std::exp(h.log_weight) * t->existence;
      held.emplace_back(w, t.get());
      out.existence += w;
      out.mean += w * t->density.mean();
    }
  }
  out.mean /= out.existence;
  for (const auto& [w, t] : held) {
    const StateVector d = t->density.mean() - out.mean;
    out.covariance += w / out.existence * (t->density.covariance() + d * d.transpose());
  }
  return out;
}

TEST(UncontestedUpdate, OneHypothesisHoldsWhatTheTwoBranchesHeld) {
  // A 20 m track, a 10 m sensor, false alarms 0.2 /s, and a measurement d
  // off where it is about as likely the track's as clutter:
  // 0.5 N(d; 0, S) = 0.2 / volume with S = (400 + 100 + the prediction's) I.
  const LinearPositionSensor sensor(10.0);
  const double false_alarms = 0.2;
  const double volume = sensor.measurement_space(PlatformPose{}, SensorSetting{}).volume();
  const double s = 400.0 + 1.0 + 1.0 / 3.0 + 100.0;  // predicted over 1 s (unit velocity variance, q = 1) plus R
  const double d = std::sqrt(2.0 * s * std::log(0.5 * volume / (false_alarms * 2.0 * M_PI * s)));
  MultiBernoulliMixtureTracker branching(known_targets(AssociationUpdate::kBranch, {target_at(0.0, 0.0)}));
  MultiBernoulliMixtureTracker marginal(known_targets(AssociationUpdate::kMarginal, {target_at(0.0, 0.0)}));
  for (MultiBernoulliMixtureTracker* t : {&branching, &marginal})
    t->update(position_at(1.0, d, 0.0), sensor, false_alarms);
  ASSERT_EQ(branching.hypotheses().size(), 2u);
  const double p_track = std::exp(branching.hypotheses()[0].log_weight);
  ASSERT_GT(p_track, 0.1);
  ASSERT_LT(p_track, 0.9);
  ASSERT_EQ(marginal.hypotheses().size(), 1u);
  EXPECT_EQ(marginal.counts().uncontested_mixtures, 1);
  EXPECT_EQ(branching.counts().uncontested_mixtures, 0);
  const Track& track = *marginal.hypotheses()[0].tracks[0];
  EXPECT_TRUE(track.confirmed);
  EXPECT_EQ(track.density.size(), 2u);  // its update and itself

  const Marginal expected = marginal_of(branching, 0), got = marginal_of(marginal, 0);
  EXPECT_NEAR(got.existence, expected.existence, 1e-12);
  EXPECT_LT((got.mean - expected.mean).norm(), 1e-9);
  EXPECT_LT((got.covariance - expected.covariance).norm(), 1e-9 * expected.covariance.norm());
  // The next measurement sees the same: another, nearer the first.
  for (MultiBernoulliMixtureTracker* t : {&branching, &marginal})
    t->update(position_at(2.0, 10.0, 5.0), sensor, false_alarms);
  const Marginal expected2 = marginal_of(branching, 0), got2 = marginal_of(marginal, 0);
  EXPECT_NEAR(got2.existence, expected2.existence, 1e-12);
  EXPECT_LT((got2.mean - expected2.mean).norm(), 1e-9);
  EXPECT_LT((got2.covariance - expected2.covariance).norm(), 1e-9 * expected2.covariance.norm());
}

TEST(UncontestedUpdate, AMeasurementTwoTracksMayHaveProducedStillBranches) {
  const LinearPositionSensor sensor(10.0);
  MultiBernoulliMixtureTracker marginal(
      known_targets(AssociationUpdate::kMarginal, {target_at(-15.0, 0.0), target_at(15.0, 0.0)}));
  marginal.update(position_at(1.0, 0.0, 0.0), sensor, 0.2);
  // The first track took it, the second did, or neither.
  EXPECT_EQ(marginal.hypotheses().size(), 3u);
  EXPECT_EQ(marginal.counts().uncontested_mixtures, 0);
}

TEST(UncontestedUpdate, ABranchingBirthKeepsTheHypothesesApart) {
  // With no false alarms an unexplained measurement is a confirmed new
  // target, held only by its own branch: the two cannot be one hypothesis.
  const LinearPositionSensor sensor(10.0);
  TrackerOptions o = known_targets(AssociationUpdate::kMarginal, {target_at(0.0, 0.0)});
  o.model.birth_rate_hz = 0.01;
  MultiBernoulliMixtureTracker tracker(o);
  tracker.update(position_at(1.0, 45.0, 0.0), sensor, 0.0);
  EXPECT_EQ(tracker.hypotheses().size(), 2u);
  EXPECT_EQ(tracker.counts().uncontested_mixtures, 0);
}

}  // namespace
}  // namespace infosched
