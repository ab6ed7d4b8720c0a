// `infosched track CONFIG --measurements FILE --out DIR`: the tracker alone
// over a recorded measurement log (the measurements.csv format of
// `infosched simulate`), writing its estimates at the config's metric times
// to DIR/tracks.csv. On the output of `simulate --tracks` it reproduces that
// run's tracks.csv exactly. With --associations, DIR/associations.csv says
// what the most probable hypothesis made of each measurement
// (io/associations_csv.hpp).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "changed_config.hpp"
#include "commands.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/io/associations_csv.hpp"
#include "infosched/io/atomic_file.hpp"
#include "infosched/io/run_outputs.hpp"
#include "infosched/io/measurement_log.hpp"
#include "infosched/io/tracks_csv.hpp"
#include "infosched/metrics/aggregate.hpp"
#include "infosched/metrics/position_bound.hpp"
#include "infosched/metrics/score.hpp"
#include "infosched/tracking/mht_tracker.hpp"

namespace infosched::cli {

namespace {

struct TrackOptions {
  std::string config;
  std::string measurements;
  std::string out;
  std::vector<std::string> sets;
  bool score = false;
  bool associations = false;
};

int track(const TrackOptions& o) {
  const PrivateConfigDir private_dir(0);
  const LoadedExperiment loaded(config_to_read(o.config, o.sets, o.out, private_dir, "track"));
  const ExperimentConfig& config = loaded.config;
  const Scenario& scenario = loaded.scenario;
  const auto log = read_measurement_log(o.measurements, scenario);
  const std::vector<double> times = config.metrics.times(scenario.duration_s);
  std::vector<TrackSnapshot> snapshots;
  std::vector<PolicyEvaluation> scored;
  std::vector<AssociationRecord> associations;
  std::size_t count = 0;
  for (const auto& [realisation, measurements] : log) {
    MhtTracker tracker(config.tracker);
    const Truth truth(scenario, config.experiment.seed, realisation);
    PolicyEvaluation evaluation;
    std::size_t next = 0;
    for (const double t : times) {
      // As in the closed loop: an estimate at t has every measurement up to t.
      for (; next < measurements.size() && measurements[next].time_s <= t; ++next) {
        const Measurement& m = measurements[next];
        const SensorInstance& sensor =
            scenario.platforms[static_cast<std::size_t>(m.platform)].sensors[static_cast<std::size_t>(m.sensor)];
        std::optional<AssociationProbe> probe;
        if (o.associations) probe.emplace(tracker);
        tracker.update(m, *sensor.model, sensor.false_alarm_rate_hz);
        if (probe) {
          associations.push_back({realisation, m, probe->after(tracker, m.time_s), tracker.best_probability(),
                                  tracker.hypotheses().size()});
        }
      }
      snapshots.push_back({realisation, t, tracker.estimates(t), tracker.best_probability()});
      if (o.score) evaluation.bins.push_back(score_estimates(truth, t, snapshots.back().estimates, config.metrics));
    }
    count += measurements.size();
    if (o.score) {
      // The bound along the logged measurements of each target (missed pulses
      // are not in a log, so with P_D < 1 it is slightly optimistic).
      std::vector<PulseRecord> pulses;
      for (const auto& m : measurements) {
        if (m.origin >= 0) pulses.push_back({m.time_s, m.platform, m.origin, m.sensor, m.setting, m.pose, true});
      }
      add_position_bound(position_bound_mse(scenario, truth, pulses, times, config.tracker), evaluation.bins);
      count_track_continuity(truth, times, evaluation);
      time_to_first_track(truth, times, evaluation);
      evaluation.rejected_updates = tracker.rejected_updates();
      evaluation.final_cardinality = static_cast<int>(evaluation.bins.back().cardinality);
      evaluation.final_true_cardinality = static_cast<int>(evaluation.bins.back().true_cardinality);
      scored.push_back(std::move(evaluation));
    }
  }
  const std::filesystem::path out = o.out;
  write_file_atomically(out / "tracks.csv", tracks_csv(snapshots));
  if (o.associations) write_file_atomically(out / "associations.csv", associations_csv(associations, scenario));
  if (o.score) {
    std::vector<const PolicyEvaluation*> column;
    for (const auto& e : scored) column.push_back(&e);
    const PolicySummary s = summarise("replay", times, column, config.metrics.average_from_s, config.metrics.ospa_order);
    write_file_atomically(out / "summary.json", replay_summary_json(o.config, o.measurements, scored.size(),
                                                                    config.metrics.average_from_s, s));
    std::printf("RMS %.2f m (final %.2f m), PCRLB %.2f m, OSPA %.2f m, NEES %.2f\n", s.rms_position_m,
                s.rms_position_final_m, s.pcrlb_position_m, s.ospa_m, s.nees_mean);
  }
  std::cout << "tracked " << count << " measurements of " << log.size() << " realisation(s); wrote "
            << (out / "tracks.csv").string() << "\n";
  return 0;
}

}  // namespace

void add_track_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("track", "run the tracker alone over a recorded measurement log");
  auto o = std::make_shared<TrackOptions>();
  cmd->add_option("CONFIG", o->config, "experiment config (YAML): receivers, sensors, tracker")->required();
  cmd->add_option("--measurements", o->measurements, "measurements.csv (the format of infosched simulate)")->required();
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->add_option("--set", o->sets,
                  "key.path=value: a config value changed, e.g. a tracker option (as run --set; the changed "
                  "config is written to OUT/config.yaml)");
  cmd->add_flag("--score", o->score,
                "score the tracks against the config's truth (same seed and realisations; as after simulate): "
                "summary.json with RMS, bound, OSPA, NEES");
  cmd->add_flag("--associations", o->associations,
                "write associations.csv: for each measurement, the track the most probable hypothesis gave it to "
                "or the track it started");
  cmd->callback([&selected, o] { selected = [o] { return track(*o); }; });
}

}  // namespace infosched::cli
