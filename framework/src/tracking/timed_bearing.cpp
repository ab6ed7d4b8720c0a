#include "infosched/tracking/timed_bearing.hpp"

namespace infosched {

std::optional<BearingGeometry> timed_bearing(const ScanTimingOptions& options, bool fixed_rate_receiver,
                                             const SensorModel& sensor, const PlatformPose& pose,
                                             const SensorSetting& setting) {
  if (!options.enabled || fixed_rate_receiver) return std::nullopt;
  return sensor.bearing_geometry(pose, setting);
}

}  // namespace infosched
