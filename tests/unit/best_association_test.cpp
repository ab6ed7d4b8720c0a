// What the most probable hypothesis made of a measurement (`infosched track
// --associations`): the track it updated, the track it started, or neither,
// on a hand case with a linear position sensor where each answer is clear.

#include <gtest/gtest.h>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/tracking/best_association.hpp"

namespace infosched {
namespace {

using conformance::LinearPositionSensor;

BestAssociation update(MultiBernoulliMixtureTracker& tracker, double t, double x, double y, double false_alarm_rate) {
  static const LinearPositionSensor sensor(10.0);
  Measurement m;
  m.time_s = t;
  m.value = MeasurementVector::Zero(2);
  m.value << x, y;
  const AssociationProbe probe(tracker);
  tracker.update(m, sensor, false_alarm_rate);
  return probe.after(tracker, t);
}

TEST(AssociationProbe, NamesTheTrackThatTookTheMeasurementOrTheOneItStarted) {
  TrackerOptions o;
  o.model.birth_rate_hz = 1.0;
  o.budgets.max_hypotheses = 50;
  MultiBernoulliMixtureTracker tracker(o);
  // No false alarms: the first measurement starts a track.
  const BestAssociation first = update(tracker, 0.0, 0.0, 0.0, 0.0);
  EXPECT_FALSE(first.track);
  ASSERT_TRUE(first.started);
  const int a = *first.started;
  // 5 m off, 1 s later: that track takes it.
  const BestAssociation second = update(tracker, 1.0, 5.0, 0.0, 0.0);
  ASSERT_TRUE(second.track);
  EXPECT_EQ(*second.track, a);
  EXPECT_FALSE(second.started);
  // 5 km off: a new track.
  const BestAssociation far = update(tracker, 2.0, 5000.0, 0.0, 0.0);
  EXPECT_FALSE(far.track);
  ASSERT_TRUE(far.started);
  EXPECT_NE(*far.started, a);
  // At the same time, next to the first track: the first track took it, and
  // the track the previous measurement started (updated at this time too) is
  // not named.
  const BestAssociation same_time = update(tracker, 2.0, 8.0, 0.0, 0.0);
  ASSERT_TRUE(same_time.track);
  EXPECT_EQ(*same_time.track, a);
  EXPECT_FALSE(same_time.started);
  // A new tracker, heavy clutter and a tiny birth rate: the measurement is a
  // false alarm, and the track it would start (existence 1e-7) is below the
  // prune threshold, so it starts none.
  MultiBernoulliMixtureTracker cluttered([] {
    TrackerOptions c;
    c.model.birth_rate_hz = 1e-6;
    return c;
  }());
  const BestAssociation clutter = update(cluttered, 0.0, 0.0, 0.0, 10.0);
  EXPECT_FALSE(clutter.track);
  EXPECT_FALSE(clutter.started);
}

}  // namespace
}  // namespace infosched
