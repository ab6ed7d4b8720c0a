// The origin model's emitter extension on its own (tracking/emitter_origin.hpp):
// the per-track state it keeps, the timing evidence it gives, and the run
// again it asks of the tracker's filter when a track's beam is fitted. The
// filter here records what it is asked, so the take-back is checked without
// a tracker around it.

#include "infosched/tracking/emitter_origin.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "infosched/conformance/load_plugin.hpp"
#include "infosched/math/angles.hpp"
#include "support/beam_pulses.hpp"

namespace infosched {
namespace {

using test::bearing_at;
constexpr double kPeriod = test::kBeamPeriod;
constexpr double kBirthRate = TrackerModel{}.birth_rate_hz;

std::vector<Measurement> pulses(int scans) { return test::beam_pulses(scans); }

// Leaves every density as it is and remembers when it was asked.
class RecordingFilter final : public EmitterOrigin::Filter {
 public:
  MixtureUpdate update_density(const GaussianMixture& density, const Measurement& m, const SensorModel&) override {
    times.push_back(m.time_s);
    return {density.components(), 0.0};
  }
  void tidy(GaussianMixture& density) const override { density.normalise(); }
  std::vector<double> times;
};

TrackerOptions options() {
  TrackerOptions o;
  o.model.pulse_rate_hz = 1.0 / kPeriod;
  return o;
}

class EmitterOriginTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sensor_ = conformance::load_sensor_plugin(
        std::filesystem::path(INFOSCHED_BUILTIN_PLUGIN_DIR) / "infosched_sensor_aoa.so", "aoa");
  }
  // A track born of m, at m's time.
  Track born_of(const EmitterOrigin& origin, const Measurement& m) const {
    Track t;
    t.density = sensor_->birth_density(m.value, m.pose, m.setting, BirthOptions{});
    t.time_s = m.time_s;
    t.emitter = origin.born(origin.read(m, *sensor_, 0.5, kBirthRate));
    return t;
  }
  std::shared_ptr<const SensorModel> sensor_;
};

TEST_F(EmitterOriginTest, OnTheFitATrackBornOfAFalseAlarmIsRunAgainFromItsFirstPulse) {
  const EmitterOrigin origin(options());
  RecordingFilter filter;
  TrackerCounts counts;
  // Born of a false alarm off the beam's time, then the pulses.
  Track track = born_of(origin, bearing_at(0, 0.02, 0.1));
  ASSERT_TRUE(track.emitter.early);
  const std::vector<Measurement> beam = pulses(5);
  std::size_t fitted_at = beam.size();
  for (std::size_t k = 0; k < beam.size() && fitted_at == beam.size(); ++k) {
    const EmitterOrigin::Reading r = origin.read(beam[k], *sensor_, 0.5, kBirthRate);
    EXPECT_EQ(origin.log_timing_factor(track, r), 0.0) << "no beam known yet, at pulse " << k;
    Track updated = track;
    updated.time_s = beam[k].time_s;
    origin.detected(track, updated, r, 0.0, filter, counts);
    if (updated.emitter.beam.locked()) fitted_at = k;
    if (fitted_at == beam.size()) {
      EXPECT_TRUE(filter.times.empty()) << "nothing is run again before the fit";
      ASSERT_TRUE(updated.emitter.early);
      EXPECT_EQ(updated.emitter.early->count, static_cast<int>(k) + 2);
    }
    track = std::move(updated);
  }
  ASSERT_LT(fitted_at, beam.size()) << "the beam is never fitted";
  EXPECT_EQ(counts.beams_fitted, 1);
  // Run again from the first pulse's birth: the filter takes the later
  // pulses up to the fit, and neither the false alarm nor the birth.
  std::vector<double> expected;
  for (std::size_t k = 1; k <= fitted_at; ++k) expected.push_back(beam[k].time_s);
  EXPECT_EQ(filter.times, expected);
  EXPECT_EQ(counts.taken_back, 1);
  EXPECT_FALSE(track.emitter.early) << "the track lets go of its early updates on the fit";
  // The beam now weighs the next bearings: one at the next pulse's time is
  // the emitter's more likely than Poisson arrivals say, one half a turn
  // later is not.
  const Measurement next = pulses(6).back();
  EXPECT_GT(origin.log_timing_factor(track, origin.read(next, *sensor_, 0.5, kBirthRate)), 0.0);
  Measurement late = next;
  late.time_s += 0.5 * kPeriod;
  EXPECT_LT(origin.log_timing_factor(track, origin.read(late, *sensor_, 0.5, kBirthRate)), std::log(0.1));
}

TEST_F(EmitterOriginTest, WithoutTakeBackTheBirthIsTheBeamsFirstBearingAndNothingIsKept) {
  TrackerOptions o = options();
  o.scan_timing.take_back = false;
  const EmitterOrigin origin(o);
  const Track track = born_of(origin, pulses(1).front());
  EXPECT_FALSE(track.emitter.early);
  EXPECT_EQ(track.emitter.beam.pending(), 1);
}

TEST_F(EmitterOriginTest, AFixedRateReceiversTimesSayNothingOfTheBeam) {
  TrackerOptions o = options();
  o.model.receiver_pulse_rate_hz = {{1.0}};  // platform 0 samples at 1 Hz
  const EmitterOrigin origin(o);
  RecordingFilter filter;
  TrackerCounts counts;
  Track track = born_of(origin, bearing_at(1, 0.5));
  const int pending = track.emitter.beam.pending();
  const EmitterOrigin::Reading fixed = origin.read(bearing_at(0, 1.0), *sensor_, 0.5, kBirthRate);
  EXPECT_FALSE(fixed.beam());
  Track updated = track;
  origin.detected(track, updated, fixed, -1.0, filter, counts);
  EXPECT_EQ(updated.emitter.beam.pending(), pending);
  EXPECT_EQ(origin.log_timing_factor(updated, fixed), 0.0);
  // It is still kept, to be run again on the fit.
  ASSERT_TRUE(updated.emitter.early);
  EXPECT_EQ(updated.emitter.early->count, 2);
  EXPECT_FALSE(updated.emitter.early->beam_reading);
  EXPECT_EQ(updated.emitter.early->pulse_rate_hz, 1.0);
}

TEST_F(EmitterOriginTest, ATentativeTrackTakesTheBeamOfItsUpdateOnlyIfItMoreLikelyProducedTheMeasurement) {
  const EmitterOrigin origin(options());
  RecordingFilter filter;
  TrackerCounts counts;
  const std::vector<Measurement> beam = pulses(1);
  const Track prior = born_of(origin, beam[0]);
  const EmitterOrigin::Reading r = origin.read(beam[1], *sensor_, 0.5, kBirthRate);
  Track detection = prior;
  origin.detected(prior, detection, r, -2.0, filter, counts);
  ASSERT_EQ(detection.emitter.beam.pending(), prior.emitter.beam.pending() + 1);
  for (const double p : {0.3, 0.7}) {
    Track out = prior;
    origin.absorbed(prior, detection, out, r, p, 0.2, -2.0, filter, counts);
    EXPECT_EQ(out.emitter.beam.pending(), (p >= 0.5 ? detection : prior).emitter.beam.pending()) << p;
    // Kept with its share whatever p.
    ASSERT_TRUE(out.emitter.early) << p;
    EXPECT_EQ(out.emitter.early->count, 2) << p;
    EXPECT_EQ(out.emitter.early->share, 0.2) << p;
    EXPECT_EQ(out.emitter.early->log_position, -2.0) << p;
  }
}

}  // namespace
}  // namespace infosched
