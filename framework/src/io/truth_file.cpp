#include "infosched/io/truth_file.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "infosched/math/random.hpp"
#include "io/csv_table.hpp"

namespace infosched {

std::map<std::size_t, std::vector<TruthFileTarget>> read_truth_file(const std::filesystem::path& file) {
  const io::CsvTable table = io::CsvTable::read(file, "truth file", "realisation,time_s,target,x_m,vx_mps,y_m,vy_mps");
  table.allow_columns({"realisation", "time_s", "target", "x_m", "vx_mps", "y_m", "vy_mps"});
  const std::size_t realisation = table.require("realisation"), time = table.require("time_s"),
                    target = table.require("target"), x = table.require("x_m"), vx = table.require("vx_mps"),
                    y = table.require("y_m"), vy = table.require("vy_mps");
  // Rows of each (realisation, target), in the order the targets appear.
  struct Rows {
    std::string name;
    std::vector<TabulatedTrajectory::Row> rows;
  };
  std::map<std::size_t, std::vector<Rows>> read;
  for (const auto& row : table.rows()) {
    const double r = table.number(row, realisation);
    if (!(r >= 0.0) || r != std::floor(r) || r > 1e9) {
      table.fail(row, realisation, "expected a whole number >= 0, got '" + row.cells[realisation] + "'");
    }
    std::vector<Rows>& targets = read[static_cast<std::size_t>(r)];
    const std::string& name = row.cells[target];
    if (name.empty()) table.fail(row, target, "a target needs a name");
    auto it = std::find_if(targets.begin(), targets.end(), [&](const Rows& t) { return t.name == name; });
    if (it == targets.end()) it = targets.insert(targets.end(), Rows{name, {}});
    TabulatedTrajectory::Row sample{table.number(row, time),
                                    {table.number(row, x), table.number(row, y)},
                                    {table.number(row, vx), table.number(row, vy)}};
    if (!it->rows.empty() && !(sample.time_s > it->rows.back().time_s)) {
      table.fail(row, time, "time of target '" + name + "' goes backwards or repeats: " + row.cells[time]);
    }
    it->rows.push_back(sample);
  }
  std::map<std::size_t, std::vector<TruthFileTarget>> out;
  RandomGenerator unused = make_keyed_generator(0);  // a tabulated trajectory draws nothing
  for (auto& [r, targets] : read) {
    for (Rows& t : targets) {
      TargetSpec described;
      described.appear_s = t.rows.front().time_s;
      described.disappear_s = t.rows.back().time_s;
      // A target seen at one time only moves on at its velocity (the table
      // needs two rows); it is present at that time alone.
      if (t.rows.size() == 1) {
        const TabulatedTrajectory::Row& only = t.rows.front();
        t.rows.push_back({only.time_s + 1.0, only.position + only.velocity, only.velocity});
      }
      const TabulatedTrajectory::Row& first = t.rows.front();
      described.initial_state << first.position.x(), first.velocity.x(), first.position.y(), first.velocity.y();
      described.table = std::make_shared<const TabulatedTrajectory>(std::move(t.rows), true);
      out[r].push_back({t.name, TargetTrajectory(described, described.disappear_s, 1.0, unused)});
    }
  }
  return out;
}

}  // namespace infosched
