#pragma once
// The world alone for one policy (`infosched simulate`): truth, platform
// paths and measurements of some realisations as CSV in OUT (truth.csv,
// platforms.csv, measurements.csv; io/simulation_csv.hpp), and with the
// tracker in the loop its estimates (tracks.csv). Realisation r is a run's
// realisation r.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace infosched::app {

struct SimulationOptions {
  std::string config;
  std::string out;
  std::string policy;  // empty: the config's first
  int runs = 1;
  int threads = 0;      // 0: the config's
  long long seed = -1;  // < 0: the config's
  std::vector<std::string> sets;  // key.path=value changes, as for a run
  bool tracks = false;
  // With the tracker in the loop: each realisation's stream for `serve`
  // and the actions it took, OUT/streams/rNNNNNN.jsonl and
  // rNNNNNN_actions.jsonl (serve_stream.hpp).
  bool stream = false;
};

struct SimulationReport {
  std::filesystem::path out;
  std::string policy;  // the one flown
  std::size_t realisations = 0;
  std::size_t measurements = 0;
};

SimulationReport simulate_world(const SimulationOptions& options);

}  // namespace infosched::app
