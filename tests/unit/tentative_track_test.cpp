// Tentative tracks (TrackerOptions::association.tentative "marginal"): a track
// whose existence has never reached the report threshold absorbs a
// measurement as one Bernoulli instead of branching a hypothesis. Against a
// hand computation, and on a hand case of the failure it exists for: weak
// evidence for a new target lost among hypotheses that clutter fills.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/math/gaussian.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "support/beam_pulses.hpp"
#include "support/position_measurement.hpp"

namespace infosched {
namespace {

using conformance::LinearPositionSensor;
using test_support::position_at;

// The hand cases: a 10 m position sensor, birth 0.01 /s, false alarms 0.2 /s,
// pulse rate 0.5 /s, every component kept and none merged (so the parts of a
// mixture can be checked).
constexpr double kSigma = 10.0, kBeta = 0.01, kLambda = 0.2, kPulseRate = 0.5;

TrackerOptions hand_case_options() {
  TrackerOptions o;
  o.model.birth_rate_hz = kBeta;
  o.model.pulse_rate_hz = kPulseRate;
  o.budgets.component_prune_weight = 0.0;
  o.merge.component_distance = 0.0;
  return o;
}

TEST(TentativeTrack, AbsorbsAMeasurementAsOneBernoulliAsComputedByHand) {
  // The case of MultiBernoulliMixtureTracker.HypothesisProbabilitiesAndExistenceMatchAHand-
  // Computation, with the second measurement 64 m off, where it is about as
  // likely from the first track as not: branching gives two hypotheses,
  // marginal one.
  const double sigma = kSigma, beta = kBeta, lambda = kLambda, pulse_rate = kPulseRate;
  const LinearPositionSensor sensor(sigma);
  TrackerOptions o = hand_case_options();
  o.budgets.hypothesis_ratio = 0.0;
  MultiBernoulliMixtureTracker tracker(o);
  tracker.update(position_at(0.0, 0.0, 0.0), sensor, lambda);
  const double r1 = beta / (beta + lambda);
  ASSERT_EQ(tracker.hypotheses().size(), 1u);
  ASSERT_FALSE(tracker.hypotheses()[0].tracks[0]->confirmed);

  tracker.update(position_at(0.0, 64.0, 0.0), sensor, lambda);
  const double volume = sensor.measurement_space(PlatformPose{}, SensorSetting{}).volume();
  const Matrix2 s = Matrix2::Identity() * 2.0 * sigma * sigma;
  const double from_track = r1 * pulse_rate * std::exp(log_normal_density(Vector2(64.0, 0.0), s));
  const double unexplained = (beta + lambda) / volume;
  const double p = from_track / (from_track + unexplained);
  ASSERT_EQ(tracker.hypotheses().size(), 1u);
  const auto& tracks = tracker.hypotheses()[0].tracks;
  ASSERT_EQ(tracks.size(), 2u);
  // The first track: existence p + (1 - p) r1; density its update (mean
  // halfway, the Kalman filter with equal variances) with weight p over
  // that, and its prior with the rest.
  const double r = p + (1.0 - p) * r1;
  EXPECT_NEAR(tracks[0]->existence, r, 1e-12);
  EXPECT_EQ(tracks[0]->confirmed, r >= o.existence_report_threshold);
  ASSERT_EQ(tracks[0]->density.size(), 2u);
  const auto& updated = tracks[0]->density.components()[0];
  const auto& prior = tracks[0]->density.components()[1];
  EXPECT_NEAR(updated.weight, p / r, 1e-12);
  EXPECT_NEAR(prior.weight, (1.0 - p) * r1 / r, 1e-12);
  EXPECT_NEAR(updated.mean[kX], 32.0, 1e-9);
  EXPECT_NEAR(prior.mean[kX], 0.0, 1e-12);
  // The second starts with the odds of a new target against every other
  // explanation, the first track's included.
  EXPECT_NEAR(tracks[1]->existence, (beta / volume) / (from_track + unexplained), 1e-12);
  ASSERT_GT(p, 0.2);  // the case is not a trivial one
  ASSERT_LT(p, 0.8);
}

TEST(TentativeTrack, IsSharedByEveryHypothesisAndTakesTheMeasurementWithItsProbabilityOverThem) {
  // A confirmed track A at the origin; a measurement 120 m off starts a
  // tentative track T (A's child there is below the hypothesis ratio); a
  // measurement halfway between may be A's (one child), or T's, a new
  // target's or a false alarm (the other).
  const double sigma = kSigma, beta = kBeta, lambda = kLambda, pulse_rate = kPulseRate;
  const LinearPositionSensor sensor(sigma);
  TrackerOptions o = hand_case_options();
  o.budgets.existence_prune_threshold = 1e-9;              // keeps the new track, to check it
  o.association.uncontested = AssociationUpdate::kBranch;  // A's two children as hypotheses
  GaussianComponent a;
  a.mean << 0.0, 0.0, 0.0, 0.0;
  a.covariance = StateMatrix::Identity() * sigma * sigma;
  o.model.initial_tracks = {GaussianMixture({a})};
  MultiBernoulliMixtureTracker tracker(o);
  tracker.update(position_at(0.0, 120.0, 0.0), sensor, lambda);
  ASSERT_EQ(tracker.hypotheses().size(), 1u);
  const double r1 = beta / (beta + lambda);
  ASSERT_NEAR(tracker.hypotheses()[0].tracks[1]->existence, r1, 1e-12);

  tracker.update(position_at(0.0, 60.0, 0.0), sensor, lambda);
  const double volume = sensor.measurement_space(PlatformPose{}, SensorSetting{}).volume();
  const double likelihood = std::exp(log_normal_density(Vector2(60.0, 0.0), Matrix2::Identity() * 2.0 * sigma * sigma));
  const double from_a = 1.0 * pulse_rate * likelihood;
  const double from_t = r1 * pulse_rate * likelihood;
  const double unexplained = (beta + lambda) / volume + from_t;
  const double p_unexplained = unexplained / (unexplained + from_a);
  const auto& hyps = tracker.hypotheses();
  ASSERT_EQ(hyps.size(), 2u);
  EXPECT_NEAR(std::exp(hyps[0].log_weight), 1.0 - p_unexplained, 1e-9);  // A took it
  // Both hold the same T, which took it with probability P(unexplained) x
  // its share of the unexplained child, and the same new track.
  ASSERT_EQ(hyps[0].tracks.size(), 3u);
  ASSERT_EQ(hyps[1].tracks.size(), 3u);
  EXPECT_EQ(hyps[0].tracks[1], hyps[1].tracks[1]);
  EXPECT_EQ(hyps[0].tracks[2], hyps[1].tracks[2]);
  const double p = p_unexplained * from_t / unexplained;
  EXPECT_NEAR(hyps[0].tracks[1]->existence, p + (1.0 - p) * r1, 1e-9);
  EXPECT_NEAR(hyps[0].tracks[2]->existence, p_unexplained * (beta / volume) / unexplained, 1e-12);
}

TEST(TentativeTrack, AMeasurementIsItsLastUpdateOnlyIfItMoreLikelyCameFromItThanNot) {
  // The last update is what death_after_s counts from: a tentative track fed
  // only by measurements that were probably not its own still dies. A track
  // at the origin, then one measurement 5 s later at a range of distances;
  // a report threshold of 0.99 keeps it tentative, and a pulse rate of 0.01
  // and a long lifetime keep its existence before the update near r1, so
  // the probability it took the measurement is (r' - r1) / (1 - r1).
  const LinearPositionSensor sensor(kSigma);
  bool saw_likely = false, saw_unlikely = false;
  for (double d = 0.0; d <= 600.0; d += 20.0) {
    TrackerOptions o = hand_case_options();
    o.model.pulse_rate_hz = 0.01;
    o.model.target_lifetime_s = 1e6;
    o.existence_report_threshold = 0.99;
    o.budgets.existence_prune_threshold = 1e-6;
    MultiBernoulliMixtureTracker tracker(o);
    tracker.update(position_at(0.0, 0.0, 0.0), sensor, kLambda);
    const double r1 = tracker.hypotheses()[0].tracks[0]->existence;
    tracker.update(position_at(5.0, d, 0.0), sensor, kLambda);
    const Track& t = *tracker.hypotheses()[0].tracks[0];
    ASSERT_FALSE(t.confirmed);
    const double p = (t.existence - r1) / (1.0 - r1);
    if (std::abs(p - 0.5) < 0.05) continue;  // r before the update is only near r1
    (p > 0.5 ? saw_likely : saw_unlikely) = true;
    EXPECT_EQ(t.last_update_s, p > 0.5 ? 5.0 : 0.0) << "d = " << d << " m, p = " << p;
  }
  EXPECT_TRUE(saw_likely);
  EXPECT_TRUE(saw_unlikely);
}

TEST(TentativeTrack, KeepsEveryMeasurementItTookForTheTakeBackHoweverSmallItsShare) {
  // Until its beam is fitted a track keeps what it took (early_updates.hpp),
  // to take it again on the fit; a measurement it took with a small share is
  // kept with that share. The first hand case, with the second
  // measurement at increasing distances, at the same time (so the existence
  // before the update is r1): p = (r' - r1) / (1 - r1), the share p / r'.
  const LinearPositionSensor sensor(kSigma);
  int small_shares = 0;
  for (double d = 0.0; d <= 200.0; d += 5.0) {
    MultiBernoulliMixtureTracker tracker(hand_case_options());
    tracker.update(position_at(0.0, 0.0, 0.0), sensor, kLambda);
    const double r1 = tracker.hypotheses()[0].tracks[0]->existence;
    tracker.update(position_at(0.0, d, 0.0), sensor, kLambda);
    ASSERT_EQ(tracker.hypotheses().size(), 1u);  // the tentative track absorbed it
    const Track& t = *tracker.hypotheses()[0].tracks[0];
    const double p = (t.existence - r1) / (1.0 - r1);
    if (!(p > 1e-6)) continue;  // not taken at all
    ASSERT_TRUE(t.emitter.early) << "d = " << d;
    EXPECT_EQ(t.emitter.early->count, 2) << "d = " << d << " m, p = " << p;
    EXPECT_NEAR(t.emitter.early->share, p / t.existence, 1e-9 * p / t.existence) << "d = " << d;
    if (p / t.existence < 0.01) ++small_shares;
  }
  EXPECT_GE(small_shares, 2);  // the case reaches small shares
}

// A hypothesis budget of 8, filled by four pairs of false alarms far apart,
// each pair nearly as likely one target as two (0.8 : 1; 2^4 hypotheses of
// comparable weight);
// then three measurements of a new target, each about half as likely from
// another one's track as from anything else. Every child that associates
// them is lighter than its unexplained sibling, so a budget spent on the
// clutter's combinations never keeps one: the target is not tracked. This is
// how heavy clutter delays a track.
std::vector<TrackEstimate> track_after_clutter(AssociationUpdate tentative_update, int max_hypotheses) {
  const LinearPositionSensor sensor(10.0);
  TrackerOptions o;
  o.model.birth_rate_hz = 0.01;
  o.model.pulse_rate_hz = 0.5;
  o.budgets.max_hypotheses = max_hypotheses;
  o.association.tentative = tentative_update;
  MultiBernoulliMixtureTracker tracker(o);
  const double lambda = 1.0;
  // r pulse_rate N(d; 0, 2 sigma^2) = 0.8 (beta + lambda) / V at d = 55.1 m.
  for (int pair = 0; pair < 4; ++pair) {
    const double x = 5000.0 * (pair + 1);
    tracker.update(position_at(0.0, x, 0.0), sensor, lambda);
    tracker.update(position_at(0.0, x + 55.1, 0.0), sensor, lambda);
  }
  // Half as likely from the nearest earlier track at 56.7 m.
  tracker.update(position_at(0.0, 0.0, 0.0), sensor, lambda);
  tracker.update(position_at(0.0, 56.7, 0.0), sensor, lambda);
  tracker.update(position_at(0.0, 28.35, 49.1), sensor, lambda);
  return tracker.estimates(0.0);
}

TEST(TentativeTrack, WeakEvidenceForANewTargetOutlivesAHypothesisBudgetFilledByClutter) {
  const auto marginal = track_after_clutter(AssociationUpdate::kMarginal, 8);
  // Branching loses it within the same budget...
  EXPECT_TRUE(track_after_clutter(AssociationUpdate::kBranch, 8).empty());
  // ...and finds it with a budget that holds every combination (80
  // hypotheses): the reference the marginal track is held to. Its error is
  // the multi-Bernoulli approximation's (the measurements' exclusive origins
  // forgotten), small next to the posterior's 6 m standard deviation.
  const auto full = track_after_clutter(AssociationUpdate::kBranch, 2000);
  ASSERT_EQ(full.size(), 1u);
  ASSERT_EQ(marginal.size(), 1u);
  EXPECT_NEAR(marginal[0].existence, full[0].existence, 0.02);
  EXPECT_NEAR(marginal[0].mean[kX], full[0].mean[kX], 1.5);
  EXPECT_NEAR(marginal[0].mean[kY], full[0].mean[kY], 1.5);
}

}  // namespace
}  // namespace infosched

