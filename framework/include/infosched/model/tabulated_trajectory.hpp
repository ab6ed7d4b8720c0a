#pragma once
// A target trajectory given as a table (e.g. read from a CSV file): positions
// at increasing times, interpolated linearly between rows; velocities from the
// table when given (interpolated likewise), else the slope of each segment.

#include <filesystem>
#include <vector>

#include "infosched/math/types.hpp"

namespace infosched {

class TabulatedTrajectory {
 public:
  struct Row {
    double time_s;
    Vector2 position;
    Vector2 velocity;
  };

  // At least two rows with strictly increasing times. `has_velocity`: the
  // rows' velocities are given; otherwise they are computed. Throws
  // ParameterError.
  TabulatedTrajectory(std::vector<Row> rows, bool has_velocity);

  // Reads `time_s, x_m, y_m[, vx_mps, vy_mps]` (header row required, columns
  // in any order, extra columns are errors). Throws ConfigError naming the
  // file, line and column: missing file or column, a non-number, time not
  // increasing, fewer than two rows.
  static TabulatedTrajectory read_csv(const std::filesystem::path& file);

  double start_s() const { return rows_.front().time_s; }
  double end_s() const { return rows_.back().time_s; }

  // State at t, clamped to the table's time span (held at the ends).
  StateVector state(double t) const;

 private:
  std::vector<Row> rows_;
  bool has_velocity_;
};

}  // namespace infosched
