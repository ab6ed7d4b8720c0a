#include "infosched/tracking/timed_bearing.hpp"

#include "infosched/math/angles.hpp"

namespace infosched {

std::optional<BearingGeometry> timed_bearing(const ScanTimingOptions& options, bool fixed_rate_receiver,
                                             const SensorModel& sensor, const PlatformPose& pose,
                                             const SensorSetting& setting) {
  if (!options.enabled || fixed_rate_receiver) return std::nullopt;
  return sensor.bearing_geometry(pose, setting);
}

std::optional<BeamObservation> beam_reading(const ScanTimingOptions& options, bool fixed_rate_receiver,
                                            const SensorModel& sensor, const Measurement& m) {
  const auto g = timed_bearing(options, fixed_rate_receiver, sensor, m.pose, m.setting);
  if (!g) return std::nullopt;
  return BeamObservation{m.time_s, wrap_angle(m.value[0] - kPi), g->noise_std_rad * g->noise_std_rad};
}

}  // namespace infosched
