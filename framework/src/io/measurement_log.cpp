#include "infosched/io/measurement_log.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "infosched/errors.hpp"

namespace infosched {

std::map<std::size_t, std::vector<Measurement>> read_measurement_log(const std::filesystem::path& file,
                                                                     const Scenario& scenario) {
  const std::string name = file.string();
  const auto fail = [&](int line, int column, const std::string& problem) {
    return ConfigError(SourceLocation{name, line, column, ""}, problem);
  };
  std::ifstream in(file);
  if (!in) throw fail(0, 0, "cannot be read");
  std::string text;
  int line_no = 0;
  const auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream ss(s);
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    if (!s.empty() && s.back() == ',') out.emplace_back();
    return out;
  };
  if (!std::getline(in, text)) throw fail(0, 0, "the file is empty");
  ++line_no;
  const auto header = split(text);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* required : {"realisation", "time_s", "receiver", "sensor", "setting", "value_0", "value_1",
                               "receiver_x_m", "receiver_y_m"}) {
    if (!col.count(required)) throw fail(1, 1, std::string("missing column '") + required + "'");
  }
  std::map<std::size_t, std::vector<Measurement>> out;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.empty()) continue;
    const auto cells = split(text);
    if (cells.size() != header.size()) throw fail(line_no, 1, "expected " + std::to_string(header.size()) + " columns");
    std::vector<int> start;
    int c = 1;
    for (const auto& cell : cells) {
      start.push_back(c);
      c += static_cast<int>(cell.size()) + 1;
    }
    const auto number = [&](const std::string& key) {
      const std::size_t i = col.at(key);
      double v = 0.0;
      const std::string& s = cells[i];
      const auto [end, err] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (err != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
        throw fail(line_no, start[i], key + ": expected a number, got '" + s + "'");
      }
      return v;
    };
    Measurement m;
    const double r = number("realisation");
    if (!(r >= 0.0) || r != std::floor(r) || r > 1e9) {
      throw fail(line_no, start[col.at("realisation")],
                 "realisation: expected a whole number >= 0, got '" + cells[col.at("realisation")] + "'");
    }
    m.time_s = number("time_s");
    const std::string& receiver = cells[col.at("receiver")];
    m.platform = -1;
    for (std::size_t p = 0; p < scenario.platforms.size(); ++p)
      if (scenario.platforms[p].name == receiver) m.platform = static_cast<int>(p);
    if (m.platform < 0) throw fail(line_no, start[col.at("receiver")], "no platform named '" + receiver + "' in the config");
    const auto& platform = scenario.platforms[static_cast<std::size_t>(m.platform)];
    const std::string& sensor = cells[col.at("sensor")];
    m.sensor = -1;
    for (std::size_t s = 0; s < platform.sensors.size(); ++s)
      if (platform.sensors[s].name == sensor) m.sensor = static_cast<int>(s);
    if (m.sensor < 0) throw fail(line_no, start[col.at("sensor")], "platform '" + receiver + "' has no sensor '" + sensor + "'");
    std::istringstream settings(cells[col.at("setting")]);
    for (std::string v; std::getline(settings, v, ';');) {
      double x = 0.0;
      const auto [end, err] = std::from_chars(v.data(), v.data() + v.size(), x);
      if (err != std::errc() || end != v.data() + v.size()) throw fail(line_no, start[col.at("setting")], "setting: expected numbers separated by ';'");
      m.setting.push_back(x);
    }
    const int d = platform.sensors[static_cast<std::size_t>(m.sensor)].model->measurement_dimension();
    m.value.resize(d);
    m.value[0] = number("value_0");
    if (d > 1) m.value[1] = number("value_1");
    m.pose.position = {number("receiver_x_m"), number("receiver_y_m")};
    m.origin = -1;
    if (col.count("origin")) {
      // A target's name, or `clutter` (or empty) for a false alarm.
      const std::string& origin = cells[col.at("origin")];
      std::vector<std::string> allowed;
      for (std::size_t i = 0; i < scenario.targets.size(); ++i) {
        if (scenario.targets[i].name == origin) m.origin = static_cast<int>(i);
        allowed.push_back(scenario.targets[i].name);
      }
      if (m.origin < 0 && !origin.empty() && origin != "clutter") {
        std::string list = "clutter";
        for (const auto& a : allowed) list += ", " + a;
        throw fail(line_no, start[col.at("origin")], "origin: unknown '" + origin + "'; allowed: " + list);
      }
    }
    m.pose.time_s = m.time_s;
    auto& list = out[static_cast<std::size_t>(r)];
    if (!list.empty() && m.time_s < list.back().time_s) {
      throw fail(line_no, start[col.at("time_s")], "time goes backwards within realisation " + std::to_string(static_cast<std::size_t>(r)));
    }
    list.push_back(std::move(m));
  }
  return out;
}

}  // namespace infosched
