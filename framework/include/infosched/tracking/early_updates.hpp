#pragma once
// The measurements a track took before its emitter's beam was known. Until
// then a false alarm inside the track's spread of bearings looks like the
// emitter's, and one taken in a track's first seconds (or the false alarm it
// was born from) can set its motion wrong for good: later bearings only
// refine it. Once the beam is fitted, the tracker runs the track again from
// these without the bearings that arrived when the beam was not pointing
// along them (MultiBernoulliMixtureTracker: "taken back").
//
// A chain shared between the versions of a track (each version adds one link
// and copies none), newest first.

#include <memory>

#include "infosched/sensing/measurement.hpp"

namespace infosched {

class SensorModel;

struct EarlyUpdate {
  static constexpr int kMaxKept = 32;  // a longer chain is dropped

  Measurement measurement;
  const SensorModel* sensor = nullptr;  // owned by the scenario, outlives the run
  // The share of the track's density that took it: 1 for the track's own
  // update, p / r' for a Bernoulli that took it with probability p.
  double share = 1.0;
  double false_alarm_rate_hz = 0.0;  // its receiver's, as the tracker was told
  // log sum_a w_a P_D,a N(z; ...) under the track when it took it (the
  // birth's: 0, unused).
  double log_position = 0.0;
  int count = 1;  // links up to this one (the birth's is 1)
  std::shared_ptr<const EarlyUpdate> previous;  // null at the track's birth
};

using EarlyUpdates = std::shared_ptr<const EarlyUpdate>;

// The chain with one more measurement; null once it would hold more than
// kMaxKept (the track is then kept as it is).
inline EarlyUpdates appended(const EarlyUpdates& chain, const Measurement& m, const SensorModel& sensor,
                             double false_alarm_rate_hz, double share, double log_position) {
  const int count = chain ? chain->count + 1 : 1;
  if (count > EarlyUpdate::kMaxKept) return nullptr;
  auto link = std::make_shared<EarlyUpdate>();
  link->measurement = m;
  link->sensor = &sensor;
  link->share = share;
  link->false_alarm_rate_hz = false_alarm_rate_hz;
  link->log_position = log_position;
  link->count = count;
  link->previous = chain;
  return link;
}

}  // namespace infosched
