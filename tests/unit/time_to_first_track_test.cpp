// How long a target that appears mid-run goes untracked: by hand on a truth
// of three targets (one there from the start, two appearing), through the
// realisation record, and summed over realisations.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

#include "infosched/io/realisation_record.hpp"
#include "infosched/metrics/aggregate.hpp"
#include "infosched/metrics/score.hpp"
#include "infosched/sim/truth.hpp"

namespace infosched {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Scenario three_targets() {
  Scenario s;
  s.duration_s = 10.0;
  for (const double appear : {0.0, 2.5, 4.0}) {
    TargetSpec t;
    t.initial_state << 0, 10, 0, 0;
    t.appear_s = appear;
    s.targets.push_back({"T", t});
  }
  return s;
}

// Bins at t = 0..9 s; `tracked[i]` is the first bin at which target i has a
// track (-1: never).
PolicyEvaluation bins_with_tracks(const std::vector<int>& tracked) {
  PolicyEvaluation run;
  for (int k = 0; k < 10; ++k) {
    BinMetrics b;
    for (std::size_t i = 0; i < tracked.size(); ++i) {
      b.assigned_track.push_back(tracked[i] >= 0 && k >= tracked[i] ? static_cast<int>(i) : -1);
    }
    run.bins.push_back(b);
  }
  return run;
}

const std::vector<double> kTimes = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};

TEST(TimeToFirstTrack, IsFromAppearanceToTheFirstBinWithATrackForEachTargetThatAppearsLater) {
  const Truth truth(three_targets(), 1, 0);
  PolicyEvaluation run = bins_with_tracks({0, 6, -1});
  time_to_first_track(truth, kTimes, run);
  // The first target is there from the start and is not counted; the second
  // appears at 2.5 s and is first tracked at 6 s; the third never is.
  ASSERT_EQ(run.first_track_delay_s.size(), 2u);
  EXPECT_DOUBLE_EQ(run.first_track_delay_s[0], 3.5);
  EXPECT_TRUE(std::isnan(run.first_track_delay_s[1]));
}

TEST(TimeToFirstTrack, ATrackBeforeTheTargetIsThereDoesNotCount) {
  // A track assigned to the fourth-second target's slot at 3 s cannot be it
  // (it is not present): the delay is from the first bin it is present in.
  const Truth truth(three_targets(), 1, 0);
  PolicyEvaluation run = bins_with_tracks({0, 3, 1});
  time_to_first_track(truth, kTimes, run);
  EXPECT_DOUBLE_EQ(run.first_track_delay_s[0], 0.5);
  EXPECT_DOUBLE_EQ(run.first_track_delay_s[1], 0.0);
}

TEST(TimeToFirstTrack, ATargetThatAppearsAfterTheLastMetricTimeIsNotCounted) {
  Scenario s = three_targets();
  s.targets[2].spec.appear_s = 9.5;  // after the last bin at 9 s
  const Truth truth(s, 1, 0);
  PolicyEvaluation run = bins_with_tracks({0, 6, -1});
  time_to_first_track(truth, kTimes, run);
  ASSERT_EQ(run.first_track_delay_s.size(), 1u);
  EXPECT_DOUBLE_EQ(run.first_track_delay_s[0], 3.5);
}

TEST(TimeToFirstTrack, SurvivesTheRecordAndOldRecordsHaveNone) {
  PolicyEvaluation e = bins_with_tracks({0});
  e.first_track_delay_s = {3.5, kNaN, 0.0};
  const std::string text = record_text({"f", {e}});
  const auto back = parse_record(text, "f", "test").policies[0].first_track_delay_s;
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0], 3.5);
  EXPECT_TRUE(std::isnan(back[1]));
  EXPECT_EQ(back[2], 0.0);
  auto old = nlohmann::json::parse(text);
  for (auto& policy : old.at("policies")) policy.erase("first_track_delay_s");
  EXPECT_TRUE(parse_record(old.dump(), "f", "test").policies[0].first_track_delay_s.empty());
}

TEST(TimeToFirstTrack, TheSummaryIsTheMeanOverTrackedTargetsAndTheShareNeverTracked) {
  std::vector<PolicyEvaluation> runs(3, bins_with_tracks({0}));
  runs[0].first_track_delay_s = {2.0, kNaN};
  runs[1].first_track_delay_s = {4.0};
  runs[2].first_track_delay_s = {9.0, 1.0};
  std::vector<const PolicyEvaluation*> pointers;
  for (const auto& r : runs) pointers.push_back(&r);
  const PolicySummary s = summarise("p", kTimes, pointers);
  EXPECT_EQ(s.appearing_targets, 5);
  EXPECT_DOUBLE_EQ(s.never_tracked_share, 0.2);
  const std::vector<double> tracked = {2.0, 4.0, 9.0, 1.0};
  double mean = 0.0, sq = 0.0;
  for (const double d : tracked) mean += d / 4.0;
  for (const double d : tracked) sq += (d - mean) * (d - mean);
  EXPECT_DOUBLE_EQ(s.first_track_delay_s, mean);
  EXPECT_NEAR(s.first_track_delay_ci95_s, 1.96 * std::sqrt(sq / 3.0 / 4.0), 1e-12);
}

TEST(TimeToFirstTrack, WithNoTargetAppearingTheSummaryHasNoFigure) {
  const PolicyEvaluation run = bins_with_tracks({0});
  const PolicySummary s = summarise("p", kTimes, {&run});
  EXPECT_EQ(s.appearing_targets, 0);
  EXPECT_TRUE(std::isnan(s.first_track_delay_s));
  EXPECT_TRUE(std::isnan(s.never_tracked_share));
}

}  // namespace
}  // namespace infosched
