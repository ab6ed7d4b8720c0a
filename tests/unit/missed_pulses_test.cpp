// Pulses a track should have been heard at (tracking/missed_pulses.hpp): the
// silent interval with pulses at known times against a fine-step discrete
// Bernoulli filter and a hand case; each pulse judged once, when it is due,
// and not if the track took it; and, in the tracker, a track whose emitter
// falls silent losing its existence at the pace of the pulses it misses
// while one that hears every pulse keeps it.

#include "infosched/tracking/missed_pulses.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "infosched/math/angles.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "infosched/tracking/silent_interval.hpp"
#include "support/beam_pulses.hpp"
#include "support/bearing_sensor.hpp"
#include "support/gaussian_track.hpp"
#include "support/known_targets.hpp"

namespace infosched {
namespace {

TEST(SilentInterval, WithPulsesMatchesAFineStepDiscreteBernoulliFilter) {
  // Two components: Poisson rates 0.3 and 1.2 Hz besides their own pulses.
  const double r0 = 0.8, mu = 0.2, tau = 3.0;
  const std::vector<double> w0{0.35, 0.65};
  const std::vector<std::vector<MissedPulse>> pulses{{{0.4, 0.9}, {1.7, 0.6}, {2.9, 0.95}}, {{1.1, 0.7}}};
  const std::vector<ComponentSilence> silence{{0.3, pulses[0]}, {1.2, pulses[1]}};
  std::vector<double> posterior(2);
  const SilentIntervalResult closed = silent_interval(r0, mu, w0, silence, tau, posterior);

  const int steps = 300000;
  const double dt = tau / steps;
  double r = r0, log_l = 0.0;
  std::vector<double> w = w0;
  for (int k = 0; k < steps; ++k) {
    const double start = k * dt, end = start + dt;
    const double predicted = r * std::exp(-mu * dt);
    std::vector<double> miss(2);
    double detected = 0.0;
    for (int a = 0; a < 2; ++a) {
      miss[a] = 1.0 - silence[a].detection_rate_hz * dt;
      for (const MissedPulse& p : pulses[a]) {
        if (p.offset_s >= start && p.offset_s < end) miss[a] *= 1.0 - p.detection_probability;
      }
      detected += w[a] * (1.0 - miss[a]);
    }
    const double no_detection = 1.0 - predicted * detected;
    log_l += std::log(no_detection);
    r = predicted * (1.0 - detected) / no_detection;
    double total = 0.0;
    for (int a = 0; a < 2; ++a) total += (w[a] *= miss[a]);
    for (auto& x : w) x /= total;
  }
  // First-order discretisation: errors of order mu dt, Lambda dt = 1e-5.
  EXPECT_NEAR(closed.existence, r, 1e-4);
  EXPECT_NEAR(closed.log_likelihood, log_l, 1e-4);
  EXPECT_NEAR(posterior[0], w[0], 1e-4);
  EXPECT_NEAR(posterior[1], w[1], 1e-4);

  // Without pulses it is the Poisson form.
  const std::vector<ComponentSilence> plain{{0.3, {}}, {1.2, {}}};
  std::vector<double> plain_posterior(2), rate_posterior(2);
  const SilentIntervalResult a = silent_interval(r0, mu, w0, plain, tau, plain_posterior);
  const SilentIntervalResult b = silent_interval(r0, mu, w0, std::vector<double>{0.3, 1.2}, tau, rate_posterior);
  EXPECT_EQ(a.existence, b.existence);
  EXPECT_EQ(a.log_likelihood, b.log_likelihood);
  EXPECT_EQ(plain_posterior, rate_posterior);
}

TEST(SilentInterval, OneMissedPulseOfAnImmortalTargetCostsOneMinusPd) {
  const std::vector<MissedPulse> pulse{{0.5, 0.9}};
  const std::vector<ComponentSilence> silence{{0.0, pulse}};
  std::vector<double> posterior(1);
  const SilentIntervalResult s = silent_interval(0.99, 0.0, std::vector<double>{1.0}, silence, 2.0, posterior);
  // alive and missed: 0.99 x 0.1; never existed: 0.01.
  EXPECT_NEAR(s.log_likelihood, std::log(0.099 + 0.01), 1e-15);
  EXPECT_NEAR(s.existence, 0.099 / 0.109, 1e-15);
}

// A beam known to 1e-4 rad, turning at pi rad/s, at angle 1.1 at t = 0; the
// target at rest at the origin, the receiver 1 km out along 0.3 rad: the
// pulses are at (wrap(0.3 - 1.1) + 2 pi n) / pi.
constexpr double kRate = kPi, kAngle = 1.1, kDirection = 0.3;
BeamEstimate sharp_beam() { return BeamEstimate::known(0.0, kAngle, kRate, Matrix2::Identity() * 1e-8); }
PlatformPose receiver_at(const Vector2& position, const Vector2& velocity = Vector2::Zero()) {
  PlatformPose pose;
  pose.position = position;
  pose.velocity = velocity;
  return pose;
}
const PlatformPose kReceiver = receiver_at(1000.0 * Vector2(std::cos(kDirection), std::sin(kDirection)));
// At rest at the origin, 1 m std in position (1e-3 rad at 1 km), velocity known.
GaussianComponent target_at_rest(double position_variance = 1.0) {
  GaussianComponent c;
  c.weight = 1.0;
  c.mean = StateVector::Zero();
  c.covariance = StateMatrix::Zero();
  c.covariance(kX, kX) = c.covariance(kY, kY) = position_variance;
  return c;
}
const GaussianComponent kTarget = target_at_rest();
double pulse_time(int n) { return (wrap_angle(kDirection - kAngle) + 2.0 * kPi * n) / kRate; }

TEST(MissedPulses, EachPulseIsJudgedOnceWhenItIsDue) {
  const BeamEstimate beam = sharp_beam();
  const TakenPulses none;
  // Intervals of uneven length that cover (0, 10]: every pulse due in it is
  // judged in exactly one, at its own time.
  const std::vector<double> cuts{0.0, 0.3, 0.31, 1.9, 2.6, 2.61, 4.2, 7.7, 7.71, 10.0};
  std::vector<double> judged;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    std::vector<MissedPulse> out;
    ASSERT_TRUE(missed_pulses(beam, kTarget, kReceiver, 0.0, 3, none, cuts[i], cuts[i + 1], 0.8, out));
    for (const MissedPulse& p : out) {
      EXPECT_EQ(p.detection_probability, 0.8);
      judged.push_back(cuts[i] + p.offset_s);
    }
  }
  std::vector<double> expected;
  for (int n = 0; pulse_time(n) < 10.0; ++n) {
    if (pulse_time(n) > 0.0) expected.push_back(pulse_time(n));
  }
  ASSERT_EQ(judged.size(), expected.size());
  for (std::size_t k = 0; k < judged.size(); ++k) EXPECT_NEAR(judged[k], expected[k], 1e-9);

