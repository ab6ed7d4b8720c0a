// `infosched track CONFIG --measurements FILE --out DIR`: the tracker alone
// over a recorded measurement log (app/log_replay.hpp).

#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "infosched/app/log_replay.hpp"

namespace infosched::cli {

namespace {

int track(const app::ReplayOptions& o) {
  const app::ReplayReport report = app::replay_log(o);
  if (!report.without_truth_rows.empty()) {
    std::string list;
    for (const std::size_t r : report.without_truth_rows) list += (list.empty() ? "" : ", ") + std::to_string(r);
    std::fprintf(stderr, "infosched: warning: %s has no row of realisation(s) %s: scored as having no target\n",
                 o.truth.c_str(), list.c_str());
  }
  if (report.score) {
    const PolicySummary& s = *report.score;
    char bound[48] = "none (scored against a truth file)";
    if (std::isfinite(s.pcrlb_position_m)) std::snprintf(bound, sizeof bound, "%.2f m", s.pcrlb_position_m);
    std::printf("RMS %.2f m (final %.2f m), PCRLB %s, OSPA %.2f m, GOSPA %.2f m, NEES %.2f\n", s.rms_position_m,
                s.rms_position_final_m, bound, s.ospa_m, s.gospa_m, s.nees_mean);
  }
  std::cout << "tracked " << report.measurements << " measurements of " << report.realisations
            << " realisation(s); wrote " << report.tracks.string() << "\n";
  return 0;
}

}  // namespace

void add_track_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("track", "run the tracker alone over a recorded measurement log");
  auto o = std::make_shared<app::ReplayOptions>();
  cmd->add_option("CONFIG", o->config, "experiment config (YAML): receivers, sensors, tracker")->required();
  cmd->add_option("--measurements", o->measurements, "measurements.csv (the format of infosched simulate)")->required();
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->add_option("--set", o->sets,
                  "key.path=value: a config value changed, e.g. a tracker option (as run --set; the changed "
                  "config is written to OUT/config.yaml)");
  cmd->add_flag("--score", o->score,
                "score the tracks against the config's truth (same seed and realisations; as after simulate): "
                "summary.json with RMS, bound, OSPA, NEES");
  cmd->add_option("--truth", o->truth,
                  "score the tracks against this truth instead (truth.csv's format: realisation, time_s, target, "
                  "x_m, vx_mps, y_m, vy_mps; a target present from its first row to its last); implies --score, "
                  "without the bound");
  cmd->add_flag("--associations", o->associations,
                "write associations.csv: for each measurement, the track the most probable hypothesis gave it to "
                "or the track it started");
  cmd->callback([&selected, o] { selected = [o] { return track(*o); }; });
}

}  // namespace infosched::cli
