#pragma once
// The measurements a track took before its emitter's beam was known. Until
// then a false alarm inside the track's spread of bearings looks like the
// emitter's, and one taken in a track's first seconds (or the false alarm it
// was born from) can set its motion wrong for good: later bearings only
// refine it. Once the beam is fitted, the tracker runs the track again from
// these without the bearings that arrived when the beam was not pointing
// along them (EmitterOrigin, emitter_origin.hpp: "taken back").
//
// A chain shared between the versions of a track (each version adds one link
// and copies none), newest first.

#include <memory>
#include <optional>
#include <utility>

#include "infosched/sensing/measurement.hpp"
#include "infosched/tracking/scan_timing.hpp"

namespace infosched {

class SensorModel;

struct EarlyUpdate {
  static constexpr int kMaxKept = 32;  // a longer chain is dropped

  Measurement measurement;
  const SensorModel* sensor = nullptr;  // owned by the scenario, outlives the run
  // Its reading of the emitter's beam, where the timing applies, and its
  // receiver's pulse rate, as the tracker had them.
  std::optional<BeamObservation> beam_reading;
  double pulse_rate_hz = 0.0;
  // The share of the track's density that took it: 1 for the track's own
  // update, p / r' for a Bernoulli that took it with probability p.
  double share = 1.0;
  double false_alarm_rate_hz = 0.0;  // its receiver's, as the tracker was told
  double birth_rate_hz = 0.0;        // of a new target's measurements there, as the tracker had it
  // log sum_a w_a P_D,a N(z; ...) under the track when it took it (the
  // birth's: 0, unused).
  double log_position = 0.0;
  int count = 1;  // links up to this one (the birth's is 1)
  std::shared_ptr<const EarlyUpdate> previous;  // null at the track's birth
};

using EarlyUpdates = std::shared_ptr<const EarlyUpdate>;

// The chain with `link` added (its count and previous set here); null once
// it would hold more than kMaxKept (the track is then kept as it is).
inline EarlyUpdates appended(const EarlyUpdates& chain, EarlyUpdate link) {
  link.count = chain ? chain->count + 1 : 1;
  if (link.count > EarlyUpdate::kMaxKept) return nullptr;
  link.previous = chain;
  return std::make_shared<const EarlyUpdate>(std::move(link));
}

}  // namespace infosched