  // A pulse not yet due (the interval ends at its time) is left to the next.
  std::vector<MissedPulse> out;
  ASSERT_TRUE(missed_pulses(beam, kTarget, kReceiver, 0.0, 3, none, 0.5, pulse_time(2), 0.8, out));
  ASSERT_EQ(out.size(), 1u);  // pulse 1 only
  EXPECT_NEAR(out[0].offset_s, pulse_time(1) - 0.5, 1e-12);
  // Taken from this platform at its time: not missed; from another: missed.
  TakenPulses taken;
  taken.add(3, pulse_time(1) + 1e-4);
  out.clear();
  ASSERT_TRUE(missed_pulses(beam, kTarget, kReceiver, 0.0, 3, taken, pulse_time(1), 3.0, 0.8, out));
  EXPECT_TRUE(out.empty());
  out.clear();
  ASSERT_TRUE(missed_pulses(beam, kTarget, kReceiver, 0.0, 4, taken, pulse_time(1), 3.0, 0.8, out));
  EXPECT_EQ(out.size(), 1u);
}

TEST(MissedPulses, TheLineIsTakenAtThePulsesOwnTime) {
  // A receiver about 300 m out, reported at 1.5 s, crossing the line at
  // 30 m/s, and a target moving at 30 m/s: the line turns at about 0.2
  // rad/s. Each pulse against the root of theta(t) = direction(t), found by
  // bisection on the exact geometry.
  PlatformPose receiver = receiver_at({300.0, 0.0}, {0.0, 30.0});
  receiver.time_s = 1.5;
  GaussianComponent target = target_at_rest();
  target.mean[kVx] = -20.0;
  target.mean[kVy] = 22.0;
  const auto mismatch = [&](double t) {
    const Vector2 d = receiver.position + receiver.velocity * (t - receiver.time_s) -
                      Vector2(target.mean[kVx] * t, target.mean[kVy] * t);
    return wrap_angle(kAngle + kRate * t - std::atan2(d.y(), d.x()));
  };
  std::vector<MissedPulse> out;
  ASSERT_TRUE(missed_pulses(sharp_beam(), target, receiver, 0.0, 0, TakenPulses{}, 0.0, 3.0, 0.8, out));
  std::vector<double> roots;
  for (double t = 0.0; t < 3.0; t += 1e-3) {
    if (mismatch(t) < 0.0 && mismatch(t + 1e-3) >= 0.0) {
      double lo = t, hi = t + 1e-3;
      for (int k = 0; k < 60; ++k) (mismatch(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
      roots.push_back(lo);
    }
  }
  ASSERT_EQ(out.size(), roots.size());
  ASSERT_GE(roots.size(), 1u);
  for (std::size_t k = 0; k < roots.size(); ++k) EXPECT_NEAR(out[k].offset_s, roots[k], 1e-6) << k;
}

TEST(MissedPulses, AVagueTimeOrABeamNotYetKnownLeavesThePoissonModel) {
  // Vague: the target's spread, the beam's rate, a receiver that may have
  // turned; unknown: no beam; none: the receiver at the target.
  std::vector<MissedPulse> out{{0.1, 0.5}};
  const TakenPulses none;
  // The target spread 500 m across the line at 1 km: 0.5 rad.
  EXPECT_FALSE(missed_pulses(sharp_beam(), target_at_rest(2.5e5), kReceiver, 0.0, 0, none, 0.0, 5.0, 0.8, out));
  // The beam's rate known to 0.05 rad/s: vague after a few seconds, the
  // pulses before then left out as well.
  Matrix2 loose = Matrix2::Identity() * 1e-8;
  loose(1, 1) = 0.0025;
  EXPECT_FALSE(missed_pulses(BeamEstimate::known(0.0, kAngle, kRate, loose), kTarget, kReceiver, 0.0, 0, none, 0.0,
                             20.0, 0.8, out));
  EXPECT_FALSE(missed_pulses(BeamEstimate{}, kTarget, kReceiver, 0.0, 0, none, 0.0, 5.0, 0.8, out));
  // A receiver whose velocity lately changed by 100 m/s, reported at 0 s:
  // 0.2 s on it may be 20 m from where it was heading (0.02 rad at 1 km), 3 s
  // on 300 m (0.3 rad).
  EXPECT_TRUE(missed_pulses(sharp_beam(), kTarget, kReceiver, 100.0, 0, none, 0.0, 0.4, 0.8, out));
  EXPECT_FALSE(missed_pulses(sharp_beam(), kTarget, kReceiver, 100.0, 0, none, 0.0, 6.0, 0.8, out));
  out.resize(1);
  EXPECT_FALSE(missed_pulses(sharp_beam(), kTarget, receiver_at(Vector2::Zero()), 0.0, 0, none, 0.0, 5.0, 0.8, out));
  EXPECT_EQ(out.size(), 1u);  // nothing appended
}

// The known target at the origin heard by the three receivers of
// beam_pulses.hpp with P_D 0.9, its existence readable down to 1e-9.
TrackerOptions silent_emitter_options(bool missed) {
  TrackerOptions o = test_support::known_targets(AssociationUpdate::kBranch,
                                                 {test_support::gaussian_track(0, 0.0, 0.0, 20.0)->density});
  o.model.process_noise_q = 0.01;
  o.association.gate_margin = 0.0;
  o.existence_report_threshold = 1e-9;
  o.budgets.existence_prune_threshold = 1e-12;
  o.scan_timing.missed_pulses = missed;
  return o;
}

double existence_at(const MultiBernoulliMixtureTracker& tracker, double t) {
  const auto estimates = tracker.estimates(t);
  EXPECT_EQ(estimates.size(), 1u);
  return estimates.empty() ? 0.0 : estimates[0].existence;
}

TEST(MissedPulses, ASilentEmitterLosesItsTrackAtThePaceOfItsPulses) {
  const test::BearingSensor sensor(0.0175, 0.9, /*declares_geometry=*/true);
  MultiBernoulliMixtureTracker timed(silent_emitter_options(true)), plain(silent_emitter_options(false));
  const std::vector<Measurement> pulses = test::beam_pulses(5);
  // Death at 1/300 s; a pulse off the fitted beam (outlier_share 0.01)
  // arrives as at the pulse rate: 0.01 x 0.5 Hz x 0.9 per receiver.
  const double mu = 1.0 / 300.0, h = mu + 3.0 * 0.01 * 0.5 * 0.9;
  int checked = 0;
  for (std::size_t k = 0; k < pulses.size(); ++k) {
    // Once the beam is known, the one that heard every pulse so far has
    // missed none just before the next: only its death and the off-beam
    // share have cost it anything.
    if (timed.hypotheses()[0].tracks[0]->emitter.beam.locked()) {
      const double gap = pulses[k].time_s - 1e-3 - pulses[k - 1].time_s;
      const double alive = std::exp(-h * gap), died = mu / h * -std::expm1(-h * gap);
      EXPECT_NEAR(existence_at(timed, pulses[k].time_s - 1e-3), alive / (alive + died), 1e-9) << k;
      ++checked;
    }
    timed.update(pulses[k], sensor, 0.0);
    plain.update(pulses[k], sensor, 0.0);
    // It keeps the pulse it took, so that no later interval counts it missed.
    EXPECT_TRUE(timed.hypotheses()[0].tracks[0]->emitter.taken.holds(pulses[k].platform, pulses[k].time_s, 0.0)) << k;
  }
  ASSERT_TRUE(timed.hypotheses()[0].tracks[0]->emitter.beam.locked());
  EXPECT_GE(checked, 8);
  // Silent from the last pulse: over one scan each receiver's pulse is due
  // and missed. By hand, death at 1/300 s.
  const double last = pulses.back().time_s, r0 = timed.hypotheses()[0].tracks[0]->existence;
  std::vector<double> due;
  for (int j = 0; j < 3; ++j) {
    double turn = std::fmod(test::kReceiverDirections[j] - test::kBeamPhase - test::kBeamRate * last, 2.0 * kPi);
    if (turn < 0.0) turn += 2.0 * kPi;
    if (turn < 1e-6 || turn > 2.0 * kPi - 1e-6) turn = 2.0 * kPi;  // the last pulse itself was taken
    due.push_back(turn / test::kBeamRate);
  }
  std::sort(due.begin(), due.end());
  // Each pulse on the beam is missed with 1 - 0.99 x 0.9.
  const double tau = test::kBeamPeriod + 0.05;
  double missed = 1.0, from = 0.0, died = 0.0;
  for (double s : due) {
    died += missed * mu / h * (std::exp(-h * from) - std::exp(-h * s));
    missed *= 1.0 - 0.99 * 0.9;
    from = s;
  }
  died += missed * mu / h * (std::exp(-h * from) - std::exp(-h * tau));
  const double alive = missed * std::exp(-h * tau);
  const double expected = r0 * alive / (r0 * alive + r0 * died + 1.0 - r0);
  // The beam's fit moves the pulse times by ~1e-3 s: mu x that in the deaths.
  EXPECT_NEAR(existence_at(timed, last + tau), expected, 1e-4 * expected);
  EXPECT_LT(existence_at(timed, last + tau), 0.5);
  // The Poisson model charges exp(-P_D) a scan per receiver: still reported.
  EXPECT_GT(existence_at(plain, last + tau), 0.9);
}

}  // namespace
}  // namespace infosched
