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
  // Scores against this truth file (io/truth_file.hpp) instead of the
  // config's simulated truth; implies score. Its targets need not be the
  // config's, so no bound is computed.
  std::string truth;
  bool associations = false;
};

struct ReplayReport {
  std::filesystem::path tracks;      // OUT/tracks.csv
  std::size_t measurements = 0;
  std::size_t realisations = 0;
  std::optional<PolicySummary> score;  // with ReplayOptions::score or truth
  // With ReplayOptions::truth: the log's realisations the file has no row of,
  // scored as having no target present.
  std::vector<std::size_t> without_truth_rows;
};

ReplayReport replay_log(const ReplayOptions& options);

}  // namespace infosched::app
