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

}  // namespace
}  // namespace infosched
