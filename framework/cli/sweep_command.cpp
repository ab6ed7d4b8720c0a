// `infosched sweep CONFIG --set key.path=v1,v2,... [--set ...] --out DIR`:
// the config run once per combination of the swept values, each point in its
// own folder (DIR/point_NN, with the config it ran), every point validated
// before any runs; DIR/sweep.csv holds every point's headline metrics per
// policy with 95% intervals, and DIR/sweep_<metric>.png plots one against the
// first swept value. `--variant NAME:key=v;key=v` names a set of changes made
// together (a study's "without splitting", "every piece"); the points are
// every variant crossed with every combination of the swept values, and a
// variant's folder is its name. `--resume` resumes every point from its
// records; under `mpirun -n K` each point's realisations are spread over the
// ranks.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "changed_config.hpp"
#include "commands.hpp"
#include "infosched/config/config_override.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/errors.hpp"
#include "infosched/io/atomic_file.hpp"
#include "plot_script.hpp"
#include "process_group.hpp"

namespace infosched::cli {

namespace {

struct SweepOptions {
  std::string config;
  std::vector<std::string> sets;
  std::vector<std::string> variants;
  std::vector<std::string> policies;  // empty: all
  std::string out;
  int runs = 0;
  int threads = 0;
  long long seed = -1;
  std::string metric = "rms_position_m";
  bool plot = true;
  bool resume = false;
};

// A named set of changes made together (`--variant NAME:key=v;key=v`).
struct Variant {
  std::string name;
  std::vector<ConfigOverride> changes;
};

Variant parse_variant(const std::string& text) {
  const auto colon = text.find(':');
  const std::string name = text.substr(0, colon);
  const bool name_ok = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
  if (colon == std::string::npos || !name_ok)
    throw ParameterError("--variant '" + text +
                         "': expected NAME:key.path=value;key.path=value (NAME of letters, digits, '_', '-', '.'; "
                         "nothing after ':' runs the config as it is)");
  Variant v{name, {}};
  std::stringstream items(text.substr(colon + 1));
  for (std::string item; std::getline(items, item, ';');) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw ParameterError("--variant " + name + ": '" + item + "' is not key.path=value");
    v.changes.push_back({item.substr(0, eq), item.substr(eq + 1)});
  }
  return v;
}

// The points: every variant (or none) crossed with every combination of the
// swept values, named for their folder.
struct Point {
  std::string name;
  std::string variant;
  std::vector<ConfigOverride> changes;
  std::vector<ConfigOverride> swept;  // the swept values alone, for sweep.csv
};

std::vector<Point> make_points(const std::vector<Variant>& variants,
                               const std::vector<std::pair<std::string, std::vector<std::string>>>& options) {
  const auto combinations = options.empty() ? std::vector<std::vector<ConfigOverride>>{{}} : sweep_points(options);
  const std::vector<Variant> each = variants.empty() ? std::vector<Variant>{Variant{}} : variants;
  std::vector<Point> points;
  for (const auto& v : each) {
    for (std::size_t i = 0; i < combinations.size(); ++i) {
      char number[32];
      std::snprintf(number, sizeof number, "%02zu", options.empty() ? 0 : i);
      std::string name = v.name.empty() ? "point_" + std::string(number) : v.name;
      if (!v.name.empty() && !options.empty()) name += "_" + std::string(number);
      Point p{name, v.name, v.changes, combinations[i]};
      p.changes.insert(p.changes.end(), combinations[i].begin(), combinations[i].end());
      points.push_back(std::move(p));
    }
  }
  return points;
}

// Mean and 95% half-width of a column of runs.csv for one policy.
struct Interval {
  double mean = std::nan("");
  double half_width = std::nan("");
  int n = 0;
};
Interval column_interval(const std::filesystem::path& runs_csv, const std::string& policy, const std::string& column) {
  std::ifstream in(runs_csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto col = std::find(header.begin(), header.end(), column) - header.begin();
  double sum = 0.0, sq = 0.0;
  Interval r;
  for (std::string row; std::getline(in, row);) {
    std::vector<std::string> cells;
    for (std::stringstream c(row); std::getline(c, line, ',');) cells.push_back(line);
    if (cells.size() <= static_cast<std::size_t>(col) || cells[1] != policy || cells[col].empty()) continue;
    const double v = std::stod(cells[col]);
    sum += v;
    sq += v * v;
    ++r.n;
  }
  if (r.n == 0) return r;
  r.mean = sum / r.n;
  const double var = r.n > 1 ? std::max(0.0, (sq - r.n * r.mean * r.mean) / (r.n - 1)) : 0.0;
  r.half_width = 1.96 * std::sqrt(var / r.n);
  return r;
}

std::string cell(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

int sweep(const SweepOptions& o) {
  std::vector<std::pair<std::string, std::vector<std::string>>> options;
  for (const auto& s : o.sets) options.push_back(parse_sweep_option(s));
  std::vector<Variant> variants;
  for (const auto& v : o.variants) {
    variants.push_back(parse_variant(v));
    for (std::size_t i = 0; i + 1 < variants.size(); ++i)
      if (variants[i].name == variants.back().name)
        throw ParameterError("--variant " + variants.back().name + " is given twice");
  }
  if (options.empty() && variants.empty())
    throw ParameterError("sweep needs at least one --set key.path=v1,v2,... or --variant NAME:key=value");
  const auto points = make_points(variants, options);
  read_text(o.config);  // an unreadable config is one error, not one per point
  const std::filesystem::path out(o.out);
  // Under MPI every rank validates every point and takes part in each
  // point's run (its realisations spread over the ranks); rank 0 alone
  // writes the outputs and prints.
  ProcessGroup& group = ProcessGroup::world();
  const bool lead = group.rank() == 0;
  const PrivateConfigDir private_dir(group.rank());

  // Every point is written and validated before anything runs.
  std::vector<std::filesystem::path> configs;
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::string label;
    for (const auto& p : points[i].changes) label += (label.empty() ? "" : ", ") + p.path + "=" + p.value;
    if (label.empty()) label = "the config as it is";
    std::filesystem::path file = private_dir.folder(out, points[i].name) / "config.yaml";
    try {
      file = write_changed_config(o.config, points[i].changes, file.parent_path(),
                                  "# Sweep point " + points[i].name + " of " + o.config + ": " + label + "\n" +
                                      "# (written by infosched sweep; the sweep reads the original, not this copy)\n");
      PluginRegistry registry = default_registry();
      const ExperimentConfig config = load_experiment_config(file, registry);
      instantiate_plugins(config);
      const std::vector<Policy> policies = build_policies(config);
      for (const auto& name : o.policies) find_policy(policies, name, file.string());
    } catch (const Error& e) {
      problems.push_back(points[i].name + " (" + label + "): " + e.what());
    }
    configs.push_back(file);
  }
  if (!problems.empty()) {
    if (!lead) return 2;
    for (const auto& p : problems) std::cerr << "infosched: error: sweep " << p << "\n";
    std::cerr << "infosched: error: " << problems.size() << " of " << points.size()
              << " sweep points are invalid; nothing was run\n";
    return 2;
  }

  for (std::size_t i = 0; i < points.size(); ++i) {
    if (lead) {
      std::cout << "== " << points[i].name << ":";
      for (const auto& p : points[i].changes) std::cout << " " << p.path << "=" << p.value;
      std::cout << "\n" << std::flush;
    }
    RunOptions run;
    run.config = configs[i].string();
    run.out = (out / points[i].name).string();
    run.policies = o.policies;
    run.resume = o.resume;
    run.runs = o.runs;
    run.threads = o.threads;
    run.seed = o.seed;
    run.plot = false;
    const int status = run_experiment(run);
    if (status != 0) return status;
  }
  if (!lead) return 0;

  // The table: one row per point and policy.
  std::ostringstream csv;
  csv << "point";
  if (!variants.empty()) csv << ",variant";
  for (const auto& [path, values] : options) csv << "," << quoted(path);
  csv << ",policy,realisations,rms_position_m,rms_ci95_low_m,rms_ci95_high_m,gospa_m,gospa_ci95_m,nees_mean,"
         "final_cardinality_correct,rms_over_pcrlb_paired\n";
  // rms_position_m and gospa_m here are over each realisation's time average
  // from averages_from_s (runs.csv), as summary.json's paired "all" window;
  // the other columns are summary.json's.
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::filesystem::path dir = configs[i].parent_path();
    const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
    for (const auto& policy : summary["policies"]) {
      const std::string name = policy["name"];
      // RMS from each realisation's time-averaged squared error, its interval
      // from theirs: sqrt of mean +- 1.96 standard errors.
      const Interval mse = column_interval(dir / "runs.csv", name, "mean_squared_position_error_m2");
      const Interval gospa = column_interval(dir / "runs.csv", name, "gospa_m");
      const auto json_number = [&](const char* key) {
        return policy.contains(key) && policy[key].is_number() ? policy[key].get<double>() : std::nan("");
      };
      csv << (variants.empty() ? std::to_string(i) : quoted(points[i].name));
      if (!variants.empty()) csv << "," << quoted(points[i].variant);
      for (const auto& p : points[i].swept) csv << "," << quoted(p.value);
      csv << "," << quoted(name) << "," << mse.n << "," << cell(std::sqrt(mse.mean)) << ","
          << cell(std::sqrt(std::max(0.0, mse.mean - mse.half_width))) << ","
          << cell(std::sqrt(mse.mean + mse.half_width)) << "," << cell(gospa.mean) << "," << cell(gospa.half_width)
          << "," << cell(json_number("nees_mean")) << "," << cell(json_number("final_cardinality_correct")) << ","
          << cell(json_number("rms_over_pcrlb_paired")) << "\n";
    }
  }
  write_file_atomically(out / "sweep.csv", csv.str());
  std::cout << points.size() << " sweep points; table in " << (out / "sweep.csv").string() << "\n";
  if (o.plot && !options.empty()) {
    const int status = run_plot_script({"sweep", (out / "sweep.csv").string(), options.front().first, o.metric,
                                        (out / ("sweep_" + o.metric + ".png")).string()});
    if (status != 0) std::cerr << "infosched: warning: plotting failed (exit " << status << "); the table is complete\n";
  }
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand(
      "sweep", "run a config once per combination of swept values, with a table and a plot of the metrics");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("CONFIG", o->config, "experiment config (YAML)")->required();
  cmd->add_option("--set", o->sets,
                  "key.path=v1,v2,...: values of one config entry (lists by [name] or [index], e.g. "
                  "policies[S2].reward.params.alpha=0.1,0.5); repeatable, the points are every combination");
  cmd->add_option("--variant", o->variants,
                  "NAME:key.path=value;key.path=value: changes made together, run as one point in DIR/NAME "
                  "(nothing after ':' is the config as it is); repeatable, crossed with the --set combinations");
  cmd->add_option("--policy", o->policies, "run only this policy (repeatable; default: all)");
  cmd->add_option("--out", o->out, "output directory: one folder per point, sweep.csv, the plot")->required();
  cmd->add_option("--runs", o->runs, "realisations per point (default: the config's)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", o->threads, "threads (default: the config's)")->check(CLI::Range(1, 256));
  cmd->add_option("--seed", o->seed, "seed (default: the config's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--metric", o->metric, "sweep.csv column to plot against the first swept value (no --set: no plot)")
      ->check(CLI::IsMember({"rms_position_m", "gospa_m", "nees_mean", "final_cardinality_correct",
                             "rms_over_pcrlb_paired"}));
  cmd->add_flag("!--no-plot", o->plot, "skip the plot");
  cmd->add_flag("--resume", o->resume, "reuse each point's realisations already recorded under its folder's records");
  cmd->callback([&selected, o] { selected = [o] { return sweep(*o); }; });
}

}  // namespace infosched::cli
