#include "infosched/io/measurement_log.hpp"

#include <cmath>
#include <sstream>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/util/suggest.hpp"
#include "io/csv_table.hpp"

namespace infosched {

namespace {

// A receiver whose position the config fixes (static or scripted) must be
// logged there, up to rounding of the printed digits.
double position_tolerance_m(const Vector2& p) { return std::max(1e-3, 1e-9 * p.norm()); }

template <typename Named>
int index_by_name(const std::vector<Named>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

template <typename Named>
std::string names_of(const std::vector<Named>& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(item.name);
  return join(names);
}

}  // namespace

std::map<std::size_t, std::vector<Measurement>> read_measurement_log(const std::filesystem::path& file,
                                                                     const Scenario& scenario) {
  const io::CsvTable table = io::CsvTable::read(file, "measurement log");
  const std::size_t realisation = table.require("realisation"), time = table.require("time_s"),
                    receiver = table.require("receiver"), sensor_col = table.require("sensor"),
                    setting_col = table.require("setting"), value_0 = table.require("value_0"),
                    value_1 = table.require("value_1"), receiver_x = table.require("receiver_x_m"),
                    receiver_y = table.require("receiver_y_m");
  const auto origin_col = table.column("origin");
  std::map<std::size_t, std::vector<Measurement>> out;
  for (const auto& row : table.rows()) {
    Measurement m;
    const double r = table.number(row, realisation);
    if (!(r >= 0.0) || r != std::floor(r) || r > 1e9) {
      table.fail(row, realisation, "expected a whole number >= 0, got '" + row.cells[realisation] + "'");
    }
    m.time_s = table.number(row, time);
    if (m.time_s < 0.0 || m.time_s > scenario.duration_s) {
      table.fail(row, time, "must be in [0, " + std::to_string(scenario.duration_s) +
                                "] s (the run starts at 0 and lasts the config's duration_s), got " + row.cells[time]);
    }
    m.platform = index_by_name(scenario.platforms, row.cells[receiver]);
    if (m.platform < 0) {
      table.fail(row.line, row.columns[receiver], "no platform named '" + row.cells[receiver] +
                                                      "' in the config; platforms: " + names_of(scenario.platforms));
    }
    const PlatformSpec& platform = scenario.platforms[static_cast<std::size_t>(m.platform)];
    m.sensor = index_by_name(platform.sensors, row.cells[sensor_col]);
    if (m.sensor < 0) {
      table.fail(row.line, row.columns[sensor_col], "platform '" + platform.name + "' has no sensor '" +
                                                        row.cells[sensor_col] + "'; its sensors: " +
                                                        names_of(platform.sensors));
    }
    const SensorModel& model = *platform.sensors[static_cast<std::size_t>(m.sensor)].model;

    // The setting: one value per declared setting, ';'-separated, each in range.
    const auto specs = model.settings();
    std::vector<std::string> given;
    if (!row.cells[setting_col].empty()) {
      std::istringstream values(row.cells[setting_col]);
      for (std::string v; std::getline(values, v, ';');) given.push_back(v);
    }
    if (given.size() != specs.size()) {
      std::vector<std::string> names;
      for (const auto& spec : specs) names.push_back(spec.name);
      table.fail(row, setting_col, "sensor '" + row.cells[sensor_col] + "' takes " + std::to_string(specs.size()) +
                                       " value(s)" + (names.empty() ? "" : " (" + join(names, ";") + ")") +
                                       ", got " + std::to_string(given.size()));
    }
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const std::optional<double> v = io::parse_number(given[i]);
      if (!v || *v < specs[i].min || *v > specs[i].max) {
        std::ostringstream allowed;
        allowed << specs[i].name << " in [" << specs[i].min << ", " << specs[i].max << "]";
        table.fail(row, setting_col, "expected " + allowed.str() + ", got '" + given[i] + "'");
      }
      m.setting.push_back(*v);
    }

    m.pose.position = {table.number(row, receiver_x), table.number(row, receiver_y)};
    m.pose.time_s = m.time_s;
    if (!platform.motion.controllable()) {
      const Vector2 configured = platform.motion.pose(m.time_s).position;
      if ((m.pose.position - configured).norm() > position_tolerance_m(configured)) {
        std::ostringstream where;
        where.precision(10);
        where << "(" << configured.x() << ", " << configured.y() << ")";
        table.fail(row, receiver_x, "platform '" + platform.name + "' is " +
                                        (platform.motion.kind() == PlatformMotion::Kind::kStatic ? "static" : "scripted") +
                                        " at " + where.str() + " m at this time in the config; the log puts it at (" +
                                        row.cells[receiver_x] + ", " + row.cells[receiver_y] + ")");
      }
    }

    // The value, inside what the sensor can measure from here (its declared
    // measurement space; a non-angle may exceed the noise-free support by
    // noise, by at most one more support width).
    const MeasurementSpace space = model.measurement_space(m.pose, m.setting);
    const int d = model.measurement_dimension();
    m.value.resize(d);
    for (int c = 0; c < d; ++c) {
      const std::size_t col = c == 0 ? value_0 : value_1;
      const double v = table.number(row, col);
      const auto& support = space.components[static_cast<std::size_t>(c)];
      const double slack = support.is_angle ? 1e-9 : support.max - support.min;
      if (v < support.min - slack || v > support.max + slack) {
        std::ostringstream range;
        range.precision(6);
        range << "[" << support.min - (support.is_angle ? 0.0 : slack) << ", "
              << support.max + (support.is_angle ? 0.0 : slack) << "]";
        table.fail(row, col, "outside what sensor '" + row.cells[sensor_col] + "' can measure from here " +
                                 range.str() + (support.is_angle ? " (an angle in radians)" : "") + ", got " +
                                 row.cells[col]);
      }
      m.value[c] = v;
    }
    if (d < 2 && !row.cells[value_1].empty()) {
      table.fail(row, value_1, "sensor '" + row.cells[sensor_col] + "' measures one value; leave value_1 empty");
    }

    m.origin = -1;
    if (origin_col) {
      // A target's name, or `clutter` (or empty) for a false alarm.
      const std::string& origin = row.cells[*origin_col];
      m.origin = index_by_name(scenario.targets, origin);
      if (m.origin < 0 && !origin.empty() && origin != "clutter") {
        table.fail(row, *origin_col, "unknown '" + origin + "'; allowed: clutter" +
                                         (scenario.targets.empty() ? "" : ", " + names_of(scenario.targets)));
      }
    }
    auto& list = out[static_cast<std::size_t>(r)];
    if (!list.empty() && m.time_s < list.back().time_s) {
      table.fail(row, time, "time goes backwards within realisation " + std::to_string(static_cast<std::size_t>(r)));
    }
    list.push_back(std::move(m));
  }
  return out;
}

}  // namespace infosched
