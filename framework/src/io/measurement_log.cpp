#include "infosched/io/measurement_log.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/sim/scenario_names.hpp"
#include "infosched/util/suggest.hpp"
#include "io/csv_table.hpp"

namespace infosched {

namespace {

// The log's columns.
struct Columns {
  std::size_t realisation, time, receiver, sensor, setting, value_0, value_1, receiver_x, receiver_y;
  std::optional<std::size_t> origin;
};

// The setting: one value per declared setting, ';'-separated, each in range.
SensorSetting read_setting(const io::CsvTable& table, const io::CsvTable::Row& row, const Columns& c,
                           const SensorModel& model) {
  const auto specs = model.settings();
  std::vector<std::string> given;
  if (!row.cells[c.setting].empty()) {
    std::istringstream values(row.cells[c.setting]);
    for (std::string v; std::getline(values, v, ';');) given.push_back(v);
  }
  if (given.size() != specs.size()) {
    std::vector<std::string> names;
    for (const auto& spec : specs) names.push_back(spec.name);
    table.fail(row, c.setting, "sensor '" + row.cells[c.sensor] + "' takes " + std::to_string(specs.size()) +
                                   " value(s)" + (names.empty() ? "" : " (" + join(names, ";") + ")") + ", got " +
                                   std::to_string(given.size()));
  }
  SensorSetting setting;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::optional<double> v = io::parse_number(given[i]);
    if (!v || *v < specs[i].min || *v > specs[i].max) {
      std::ostringstream allowed;
      allowed << specs[i].name << " in [" << specs[i].min << ", " << specs[i].max << "]";
      table.fail(row, c.setting, "expected " + allowed.str() + ", got '" + given[i] + "'");
    }
    setting.push_back(*v);
  }
  return setting;
}

// A receiver whose position the config fixes must be logged where it is.
void check_logged_position(const io::CsvTable& table, const io::CsvTable::Row& row, const Columns& c,
                           const PlatformSpec& platform, const Measurement& m) {
  if (platform.motion.controllable()) return;
  const Vector2 configured = platform.motion.pose(m.time_s).position;
  if ((m.pose.position - configured).norm() <= position_tolerance_m(configured)) return;
  std::ostringstream where;
  where.precision(10);
  where << "(" << configured.x() << ", " << configured.y() << ")";
  table.fail(row, c.receiver_x, "platform '" + platform.name + "' is " +
                                    (platform.motion.kind() == PlatformMotion::Kind::kStatic ? "static" : "scripted") +
                                    " at " + where.str() + " m at this time in the config; the log puts it at (" +
                                    row.cells[c.receiver_x] + ", " + row.cells[c.receiver_y] + ")");
}

// The value, inside what the sensor can measure from here (its declared
// measurement space; a non-angle may exceed the noise-free support by
// noise, by at most one more support width).
MeasurementVector read_value(const io::CsvTable& table, const io::CsvTable::Row& row, const Columns& c,
                             const SensorModel& model, const Measurement& m) {
  const MeasurementSpace space = model.measurement_space(m.pose, m.setting);
  const int d = model.measurement_dimension();
  MeasurementVector value(d);
  for (int k = 0; k < d; ++k) {
    const std::size_t col = k == 0 ? c.value_0 : c.value_1;
    const double v = table.number(row, col);
    const auto& support = space.components[static_cast<std::size_t>(k)];
    const double slack = support.is_angle ? 1e-9 : support.max - support.min;
    if (v < support.min - slack || v > support.max + slack) {
      std::ostringstream range;
      range.precision(6);
      range << "[" << support.min - (support.is_angle ? 0.0 : slack) << ", "
            << support.max + (support.is_angle ? 0.0 : slack) << "]";
      table.fail(row, col, "outside what sensor '" + row.cells[c.sensor] + "' can measure from here " + range.str() +
                               (support.is_angle ? " (an angle in radians)" : "") + ", got " + row.cells[col]);
    }
    value[k] = v;
  }
  if (d < 2 && !row.cells[c.value_1].empty()) {
    table.fail(row, c.value_1, "sensor '" + row.cells[c.sensor] + "' measures one value; leave value_1 empty");
  }
  return value;
}

}  // namespace

std::map<std::size_t, std::vector<Measurement>> read_measurement_log(const std::filesystem::path& file,
                                                                     const Scenario& scenario) {
  const io::CsvTable table = io::CsvTable::read(file, "measurement log");
  const Columns c{table.require("realisation"), table.require("time_s"),       table.require("receiver"),
                  table.require("sensor"),      table.require("setting"),      table.require("value_0"),
                  table.require("value_1"),     table.require("receiver_x_m"), table.require("receiver_y_m"),
                  table.column("origin")};
  std::map<std::size_t, std::vector<Measurement>> out;
  for (const auto& row : table.rows()) {
    Measurement m;
    const double r = table.number(row, c.realisation);
    if (!(r >= 0.0) || r != std::floor(r) || r > 1e9) {
      table.fail(row, c.realisation, "expected a whole number >= 0, got '" + row.cells[c.realisation] + "'");
    }
    m.time_s = table.number(row, c.time);
    if (m.time_s < 0.0 || m.time_s > scenario.duration_s) {
      table.fail(row, c.time, "must be in [0, " + std::to_string(scenario.duration_s) +
                                  "] s (the run starts at 0 and lasts the config's duration_s), got " +
                                  row.cells[c.time]);
    }
    m.platform = index_by_name(scenario.platforms, row.cells[c.receiver]);
    if (m.platform < 0) {
      table.fail(row.line, row.columns[c.receiver], "no platform named '" + row.cells[c.receiver] +
                                                        "' in the config; platforms: " + names_of(scenario.platforms));
    }
    const PlatformSpec& platform = scenario.platforms[static_cast<std::size_t>(m.platform)];
    m.sensor = index_by_name(platform.sensors, row.cells[c.sensor]);
    if (m.sensor < 0) {
      table.fail(row.line, row.columns[c.sensor], "platform '" + platform.name + "' has no sensor '" +
                                                      row.cells[c.sensor] + "'; its sensors: " +
                                                      names_of(platform.sensors));
    }
    const SensorModel& model = *platform.sensors[static_cast<std::size_t>(m.sensor)].model;
    m.setting = read_setting(table, row, c, model);
    m.pose.position = {table.number(row, c.receiver_x), table.number(row, c.receiver_y)};
    m.pose.time_s = m.time_s;
    check_logged_position(table, row, c, platform, m);
    m.value = read_value(table, row, c, model, m);
    m.origin = -1;
    if (c.origin) {
      // A target's name, or `clutter` (or empty) for a false alarm.
      const std::string& origin = row.cells[*c.origin];
      m.origin = index_by_name(scenario.targets, origin);
      if (m.origin < 0 && !origin.empty() && origin != "clutter") {
        table.fail(row, *c.origin, "unknown '" + origin + "'; allowed: clutter" +
                                       (scenario.targets.empty() ? "" : ", " + names_of(scenario.targets)));
      }
    }
    auto& list = out[static_cast<std::size_t>(r)];
    if (!list.empty() && m.time_s < list.back().time_s) {
      table.fail(row, c.time, "time goes backwards within realisation " + std::to_string(static_cast<std::size_t>(r)));
    }
    list.push_back(std::move(m));
  }
  return out;
}

}  // namespace infosched
