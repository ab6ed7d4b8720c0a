#include "infosched/io/run_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "infosched/sim/truth.hpp"
#include "infosched/version.hpp"
#include "io/tracker_counts_json.hpp"

namespace infosched {

RunsCsv::RunsCsv(const std::filesystem::path& path, std::vector<std::string> names, std::vector<double> times,
                 double from_s)
    : file_(path), names_(std::move(names)), times_(std::move(times)), from_s_(from_s) {
  file_.write(
      "realisation,policy,mean_squared_position_error_m2,final_squared_position_error_m2,ospa_m,"
      "final_cardinality_correct,gospa_m,track_breaks,label_switches,nees_mean,first_track_delay_s\n");
}

void RunsCsv::add(std::size_t r, const std::vector<PolicyEvaluation>& policies) {
  std::ostringstream s;
  s.precision(10);
  for (std::size_t p = 0; p < names_.size(); ++p) {
    const PolicyEvaluation& e = policies[p];
    const BinMetrics& last = e.bins.back();
    double ospa = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < times_.size(); ++k) {
      if (times_[k] < from_s_) continue;
      ospa += e.bins[k].ospa_m;
      ++n;
    }
    const double mse = realisation_mse(e, times_, from_s_, times_.back());
    s << r << ',' << names_[p] << ',' << (std::isfinite(mse) ? std::to_string(mse) : "") << ','
      << (last.assigned ? std::to_string(last.squared_error_m2 / last.assigned) : "") << ',' << (n ? ospa / n : 0.0)
      << ',' << (e.final_cardinality == e.final_true_cardinality ? 1 : 0) << ','
      << realisation_gospa(e, times_, from_s_, times_.back()) << ',' << e.track_breaks << ',' << e.label_switches
      << ',';
    const double nees = realisation_nees(e, times_, from_s_, times_.back());
    if (std::isfinite(nees)) s << nees;
    s << ',';
    // The mean over this realisation's targets that appear after the start
    // and were tracked; empty if there are none.
    double delay = 0.0;
    int tracked = 0;
    for (const double d : e.first_track_delay_s) {
      if (!std::isfinite(d)) continue;
      delay += d;
      ++tracked;
    }
    if (tracked) s << delay / tracked;
    s << '\n';
  }
  file_.write(s.str());
}

PathsCsv::PathsCsv(const std::filesystem::path& path, const Scenario& scenario, std::vector<std::string> names,
                   std::vector<double> times, std::uint64_t seed)
    : file_(path), scenario_(scenario), names_(std::move(names)), times_(std::move(times)), seed_(seed) {
  file_.write("realisation,policy,kind,name,time_s,x_m,y_m\n");
}

void PathsCsv::add(std::size_t r, const std::vector<PolicyEvaluation>& policies) {
  std::ostringstream s;
  s.precision(8);
  const Truth truth(scenario_, seed_, r);
  for (std::size_t k = 0; k < times_.size(); ++k) {
    for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
      if (!truth.targets()[i].present(times_[k])) continue;
      const StateVector x = truth.targets()[i].state(times_[k]);
      s << r << ",," << "target," << scenario_.targets[i].name << ',' << times_[k] << ',' << x[kX] << ',' << x[kY]
        << '\n';
    }
    for (std::size_t p = 0; p < names_.size(); ++p) {
      for (std::size_t j = 0; j < scenario_.platforms.size(); ++j) {
        const Vector2& pos = policies[p].platforms[k][j].position;
        s << r << ',' << names_[p] << ",platform," << scenario_.platforms[j].name << ',' << times_[k] << ','
          << pos.x() << ',' << pos.y() << '\n';
      }
    }
  }
  file_.write(s.str());
}

ActionTable::ActionTable(const Scenario& scenario, std::vector<std::string> names, std::vector<double> times,
                         std::size_t runs)
    : scenario_(scenario),
      names_(std::move(names)),
      times_(std::move(times)),
      runs_(static_cast<double>(runs)),
      cells_(names_.size() * times_.size() * scenario.platforms.size()) {}

