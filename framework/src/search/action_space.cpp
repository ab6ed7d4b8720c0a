#include "infosched/search/action_space.hpp"

#include <limits>

#include "infosched/errors.hpp"

namespace infosched {

PlatformActionSpace::PlatformActionSpace(std::vector<SensorChoice> sensors,
                                         std::vector<Vector2> velocities, double max_speed_mps)
    : sensors_(std::move(sensors)),
      velocities_(std::move(velocities)),
      max_speed_mps_(max_speed_mps) {
  if (sensors_.empty()) throw ParameterError("an action space needs at least one sensor choice");
  if (velocities_.empty()) throw ParameterError("an action space needs at least one velocity");
  if (!(max_speed_mps_ >= 0.0)) throw ParameterError("max_speed_mps must be >= 0");
  for (const auto& s : sensors_) {
    if (s.settings.empty()) {
      throw ParameterError("sensor choice " + std::to_string(s.sensor) +
                           " lists no settings (use one empty setting for none)");
    }
    size_ += s.settings.size() * velocities_.size();
  }
}

PlatformAction PlatformActionSpace::action(std::size_t index) const {
  for (const auto& s : sensors_) {
    const std::size_t n = s.settings.size() * velocities_.size();
    if (index < n) {
      return PlatformAction{s.sensor, s.settings[index / velocities_.size()],
                            velocities_[index % velocities_.size()]};
    }
    index -= n;
  }
  throw ParameterError("action index out of range");
}

std::vector<PlatformAction> PlatformActionSpace::enumerate() const {
  std::vector<PlatformAction> out;
  out.reserve(size_);
  for (const auto& s : sensors_)
    for (const auto& setting : s.settings)
      for (const auto& v : velocities_) out.push_back(PlatformAction{s.sensor, setting, v});
  return out;
}

bool PlatformActionSpace::contains(const PlatformAction& a, double tolerance_mps,
                                   std::string* why) const {
  const SensorChoice* choice = nullptr;
  for (const auto& s : sensors_)
    if (s.sensor == a.sensor) choice = &s;
  if (choice == nullptr) {
    if (why) *why = "sensor " + std::to_string(a.sensor) + " is not in the action space";
    return false;
  }
  bool setting_ok = false;
  for (const auto& s : choice->settings) setting_ok = setting_ok || s == a.setting;
  if (!setting_ok) {
    if (why) *why = "the setting is not one of sensor " + std::to_string(a.sensor) + "'s choices";
    return false;
  }
  if (!a.velocity.allFinite()) {
    if (why) *why = "velocity is not finite";
    return false;
  }
  if (continuous_velocity() && a.velocity.norm() <= max_speed_mps_ + tolerance_mps) return true;
  for (const auto& v : velocities_)
    if ((v - a.velocity).norm() <= tolerance_mps) return true;
  if (why) {
    *why = continuous_velocity()
               ? "speed " + std::to_string(a.velocity.norm()) + " m/s exceeds the maximum " +
                     std::to_string(max_speed_mps_) + " m/s"
               : "velocity is not one of the discrete velocities";
  }
  return false;
}

std::size_t ActionSpace::joint_size() const {
  std::size_t n = 1;
  for (const auto& p : platforms_) {
    if (p.size() != 0 && n > std::numeric_limits<std::size_t>::max() / p.size()) {
      return std::numeric_limits<std::size_t>::max();
    }
    n *= p.size();
  }
  return n;
}

bool ActionSpace::contains(std::span<const PlatformAction> joint, double tolerance_mps,
                           std::string* why) const {
  if (joint.size() != platforms_.size()) {
    if (why) {
      *why = "joint action has " + std::to_string(joint.size()) + " entries for " +
             std::to_string(platforms_.size()) + " platforms";
    }
    return false;
  }
  for (std::size_t i = 0; i < joint.size(); ++i) {
    std::string reason;
    if (!platforms_[i].contains(joint[i], tolerance_mps, &reason)) {
      if (why) *why = "platform " + std::to_string(i) + ": " + reason;
      return false;
    }
  }
  return true;
}

}  // namespace infosched
