#pragma once
// What a track knows of its emitter besides its state: the per-track state of
// the origin model's emitter extension. The bearings the track took say where
// its emitter's beam points (scan_timing.hpp), which weighs where its next
// measurement comes from; until the beam is known, the measurements since
// its birth are kept (early_updates.hpp), so that those the beam's fit
// rejects can be taken back; the pulses it took lately are kept, so that once
// the beam is known the pulses it did not take can be told (missed_pulses.hpp).

#include "infosched/tracking/early_updates.hpp"
#include "infosched/tracking/missed_pulses.hpp"
#include "infosched/tracking/scan_timing.hpp"

namespace infosched {

struct EmitterTiming {
  BeamEstimate beam;
  // Until the beam is known, the measurements since the track's birth (null
  // for a track given in the options, or once the beam is known).
  EarlyUpdates early;
  // The latest pulses it took, which a silent interval does not count as
  // missed (scan_timing.missed_pulses).
  TakenPulses taken;
};

}  // namespace infosched
