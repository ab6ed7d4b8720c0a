// The tracker weighs where a bearing came from by its arrival time against
// the beam its track has learnt (TrackerOptions::scan_timing): the odds of
// the track against a false alarm are those without timing times the timing
// factor, computed here from the wrapped normal by hand; the state is updated
// from the bearing alone; and receivers whose timing says nothing of the beam
// (fixed-rate) or sensors that declare no bearing are left as they were.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "infosched/conformance/load_plugin.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "support/bearing_sensor.hpp"
#include "support/gaussian_track.hpp"
#include "support/known_targets.hpp"

namespace infosched {
namespace {

constexpr double kSigma = 0.0175;
constexpr double kPhase = 1.1, kPeriod = 2.0, kRate = 2.0 * kPi / kPeriod;
// Directions from the target (at the origin, at rest) to the three receivers.
constexpr double kDirections[3] = {0.3, 2.0, 3.7};

Vector2 receiver(int j) { return 1000.0 * Vector2(std::cos(kDirections[j]), std::sin(kDirections[j])); }

// A bearing from receiver j at time t, `off` radians from the true one.
Measurement bearing_at(int j, double t, double off = 0.0) {
  Measurement m;
  m.time_s = t;
  m.platform = j;
  m.sensor = 0;
  m.pose.position = receiver(j);
  m.pose.time_s = t;
  m.value = MeasurementVector::Constant(1, wrap_angle(kDirections[j] + kPi + off));
  return m;
}

// The one known target (its beam's period the tracker's 1 / 0.5 Hz), every
// hypothesis kept, each association a hypothesis (so the odds can be read
// off two of them).
TrackerOptions options(bool timing) {
  TrackerOptions o =
      test_support::known_targets(AssociationUpdate::kBranch, {test_support::gaussian_track(0, 5.0, -3.0, 20.0)->density});
  o.model.process_noise_q = 0.01;
  o.association.gate_margin = 0.0;
  o.scan_timing.enabled = timing;
  return o;
}

// Three scans of the beam's pulses at the three receivers, told the
// receivers' false-alarm rate (none: one hypothesis throughout). Returns the
// time of the last pulse.
double feed_pulses(MultiBernoulliMixtureTracker& tracker, const SensorModel& sensor, double false_alarm_rate_hz = 0.0) {
  std::vector<std::pair<double, int>> pulses;
  for (int scan = 0; scan < 3; ++scan) {
    for (int j = 0; j < 3; ++j) {
      pulses.emplace_back((std::fmod(kDirections[j] - kPhase + 4.0 * kPi, 2.0 * kPi) + 2.0 * kPi * scan) / kRate, j);
    }
  }
  std::sort(pulses.begin(), pulses.end());
  for (const auto& [t, j] : pulses) tracker.update(bearing_at(j, t), sensor, false_alarm_rate_hz);
  return pulses.back().first;
}

// The odds that the last measurement came from the track, against a false
// alarm: the two hypotheses' weights.
double odds_of_track(const MultiBernoulliMixtureTracker& tracker) {
  EXPECT_EQ(tracker.hypotheses().size(), 2u);
  double with = 0.0, without = 0.0;
  for (const auto& h : tracker.hypotheses()) {
    (h.tracks[0]->last_update_s == tracker.time_s() ? with : without) = std::exp(h.log_weight);
  }
  return with / without;
}

// (1 - share) 2 pi N_wrapped(r; 0, s^2) + share, by the sum over turns.
double timing_factor_by_hand(const BeamEstimate& beam, double t, double angle, double share) {
  const double dt = t - beam.time_s();
  const Matrix2& p = beam.covariance();
  const double s2 = p(0, 0) + 2.0 * dt * p(0, 1) + dt * dt * p(1, 1) + kSigma * kSigma;
  const double r = wrap_angle(angle - beam.angle() - beam.rate() * dt);
  double density = 0.0;
  for (int k = -5; k <= 5; ++k) {
    const double u = r + 2.0 * kPi * k;
    density += std::exp(-0.5 * u * u / s2) / std::sqrt(2.0 * kPi * s2);
  }
  return (1.0 - share) * 2.0 * kPi * density + share;
}

TEST(ScanTimingTracker, OddsOfTheTrackAreThoseWithoutTimingTimesTheTimingFactor) {
  const test::BearingSensor sensor(kSigma, 1.0, /*declares_geometry=*/true);
  for (const double when : {0.0, 0.25, 0.5}) {  // on the beam, a quarter and half a scan later
    MultiBernoulliMixtureTracker timed(options(true)), plain(options(false));
    const double last = feed_pulses(timed, sensor);
    feed_pulses(plain, sensor);
    const BeamEstimate beam = timed.hypotheses()[0].tracks[0]->emitter.beam;
    ASSERT_TRUE(beam.locked());
    EXPECT_NEAR(beam.rate(), kRate, 1e-3);
    ASSERT_FALSE(plain.hypotheses()[0].tracks[0]->emitter.beam.locked());
    // The next pulse at receiver 0, `when` scans late, bearing on the target.
    const double t = last + std::fmod(kDirections[0] - kPhase - kRate * last + 8.0 * kPi, 2.0 * kPi) / kRate +
                     when * kPeriod + 0.002;
    const Measurement m = bearing_at(0, t);
    timed.update(m, sensor, 0.5);
    plain.update(m, sensor, 0.5);
    const double factor = timing_factor_by_hand(beam, t, wrap_angle(m.value[0] - kPi), 0.01);
    EXPECT_NEAR(odds_of_track(timed) / odds_of_track(plain), factor, 1e-9 * factor) << when;
    if (when == 0.0) {
      EXPECT_GT(factor, 100.0);
    }
    if (when == 0.5) {
      EXPECT_LT(factor, 0.02);
    }
    // The state is the bearing's update alone: the same track with or without timing.
    for (const auto& h : timed.hypotheses()) {
      const auto& track = *h.tracks[0];
      for (const auto& g : plain.hypotheses()) {
        if (g.tracks[0]->last_update_s != track.last_update_s) continue;
        EXPECT_LT((track.density.mean() - g.tracks[0]->density.mean()).norm(), 1e-9);
      }
    }
  }
}

TEST(ScanTimingTracker, ATrackTakingBearingsAsMixturesKeepsItsBeam) {
  // With false alarms each bearing is taken as the mixture of the track's
  // update and itself (uncontested_update: marginal; nothing dropped as
  // certain with the hypothesis ratio at 0): one hypothesis, whose track
  // holds the beam its updates learnt.
  const test::BearingSensor sensor(kSigma, 1.0, true);
  TrackerOptions o = options(true);
  o.association.uncontested = AssociationUpdate::kMarginal;
  MultiBernoulliMixtureTracker tracker(o);
  feed_pulses(tracker, sensor, 0.5);
  ASSERT_EQ(tracker.hypotheses().size(), 1u);
  EXPECT_GT(tracker.counts().uncontested_mixtures, 0);
  const BeamEstimate& beam = tracker.hypotheses()[0].tracks[0]->emitter.beam;
  ASSERT_TRUE(beam.locked());
  EXPECT_NEAR(beam.rate(), kRate, 1e-3);
}

TEST(ScanTimingTracker, ATrackStartedByABearingKeepsItForTheTakeBackOrElseForItsBeam) {
  // The built-in aoa sensor (the test double starts no tracks).
  const auto sensor = conformance::load_sensor_plugin(
      std::filesystem::path(INFOSCHED_BUILTIN_PLUGIN_DIR) / "infosched_sensor_aoa.so", "aoa");
  for (const bool take_back : {true, false}) {
    TrackerOptions o;  // birth on, no initial tracks
    o.model.pulse_rate_hz = 1.0 / kPeriod;
    o.scan_timing.take_back = take_back;
    MultiBernoulliMixtureTracker tracker(o);
    tracker.update(bearing_at(0, 0.3), *sensor, 0.5);
    ASSERT_EQ(tracker.hypotheses().size(), 1u);
    ASSERT_EQ(tracker.hypotheses()[0].tracks.size(), 1u);
    const Track& track = *tracker.hypotheses()[0].tracks[0];
    // Kept to be tested against the beam once fitted (early_updates.hpp),
    // the birth does not shape the fit; without the take-back it does.
    EXPECT_EQ(track.emitter.beam.pending(), take_back ? 0 : 1);
    EXPECT_EQ(track.emitter.early != nullptr, take_back);
    if (take_back) {
      EXPECT_EQ(track.emitter.early->measurement.time_s, 0.3);
    }
  }
}

TEST(ScanTimingTracker, NoTimingAtAFixedRateReceiverNorForASensorDeclaringNoBearing) {
  const test::BearingSensor declared(kSigma, 1.0, true), undeclared(kSigma, 1.0, false);
  // Fixed-rate receivers: their sampling times say nothing of the beam.
  TrackerOptions fixed = options(true);
  fixed.model.receiver_pulse_rate_hz = {{1.0}, {1.0}, {1.0}};
  MultiBernoulliMixtureTracker sampled(fixed);
  feed_pulses(sampled, declared);
  EXPECT_FALSE(sampled.hypotheses()[0].tracks[0]->emitter.beam.locked());
  EXPECT_EQ(sampled.hypotheses()[0].tracks[0]->emitter.beam.pending(), 0);
  MultiBernoulliMixtureTracker blind(options(true));
  feed_pulses(blind, undeclared);
  EXPECT_EQ(blind.hypotheses()[0].tracks[0]->emitter.beam.pending(), 0);
}

}  // namespace
}  // namespace infosched
