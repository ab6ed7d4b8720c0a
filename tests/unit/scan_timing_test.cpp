// A track learns its emitter's beam from the bearings it takes
// (tracking/scan_timing.hpp): the fit against a Monte Carlo of noisy
// bearings, its refusal where one receiver cannot tell the rate from its
// multiples, the timing factor against a numerical integral over the scan,
// the Kalman update and forgetting, a false alarm left out of the fit, one
// of two close emitters fitted from its own pulses, and the gate a bearing
// follows the beam within.

#include "infosched/tracking/scan_timing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/LU>

#include "infosched/math/angles.hpp"
#include "infosched/math/random.hpp"

namespace infosched {
namespace {

constexpr double kSigma = 0.0175;  // 1 degree

// The bearings a beam of angle `phase` at t = 0 and period `period` gives at
// receivers that lie at angles `directions` from a target at rest, over
// `scans` scans, oldest first: at each the beam's angle, with noise.
std::vector<BeamObservation> pulses(double phase, double period, const std::vector<double>& directions, int scans,
                                    RandomGenerator& rng) {
  const double rate = 2.0 * kPi / period;
  std::vector<BeamObservation> out;
  for (int scan = 0; scan < scans; ++scan) {
    for (double d : directions) {
      const double t = (std::fmod(d - phase + 4.0 * kPi, 2.0 * kPi) + 2.0 * kPi * scan) / rate;
      out.push_back({t, wrap_angle(d + kSigma * standard_normal(rng)), kSigma * kSigma});
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  return out;
}

TEST(ScanTiming, FitRecoversTheBeamWithACovarianceThatHoldsItsError) {
  // Three receivers 100 degrees apart, two scans of a 2 s beam, periods
  // allowed from 1.33 s to 3 s; 400 trials. The fit's squared error in its
  // own covariance is chi-square with 2 degrees of freedom: mean 2, and its
  // mean over 400 trials within 2 +- 0.4 (about 6 standard errors).
  RandomGenerator rng(11);
  const double period = 2.0, rate = kPi;
  int locked = 0;
  double nees = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    const double phase = 2.0 * kPi * uniform01(rng);
    const auto o = pulses(phase, period, {0.3, 2.0, 3.7}, 2, rng);
    const auto beam = fit_beam(o.data(), static_cast<int>(o.size()), 2.0 * kPi / 3.0, 2.0 * kPi / 1.33, 25.0);
    if (!beam) continue;
    ++locked;
    ASSERT_TRUE(beam->locked());
    EXPECT_DOUBLE_EQ(beam->time_s(), o.back().time_s);
    const Vector2 error(wrap_angle(beam->angle() - (phase + rate * beam->time_s())), beam->rate() - rate);
    nees += error.dot(beam->covariance().inverse() * error);
  }
  EXPECT_GE(locked, 396);  // 99%: the chi-square test at 0.999 refuses about 1 in 1000
  nees /= locked;
  EXPECT_NEAR(nees, 2.0, 0.4);
}

TEST(ScanTiming, OneReceiverCannotTellTheRateFromItsMultiples) {
  // Its pulses every 2 s fit a 1 s beam as well. Allowed periods 0.9-4.5 s
  // hold both: no beam. Allowed 1.5-3 s hold only 2 s: that beam.
  RandomGenerator rng(3);
  const auto o = pulses(0.4, 2.0, {1.0}, 6, rng);
  const int n = static_cast<int>(o.size());
  EXPECT_FALSE(fit_beam(o.data(), n, 2.0 * kPi / 4.5, 2.0 * kPi / 0.9, 25.0));
  const auto narrow = fit_beam(o.data(), n, 2.0 * kPi / 3.0, 2.0 * kPi / 1.5, 25.0);
  ASSERT_TRUE(narrow);
  EXPECT_NEAR(narrow->rate(), kPi, 4.0 * std::sqrt(narrow->covariance()(1, 1)));
  // Two receivers at other angles tell them apart.
  const auto two = pulses(0.4, 2.0, {1.0, 2.5}, 4, rng);
  EXPECT_TRUE(fit_beam(two.data(), static_cast<int>(two.size()), 2.0 * kPi / 4.5, 2.0 * kPi / 0.9, 25.0));
}

TEST(ScanTiming, NoFitFromBearingsWithinOneScan) {
  RandomGenerator rng(5);
  const auto o = pulses(0.4, 2.0, {0.3, 1.0, 2.0, 3.0}, 1, rng);
  EXPECT_FALSE(fit_beam(o.data(), static_cast<int>(o.size()), 2.0 * kPi / 3.0, 2.0 * kPi / 1.33, 25.0));
}

TEST(ScanTiming, TimingFactorAveragesToOneOverAScanAndPeaksOnTheBeam) {
  // A beam known to 0.02 rad in angle. For a bearing
  // at a fixed angle, the factor over its arrival time across one scan
  // (midpoint rule, 20000 points) averages to 1: the timing redistributes
  // the pulse rate over the scan, it adds none.
  // (Exactly so for a known rate; an uncertain one widens the peak across
  // the scan.)
  Matrix2 p;
  p << 4e-4, 1e-5, 1e-5, 4e-6;
  const BeamEstimate beam = BeamEstimate::known(10.0, 0.5, kPi, p);
  Matrix2 known_rate;
  known_rate << 4e-4, 0.0, 0.0, 0.0;
  const BeamEstimate sharp = BeamEstimate::known(10.0, 0.5, kPi, known_rate);
  const double share = 0.01;
  for (double angle : {-2.0, 0.5, 3.0}) {
    double mean = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double t = 12.0 + 2.0 * (i + 0.5) / n;
      mean += std::exp(sharp.log_timing_factor({t, angle, kSigma * kSigma}, share)) / n;
    }
    EXPECT_NEAR(mean, 1.0, 1e-6) << angle;
  }
  // On the beam at t = 12 (angle 0.5 + 2 pi): (1 - share) 2 pi N(0; s^2) + share.
  const double s2 = p(0, 0) + 4.0 * p(0, 1) + 4.0 * p(1, 1) + kSigma * kSigma;
  const double peak = (1.0 - share) * 2.0 * kPi / std::sqrt(2.0 * kPi * s2) + share;
  EXPECT_NEAR(std::exp(beam.log_timing_factor({12.0, 0.5, kSigma * kSigma}, share)), peak, 1e-9 * peak);
  // Half a scan off: the outlier share alone.
  EXPECT_NEAR(std::exp(beam.log_timing_factor({13.0, 0.5, kSigma * kSigma}, share)), share, 1e-6);
  // Not yet known: no factor.
  EXPECT_EQ(BeamEstimate{}.log_timing_factor({13.0, 0.5, kSigma * kSigma}, share), 0.0);
}

TEST(ScanTiming, KnownBeamTakesBearingsOnItAndForgetsAfterThreeOffIt) {
  Matrix2 p;
  p << 1e-3, 0.0, 0.0, 1e-5;
  const BeamEstimate beam = BeamEstimate::known(0.0, 0.0, kPi, p);
  const ScanTimingOptions options;
  const double lo = 2.0 * kPi / 3.0, hi = 2.0 * kPi / 1.33;
  // On the beam, 1 s on (angle pi): a Kalman update, by hand.
  const BeamObservation on{1.0, wrap_angle(kPi + 0.01), kSigma * kSigma};
  const BeamEstimate after = beam.observed(on, lo, hi, options);
  const double pa = p(0, 0) + p(1, 1), s = pa + on.variance;
  EXPECT_NEAR(after.time_s(), 1.0, 0.0);
  EXPECT_NEAR(after.covariance()(0, 0), pa - pa * pa / s, 1e-12);
  EXPECT_NEAR(after.covariance()(1, 1), p(1, 1) - p(1, 1) * p(1, 1) / s, 1e-12);
  EXPECT_NEAR(wrap_angle(after.angle() - kPi), 0.01 * pa / s, 1e-12);
  EXPECT_NEAR(after.rate(), kPi + 0.01 * p(1, 1) / s, 1e-12);
  // Three bearings a radian off: the first two change nothing, the third
  // forgets the beam and keeps itself as the first of a new fit.
  BeamEstimate b = after;
  for (int k = 0; k < 3; ++k) {
    b = b.observed({2.0 + k, wrap_angle(1.0 + kPi * (2.0 + k)), kSigma * kSigma}, lo, hi, options);
    if (k < 2) {
      EXPECT_TRUE(b.locked());
      EXPECT_EQ(b.time_s(), 1.0);
    }
  }
  EXPECT_FALSE(b.locked());
  EXPECT_EQ(b.pending(), 1);
}

TEST(ScanTiming, OneFalseAlarmAmongTheBearingsIsLeftOut) {
  // Seven bearings on the beam (three receivers, from three scans) and one
  // false alarm among them: no fit of all eight; taken one at a time with
  // lock_after 7, the beam is fitted without it.
  RandomGenerator rng(7);
  auto o = pulses(1.1, 2.0, {0.3, 2.0, 3.7}, 3, rng);
  o.resize(7);
  // Between the second and third, a radian off where the beam points then.
  const double t_false = (o[1].time_s + o[2].time_s) / 2.0;
  o.insert(o.begin() + 2, BeamObservation{t_false, wrap_angle(1.1 + kPi * t_false + 1.0), kSigma * kSigma});
  const double lo = 2.0 * kPi / 3.0, hi = 2.0 * kPi / 1.33;
  ASSERT_FALSE(fit_beam(o.data(), static_cast<int>(o.size()), lo, hi, 25.0));
  ScanTimingOptions options;
  options.lock_after = 7;
  BeamEstimate b;
  for (std::size_t k = 0; k < o.size(); ++k) {
    b = b.observed(o[k], lo, hi, options);
    EXPECT_EQ(b.locked(), k + 1 == o.size()) << k;
  }
  ASSERT_TRUE(b.locked());
  EXPECT_NEAR(b.rate(), kPi, 4.0 * std::sqrt(b.covariance()(1, 1)));
  EXPECT_NEAR(wrap_angle(b.angle() - (1.1 + kPi * b.time_s())), 0.0, 4.0 * std::sqrt(b.covariance()(0, 0)));
}

TEST(ScanTiming, OneOfTwoCloseEmittersIsFittedFromItsOwnPulses) {
  // Two emitters at one place (2 s and 2.5 s beams) heard at two receivers,
  // whose pulses a track takes before either beam is known, as side by side
  // targets give: among the 8 kept bearings about half are the other
  // emitter's. Leaving out one
  // finds no beam; leaving out up to 3 fits the emitter with 5 of them,
  // whose beam then follows its own pulses and refuses the other's.
  RandomGenerator rng(13);
  const std::vector<double> directions{0.3, 2.0};
  const auto a = pulses(1.1, 2.0, directions, 10, rng);
  const auto b = pulses(0.2, 2.5, directions, 8, rng);
  std::vector<BeamObservation> both(a);
  both.insert(both.end(), b.begin(), b.end());
  std::sort(both.begin(), both.end(), [](const auto& x, const auto& y) { return x.time_s < y.time_s; });
  const double lo = 2.0 * kPi / 3.0, hi = 2.0 * kPi / 1.33;
  for (const int may_leave_out : {1, 3}) {
    ScanTimingOptions options;
    options.fit_may_leave_out = may_leave_out;
    BeamEstimate beam;
    std::size_t k = 0;
    for (; k < both.size() && !beam.locked(); ++k) beam = beam.observed(both[k], lo, hi, options);
    if (may_leave_out == 1) {
      EXPECT_FALSE(beam.locked()) << "locked at bearing " << k << " of " << both.size();
      continue;
    }
    ASSERT_TRUE(beam.locked()) << "no beam from " << both.size() << " bearings";
    const double rate_std = std::sqrt(beam.covariance()(1, 1)), angle_std = std::sqrt(beam.covariance()(0, 0));
    const bool is_a = std::abs(beam.rate() - kPi) < 4.0 * rate_std;
    const double rate = is_a ? kPi : 2.0 * kPi / 2.5, phase = is_a ? 1.1 : 0.2;
    EXPECT_NEAR(beam.rate(), rate, 4.0 * rate_std);
    EXPECT_NEAR(wrap_angle(beam.angle() - (phase + rate * beam.time_s())), 0.0, 4.0 * angle_std);
    // Each later pulse is judged by the beam: its own emitter's follow it,
    // nearly all of the other's do not.
    int own = 0, own_follow = 0, other = 0, other_follow = 0;
    for (; k < both.size(); ++k) {
      const bool from_a = std::find_if(a.begin(), a.end(), [&](const BeamObservation& o) {
                            return o.time_s == both[k].time_s;
                          }) != a.end();
      const bool follows = beam.follows(both[k]);
      if (from_a == is_a) {
        ++own;
        own_follow += follows;
      } else {
        ++other;
        other_follow += follows;
      }
      beam = beam.observed(both[k], lo, hi, options);
    }
    ASSERT_GT(own, 3);
    EXPECT_EQ(own_follow, own);
    EXPECT_LE(other_follow, other / 4);
  }
}

TEST(ScanTiming, ABearingFollowsTheBeamWithinFourStdAtItsTimeBeforeOrAfter) {
  // A beam known at t = 10 s with its angle's and rate's covariance: at
  // t = 10 + dt the beam's std is sqrt(P00 + 2 dt P01 + dt^2 P11 + s^2)
  // (the rate carries it back as well as forward).
  Matrix2 p;
  p << 4e-4, -1e-4, -1e-4, 1e-4;
  const BeamEstimate beam = BeamEstimate::known(10.0, 0.5, kPi, p);
  for (const double dt : {-6.0, -1.0, 0.0, 2.5}) {
    const double t = 10.0 + dt;
    const double std = std::sqrt(p(0, 0) + 2.0 * dt * p(0, 1) + dt * dt * p(1, 1) + kSigma * kSigma);
    const double on = 0.5 + kPi * dt;
    EXPECT_TRUE(beam.follows({t, wrap_angle(on + 3.9 * std), kSigma * kSigma})) << dt;
    EXPECT_TRUE(beam.follows({t, wrap_angle(on - 3.9 * std), kSigma * kSigma})) << dt;
    EXPECT_FALSE(beam.follows({t, wrap_angle(on + 4.1 * std), kSigma * kSigma})) << dt;
    EXPECT_FALSE(beam.follows({t, wrap_angle(on - 4.1 * std), kSigma * kSigma})) << dt;
  }
  EXPECT_FALSE(BeamEstimate{}.follows({0.0, 0.0, kSigma * kSigma}));  // no beam known
}

}  // namespace
}  // namespace infosched
