#pragma once
// The tracker alone over a recorded measurement log (`infosched track`; the
// measurements.csv format of `infosched simulate`): its estimates at the
// config's metric times in OUT/tracks.csv, which on the output of `simulate
// --tracks` is that run's tracks.csv exactly. Optionally what the most
// probable hypothesis made of each measurement (OUT/associations.csv,
// io/associations_csv.hpp) and a score against the config's truth
// (OUT/summary.json).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "infosched/metrics/aggregate.hpp"

namespace infosched::app {

struct ReplayOptions {
  std::string config;
  std::string measurements;
  std::string out;
  std::vector<std::string> sets;  // key.path=value changes, as for a run
  bool score = false;
  bool associations = false;
};

struct ReplayReport {
  std::filesystem::path tracks;      // OUT/tracks.csv
  std::size_t measurements = 0;
  std::size_t realisations = 0;
  std::optional<PolicySummary> score;  // with ReplayOptions::score
};

ReplayReport replay_log(const ReplayOptions& options);

}  // namespace infosched::app
