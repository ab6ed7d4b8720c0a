// A realisation's bin metrics survive its record, and the summary over
// realisations is the hand computation from every one of them: each field is
// named here on its own, so a field left out of BinMetrics::recorded_fields
// (the one list the record and the sums share) fails a test.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "infosched/io/realisation_record.hpp"
#include "infosched/metrics/aggregate.hpp"

namespace infosched {
namespace {

// A bin whose every field holds a value of its own (k shifts them all).
BinMetrics distinct_bin(int k) {
  BinMetrics b;
  b.squared_error_m2 = 10.0 + k;
  b.assigned = 1 + k;
  b.ospa_m = 20.5 + k;
  b.cardinality = 2.0 + k;
  b.true_cardinality = 3.0 + 2 * k;
  b.nees = 7.25 + k;
  b.nees_count = 2 + k;
  b.bound_m2 = 30.125 + k;
  b.bound_count = 3 + k;
  b.gospa_m = 40.0625 + k;
  b.gospa_localisation = 50.5 + k;
  b.gospa_missed = 4 + k;
  b.gospa_false = 5 + k;
  b.assigned_track = {6 + k, -1};
  b.paired_squared_error_m2 = 60.75 + k;
  b.paired_bound_m2 = 70.375 + k;
  b.paired_count = 7 + k;
  return b;
}

TEST(RealisationRecord, EveryBinFieldSurvivesTheRecord) {
  PolicyEvaluation e;
  e.bins = {distinct_bin(0), distinct_bin(3)};
  e.bins[1].squared_error_m2 = 0.1;  // not a short binary fraction: the text must keep every bit
  e.cpu_s = 1.5;
  e.final_cardinality = 2;
  e.final_true_cardinality = 3;
  const RealisationRecord back = parse_record(record_text({"f", {e}}), "f", "test");
  ASSERT_EQ(back.policies.size(), 1u);
  ASSERT_EQ(back.policies[0].bins.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const BinMetrics& a = e.bins[k];
    const BinMetrics& b = back.policies[0].bins[k];
    EXPECT_EQ(b.squared_error_m2, a.squared_error_m2);
    EXPECT_EQ(b.assigned, a.assigned);
    EXPECT_EQ(b.ospa_m, a.ospa_m);
    EXPECT_EQ(b.cardinality, a.cardinality);
    EXPECT_EQ(b.true_cardinality, a.true_cardinality);
    EXPECT_EQ(b.nees, a.nees);
    EXPECT_EQ(b.nees_count, a.nees_count);
    EXPECT_EQ(b.bound_m2, a.bound_m2);
    EXPECT_EQ(b.bound_count, a.bound_count);
    EXPECT_EQ(b.gospa_m, a.gospa_m);
    EXPECT_EQ(b.gospa_localisation, a.gospa_localisation);
    EXPECT_EQ(b.gospa_missed, a.gospa_missed);
    EXPECT_EQ(b.gospa_false, a.gospa_false);
    EXPECT_EQ(b.assigned_track, a.assigned_track);
    EXPECT_EQ(b.paired_squared_error_m2, a.paired_squared_error_m2);
    EXPECT_EQ(b.paired_bound_m2, a.paired_bound_m2);
    EXPECT_EQ(b.paired_count, a.paired_count);
  }
  EXPECT_EQ(back.policies[0].final_true_cardinality, 3);
}

TEST(RealisationRecord, TrackerCountsSurviveTheRecordAndOldRecordsReadAsZero) {
  PolicyEvaluation e;
  e.bins = {distinct_bin(0)};
  std::int64_t value = 11;
  for (const auto& f : TrackerCounts::fields()) e.tracker_counts.*f.value = value++;
  const std::string text = record_text({"f", {e}});
  const TrackerCounts c = parse_record(text, "f", "test").policies[0].tracker_counts;
  value = 11;
  for (const auto& f : TrackerCounts::fields()) EXPECT_EQ(c.*f.value, value++) << f.name;
  // A record written before the counters: the same text without them.
  auto old = nlohmann::json::parse(text);
  for (auto& policy : old.at("policies")) policy.erase("tracker_counts");
  ASSERT_NE(old.dump().find("\"cpu_s\""), std::string::npos);
  const TrackerCounts none = parse_record(old.dump(), "f", "test").policies[0].tracker_counts;
  for (const auto& f : TrackerCounts::fields()) EXPECT_EQ(none.*f.value, 0) << f.name;
  // One written before the refused updates were a count holds them beside
  // the counts.
  for (auto& policy : old.at("policies")) policy["rejected_updates"] = 9;
  EXPECT_EQ(parse_record(old.dump(), "f", "test").policies[0].tracker_counts.rejected_updates, 9);
}

TEST(PolicyAccumulator, EverySeriesIsItsHandComputationOverRealisations) {
  // Two realisations of one bin, summed field by field and divided as each
  // series says (aggregate.hpp), with GOSPA of order 2.
  PolicyEvaluation r0, r1;
  r0.bins = {distinct_bin(0)};
  r1.bins = {distinct_bin(1)};
  r0.cpu_s = 1.0, r1.cpu_s = 2.0;
  r0.track_breaks = 1, r1.track_breaks = 2;
  r0.label_switches = 0, r1.label_switches = 1;
  r0.degenerate_pulses = 5, r1.degenerate_pulses = 6;
  r0.stand_off_corrections = 7, r1.stand_off_corrections = 8;
  r0.tracker_counts = {1, 2, 3, 4, 5, 0, 3};
  r1.tracker_counts = {10, 20, 30, 40, 50, 0, 4};
  r0.final_cardinality = 2, r0.final_true_cardinality = 2;  // right
  r1.final_cardinality = 2, r1.final_true_cardinality = 5;  // wrong
  r0.decision_us = {10.0};
  r1.decision_us = {20.0};
  const PolicySummary s = summarise("p", {0.0}, {&r0, &r1}, 0.0, 2.0);
  const TimeSeries& t = s.series;
  ASSERT_EQ(t.rms_position_m.size(), 1u);
  EXPECT_DOUBLE_EQ(t.rms_position_m[0], std::sqrt((10.0 + 11.0) / (1 + 2)));
  EXPECT_DOUBLE_EQ(t.pcrlb_position_m[0], std::sqrt((30.125 + 31.125) / (3 + 4)));
  EXPECT_DOUBLE_EQ(t.ospa_m[0], (20.5 + 21.5) / 2);
  EXPECT_DOUBLE_EQ(t.cardinality_mean[0], (2.0 + 3.0) / 2);
  EXPECT_DOUBLE_EQ(t.true_cardinality_mean[0], (3.0 + 5.0) / 2);
  EXPECT_DOUBLE_EQ(t.cardinality_error[0], (1.0 + 2.0) / 2);
  EXPECT_DOUBLE_EQ(t.nees_mean[0], (7.25 + 8.25) / (2 + 3));
  EXPECT_DOUBLE_EQ(t.gospa_m[0], (40.0625 + 41.0625) / 2);
  EXPECT_DOUBLE_EQ(t.gospa_localisation_m[0], std::sqrt((50.5 + 51.5) / 2));
  EXPECT_DOUBLE_EQ(t.gospa_missed[0], (4 + 5) / 2.0);
  EXPECT_DOUBLE_EQ(t.gospa_false[0], (5 + 6) / 2.0);
  EXPECT_DOUBLE_EQ(t.uncovered_share[0], 1.0 - (1 + 2) / (3.0 + 5.0));
  EXPECT_DOUBLE_EQ(s.rms_over_pcrlb_paired, std::sqrt((60.75 + 61.75) / (70.375 + 71.375)));
  EXPECT_DOUBLE_EQ(s.cpu_s, 3.0);
  EXPECT_DOUBLE_EQ(s.track_breaks, 1.5);
  EXPECT_DOUBLE_EQ(s.label_switches, 0.5);
  EXPECT_EQ(s.tracker_counts.rejected_updates, 7);
  EXPECT_EQ(s.degenerate_pulses, 11);
  EXPECT_EQ(s.stand_off_corrections, 15);
  EXPECT_EQ(s.tracker_counts.ray_updates, 11);
  EXPECT_EQ(s.tracker_counts.uncontested_mixtures, 22);
  EXPECT_EQ(s.tracker_counts.merged_hypotheses, 33);
  EXPECT_EQ(s.tracker_counts.beams_fitted, 44);
  EXPECT_EQ(s.tracker_counts.taken_back, 55);
  EXPECT_DOUBLE_EQ(s.final_cardinality_correct, 0.5);
  // One bin: each time average is that bin's value.
  EXPECT_DOUBLE_EQ(s.nees_mean, t.nees_mean[0]);
  EXPECT_DOUBLE_EQ(s.gospa_false, t.gospa_false[0]);
}

}  // namespace
}  // namespace infosched
