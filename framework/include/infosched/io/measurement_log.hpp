#pragma once
// Reading a measurement log in the measurements.csv format of
// `infosched simulate` (docs/outputs.md), against a scenario's receivers and
// sensors by name.

#include <filesystem>
#include <map>
#include <vector>

#include "infosched/sensing/measurement.hpp"
#include "infosched/sim/scenario.hpp"

namespace infosched {

// Measurements per realisation, in file order (which must be time order).
// `origin` is read when present (a target's name; anything else: -1).
// Throws ConfigError naming the file, line and column: missing columns,
// non-numbers, unknown receivers or sensors, time going backwards.
std::map<std::size_t, std::vector<Measurement>> read_measurement_log(const std::filesystem::path& file,
                                                                     const Scenario& scenario);

}  // namespace infosched
