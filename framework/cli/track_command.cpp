// `infosched track CONFIG --measurements FILE --out DIR`: the tracker alone
// over a recorded measurement log (the measurements.csv format of
// `infosched simulate`), writing its estimates at the config's metric times
// to DIR/tracks.csv. On the output of `simulate --tracks` it reproduces that
// run's tracks.csv exactly.

#include <iostream>

#include "commands.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/io/atomic_file.hpp"
#include "infosched/io/measurement_log.hpp"
#include "infosched/io/tracks_csv.hpp"
#include "infosched/tracking/mht_tracker.hpp"

namespace infosched::cli {

namespace {

struct TrackOptions {
  std::string config;
  std::string measurements;
  std::string out;
};

int track(const TrackOptions& o) {
  PluginRegistry registry = PluginRegistry::with_default_paths();
  for (const auto& problem : registry.load_problems()) std::cerr << "infosched: warning: " << problem << "\n";
  const ExperimentConfig config = load_experiment_config(o.config, registry);
  const Scenario scenario = build_scenario(config);
  const auto log = read_measurement_log(o.measurements, scenario);
  const std::vector<double> times = config.metrics.times(scenario.duration_s);
  std::vector<TrackSnapshot> snapshots;
  std::size_t count = 0;
  for (const auto& [realisation, measurements] : log) {
    MhtTracker tracker(config.tracker);
    std::size_t next = 0;
    for (const double t : times) {
      // As in the closed loop: an estimate at t has every measurement up to t.
      for (; next < measurements.size() && measurements[next].time_s <= t; ++next) {
        const Measurement& m = measurements[next];
        const SensorInstance& sensor =
            scenario.platforms[static_cast<std::size_t>(m.platform)].sensors[static_cast<std::size_t>(m.sensor)];
        tracker.update(m, *sensor.model, sensor.false_alarm_rate_hz);
      }
      snapshots.push_back({realisation, t, tracker.estimates(t), tracker.best_probability()});
    }
    count += measurements.size();
  }
  const std::filesystem::path out = o.out;
  write_file_atomically(out / "tracks.csv", tracks_csv(snapshots));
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
  cmd->callback([&selected, o] { selected = [o] { return track(*o); }; });
}

}  // namespace infosched::cli
