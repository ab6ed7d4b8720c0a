#pragma once
// TrackerCounts as the JSON object of the realisation records and
// summary.json: one member per counter, under its name.

#include <nlohmann/json.hpp>

#include "infosched/tracking/tracker_counts.hpp"

namespace infosched {

inline nlohmann::json tracker_counts_json(const TrackerCounts& counts) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& f : TrackerCounts::fields()) out[std::string(f.name)] = counts.*f.value;
  return out;
}

}  // namespace infosched
