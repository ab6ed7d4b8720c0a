#pragma once
// A config run once per point of a sweep (`infosched sweep`): every
// combination of swept values (`sets`: key.path=v1,v2,...), crossed with
// named sets of changes made together (`variants`: NAME:key=v;key=v). Each
// point runs in its own folder (OUT/point_NN, OUT/NAME or OUT/NAME_NN) from
// the changed config written there; every point is validated before any
// runs. OUT/sweep.csv holds each point's headline metrics per policy with
// 95% intervals. Under MPI each point's realisations are spread over the
// ranks; rank 0 alone writes the table.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "infosched/app/experiment_runner.hpp"
#include "infosched/config/config_override.hpp"

namespace infosched::app {

struct SweepOptions {
  std::string config;
  std::vector<std::string> sets;
  std::vector<std::string> variants;
  std::vector<std::string> policies;  // empty: all
  std::string out;
  int runs = 0;         // 0: the config's
  int threads = 0;      // 0: the config's
  long long seed = -1;  // < 0: the config's
  bool resume = false;
};

struct SweepPoint {
  std::string name;     // its folder under OUT
  std::string variant;  // empty without variants
  std::vector<ConfigOverride> changes;  // the variant's and the swept values
  std::vector<ConfigOverride> swept;    // the swept values alone, for sweep.csv
};

struct SweepReport {
  // Invalid points ("NAME (changes): why"); if any, nothing was run.
  std::vector<std::string> problems;
  std::vector<SweepPoint> points;
  bool wrote_outputs = true;  // false on an MPI rank other than 0
  std::filesystem::path table;  // OUT/sweep.csv
};

// `before` is told of each point as it starts, `after` of its run.
// Throws ParameterError for a malformed --set or --variant.
SweepReport run_sweep(const SweepOptions& options, const std::function<void(const SweepPoint&)>& before,
                      const std::function<void(const SweepPoint&, const RunReport&)>& after);

}  // namespace infosched::app
