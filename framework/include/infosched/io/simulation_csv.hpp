#pragma once
// The CSV files of `infosched simulate` (documented in docs/outputs.md):
// truth.csv, platforms.csv and measurements.csv for a set of realisations of
// one policy. Numbers are written with 17 significant digits so files are
// exact and comparable byte for byte.

#include <string>
#include <vector>

#include "infosched/io/tracks_csv.hpp"
#include "infosched/sim/engine.hpp"
#include "infosched/sim/truth.hpp"

namespace infosched {

struct SimulatedRealisation {
  std::size_t realisation = 0;
  Truth truth;
  RunRecord record;
  std::vector<TrackSnapshot> tracks;  // with --tracks: estimates at the metric times
};

std::string truth_csv(const Scenario& scenario, const std::vector<SimulatedRealisation>& runs);
std::string platforms_csv(const Scenario& scenario, const std::vector<SimulatedRealisation>& runs);
std::string measurements_csv(const Scenario& scenario, const std::vector<SimulatedRealisation>& runs);

}  // namespace infosched
