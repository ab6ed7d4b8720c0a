#include "infosched/io/realisation_record.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>
#include <type_traits>

#include "infosched/errors.hpp"
#include "infosched/io/atomic_file.hpp"
#include "io/tracker_counts_json.hpp"

namespace infosched {

namespace {

using nlohmann::json;

constexpr double kNoDelay = std::numeric_limits<double>::quiet_NaN();

// A target never tracked is null (JSON has no NaN).
json delays_json(const std::vector<double>& delays) {
  json out = json::array();
  for (const double d : delays) out.push_back(std::isfinite(d) ? json(d) : json(nullptr));
  return out;
}

json to_json(const PolicyEvaluation& e) {
  json bins = json::array();
  for (const auto& b : e.bins) {
    std::apply([&](const auto&... field) { bins.push_back(json::array({json(field)...})); },
               BinMetrics::recorded_fields(b));
  }
  json platforms = json::array();
  for (const auto& bin : e.platforms) {
    json row = json::array();
    for (const auto& p : bin) {
      std::vector<double> setting;
      for (int i = 0; i < p.setting.size(); ++i) setting.push_back(p.setting[i]);
      row.push_back({p.position.x(), p.position.y(), p.sensor, setting});
    }
    platforms.push_back(row);
  }
  return {{"bins", bins},
          {"decision_us", e.decision_us},
          {"cpu_s", e.cpu_s},
          {"final_cardinality", e.final_cardinality},
          {"final_true_cardinality", e.final_true_cardinality},
          {"track_breaks", e.track_breaks},
          {"label_switches", e.label_switches},
          {"first_track_delay_s", delays_json(e.first_track_delay_s)},
          {"degenerate_pulses", e.degenerate_pulses},
          {"stand_off_corrections", e.stand_off_corrections},
          {"budget_cuts", e.budget_cuts},
          {"tracker_counts", tracker_counts_json(e.tracker_counts)},
          {"platforms", platforms}};
}

PolicyEvaluation from_json(const json& j) {
  PolicyEvaluation e;
  for (const auto& j_bin : j.at("bins")) {
    BinMetrics b;
    std::size_t i = 0;
    // Fields added after a record was written are missing from its end: their defaults.
    const auto read = [&](auto& field) {
      if (i < j_bin.size()) field = j_bin.at(i).get<std::remove_cvref_t<decltype(field)>>();
      ++i;
    };
    std::apply([&](auto&... field) { (read(field), ...); }, BinMetrics::recorded_fields(b));
    e.bins.push_back(std::move(b));
  }
  e.decision_us = j.at("decision_us").get<std::vector<double>>();
  e.cpu_s = j.at("cpu_s").get<double>();
  e.final_cardinality = j.at("final_cardinality").get<int>();
  e.final_true_cardinality = j.at("final_true_cardinality").get<int>();
  e.track_breaks = j.at("track_breaks").get<int>();
  e.label_switches = j.at("label_switches").get<int>();
  // Records written before the delays existed hold none.
  if (const auto d = j.find("first_track_delay_s"); d != j.end()) {
    for (const auto& v : *d) e.first_track_delay_s.push_back(v.is_number() ? v.get<double>() : kNoDelay);
  }
  e.degenerate_pulses = j.at("degenerate_pulses").get<int>();
  e.stand_off_corrections = j.at("stand_off_corrections").get<int>();
  e.budget_cuts = j.value("budget_cuts", 0);  // none in records written before the budget existed
  // Records written before the counters existed hold none: zero.
  if (const auto c = j.find("tracker_counts"); c != j.end()) {
    for (const auto& f : TrackerCounts::fields()) e.tracker_counts.*f.value = c->value(f.name, std::int64_t{0});
  }
  // Records written before the refused updates were a tracker count hold
  // them beside the counts.
  if (const auto r = j.find("rejected_updates"); r != j.end()) e.tracker_counts.rejected_updates = r->get<std::int64_t>();
  for (const auto& row : j.at("platforms")) {
    std::vector<PlatformSnapshot> bin;
    for (const auto& p : row) {
      PlatformSnapshot s;
      s.position = {p.at(0).get<double>(), p.at(1).get<double>()};
      s.sensor = p.at(2).get<int>();
      for (double v : p.at(3).get<std::vector<double>>()) s.setting.push_back(v);
      bin.push_back(s);
    }
    e.platforms.push_back(std::move(bin));
  }
  return e;
}

}  // namespace

std::filesystem::path record_path(const std::filesystem::path& output_dir, std::size_t realisation) {
  char name[32];
  std::snprintf(name, sizeof name, "r%06zu.json", realisation);
  return output_dir / "records" / name;
}

std::string record_text(const RealisationRecord& record) {
  json policies = json::array();
  for (const auto& p : record.policies) policies.push_back(to_json(p));
  return json{{"fingerprint", record.fingerprint}, {"policies", policies}}.dump();
}

RealisationRecord parse_record(const std::string& text, const std::string& fingerprint, const std::string& where) {
  try {
    const json j = json::parse(text);
    RealisationRecord r;
    r.fingerprint = j.at("fingerprint").get<std::string>();
    if (r.fingerprint != fingerprint) {
      throw Error(where + " belongs to another run (config text, seed, policies, or the build or version of a plugin or the core differ); remove the output directory or choose another --out");
    }
    for (const auto& p : j.at("policies")) r.policies.push_back(from_json(p));
    return r;
  } catch (const json::exception& e) {
    throw Error("cannot read the record " + where + ": " + e.what());
  }
}

void write_record(const std::filesystem::path& output_dir, std::size_t realisation, const RealisationRecord& record) {
  write_file_atomically(record_path(output_dir, realisation), record_text(record));
}

std::optional<RealisationRecord> read_record(const std::filesystem::path& output_dir, std::size_t realisation,
                                             const std::string& fingerprint) {
  const auto path = record_path(output_dir, realisation);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return parse_record(text.str(), fingerprint, path.string());
}

}  // namespace infosched
