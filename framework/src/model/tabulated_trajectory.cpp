#include "infosched/model/tabulated_trajectory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "infosched/errors.hpp"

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
  const std::string name = file.string();
  const auto fail = [&](int line, int column, const std::string& problem) -> ConfigError {
    return ConfigError(SourceLocation{name, line, column, ""}, problem);
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw fail(0, 0, "no such trajectory file");
  std::ifstream in(file);
  std::string text;
  int line_no = 0;
  std::vector<std::string> header;
  const auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream ss(s);
    while (std::getline(ss, cell, ',')) {
      cell.erase(0, cell.find_first_not_of(" \t\r"));
      cell.erase(cell.find_last_not_of(" \t\r") + 1);
      out.push_back(cell);
    }
    if (!s.empty() && s.back() == ',') out.emplace_back();
    return out;
  };
  while (std::getline(in, text)) {
    ++line_no;
    if (text.find_first_not_of(" \t\r") == std::string::npos || text[text.find_first_not_of(" \t")] == '#') continue;
    header = split(text);
    break;
  }
  if (header.empty()) throw fail(0, 0, "the file is empty; expected a header time_s,x_m,y_m[,vx_mps,vy_mps]");
  const std::vector<std::string> allowed{"time_s", "x_m", "y_m", "vx_mps", "vy_mps"};
  std::map<std::string, std::size_t> column;
  int col = 1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (std::find(allowed.begin(), allowed.end(), header[i]) == allowed.end()) {
      throw fail(line_no, col, "unknown column '" + header[i] + "'; allowed: time_s, x_m, y_m, vx_mps, vy_mps");
    }
    if (!column.emplace(header[i], i).second) throw fail(line_no, col, "column '" + header[i] + "' given twice");
    col += static_cast<int>(header[i].size()) + 1;
  }
  for (const char* required : {"time_s", "x_m", "y_m"}) {
    if (!column.count(required)) throw fail(line_no, 1, std::string("missing column '") + required + "'");
  }
  const bool has_velocity = column.count("vx_mps") && column.count("vy_mps");
  if (column.count("vx_mps") != column.count("vy_mps")) throw fail(line_no, 1, "give both vx_mps and vy_mps, or neither");
  std::vector<Row> rows;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(text);
    if (cells.size() != header.size()) {
      throw fail(line_no, 1, "expected " + std::to_string(header.size()) + " columns, got " + std::to_string(cells.size()));
    }
    std::vector<int> starts;
    int c = 1;
    for (const auto& cell : cells) {
      starts.push_back(c);
      c += static_cast<int>(cell.size()) + 1;
    }
    const auto number = [&](const char* key) {
      const std::size_t i = column.at(key);
      double v = 0.0;
      const std::string& s = cells[i];
      const auto [end, err] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (err != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
        throw fail(line_no, starts[i], std::string(key) + ": expected a number, got '" + s + "'");
      }
      return v;
    };
    Row r{number("time_s"), {number("x_m"), number("y_m")}, Vector2::Zero()};
    if (has_velocity) r.velocity = {number("vx_mps"), number("vy_mps")};
    if (!rows.empty() && !(r.time_s > rows.back().time_s)) {
      throw fail(line_no, starts[column.at("time_s")],
                 "time goes backwards or repeats: " + std::to_string(r.time_s) + " after " + std::to_string(rows.back().time_s));
    }
    rows.push_back(r);
  }
  if (rows.size() < 2) throw fail(line_no, 0, "a trajectory needs at least two rows, got " + std::to_string(rows.size()));
  return TabulatedTrajectory(std::move(rows), has_velocity);
}

}  // namespace infosched
