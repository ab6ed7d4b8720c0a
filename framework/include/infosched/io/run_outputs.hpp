#pragma once
// The per-realisation outputs of `infosched run` (runs.csv, paths.csv) written
// as realisations finish, and the per-bin action statistics (actions.csv)
// accumulated the same way, so a run's memory does not grow with the number
// of realisations. Realisations must be added in realisation order. Also the
// time series (timeseries.csv) and the summary (summary.json) of a run.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "infosched/io/atomic_file.hpp"
#include "infosched/metrics/aggregate.hpp"
#include "infosched/metrics/policy_evaluation.hpp"
#include "infosched/sim/scenario.hpp"

namespace infosched {

// One row per realisation and policy, for users' own statistics.
class RunsCsv {
 public:
  RunsCsv(const std::filesystem::path& path, std::vector<std::string> names, std::vector<double> times,
          double from_s);
  void add(std::size_t realisation, const std::vector<PolicyEvaluation>& policies);
  void commit() { file_.commit(); }

 private:
  AtomicFileStream file_;
  std::vector<std::string> names_;
  std::vector<double> times_;
  double from_s_;
};

// Every realisation's platform positions and the targets' true positions at
// the metric times (the paper's Fig. 8 and the density of paths).
class PathsCsv {
 public:
  PathsCsv(const std::filesystem::path& path, const Scenario& scenario, std::vector<std::string> names,
           std::vector<double> times, std::uint64_t seed);
  void add(std::size_t realisation, const std::vector<PolicyEvaluation>& policies);
  void commit() { file_.commit(); }

 private:
  AtomicFileStream file_;
  const Scenario& scenario_;
  std::vector<std::string> names_;
  std::vector<double> times_;
  std::uint64_t seed_;
};

// Per policy, time bin and platform: the most selected sensor (and its share
// of realisations), the most selected setting of that sensor, and the mean
// position. The paper's Fig. 4 and 5.
class ActionTable {
 public:
  ActionTable(const Scenario& scenario, std::vector<std::string> names, std::vector<double> times,
              std::size_t runs);
  void add(const std::vector<PolicyEvaluation>& policies);
  std::string csv() const;

  // Distinct values of a setting counted per cell: searches pick settings
  // from a grid, so this is never reached in practice; a search with
  // continuous settings gets the mode over the first values seen.
  static constexpr std::size_t kMaxDistinctSettings = 1024;

 private:
  struct SensorCount {
    int count = 0;
    std::map<double, int> settings;  // first setting value -> count
  };
  struct Cell {
    std::map<int, SensorCount> sensors;
    Vector2 mean = Vector2::Zero();
  };
  const Scenario& scenario_;
  std::vector<std::string> names_;
  std::vector<double> times_;
  double runs_;
  std::vector<Cell> cells_;  // [policy][bin][platform]
};

// timeseries.csv from the summaries.
std::string timeseries_csv(const std::vector<PolicySummary>& policies);

// What summary.json says about the run as a whole.
struct RunDescription {
  std::string config;
  std::size_t runs = 0;
  std::uint64_t seed = 0;
  int threads = 0;
  double wall_s = 0.0;
  double averages_from_s = 0.0;
  double peak_memory_mb = 0.0;
};

// summary.json (docs/outputs.md): the run, then each policy's figures and its
// paired comparisons against the first policy.
std::string summary_json(const RunDescription& run, const std::vector<PolicySummary>& policies);

// summary.json of `infosched track --score`: the replay's tracking figures
// (those of a run's policy), what was replayed, and the truth it was scored
// against (`truth`: a truth file's path; empty: the config's, written "config").
std::string replay_summary_json(const std::string& config, const std::string& measurements, const std::string& truth,
                                std::size_t realisations, double averages_from_s, const PolicySummary& replay);

}  // namespace infosched
