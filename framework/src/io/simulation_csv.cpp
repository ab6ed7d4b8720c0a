#include "infosched/io/simulation_csv.hpp"

#include <cmath>
#include <sstream>

namespace infosched {

namespace {

std::ostringstream csv_stream() {
  std::ostringstream s;
  s.precision(17);
  return s;
}

// Sample times 0, step, 2 step, ... up to and including the duration.
std::vector<double> sample_times(const Scenario& scenario) {
  std::vector<double> times;
  const auto n = static_cast<long>(std::floor(scenario.duration_s / scenario.truth_step_s + 1e-9));
  for (long k = 0; k <= n; ++k) times.push_back(static_cast<double>(k) * scenario.truth_step_s);
  return times;
}

std::string setting_text(const SensorSetting& s) {
  std::ostringstream out;
  out.precision(17);
  for (int i = 0; i < s.size(); ++i) out << (i ? ";" : "") << s[i];
  return out.str();
}

}  // namespace

std::string truth_csv(const Scenario& scenario, const std::vector<SimulatedRealisation>& runs) {
  auto s = csv_stream();
  s << "realisation,time_s,target,x_m,vx_mps,y_m,vy_mps\n";
  for (const auto& run : runs) {
    for (double t : sample_times(scenario)) {
      for (std::size_t i = 0; i < scenario.targets.size(); ++i) {
        const auto& trajectory = run.truth.targets()[i];
        if (!trajectory.present(t)) continue;
        const StateVector x = trajectory.state(t);
        s << run.realisation << ',' << t << ',' << scenario.targets[i].name << ',' << x[kX] << ','
          << x[kVx] << ',' << x[kY] << ',' << x[kVy] << '\n';
      }
    }
  }
  return s.str();
}

std::string platforms_csv(const Scenario& scenario, const std::vector<SimulatedRealisation>& runs) {
  auto s = csv_stream();
  s << "realisation,time_s,platform,x_m,y_m,vx_mps,vy_mps,sensor,setting\n";
  for (const auto& run : runs) {
    std::size_t d = 0;
    for (double t : sample_times(scenario)) {
      while (d + 1 < run.record.decisions.size() && run.record.decisions[d + 1].time_s <= t) ++d;
      const auto poses = platform_poses(scenario, run.record.decisions, t);
      for (std::size_t p = 0; p < scenario.platforms.size(); ++p) {
        const PlatformAction& a = run.record.decisions.at(d).action[p];
        s << run.realisation << ',' << t << ',' << scenario.platforms[p].name << ','
          << poses[p].position.x() << ',' << poses[p].position.y() << ',' << poses[p].velocity.x()
          << ',' << poses[p].velocity.y() << ','
          << scenario.platforms[p].sensors[static_cast<std::size_t>(a.sensor)].name << ','
          << setting_text(a.setting) << '\n';
      }
    }
  }
  return s.str();
}

std::string measurements_csv(const Scenario& scenario,
                             const std::vector<SimulatedRealisation>& runs) {
  auto s = csv_stream();
  s << "realisation,time_s,receiver,sensor,setting,value_0,value_1,origin,true_value_0,"
       "true_value_1,receiver_x_m,receiver_y_m\n";
  for (const auto& run : runs) {
    for (const Measurement& m : run.record.measurements) {
      const auto& platform = scenario.platforms[static_cast<std::size_t>(m.platform)];
      const auto value = [&](const MeasurementVector& v, int i) -> std::string {
        if (i >= v.size()) return "";
        std::ostringstream o;
        o.precision(17);
        o << v[i];
        return o.str();
      };
      s << run.realisation << ',' << m.time_s << ',' << platform.name << ','
        << platform.sensors[static_cast<std::size_t>(m.sensor)].name << ',' << setting_text(m.setting)
        << ',' << value(m.value, 0) << ',' << value(m.value, 1) << ','
        << (m.origin < 0 ? std::string("clutter")
                         : scenario.targets[static_cast<std::size_t>(m.origin)].name)
        << ',' << value(m.true_value, 0) << ',' << value(m.true_value, 1) << ','
        << m.pose.position.x() << ',' << m.pose.position.y() << '\n';
    }
  }
  return s.str();
}

}  // namespace infosched