namespace infosched {
namespace {

// association.tentative_until_beam: without clutter a new track's existence
// is 1, so it would be confirmed (held per hypothesis) at once; with the
// option it stays one shared Bernoulli until its beam is fitted, then is
// confirmed.
TEST(TentativeTrack, StaysTentativeUntilItsBeamIsFittedWhereAskedWhateverItsExistence) {
  const auto sensor = conformance::load_sensor_plugin(
      std::filesystem::path(INFOSCHED_BUILTIN_PLUGIN_DIR) / "infosched_sensor_aoa.so", "aoa");
  for (const bool until_beam : {false, true}) {
    TrackerOptions o;
    o.model.pulse_rate_hz = 1.0 / test::kBeamPeriod;
    o.association.tentative_until_beam = until_beam;
    MultiBernoulliMixtureTracker tracker(o);
    bool locked = false;
    for (const Measurement& m : test::beam_pulses(5)) {
      tracker.update(m, *sensor, 0.0);
      // Shared, the young track and the new target each pulse may be do not
      // branch; confirmed, they do.
      if (until_beam && !locked) {
        ASSERT_EQ(tracker.hypotheses().size(), 1u);
      }
      const Track& track = *tracker.hypotheses()[0].tracks[0];
      EXPECT_GT(track.existence, o.existence_report_threshold);
      EXPECT_EQ(track.confirmed, !until_beam || track.emitter.beam.locked()) << m.time_s;
      locked = locked || track.emitter.beam.locked();
    }
    EXPECT_TRUE(locked) << "the scene fits its beam";
  }
}

}  // namespace
}  // namespace infosched
