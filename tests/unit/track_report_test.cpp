// What the tracker reports: existence marginalised over the hypotheses,
// counting a target held under another id, the mean over the hypotheses
// inside the best track's gate and the spread over all of them, and labels
// that stay with the target. Hypotheses are built by hand here, so each case
// is computed on paper.

#include <gtest/gtest.h>

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/tracking/track_report.hpp"
#include "support/gaussian_track.hpp"

namespace infosched {
namespace {

TrackPtr track(int id, double x, double y, double position_std = 10.0, double existence = 1.0) {
  return test_support::gaussian_track(id, x, y, position_std, existence);
}

std::vector<int> labels(const std::vector<TrackEstimate>& estimates) {
  std::vector<int> out;
  for (const auto& e : estimates) out.push_back(e.id);
  return out;
}

TEST(TrackReport, MarginalisesExistenceOverTheHypotheses) {
  // P = 0.6 holds the track with r = 0.5, P = 0.4 with r = 1: 0.3 + 0.4.
  const std::vector<double> log_w{std::log(0.6), std::log(0.4)};
  const std::vector<std::vector<TrackPtr>> tracks{{track(1, 0, 0, 10, 0.5)}, {track(1, 0, 0, 10, 1.0)}};
  const auto estimates = TrackReport(0.5).report(log_w, tracks);
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_NEAR(estimates[0].existence, 0.7, 1e-12);
  EXPECT_TRUE(TrackReport(0.71).report(log_w, tracks).empty());
  // A track only the best hypothesis holds exists with that hypothesis'
  // probability: with weights given up to a common offset, 0.6 of 1.
  const std::vector<double> offset{std::log(0.6) + 3.0, std::log(0.4) + 3.0};
  const auto alone = TrackReport(0.5).report(offset, {{track(1, 0, 0)}, {}});
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_NEAR(alone[0].existence, 0.6, 1e-12);
}

TEST(TrackReport, CountsATargetHeldUnderAnotherId) {
  // Best hypothesis (0.55) holds the target as id 1, the other (0.45) as id
  // 2. 40 m apart with 10 m on each is d^2 = 8, the same target: existence 1.
  // 70 m apart (d^2 = 24.5, beyond chi-square(4)'s 99.9% point) it is
  // another, and id 1 alone has 0.55, below the threshold.
  const std::vector<double> log_w{std::log(0.55), std::log(0.45)};
  const auto near = TrackReport(0.6).report(log_w, {{track(1, 0, 0)}, {track(2, 40, 0)}});
  ASSERT_EQ(near.size(), 1u);
  EXPECT_NEAR(near[0].existence, 1.0, 1e-12);
  EXPECT_TRUE(TrackReport(0.6).report(log_w, {{track(1, 0, 0)}, {track(2, 70, 0)}}).empty());
}

TEST(TrackReport, ReportsTheMeanOverTheHypothesesWithTheSpreadAboutItAsItsCovariance) {
  // 40 m apart with 10 m each: d^2 = 16 under the best track's own
  // covariance, inside its gate, so both count for the mean.
  // Weights P(h) r_h: 0.55 * 1 and 0.45 * 0.5 = 0.225, of 0.775. x mean:
  // 0.225 * 40 / 0.775 = 11.61; x variance: 100 + (0.55 * 11.61^2 + 0.225 *
  // (40 - 11.61)^2) / 0.775 = 429.7; nothing else spreads.
  const std::vector<double> log_w{std::log(0.55), std::log(0.45)};
  const auto estimates =
      TrackReport(0.6).report(log_w, {{track(1, 0, 0)}, {track(2, 40, 0, 10.0, 0.5)}});
  ASSERT_EQ(estimates.size(), 1u);
  const double mean_x = 0.225 * 40.0 / 0.775;
  EXPECT_NEAR(estimates[0].mean(kX), mean_x, 1e-12);
  EXPECT_NEAR(estimates[0].mean(kY), 0.0, 1e-12);
  StateMatrix expected = StateMatrix::Identity();
  expected(kX, kX) = 100.0 + (0.55 * mean_x * mean_x + 0.225 * (40.0 - mean_x) * (40.0 - mean_x)) / 0.775;
  expected(kY, kY) = 100.0;
  EXPECT_NEAR(expected(kX, kX), 429.7, 0.05);  // the figure above
  EXPECT_LT((estimates[0].covariance - expected).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(TrackReport, LeavesOutOfTheMeanACounterpartOutsideTheBestTracksOwnGate) {
  // The other hypothesis (0.45) holds id 1 as a stale, wide track 500 m off:
  // inside the summed covariances' gate, so it counts for existence and
  // spread, but d^2 = 2500 under the best track's own 10 m, beyond
  // chi-square(4)'s 99.9% point, so the mean is the best track's. x
  // variance: 0.55 * 100 + 0.45 * (1000^2 + 500^2); y: 0.55 * 100 + 0.45 * 1000^2.
  const std::vector<double> log_w{std::log(0.55), std::log(0.45)};
  const auto estimates = TrackReport(0.6).report(log_w, {{track(1, 0, 0)}, {track(1, 500, 0, 1000.0)}});
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_NEAR(estimates[0].existence, 1.0, 1e-12);
  EXPECT_NEAR(estimates[0].mean(kX), 0.0, 1e-12);
  EXPECT_NEAR(estimates[0].covariance(kX, kX), 0.55 * 100.0 + 0.45 * (1e6 + 500.0 * 500.0), 1e-6);
  EXPECT_NEAR(estimates[0].covariance(kY, kY), 0.55 * 100.0 + 0.45 * 1e6, 1e-6);
}

TEST(TrackReport, KeepsTheLabelWhenTheBestHypothesisFlipsIds) {
  TrackReport report(0.5);
  EXPECT_EQ(labels(report.report({0.0}, {{track(1, 0, 0)}})), (std::vector<int>{1}));
  // Now the best hypothesis holds the target as id 2, the other as id 1.
  const std::vector<double> flipped{std::log(0.6), std::log(0.4)};
  EXPECT_EQ(labels(report.report(flipped, {{track(2, 5, 0)}, {track(1, 0, 0)}})), (std::vector<int>{1}));
  // And once id 1 is gone, id 2 carries the label it was reported under.
  EXPECT_EQ(labels(report.report({0.0}, {{track(2, 5, 0)}})), (std::vector<int>{1}));
}

TEST(TrackReport, ForgetsALabelWhoseIdHoldsLessThanATenthOfTheTarget) {
  TrackReport report(0.5);
  EXPECT_EQ(labels(report.report({0.0}, {{track(1, 0, 0)}})), (std::vector<int>{1}));
  const std::vector<double> log_w{std::log(0.95), std::log(0.05)};
  EXPECT_EQ(labels(report.report(log_w, {{track(2, 5, 0)}, {track(1, 0, 0)}})), (std::vector<int>{2}));
}

TEST(TrackReport, ALabelStaysWithTheTargetWhenItsIdMovesToAnother) {
  TrackReport report(0.5);
  // Target A held as ids 1 and 2: reported as 1, both ids remember label 1.
  const std::vector<double> log_w{std::log(0.6), std::log(0.4)};
  EXPECT_EQ(labels(report.report(log_w, {{track(1, 0, 0)}, {track(2, 0, 0)}})), (std::vector<int>{1}));
  // Then id 2 holds A and id 1 a target B 3 km off. A keeps label 1; B may
  // not take it, nor its own id 1 (taken), so it gets a label of its own.
  const auto estimates = report.report({0.0}, {{track(2, 0, 0), track(1, 3000, 0)}});
  ASSERT_EQ(estimates.size(), 2u);
  EXPECT_EQ(estimates[0].id, 1);
  EXPECT_NE(estimates[1].id, 1);
  EXPECT_NE(estimates[1].id, 2);  // not another reported track's own id either
}

TEST(TrackReport, RefusesAThresholdOutsideZeroToOne) {
  EXPECT_THROW(TrackReport(0.0), ParameterError);
  EXPECT_THROW(TrackReport(1.5), ParameterError);
  EXPECT_THROW(TrackReport(std::nan("")), ParameterError);
}

}  // namespace
}  // namespace infosched
