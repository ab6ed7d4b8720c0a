#include "infosched/app/sweep_runner.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "infosched/app/changed_config.hpp"
#include "infosched/app/loaded_experiment.hpp"
#include "infosched/app/process_group.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/errors.hpp"
#include "infosched/io/atomic_file.hpp"

namespace infosched::app {

namespace {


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
using Point = SweepPoint;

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

using SweptValues = std::vector<std::pair<std::string, std::vector<std::string>>>;

// Writes every point's changed config (under OUT, or this rank's private
// directory) and loads it as a run would: the configs in point order, and a
// problem per point that fails.
std::vector<std::filesystem::path> write_and_check(const SweepOptions& o, const std::vector<Point>& points,
                                                   const PrivateConfigDir& private_dir,
                                                   std::vector<std::string>& problems) {
  const std::filesystem::path out(o.out);
  std::vector<std::filesystem::path> configs;
  for (const Point& point : points) {
    std::string label;
    for (const auto& p : point.changes) label += (label.empty() ? "" : ", ") + p.path + "=" + p.value;
    if (label.empty()) label = "the config as it is";
    std::filesystem::path file = private_dir.folder(out, point.name) / "config.yaml";
    try {
      file = write_changed_config(o.config, point.changes, file.parent_path(),
                                  "# Sweep point " + point.name + " of " + o.config + ": " + label + "\n" +
                                      "# (written by infosched sweep; the sweep reads the original, not this copy)\n");
      PluginRegistry registry = default_registry();
      const ExperimentConfig config = load_experiment_config(file, registry);
      instantiate_plugins(config);
      const std::vector<Policy> policies = build_policies(config);
      for (const auto& name : o.policies) find_policy(policies, name, file.string());
    } catch (const Error& e) {
      problems.push_back(point.name + " (" + label + "): " + e.what());
    }
    configs.push_back(file);
  }
  return configs;
}

// sweep.csv: one row per point and policy. rms_position_m and gospa_m are
// over each realisation's time average from averages_from_s (runs.csv), as
// summary.json's paired "all" window; the other columns are summary.json's.
std::string sweep_table(const std::vector<Point>& points, const std::vector<std::filesystem::path>& configs,
                        bool with_variants, const SweptValues& options) {
  std::ostringstream csv;
  csv << "point";
  if (with_variants) csv << ",variant";
  for (const auto& [path, values] : options) csv << "," << quoted(path);
  csv << ",policy,realisations,rms_position_m,rms_ci95_low_m,rms_ci95_high_m,gospa_m,gospa_ci95_m,nees_mean,"
         "final_cardinality_correct,rms_over_pcrlb_paired\n";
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
      csv << (with_variants ? quoted(points[i].name) : std::to_string(i));
      if (with_variants) csv << "," << quoted(points[i].variant);
      for (const auto& p : points[i].swept) csv << "," << quoted(p.value);
      csv << "," << quoted(name) << "," << mse.n << "," << cell(std::sqrt(mse.mean)) << ","
          << cell(std::sqrt(std::max(0.0, mse.mean - mse.half_width))) << ","
          << cell(std::sqrt(mse.mean + mse.half_width)) << "," << cell(gospa.mean) << "," << cell(gospa.half_width)
          << "," << cell(json_number("nees_mean")) << "," << cell(json_number("final_cardinality_correct")) << ","
          << cell(json_number("rms_over_pcrlb_paired")) << "\n";
    }
  }
  return csv.str();
}

}  // namespace

SweepReport run_sweep(const SweepOptions& o, const std::function<void(const SweepPoint&)>& before,
                      const std::function<void(const SweepPoint&, const RunReport&)>& after) {
  SweptValues options;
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
  SweepReport report;
  report.points = make_points(variants, options);
  read_text(o.config);  // an unreadable config is one error, not one per point
  const std::filesystem::path out(o.out);
  report.table = out / "sweep.csv";
  // Under MPI every rank validates every point and takes part in each
  // point's run (its realisations spread over the ranks); rank 0 alone
  // writes the outputs.
  ProcessGroup& group = ProcessGroup::world();
  report.wrote_outputs = group.rank() == 0;
  const PrivateConfigDir private_dir(group.rank());
  // Every point is written and validated before anything runs.
  const std::vector<std::filesystem::path> configs = write_and_check(o, report.points, private_dir, report.problems);
  if (!report.problems.empty()) return report;
  for (std::size_t i = 0; i < report.points.size(); ++i) {
    const SweepPoint& point = report.points[i];
    if (before) before(point);
    RunOptions run;
    run.config = configs[i].string();
    run.out = (out / point.name).string();
    run.policies = o.policies;
    run.resume = o.resume;
    run.runs = o.runs;
    run.threads = o.threads;
    run.seed = o.seed;
    const RunReport done = run_experiment(run);
    if (after) after(point, done);
  }
  if (report.wrote_outputs) {
    write_file_atomically(report.table, sweep_table(report.points, configs, !variants.empty(), options));
  }
  return report;
}

}  // namespace infosched::app
