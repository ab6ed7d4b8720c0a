#include "infosched/sensing/emitter_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "infosched/math/angles.hpp"

namespace infosched {
namespace {

TEST(EmitterScan, StaticReceiverGetsOnePulsePerScan) {
  const EmitterScan scan(0.3, 2.0);
  const auto bearing = [](double) { return 1.0; };
  double t = scan.next_pulse(0.0, bearing);
  EXPECT_NEAR(t, (1.0 - 0.3) / kPi, 1e-12);
  for (int k = 0; k < 5; ++k) {
    const double next = scan.next_pulse(t + 0.5, bearing);
    EXPECT_NEAR(next - t, 2.0, 1e-9);
    t = next;
  }
}

TEST(EmitterScan, MovingGeometryPulseIsWhereTheBeamMeetsTheReceiver) {
  const EmitterScan scan(2.0, 2.0);
  // The bearing turns at 0.3 rad/s and crosses +-pi.
  const auto bearing = [](double t) { return wrap_angle(3.0 + 0.3 * t); };
  double t = 0.0;
  for (int k = 0; k < 10; ++k) {
    const double next = scan.next_pulse(k == 0 ? 0.0 : t + 0.5, bearing);
    EXPECT_GT(next, t);
    EXPECT_NEAR(std::cos(scan.beam_angle(next) - bearing(next)), 1.0, 1e-12);
    // The beam turns at pi rad/s, the bearing follows at 0.3 rad/s.
    if (k > 0) {
      EXPECT_NEAR(next - t, 2.0 * kPi / (kPi - 0.3), 1e-6);
    }
    t = next;
  }
}


// A receiver a few metres from the emitter, passing it fast: its bearing turns
// faster than the beam for a while. Every pulse found is where the beam
// points at it, and none is skipped: between two pulses found, a dense scan
// of the beam's lead over the bearing crosses no multiple of 2 pi.
TEST(EmitterScan, ReceiverPassingCloseGetsEveryPulseWhereTheBeamMeetsIt) {
  // The phase puts three pulses within 0.9 s of closest approach, the middle one
  // met backwards.
  const EmitterScan scan(-0.5 * kPi + 0.2, 2.0);
  // The target at the origin; the receiver flies past at 30 m/s, 3 m off,
  // turning about it the way the beam turns, up to 10 rad/s against its pi.
  const auto bearing = [](double t) { return std::atan2(3.0, -30.0 * (t - 5.0)); };
  const auto lead = [&](double t) { return scan.beam_angle(t) - bearing(t); };
  double t = 0.0;
  int pulses = 0;
  bool fast_seen = false;
  while (true) {
    const double next = scan.next_pulse(pulses == 0 ? 0.0 : t + 1e-6, bearing);
    ASSERT_TRUE(std::isfinite(next));
    ASSERT_GT(next, t);
    if (next > 10.0) break;
    EXPECT_NEAR(wrap_angle(lead(next)), 0.0, 1e-9) << "pulse at " << next;
    // No crossing strictly between t and next (sampled every 0.1 ms).
    if (pulses > 0) {
      const double band = std::floor(lead(t + 1e-5) / (2.0 * kPi));
      for (double s = t + 1e-5; s < next - 1e-5; s += 1e-4) {
        ASSERT_EQ(std::floor(lead(s) / (2.0 * kPi)), band) << "a pulse at " << s << " between " << t << " and " << next;
      }
    }
    // The bearing turns at 30 / 3 = 10 rad/s at closest approach.
    if (std::abs(next - 5.0) < 0.2) fast_seen = true;
    t = next;
    ++pulses;
  }
  EXPECT_TRUE(fast_seen);
  EXPECT_EQ(pulses, 7);  // by a dense scan of the lead: 0.44, 2.45, 4.50, 5.03, 5.35, 7.42, 9.43 s
}

}  // namespace
}  // namespace infosched
