#include "infosched/app/serve_stream.hpp"

#include <nlohmann/json.hpp>

namespace infosched::app {

namespace {

using Line = nlohmann::ordered_json;

Line decide_line(double t) { return Line{{"type", "decide"}, {"time_s", t}}; }

Line setting_of(const SensorSetting& s) {
  Line out = Line::array();
  for (int i = 0; i < s.size(); ++i) out.push_back(s[i]);
  return out;
}

}  // namespace

std::string serve_stream(const Scenario& scenario, const RunRecord& record) {
  std::string out;
  // The loop decides at 0 and after each measurement it gets.
  std::size_t decision = 0;
  const auto decide = [&] {
    if (decision < record.decisions.size()) out += decide_line(record.decisions[decision++].time_s).dump() + "\n";
  };
  decide();
  for (const Measurement& m : record.measurements) {
    const PlatformSpec& platform = scenario.platforms[static_cast<std::size_t>(m.platform)];
    Line value = Line::array();
    for (int k = 0; k < m.value.size(); ++k) value.push_back(m.value[k]);
    Line line{{"type", "measurement"},
              {"time_s", m.time_s},
              {"platform", platform.name},
              {"sensor", platform.sensors[static_cast<std::size_t>(m.sensor)].name},
              {"setting", setting_of(m.setting)},
              {"value", value},
              {"position", Line::array({m.pose.position.x(), m.pose.position.y()})}};
    out += line.dump() + "\n";
    decide();
  }
  return out;
}

std::string served_actions(const Scenario& scenario, const RunRecord& record) {
  std::string out;
  for (const Decision& d : record.decisions) {
    Line actions = Line::array();
    for (std::size_t p = 0; p < d.action.size(); ++p) {
      const PlatformSpec& platform = scenario.platforms[p];
      const PlatformAction& a = d.action[p];
      actions.push_back({{"platform", platform.name},
                         {"sensor", platform.sensors[static_cast<std::size_t>(a.sensor)].name},
                         {"setting", setting_of(a.setting)},
                         {"velocity", Line::array({a.velocity.x(), a.velocity.y()})}});
    }
    out += Line{{"type", "actions"}, {"time_s", d.time_s}, {"actions", actions}}.dump() + "\n";
  }
  return out;
}

}  // namespace infosched::app
