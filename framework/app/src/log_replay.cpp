#include "infosched/app/log_replay.hpp"

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "infosched/app/changed_config.hpp"
#include "infosched/app/loaded_experiment.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/io/associations_csv.hpp"
#include "infosched/io/atomic_file.hpp"
#include "infosched/io/measurement_log.hpp"
#include "infosched/io/run_outputs.hpp"
#include "infosched/io/tracks_csv.hpp"
#include "infosched/io/truth_file.hpp"
#include "infosched/metrics/position_bound.hpp"
#include "infosched/metrics/score.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched::app {

namespace {

// A realisation the file has no row of had no target present.
Truth truth_of(const std::map<std::size_t, std::vector<TruthFileTarget>>& file, std::size_t realisation,
               std::uint64_t seed, std::vector<std::size_t>& without_rows) {
  std::vector<TargetTrajectory> targets;
  if (const auto it = file.find(realisation); it != file.end()) {
    for (const auto& t : it->second) targets.push_back(t.trajectory);
  } else {
    without_rows.push_back(realisation);
  }
  return Truth(seed, realisation, std::move(targets));
}

}  // namespace

ReplayReport replay_log(const ReplayOptions& o) {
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
  ReplayReport report;
  const bool score = o.score || !o.truth.empty();
  std::map<std::size_t, std::vector<TruthFileTarget>> truth_file;
  if (!o.truth.empty()) truth_file = read_truth_file(o.truth);
  for (const auto& [realisation, measurements] : log) {
    MultiBernoulliMixtureTracker tracker(config.tracker);
    const Truth truth = o.truth.empty()
                            ? Truth(scenario, config.experiment.seed, realisation)
                            : truth_of(truth_file, realisation, config.experiment.seed, report.without_truth_rows);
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
      if (score) evaluation.bins.push_back(score_estimates(truth, t, snapshots.back().estimates, config.metrics));
    }
    count += measurements.size();
    if (score) {
      // The bound along the logged measurements of each target (missed pulses
      // are not in a log, so with P_D < 1 it is slightly optimistic); a log's
      // origins name the config's targets, so not against a truth file.
      if (o.truth.empty()) {
        std::vector<PulseRecord> pulses;
        for (const auto& m : measurements) {
          if (m.origin >= 0) pulses.push_back({m.time_s, m.platform, m.origin, m.sensor, m.setting, m.pose, true});
        }
        add_position_bound(position_bound_mse(scenario, truth, pulses, times, config.tracker), evaluation.bins);
      }
      count_track_continuity(truth, times, evaluation);
      time_to_first_track(truth, times, evaluation);
      evaluation.final_cardinality = static_cast<int>(evaluation.bins.back().cardinality);
      evaluation.final_true_cardinality = static_cast<int>(evaluation.bins.back().true_cardinality);
      scored.push_back(std::move(evaluation));
    }
  }
  const std::filesystem::path out = o.out;
  write_file_atomically(out / "tracks.csv", tracks_csv(snapshots));
  if (o.associations) write_file_atomically(out / "associations.csv", associations_csv(associations, scenario));
  if (score) {
    std::vector<const PolicyEvaluation*> column;
    for (const auto& e : scored) column.push_back(&e);
    const PolicySummary s = summarise("replay", times, column, config.metrics.average_from_s, config.metrics.ospa_order);
    write_file_atomically(out / "summary.json", replay_summary_json(o.config, o.measurements, o.truth, scored.size(),
                                                                    config.metrics.average_from_s, s));
    report.score = s;
  }
  report.tracks = out / "tracks.csv";
  report.measurements = count;
  report.realisations = log.size();
  return report;
}

}  // namespace infosched::app
