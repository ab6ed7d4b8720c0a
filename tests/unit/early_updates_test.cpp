// A track's early updates (tracking/early_updates.hpp): a chain the versions
// of a track share, each adding one link, dropped past kMaxKept.

#include "infosched/tracking/early_updates.hpp"

#include <gtest/gtest.h>

#include "support/bearing_sensor.hpp"

namespace infosched {
namespace {

EarlyUpdate at(double t, const SensorModel& sensor, double false_alarm_rate_hz, double share, double log_position) {
  EarlyUpdate e;
  e.measurement.time_s = t;
  e.measurement.value = MeasurementVector::Constant(1, 0.1 * t);
  e.sensor = &sensor;
  e.false_alarm_rate_hz = false_alarm_rate_hz;
  e.share = share;
  e.log_position = log_position;
  e.count = 7;  // set by appended()
  return e;
}

TEST(EarlyUpdates, EachVersionAddsOneLinkToTheChainItShares) {
  const test::BearingSensor sensor(0.01, 1.0, true);
  const EarlyUpdates birth = appended(nullptr, at(0.0, sensor, 0.5, 1.0, 0.0));
  const EarlyUpdates a = appended(birth, at(1.0, sensor, 0.5, 0.3, -2.0));
  const EarlyUpdates b = appended(birth, at(1.5, sensor, 0.2, 1.0, -1.0));  // another version
  ASSERT_TRUE(birth && a && b);
  EXPECT_EQ(birth->count, 1);
  EXPECT_EQ(birth->previous, nullptr);
  EXPECT_EQ(a->count, 2);
  EXPECT_EQ(a->previous, birth);
  EXPECT_EQ(b->previous, birth);
  EXPECT_EQ(a->measurement.time_s, 1.0);
  EXPECT_EQ(a->sensor, &sensor);
  EXPECT_EQ(a->share, 0.3);
  EXPECT_EQ(a->log_position, -2.0);
  EXPECT_EQ(b->false_alarm_rate_hz, 0.2);
}

TEST(EarlyUpdates, AChainLongerThanKeptIsDropped) {
  const test::BearingSensor sensor(0.01, 1.0, true);
  EarlyUpdates chain;
  for (int k = 0; k < EarlyUpdate::kMaxKept; ++k) {
    chain = appended(chain, at(k, sensor, 0.5, 1.0, 0.0));
    ASSERT_TRUE(chain);
    EXPECT_EQ(chain->count, k + 1);
  }
  EXPECT_EQ(appended(chain, at(100.0, sensor, 0.5, 1.0, 0.0)), nullptr);
}

}  // namespace
}  // namespace infosched
