#pragma once
// The parts of the Python module, each registering its functions.

#include <pybind11/pybind11.h>

namespace infosched::python {

// Reward, Sensor, Platform, Belief, rewards(), best().
void bind_evaluation(pybind11::module_& m);

// Scheduler: the live loop of `infosched serve`.
void bind_scheduler(pybind11::module_& m);

}  // namespace infosched::python
