#pragma once
// A truth given as a file, to score tracks against one that no config
// simulates (a recorded exercise, another tool's scenario): the format of
// `infosched simulate`'s truth.csv,
//   realisation,time_s,target,x_m,vx_mps,y_m,vy_mps
// one row per realisation, time and present target (columns in any order).
// A target of a realisation is present from its first row to its last and
// moves linearly between rows (positions and velocities interpolated).

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "infosched/model/target_trajectory.hpp"

namespace infosched {

struct TruthFileTarget {
  std::string name;
  TargetTrajectory trajectory;
};

// Per realisation, its targets in the order they first appear in the file.
// Throws ConfigError naming the file, line and column: a missing or unknown
// column, a number that is not one, a realisation that is not a whole number
// >= 0, a target's time that does not increase.
std::map<std::size_t, std::vector<TruthFileTarget>> read_truth_file(const std::filesystem::path& file);

}  // namespace infosched
