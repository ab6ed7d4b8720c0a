// The plugin author's side of the conformance kit: one line per plugin.
#include "infosched/conformance/gtest/conformance_suites.hpp"

INFOSCHED_SENSOR_CONFORMANCE(ExampleRange, "example_range");
