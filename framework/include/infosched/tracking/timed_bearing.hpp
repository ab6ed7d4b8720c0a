#pragma once
// Where the tracker reads a bearing's arrival time against its emitter's
// beam (scan_timing.hpp): scan_timing on, a receiver that gets pulses as the
// beam passes (not one sampling at its own fixed rate), and a sensor that
// declares its bearing geometry. The tracker and the position bound both ask
// here, so they agree on which detections the timing sets apart from false
// alarms.

#include <optional>

#include "infosched/sensing/measurement.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/tracking/scan_timing.hpp"

namespace infosched {

std::optional<BearingGeometry> timed_bearing(const ScanTimingOptions& options, bool fixed_rate_receiver,
                                             const SensorModel& sensor, const PlatformPose& pose,
                                             const SensorSetting& setting);

// The measurement's reading of its emitter's beam (the bearing turned by pi,
// at its arrival time), where the timing applies.
std::optional<BeamObservation> beam_reading(const ScanTimingOptions& options, bool fixed_rate_receiver,
                                            const SensorModel& sensor, const Measurement& m);

}  // namespace infosched
