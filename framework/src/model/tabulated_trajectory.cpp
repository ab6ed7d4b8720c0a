#include "infosched/model/tabulated_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "infosched/errors.hpp"
#include "io/csv_table.hpp"

namespace infosched {

TabulatedTrajectory::TabulatedTrajectory(std::vector<Row> rows, bool has_velocity)
    : rows_(std::move(rows)), has_velocity_(has_velocity) {
  if (rows_.size() < 2) throw ParameterError("a tabulated trajectory needs at least two rows");
  for (std::size_t i = 1; i < rows_.size(); ++i) {
    if (!(rows_[i].time_s > rows_[i - 1].time_s)) throw ParameterError("trajectory times must increase");
  }
  if (!has_velocity_) {
    // Each row carries the slope of the segment it starts (the last: the one it ends).
    for (std::size_t i = 0; i + 1 < rows_.size(); ++i) {
      rows_[i].velocity = (rows_[i + 1].position - rows_[i].position) / (rows_[i + 1].time_s - rows_[i].time_s);
    }
    rows_.back().velocity = rows_[rows_.size() - 2].velocity;
  }
}

StateVector TabulatedTrajectory::state(double t) const {
  t = std::clamp(t, start_s(), end_s());
  auto it = std::upper_bound(rows_.begin(), rows_.end(), t, [](double v, const Row& r) { return v < r.time_s; });
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - rows_.begin(), 1)),
                                              rows_.size() - 1);
  const Row& a = rows_[i - 1];
  const Row& b = rows_[i];
  const double u = (t - a.time_s) / (b.time_s - a.time_s);
  const Vector2 p = a.position + u * (b.position - a.position);
  const Vector2 v = has_velocity_ ? Vector2(a.velocity + u * (b.velocity - a.velocity)) : a.velocity;
  StateVector x;
  x << p.x(), v.x(), p.y(), v.y();
  return x;
}

TabulatedTrajectory TabulatedTrajectory::read_csv(const std::filesystem::path& file) {
  const io::CsvTable table = io::CsvTable::read(file, "trajectory file", "time_s,x_m,y_m[,vx_mps,vy_mps]");
  table.allow_columns({"time_s", "x_m", "y_m", "vx_mps", "vy_mps"});
  const std::size_t time = table.require("time_s"), x = table.require("x_m"), y = table.require("y_m");
  const auto vx = table.column("vx_mps"), vy = table.column("vy_mps");
  if (vx.has_value() != vy.has_value()) table.fail(1, 1, "give both vx_mps and vy_mps, or neither");
  const bool has_velocity = vx.has_value();
  std::vector<Row> rows;
  for (const auto& row : table.rows()) {
    Row r{table.number(row, time), {table.number(row, x), table.number(row, y)}, Vector2::Zero()};
    if (has_velocity) r.velocity = {table.number(row, *vx), table.number(row, *vy)};
    if (!rows.empty() && !(r.time_s > rows.back().time_s)) {
      table.fail(row, time, "time goes backwards or repeats: " + std::to_string(r.time_s) + " after " +
                                std::to_string(rows.back().time_s));
    }
    rows.push_back(r);
  }
  if (rows.size() < 2) {
    table.fail(0, 0, "a trajectory needs at least two rows, got " + std::to_string(rows.size()));
  }
  return TabulatedTrajectory(std::move(rows), has_velocity);
}

}  // namespace infosched
