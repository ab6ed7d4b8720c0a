#include "infosched/evaluation/evaluate_policy.hpp"

#include <time.h>

#include <cmath>

#include "infosched/metrics/position_bound.hpp"
#include "infosched/metrics/score.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched {

namespace {
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

PolicyEvaluation evaluate_policy(const Scenario& scenario, const Truth& truth, const Policy& policy,
                                 const TrackerOptions& tracker_options, const MetricOptions& metrics) {
  const double cpu_start = thread_cpu_s();
  PolicyEvaluation out;
  MultiBernoulliMixtureTracker tracker(tracker_options);
  Probe probe;
  probe.times = metrics.times(scenario.duration_s);
  out.bins.resize(probe.times.size());
  std::size_t bin = 0;
  probe.at = [&](double t) { out.bins[bin++] = score_estimates(truth, t, tracker.estimates(t), metrics); };
  RunRecord record = run_policy(scenario, truth, policy, &tracker, probe);
  add_position_bound(position_bound_mse(scenario, truth, record.pulses, probe.times, tracker_options), out.bins);
  for (const auto& d : record.decisions) out.decision_us.push_back(d.wall_us);
  std::size_t in_force = 0;
  for (const double t : probe.times) {
    while (in_force + 1 < record.decisions.size() && record.decisions[in_force + 1].time_s <= t) ++in_force;
    const auto poses = platform_poses(scenario, record.decisions, t);
    std::vector<PlatformSnapshot> snapshot;
    for (std::size_t p = 0; p < poses.size(); ++p) {
      const PlatformAction& a = record.decisions[in_force].action[p];
      snapshot.push_back({poses[p].position, a.sensor, a.setting});
    }
    out.platforms.push_back(std::move(snapshot));
  }
  count_track_continuity(truth, probe.times, out);
  time_to_first_track(truth, probe.times, out);
  out.tracker_counts = tracker.counts();
  out.degenerate_pulses = record.degenerate_pulses;
  out.stand_off_corrections = record.stand_off_corrections;
  out.budget_cuts = record.budget_cuts;
  out.final_cardinality = out.bins.empty() ? 0 : static_cast<int>(out.bins.back().cardinality);
  out.final_true_cardinality = out.bins.empty() ? 0 : static_cast<int>(out.bins.back().true_cardinality);
  out.decisions = std::move(record.decisions);
  out.cpu_s = thread_cpu_s() - cpu_start;
  return out;
}

}  // namespace infosched
