// `infosched run CONFIG [--runs N] [--threads T] [--seed S] [--out DIR]`: every
// policy of the config over N realisations on common random numbers, with the
// tracker in the loop; summary.json, timeseries.csv and plots.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <cmath>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/io/atomic_file.hpp"
#include "infosched/io/realisation_record.hpp"
#include "infosched/metrics/aggregate.hpp"
#include "infosched/sim/parallel_runner.hpp"
#include "infosched/sim/policy_evaluation.hpp"
#include "infosched/util/suggest.hpp"
#include "infosched/version.hpp"
#include "plot_script.hpp"

namespace infosched::cli {

namespace {

struct RunOptions {
  std::string config;
  int runs = 0;     // 0: the config's
  int threads = 0;  // 0: the config's
  long long seed = -1;
  std::string out;
  std::vector<std::string> policies;  // empty: all
  bool plot = true;
  bool resume = false;
};

// FNV-1a: a stable fingerprint of what a run's records depend on.
std::string fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

// Progress on stderr: a bar with ETA on a terminal, a line per tenth otherwise.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}
  void step() {
    ++done_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done_ ? elapsed * static_cast<double>(total_ - done_) / static_cast<double>(done_) : 0.0;
    if (tty_) {
      const int width = 30;
      const int filled = static_cast<int>(width * done_ / total_);
      std::fprintf(stderr, "\r[%s%s] %zu/%zu realisations, %.0f s elapsed, ETA %.0f s",
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done_, total_, elapsed, eta);
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else if (done_ * 10 / total_ != (done_ - 1) * 10 / total_ || done_ == total_) {
      std::fprintf(stderr, "%zu/%zu realisations done (%.1f s)\n", done_, total_, elapsed);
    }
  }

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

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

// One row per realisation and policy, for users' own statistics.
std::string runs_csv(const std::vector<std::string>& names, const std::vector<double>& times, double from_s,
                     const std::vector<std::vector<PolicyEvaluation>>& results) {
  std::ostringstream s;
  s.precision(10);
  s << "realisation,policy,mean_squared_position_error_m2,final_squared_position_error_m2,ospa_m,"
       "final_cardinality_correct,gospa_m,track_breaks,label_switches\n";
  for (std::size_t r = 0; r < results.size(); ++r) {
    for (std::size_t p = 0; p < names.size(); ++p) {
      const PolicyEvaluation& e = results[r][p];
      const BinMetrics& last = e.bins.back();
      double ospa = 0.0;
      int n = 0;
      for (std::size_t k = 0; k < times.size(); ++k) {
        if (times[k] < from_s) continue;
        ospa += e.bins[k].ospa_m;
        ++n;
      }
      const double mse = realisation_mse(e, times, from_s, times.back());
      s << r << ',' << names[p] << ',' << (std::isfinite(mse) ? std::to_string(mse) : "") << ','
        << (last.assigned ? std::to_string(last.squared_error_m2 / last.assigned) : "") << ',' << (n ? ospa / n : 0.0)
        << ',' << (e.final_cardinality == e.final_true_cardinality ? 1 : 0) << ','
        << realisation_gospa(e, times, from_s, times.back()) << ',' << e.track_breaks << ',' << e.label_switches
        << '\n';
    }
  }
  return s.str();
}

// Per policy, time bin and platform: the most selected sensor (and its share
// of realisations), the most selected setting of that sensor, and the mean
// position. The paper's Fig. 4 and 5.
std::string actions_csv(const Scenario& scenario, const std::vector<std::string>& names,
                        const std::vector<double>& times, const std::vector<std::vector<PolicyEvaluation>>& results) {
  std::ostringstream s;
  s.precision(10);
  s << "time_s,policy,platform,sensor,sensor_share,setting,setting_share,mean_x_m,mean_y_m\n";
  const double n = static_cast<double>(results.size());
  for (std::size_t p = 0; p < names.size(); ++p) {
    for (std::size_t k = 0; k < times.size(); ++k) {
      for (std::size_t j = 0; j < scenario.platforms.size(); ++j) {
        std::map<int, int> sensors;
        Vector2 mean = Vector2::Zero();
        for (const auto& r : results) {
          const PlatformSnapshot& snap = r[p].platforms[k][j];
          ++sensors[snap.sensor];
          mean += snap.position / n;
        }
        const auto top = std::max_element(sensors.begin(), sensors.end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; });
        std::map<double, int> settings;
        for (const auto& r : results) {
          const PlatformSnapshot& snap = r[p].platforms[k][j];
          if (snap.sensor == top->first && snap.setting.size() > 0) ++settings[snap.setting[0]];
        }
        std::string setting, setting_share;
        if (!settings.empty()) {
          const auto best = std::max_element(settings.begin(), settings.end(),
                                             [](const auto& a, const auto& b) { return a.second < b.second; });
          std::ostringstream v;
          v.precision(10);
          v << best->first;
          setting = v.str();
          setting_share = std::to_string(best->second / static_cast<double>(top->second));
        }
        s << times[k] << ',' << names[p] << ',' << scenario.platforms[j].name << ','
          << scenario.platforms[j].sensors[static_cast<std::size_t>(top->first)].name << ',' << top->second / n << ','
          << setting << ',' << setting_share << ',' << mean.x() << ',' << mean.y() << '\n';
      }
    }
  }
  return s.str();
}

// Every realisation's platform positions and the targets' true positions at
// the metric times (the paper's Fig. 8 and the density of paths).
std::string paths_csv(const Scenario& scenario, const std::vector<std::string>& names,
                      const std::vector<double>& times, std::uint64_t seed,
                      const std::vector<std::vector<PolicyEvaluation>>& results) {
  std::ostringstream s;
  s.precision(8);
  s << "realisation,policy,kind,name,time_s,x_m,y_m\n";
  for (std::size_t r = 0; r < results.size(); ++r) {
    const Truth truth(scenario, seed, r);
    for (std::size_t k = 0; k < times.size(); ++k) {
      for (std::size_t i = 0; i < scenario.targets.size(); ++i) {
        if (!truth.targets()[i].present(times[k])) continue;
        const StateVector x = truth.targets()[i].state(times[k]);
        s << r << ",," << "target," << scenario.targets[i].name << ',' << times[k] << ',' << x[kX] << ',' << x[kY] << '\n';
      }
      for (std::size_t p = 0; p < names.size(); ++p) {
        for (std::size_t j = 0; j < scenario.platforms.size(); ++j) {
          const Vector2& pos = results[r][p].platforms[k][j].position;
          s << r << ',' << names[p] << ",platform," << scenario.platforms[j].name << ',' << times[k] << ',' << pos.x()
            << ',' << pos.y() << '\n';
        }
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

int run(const RunOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  PluginRegistry registry = default_registry();
  const ExperimentConfig config = load_experiment_config(o.config, registry);
  const Scenario scenario = build_scenario(config);
  std::vector<Policy> policies = build_policies(config);
  if (!o.policies.empty()) {
    std::vector<Policy> chosen;
    for (const auto& wanted : o.policies) chosen.push_back(find_policy(policies, wanted, o.config));
    policies = std::move(chosen);
  }
  const auto runs = static_cast<std::size_t>(o.runs > 0 ? o.runs : config.experiment.realisations);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(config.experiment.threads);
  const std::uint64_t seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : config.experiment.seed;
  const std::filesystem::path out = o.out.empty() ? config.experiment.output_dir : std::filesystem::path(o.out);
  const std::vector<double> times = config.metrics.times(scenario.duration_s);

  // Records depend on the config text, the seed and the policies run.
  std::ifstream config_in(o.config);
  std::stringstream config_text;
  config_text << config_in.rdbuf();
  std::string key = config_text.str() + "\nseed=" + std::to_string(seed);
  for (const auto& p : policies) key += "\npolicy=" + p.name;
  key += "\nrecord_format=4";
  const std::string print = fingerprint(key);

  Progress progress(runs);
  std::atomic<std::size_t> resumed{0};
  const auto results = run_realisations<std::vector<PolicyEvaluation>>(
      runs, threads,
      [&](std::size_t r) {
        if (o.resume) {
          if (auto record = read_record(out, r, print)) {
            if (record->policies.size() == policies.size()) {
              ++resumed;
              return std::move(record->policies);
            }
          }
        }
        const Truth truth(scenario, seed, r);
        std::vector<PolicyEvaluation> per_policy;
        for (const Policy& p : policies) {
          per_policy.push_back(evaluate_policy(scenario, truth, p, config.tracker, config.metrics));
        }
        write_record(out, r, RealisationRecord{print, per_policy});
        return per_policy;
      },
      [&](std::size_t) { progress.step(); });
  if (o.resume) std::printf("resumed %zu of %zu realisations from %s\n", resumed.load(), runs, (out / "records").string().c_str());

  std::vector<PolicySummary> summaries;
  std::vector<std::vector<const PolicyEvaluation*>> columns(policies.size());
  for (std::size_t p = 0; p < policies.size(); ++p) {
    for (const auto& r : results) columns[p].push_back(&r[p]);
    summaries.push_back(summarise(policies[p].name, times, columns[p], config.metrics.average_from_s,
                                  config.metrics.ospa_order));
  }
  std::vector<ComparisonWindow> windows{{"all", config.metrics.average_from_s, scenario.duration_s}};
  windows.insert(windows.end(), config.metrics.windows.begin(), config.metrics.windows.end());
  for (std::size_t p = 0; p < policies.size(); ++p) {
    for (const auto& w : windows) {
      summaries[p].comparisons.push_back(compare(w.name, w.from_s, w.to_s, times, columns[p], columns[0]));
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json summary{{"config", o.config}, {"runs", runs}, {"seed", seed}, {"threads", threads},
                         {"wall_s", wall_s}, {"version", std::string(library_version())},
                         {"averages_from_s", config.metrics.average_from_s}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& s : summaries) {
    list.push_back({{"name", s.name},
                    {"rms_position_m", number(s.rms_position_m)},
                    {"rms_position_final_m", number(s.rms_position_final_m)},
                    {"pcrlb_position_m", number(s.pcrlb_position_m)},
                    {"rms_over_pcrlb", number(s.rms_position_m / s.pcrlb_position_m)},
                    {"rms_over_pcrlb_paired", number(s.rms_over_pcrlb_paired)},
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
                    {"rejected_updates", s.rejected_updates},
                    {"degenerate_pulses", s.degenerate_pulses},
                    {"decision_time_us", {{"median", number(s.decision_time_median_us)},
                                          {"p99", number(s.decision_time_p99_us)}}},
                    {"cpu_s", number(s.cpu_s)},
                    {"paired_vs_" + summaries.front().name, paired_json(s.comparisons)}});
  }
  summary["policies"] = list;
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  write_file_atomically(out / "timeseries.csv", timeseries_csv(summaries));
  std::vector<std::string> names;
  for (const auto& p : policies) names.push_back(p.name);
  write_file_atomically(out / "runs.csv", runs_csv(names, times, config.metrics.average_from_s, results));
  write_file_atomically(out / "actions.csv", actions_csv(scenario, names, times, results));
  write_file_atomically(out / "paths.csv", paths_csv(scenario, names, times, seed, results));

  std::printf("%-16s %10s %10s %10s %8s %9s %12s\n", "policy", "RMS (m)", "final (m)", "PCRLB (m)", "RMS/CRB",
              "card.err", "decision us");
  for (const auto& s : summaries) {
    std::printf("%-16s %10.2f %10.2f %10.2f %8.2f %9.3f %12.1f\n", s.name.c_str(), s.rms_position_m,
                s.rms_position_final_m, s.pcrlb_position_m, s.rms_position_m / s.pcrlb_position_m,
                s.cardinality_error, s.decision_time_median_us);
  }
  std::printf("%zu realisations in %.1f s; results in %s\n", runs, wall_s, out.string().c_str());
  // Measurements that did not reach the tracker whole are reported, once per run.
  for (const auto& s : summaries) {
    if (s.rejected_updates > 0 || s.degenerate_pulses > 0) {
      std::fprintf(stderr,
                   "infosched: warning: policy '%s': %lld component updates refused for numerical trouble (a sigma "
                   "point at the receiver, a covariance not positive definite) and %lld pulses not measured for "
                   "degenerate geometry, over all realisations (summary.json: rejected_updates, degenerate_pulses)\n",
                   s.name.c_str(), static_cast<long long>(s.rejected_updates),
                   static_cast<long long>(s.degenerate_pulses));
    }
  }
  if (o.plot) {
    const int status = run_plot_script({"run", out.string()});
    if (status != 0) {
      std::cerr << "infosched: warning: plotting failed (exit " << status << "); the results are complete\n";
    }
  }
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("run", "run every policy of a config over Monte Carlo realisations");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("CONFIG", o->config, "experiment config (YAML)")->required();
  cmd->add_option("--runs", o->runs, "realisations (default: the config's)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", o->threads, "threads (default: the config's)")->check(CLI::Range(1, 256));
  cmd->add_option("--seed", o->seed, "seed (default: the config's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", o->out, "output directory (default: the config's output_dir)");
  cmd->add_option("--policy", o->policies, "run only this policy (repeatable; default: all)");
  cmd->add_flag("!--no-plot", o->plot, "skip the plots");
  cmd->add_flag("--resume", o->resume, "reuse the realisations already recorded under OUT/records");
  cmd->callback([&selected, o] { selected = [o] { return run(*o); }; });
}

}  // namespace infosched::cli
