// What the tracker reports: existence marginalised over the hypotheses,
// counting a target held under another id, the spread covariance, and labels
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

TEST(TrackReport, ReportsTheBestMeanWithTheSpreadOfAllHypothesesAsItsCovariance) {
  // x variance: 0.55 * 100 + 0.45 * (100 + 40^2) = 820; nothing else spreads.
  const std::vector<double> log_w{std::log(0.55), std::log(0.45)};
  const auto estimates = TrackReport(0.6).report(log_w, {{track(1, 0, 0)}, {track(2, 40, 0)}});
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_DOUBLE_EQ(estimates[0].mean(kX), 0.0);
  StateMatrix expected = StateMatrix::Identity();
  expected(kX, kX) = 820.0;
  expected(kY, kY) = 100.0;
  EXPECT_LT((estimates[0].covariance - expected).cwiseAbs().maxCoeff(), 1e-9);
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
