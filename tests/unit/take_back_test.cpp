// Taking back, on the fit of a track's beam, what it took before
// (TrackerOptions::scan_timing.take_back; EmitterOrigin, through the tracker):
// a track born from a false alarm is born again from its first bearing on
// the beam, and ends where a track that never saw the false alarm does.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "infosched/conformance/load_plugin.hpp"
#include "infosched/math/angles.hpp"
#include "support/beam_pulses.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched {
namespace {

using test::bearing_at;
constexpr double kPeriod = test::kBeamPeriod;

std::vector<Measurement> pulses(int scans) { return test::beam_pulses(scans); }

// The one estimate after five scans of the beam's pulses at the three
// receivers, every receiver told 0.5 false alarms per second; first, if
// `false_alarm_off` is not 0, a false alarm at receiver 0 that far off the
// target's bearing, just after the start (before any pulse, and off the
// beam then).
TrackEstimate estimate_after(const SensorModel& sensor, bool take_back, double false_alarm_off,
                             std::int64_t* taken_back = nullptr) {
  TrackerOptions o;  // births on
  o.model.pulse_rate_hz = 1.0 / kPeriod;
  o.model.process_noise_q = 0.01;
  o.scan_timing.take_back = take_back;
  MultiBernoulliMixtureTracker tracker(o);
  if (false_alarm_off != 0.0) tracker.update(bearing_at(0, 0.02, false_alarm_off), sensor, 0.5);
  double last = 0.0;
  for (const auto& m : pulses(5)) {
    tracker.update(m, sensor, 0.5);
    last = m.time_s;
  }
  if (taken_back) *taken_back = tracker.counts().taken_back;
  const auto estimates = tracker.estimates(last);
  EXPECT_EQ(estimates.size(), 1u);
  return estimates.empty() ? TrackEstimate{} : estimates.front();
}

TEST(TakeBack, ATrackBornFromAFalseAlarmEndsWhereOneThatNeverSawItDoes) {
  const auto sensor = conformance::load_sensor_plugin(
      std::filesystem::path(INFOSCHED_BUILTIN_PLUGIN_DIR) / "infosched_sensor_aoa.so", "aoa");
  const TrackEstimate clean = estimate_after(*sensor, true, 0.0);
  const double spread = std::sqrt(clean.covariance(0, 0) + clean.covariance(2, 2));
  const auto position = [](const TrackEstimate& e) { return Vector2(e.mean(0), e.mean(2)); };
  ASSERT_LT(position(clean).norm(), 0.2 * spread);
  // Bearings 0.1 and 0.15 rad off: the false alarm starts the track the
  // pulses then update, and without taking it back the track keeps the
  // motion it set (about 0.3 of the spread off where the clean one is, 5-8
  // m/s for a target at rest). Taken back, the track is run again from its
  // first pulse: the clean track up to the mixture's reduction (a twentieth
  // of the spread).
  for (const double off : {0.1, 0.15}) {
    std::int64_t taken_back = 0;
    const TrackEstimate with = estimate_after(*sensor, true, off, &taken_back);
    const TrackEstimate without = estimate_after(*sensor, false, off);
    EXPECT_GT(taken_back, 0) << off;
    EXPECT_LT((position(with) - position(clean)).norm(), 0.05 * spread) << off;
    EXPECT_GT((position(without) - position(clean)).norm(), 0.2 * spread) << off;
  }
}

}  // namespace
}  // namespace infosched
