#pragma once
// A position fix (x, y) at time t from a receiver at the origin: the
// measurement of conformance::LinearPositionSensor that the tracker's hand
// cases feed it.

#include "infosched/sensing/measurement.hpp"

namespace infosched::test_support {

inline Measurement position_at(double t, double x, double y) {
  Measurement m;
  m.time_s = t;
  m.value = MeasurementVector::Zero(2);
  m.value << x, y;
  return m;
}

}  // namespace infosched::test_support
