#pragma once
// Test scene: an emitter at rest at the origin whose 2 s beam is heard by
// three AOA receivers 1 km out, as bearings at the times its beam points at
// each (noise-free), for the tests of the emitter's timing and take-back.

#include <algorithm>
#include <cmath>
#include <vector>

#include "infosched/math/angles.hpp"
#include "infosched/sensing/measurement.hpp"

namespace infosched::test {

constexpr double kBeamPhase = 1.1, kBeamPeriod = 2.0, kBeamRate = 2.0 * kPi / kBeamPeriod;
constexpr double kReceiverDirections[3] = {0.3, 2.0, 3.7};  // of the receivers, from the emitter

// Receiver j's bearing of the emitter at t, `off` rad away from it.
inline Measurement bearing_at(int j, double t, double off = 0.0) {
  Measurement m;
  m.time_s = t;
  m.platform = j;
  m.sensor = 0;
  m.pose.position = 1000.0 * Vector2(std::cos(kReceiverDirections[j]), std::sin(kReceiverDirections[j]));
  m.pose.time_s = t;
  m.value = MeasurementVector::Constant(1, wrap_angle(kReceiverDirections[j] + kPi + off));
  return m;
}

// The beam's pulses at the three receivers over `scans` turns, in time order.
inline std::vector<Measurement> beam_pulses(int scans) {
  std::vector<Measurement> out;
  for (int scan = 0; scan < scans; ++scan) {
    for (int j = 0; j < 3; ++j) {
      const double t = (std::fmod(kReceiverDirections[j] - kBeamPhase + 4.0 * kPi, 2.0 * kPi) + 2.0 * kPi * scan) /
                       kBeamRate;
      out.push_back(bearing_at(j, t));
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  return out;
}

}  // namespace infosched::test