void ActionTable::add(const std::vector<PolicyEvaluation>& policies) {
  std::size_t c = 0;
  for (std::size_t p = 0; p < names_.size(); ++p) {
    for (std::size_t k = 0; k < times_.size(); ++k) {
      for (std::size_t j = 0; j < scenario_.platforms.size(); ++j, ++c) {
        const PlatformSnapshot& snap = policies[p].platforms[k][j];
        Cell& cell = cells_[c];
        SensorCount& sensor = cell.sensors[snap.sensor];
        ++sensor.count;
        cell.mean += snap.position / runs_;
        if (snap.setting.size() > 0) {
          const auto it = sensor.settings.find(snap.setting[0]);
          if (it != sensor.settings.end()) {
            ++it->second;
          } else if (sensor.settings.size() < kMaxDistinctSettings) {
            sensor.settings.emplace(snap.setting[0], 1);
          }
        }
      }
    }
  }
}

std::string ActionTable::csv() const {
  std::ostringstream s;
  s.precision(10);
  s << "time_s,policy,platform,sensor,sensor_share,setting,setting_share,mean_x_m,mean_y_m\n";
  std::size_t c = 0;
  for (std::size_t p = 0; p < names_.size(); ++p) {
    for (std::size_t k = 0; k < times_.size(); ++k) {
      for (std::size_t j = 0; j < scenario_.platforms.size(); ++j, ++c) {
        const Cell& cell = cells_[c];
        // Ties: the lowest sensor index, the lowest setting value.
        const auto top = std::max_element(cell.sensors.begin(), cell.sensors.end(),
                                          [](const auto& a, const auto& b) { return a.second.count < b.second.count; });
        std::string setting, setting_share;
        const auto& settings = top->second.settings;
        if (!settings.empty()) {
          const auto best = std::max_element(settings.begin(), settings.end(),
                                             [](const auto& a, const auto& b) { return a.second < b.second; });
          std::ostringstream v;
          v.precision(10);
          v << best->first;
          setting = v.str();
          setting_share = std::to_string(best->second / static_cast<double>(top->second.count));
        }
        s << times_[k] << ',' << names_[p] << ',' << scenario_.platforms[j].name << ','
          << scenario_.platforms[j].sensors[static_cast<std::size_t>(top->first)].name << ','
          << top->second.count / runs_ << ',' << setting << ',' << setting_share << ',' << cell.mean.x() << ','
          << cell.mean.y() << '\n';
      }
    }
  }
  return s.str();
}

std::string timeseries_csv(const std::vector<PolicySummary>& policies) {
  std::ostringstream s;
  s.precision(10);
  s << "time_s,policy,rms_position_m,pcrlb_position_m,ospa_m,cardinality_mean,nees_mean,gospa_m,"
       "gospa_localisation_m,gospa_missed,gospa_false,uncovered_share,true_cardinality_mean\n";
  const auto cell = [](double v) {
    std::ostringstream c;
    c.precision(10);
    if (std::isfinite(v)) c << v;
    return c.str();
  };
  for (const auto& p : policies) {
    const TimeSeries& t = p.series;
    for (std::size_t k = 0; k < t.time_s.size(); ++k) {
      s << t.time_s[k] << ',' << p.name << ',' << cell(t.rms_position_m[k]) << ',' << cell(t.pcrlb_position_m[k])
        << ',' << cell(t.ospa_m[k]) << ',' << cell(t.cardinality_mean[k]) << ',' << cell(t.nees_mean[k]) << ','
        << cell(t.gospa_m[k]) << ',' << cell(t.gospa_localisation_m[k]) << ',' << cell(t.gospa_missed[k]) << ','
        << cell(t.gospa_false[k]) << ',' << cell(t.uncovered_share[k]) << ','
        << cell(t.true_cardinality_mean[k]) << '\n';
    }
  }
  return s.str();
}

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json paired_json(const std::vector<PairedComparison>& comparisons) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& c : comparisons) {
    out[c.window] = {{"from_s", c.from_s},
                     {"to_s", c.to_s},
                     {"rms_position_m", number(c.rms_position_m)},
                     {"reference_rms_position_m", number(c.reference_rms_position_m)},
                     {"mse_difference_m2", number(c.mse_difference_m2)},
                     {"mse_difference_ci95_m2", number(c.mse_difference_ci95_m2)},
                     {"realisations", c.realisations},
                     {"gospa_m", number(c.gospa_m)},
                     {"reference_gospa_m", number(c.reference_gospa_m)},
                     {"gospa_difference_m", number(c.gospa_difference_m)},
                     {"gospa_difference_ci95_m", number(c.gospa_difference_ci95_m)},
                     {"gospa_realisations", c.gospa_realisations}};
  }
  return out;
}

// How well a policy's tracks did: the figures a run's summary and a replay's
// share.
nlohmann::json tracking_figures(const PolicySummary& s) {
  return {{"rms_position_m", number(s.rms_position_m)},
          {"rms_position_final_m", number(s.rms_position_final_m)},
          {"pcrlb_position_m", number(s.pcrlb_position_m)},
          {"rms_over_pcrlb", number(s.rms_position_m / s.pcrlb_position_m)},
          {"rms_over_pcrlb_paired", number(s.rms_over_pcrlb_paired)},
          {"rms_over_pcrlb_paired_ci95", {number(s.rms_over_pcrlb_paired_low95), number(s.rms_over_pcrlb_paired_high95)}},
          {"ospa_m", number(s.ospa_m)},
          {"cardinality_error", number(s.cardinality_error)},
          {"final_cardinality_correct", number(s.final_cardinality_correct)},
          {"nees_mean", number(s.nees_mean)},
          {"gospa_m", number(s.gospa_m)},
          {"gospa_parts", {{"localisation_m", number(s.gospa_localisation_m)},
                           {"missed", number(s.gospa_missed)},
                           {"false", number(s.gospa_false)}}},
          {"uncovered_share", number(s.uncovered_share)},
          {"track_breaks_per_run", number(s.track_breaks)},
          {"label_switches_per_run", number(s.label_switches)},
          {"time_to_first_track", {{"appearing_targets", s.appearing_targets},
                                   {"mean_s", number(s.first_track_delay_s)},
                                   {"ci95_s", number(s.first_track_delay_ci95_s)},
                                   {"never_tracked_share", number(s.never_tracked_share)}}}};
}

}  // namespace

std::string replay_summary_json(const std::string& config, const std::string& measurements, const std::string& truth,
                                std::size_t realisations, double averages_from_s, const PolicySummary& replay) {
  nlohmann::json summary = tracking_figures(replay);
  summary["config"] = config;
  summary["measurements"] = measurements;
  summary["truth"] = truth.empty() ? nlohmann::json("config") : nlohmann::json(truth);
  summary["realisations"] = realisations;
  summary["averages_from_s"] = averages_from_s;
  return summary.dump(2) + "\n";
}

std::string summary_json(const RunDescription& run, const std::vector<PolicySummary>& policies) {
  nlohmann::json summary{{"config", run.config}, {"runs", run.runs}, {"seed", run.seed}, {"threads", run.threads},
                         {"wall_s", run.wall_s}, {"version", std::string(library_version())},
                         {"averages_from_s", run.averages_from_s},
                         {"peak_memory_mb", run.peak_memory_mb}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& s : policies) {
    nlohmann::json p = tracking_figures(s);
    p["name"] = s.name;
    p["degenerate_pulses"] = s.degenerate_pulses;
    p["stand_off_corrections"] = s.stand_off_corrections;
    p["budget_cuts"] = s.budget_cuts;
    p["tracker_counts"] = tracker_counts_json(s.tracker_counts);
    p["nees_refused"] = s.nees_refused;
    p["decision_time_us"] = {{"median", number(s.decision_time_median_us)}, {"p99", number(s.decision_time_p99_us)}};
    p["cpu_s"] = number(s.cpu_s);
    p["paired_vs_" + policies.front().name] = paired_json(s.comparisons);
    if (!s.comparisons_vs_random.empty()) p["paired_vs_random"] = paired_json(s.comparisons_vs_random);
    list.push_back(std::move(p));
  }
  summary["policies"] = list;
  return summary.dump(2) + "\n";
}

}  // namespace infosched
