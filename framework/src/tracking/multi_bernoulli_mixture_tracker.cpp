#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>
#include <utility>

#include "infosched/belief/target_share.hpp"
#include "infosched/errors.hpp"
#include "infosched/math/log_sum_exp.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "infosched/sensing/ukf_update.hpp"
#include "infosched/tracking/belief_reduction.hpp"
#include "infosched/tracking/component_split.hpp"
#include "infosched/tracking/first_detection.hpp"
#include "infosched/tracking/hypothesis_merge.hpp"
#include "infosched/tracking/ray_bearing_update.hpp"
#include "infosched/tracking/silent_interval.hpp"
#include "infosched/tracking/timed_bearing.hpp"
#include "measurement_step.hpp"

namespace infosched {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

TrackerOptions validated(TrackerOptions options) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw ParameterError("tracker: " + problem);
  return options;
}

}  // namespace

MultiBernoulliMixtureTracker::MultiBernoulliMixtureTracker(TrackerOptions options)
    : options_(validated(std::move(options))),
      ut_(options_.unscented),
      emitter_(options_),
      marginal_tentative_(options_.association.tentative == AssociationUpdate::kMarginal),
      marginal_uncontested_(options_.association.uncontested == AssociationUpdate::kMarginal),
      undetected_(options_.undetected, options_.model.target_lifetime_s),
      report_(options_.existence_report_threshold) {
  Hypothesis start{0.0, {}};
  for (const auto& mixture : options_.model.initial_tracks) {
    auto t = std::make_shared<Track>();
    t->id = next_id_++;
    t->density = mixture;
    t->density.normalise();
    start.tracks.push_back(std::move(t));
  }
  HypothesisCluster all;
  all.hypotheses.push_back(std::move(start));
  clusters_.push_back(std::move(all));
  joint_ = clusters_.front().hypotheses;
}

std::optional<BearingGeometry> MultiBernoulliMixtureTracker::ray_receiver(const Measurement& m,
                                                                          const SensorModel& sensor) const {
  return options_.ray_update.enabled ? sensor.bearing_geometry(m.pose, m.setting) : std::nullopt;
}

MixtureUpdate MultiBernoulliMixtureTracker::update_components(const GaussianMixture& density, const Measurement& m,
                                                              const SensorModel& sensor,
                                                              const std::optional<BearingGeometry>& bearing) {
  std::vector<double> log_terms;
  MixtureUpdate out;
  const double total_weight = density.total_weight();
  const auto add = [&](const GaussianComponent& prior, const UkfUpdate& u, double pd) {
    const double term = std::log(prior.weight) + std::log(pd) + u.log_likelihood;
    log_terms.push_back(term);
    out.components.push_back(u.posterior);
    out.components.back().weight = term;  // log, normalised below
    // No covariance outside the cone goes further than the update that made
    // it: every later step (prediction, gating, the report, the NEES) factors it.
    StateMatrix& p = out.components.back().covariance;
    if (!is_symmetric_positive_definite(p)) {
      p = repaired_covariance(p, 1e-9 * std::max(1.0, p.diagonal().maxCoeff()), "posterior covariance");
      ++counts_.covariance_repairs;
    }
  };
  for (const auto& c : density.components()) {
    try {
      if (bearing &&
          holds_receiver(c, bearing->receiver, ray_update_reach(options_.ray_update, bearing->noise_std_rad))) {
        const double pd = sensor.detection_probability(c.mean, m.pose, m.setting);
        if (pd > 0.0) {
          add(c, ray_bearing_update(c, m.value[0], bearing->noise_std_rad, bearing->receiver, options_.ray_update.rays),
              pd);
        }
        ++counts_.ray_updates;
        continue;
      }
      for (const auto& piece :
           split_for_update(c, sensor, m.pose, m.setting, split_for_weight(options_.split, c.weight / total_weight))) {
        const double pd = sensor.detection_probability(piece.mean, m.pose, m.setting);
        if (pd <= 0.0) continue;
        add(piece, ukf_update(piece, m.value, sensor, m.pose, m.setting, ut_), pd);
      }
    } catch (const NumericalError&) {
      // A component the sensor cannot see (sigma point at the sensor,
      // degenerate covariance) cannot have produced the measurement; the
      // density's other components still can.
      ++counts_.rejected_updates;
    }
  }
  out.log_position = out.components.empty() ? kMinusInfinity : log_sum_exp(log_terms);
  if (std::isfinite(out.log_position)) {
    for (auto& c : out.components) c.weight = std::exp(c.weight - out.log_position);
  }
  return out;
}

MixtureUpdate MultiBernoulliMixtureTracker::update_density(const GaussianMixture& density, const Measurement& m,
                                                           const SensorModel& sensor) {
  return update_components(density, m, sensor, ray_receiver(m, sensor));
}

MultiBernoulliMixtureTracker::Advanced MultiBernoulliMixtureTracker::advance(const TrackPtr& track, double t) const {
  if (t <= track->time_s) return {track, 0.0};
  const double tau = t - track->time_s;
  auto out = std::make_shared<Track>(*track);
  auto& components = out->density.components();
  for (auto& c : components) c = predict_component(c, options_.model.process_noise_q, tau);
  out->time_s = t;
  // Detections of each component (at mid-interval) by the known receivers.
  const StateMatrix to_mid = cv_transition(0.5 * tau);
  const auto& prior = track->density.components();
  const std::size_t n = prior.size();
  std::vector<double> weights(n), posterior(n);
  std::vector<ComponentSilence> silence(n);
  const bool timed = options_.scan_timing.missed_pulses && track->emitter.beam.locked();
  for (std::size_t a = 0; a < n; ++a) weights[a] = prior[a].weight;
  // With timed misses each component's pulses, sorted, one run after
  // another in `pulses`; the spans are set once it no longer grows.
  std::vector<MissedPulse> pulses;
  std::vector<std::size_t> first;
  if (timed) first.resize(n + 1, 0);
  for (std::size_t a = 0; a < n; ++a) {
    if (!timed) {
      silence[a].detection_rate_hz = detection_rate_at(to_mid * prior[a].mean);
      continue;
    }
    first[a] = pulses.size();
    silence[a].detection_rate_hz = detections_between(*track, prior[a], track->time_s, t, pulses);
    std::sort(pulses.begin() + static_cast<std::ptrdiff_t>(first[a]), pulses.end(),
              [](const MissedPulse& x, const MissedPulse& y) { return x.offset_s < y.offset_s; });
  }
  if (timed) {
    first[n] = pulses.size();
    for (std::size_t a = 0; a < n; ++a) {
      silence[a].pulses = std::span<const MissedPulse>(pulses.data() + first[a], first[a + 1] - first[a]);
    }
  }
  const SilentIntervalResult silent =
      silent_interval(track->existence, 1.0 / options_.model.target_lifetime_s, weights, silence, tau, posterior);
  for (std::size_t a = 0; a < components.size(); ++a) components[a].weight = posterior[a];
  out->existence = silent.existence;
  return {out, silent.log_likelihood};
}

double MultiBernoulliMixtureTracker::detections_between(const Track& track, const GaussianComponent& component,
                                                        double from_s, double to_s,
                                                        std::vector<MissedPulse>& pulses) const {
  double rate = 0.0;
  const StateVector mid = cv_transition(0.5 * (to_s - from_s)) * component.mean;
  const double outlier = options_.scan_timing.outlier_share;
  for (const Receiver& r : receivers_) {
    if (r.model == nullptr) continue;
    double pd = 0.0;
    try {
      pd = r.model->detection_probability(mid, r.pose, r.setting);
    } catch (const NumericalError&) {
      continue;  // a target at the receiver: it cannot be detected there
    }
    const bool times = timed_bearing(options_.scan_timing, options_.model.fixed_rate_at(r.platform, r.sensor), *r.model,
                                     r.pose, r.setting)
                           .has_value();
    // A pulse off the fitted beam (outlier_share) arrives as if at the pulse
    // rate, as the timing factor of a detection has it.
    PlatformPose moving = r.pose;
    moving.velocity = r.velocity;
    if (times && missed_pulses(track.emitter.beam, component, moving, r.velocity_change_mps, r.platform,
                               track.emitter.taken, from_s, to_s, (1.0 - outlier) * pd, pulses)) {
      rate += outlier * r.pulse_rate_hz * pd;
      continue;
    }
    rate += r.pulse_rate_hz * pd;
  }
  return rate;
}

double MultiBernoulliMixtureTracker::detection_rate_at(const StateVector& x) const {
  double rate = 0.0;
  for (const Receiver& r : receivers_) {
    if (r.model == nullptr) continue;
    try {
      rate += r.pulse_rate_hz * r.model->detection_probability(x, r.pose, r.setting);
    } catch (const NumericalError&) {
      // A target at the receiver: it cannot be detected there.
    }
  }
  return rate;
}

std::vector<double> MultiBernoulliMixtureTracker::undetected_detection_rates() const {
  std::vector<double> rates;
  rates.reserve(undetected_.cells());
  for (std::size_t c = 0; c < undetected_.cells(); ++c) rates.push_back(detection_rate_at(undetected_.cell_mean(c)));
  return rates;
}

double MultiBernoulliMixtureTracker::birth_rate_at(const Measurement& m, const SensorModel& sensor) const {
  const double rate = options_.model.birth_rate_hz;
  if (!options_.undetected.births || undetected_.cells() == 0 || !sensor.initiates_tracks()) return rate;
  const double volume = sensor.measurement_space(m.pose, m.setting).volume();
  const double first =
      first_detection_density(undetected_, options_.model.birth.velocity_std_mps, m.value, sensor, m.pose, m.setting);
  return rate + options_.model.pulse_rate_at(m.platform, m.sensor) * volume * first;
}

void MultiBernoulliMixtureTracker::add_undetected(BeliefView& view, double t) const {
  std::vector<double> expected(undetected_.cells());
  undetected_.predicted(t - time_s_, undetected_detection_rates(), expected);
  for (std::size_t c = 0; c < expected.size(); ++c) {
    if (!(expected[c] > 0.0)) continue;
    // Uniform over the cell, at rest on average with the birth's velocity
    // spread.
    BeliefComponent b;
    b.weight = expected[c];
    b.mean = undetected_.cell_mean(c);
    b.covariance = undetected_.cell_covariance(c, options_.model.birth.velocity_std_mps);
    b.target = static_cast<int>(c);
    b.existence = -std::expm1(-expected[c]);
    view.undetected.push_back(b);
  }
}

void MultiBernoulliMixtureTracker::tidy(GaussianMixture& density) const {
  density.normalise();
  density.prune(options_.budgets.component_prune_weight);
  if (options_.merge.component_distance > 0.0) density.merge(options_.merge.component_distance);
  density.reduce(static_cast<std::size_t>(options_.budgets.max_components));
}

bool MultiBernoulliMixtureTracker::is_tentative(const Track& track) const {
  return marginal_tentative_ && !track.confirmed;
}

bool MultiBernoulliMixtureTracker::may_confirm(const Track& track) const {
  return !(marginal_tentative_ && options_.association.tentative_until_beam) || track.emitter.beam.locked();
}

void MultiBernoulliMixtureTracker::remember_receiver(const Measurement& m, const SensorModel& sensor) {
  if (m.platform < 0) return;
  const auto p = static_cast<std::size_t>(m.platform);
  if (receivers_.size() <= p) receivers_.resize(p + 1);
  Receiver& r = receivers_[p];
  // Its velocity from its last two reports, which a replayed log holds too,
  // and how much that has been changing (the largest change lately, fading
  // by half every report).
  if (r.model != nullptr && m.time_s > r.pose.time_s) {
    const Vector2 velocity = (m.pose.position - r.pose.position) / (m.time_s - r.pose.time_s);
    if (r.reports > 1) r.velocity_change_mps = std::max((velocity - r.velocity).norm(), 0.5 * r.velocity_change_mps);
    r.velocity = velocity;
  }
  ++r.reports;
  r.platform = m.platform;
  r.sensor = m.sensor;
  r.model = &sensor;
  r.setting = m.setting;
  r.pose = m.pose;
  r.pose.time_s = m.time_s;
  r.pulse_rate_hz = options_.model.pulse_rate_at(m.platform, m.sensor);
}

void MultiBernoulliMixtureTracker::update(const Measurement& m, const SensorModel& sensor, double false_alarm_rate_hz) {
  if (m.time_s < time_s_) throw ParameterError("tracker: measurements must come in time order");
  if (!m.value.allFinite()) throw NumericalError("tracker: measurement value is not finite");
  if (undetected_.cells() > 0) undetected_.advance(m.time_s - time_s_, undetected_detection_rates());
  time_s_ = m.time_s;
  MeasurementStep step(*this, m, sensor, false_alarm_rate_hz);
  HypothesisCluster cluster = taking_cluster(step);
  const MeasurementStep::SharedTentative shared = step.shared_tentative(cluster.hypotheses);
  const MeasurementStep::Birth birth = step.birth(shared);
  MeasurementStep::Children children = step.children(cluster.hypotheses, shared, birth);
  step.share_tentative(children, shared, birth);
  step.merge_uncontested(children);
  remember_receiver(m, sensor);
  if (children.hypotheses.empty()) {
    // Nothing can explain it (no birth, no clutter, no reachable track): keep
    // the prediction and ignore the measurement.
    step.keep_prediction(cluster.hypotheses);
  } else {
    cluster.hypotheses = std::move(children.hypotheses);
  }
  prune_hypotheses(cluster.hypotheses);
  if (!options_.association.clusters) {
    clusters_.push_back(std::move(cluster));
    return;
  }
  cluster.competitions.push_back(Competition{m.time_s, step.competitors(cluster.hypotheses)});
  for (HypothesisCluster& part : split(std::move(cluster), m.time_s - options_.association.cluster_window_s)) {
    clusters_.push_back(std::move(part));
  }
  joint_ = best_of_product(clusters_, static_cast<std::size_t>(options_.budgets.max_hypotheses));
}

HypothesisCluster MultiBernoulliMixtureTracker::taking_cluster(MeasurementStep& step) {
  if (!options_.association.clusters) {
    HypothesisCluster all = std::move(clusters_.front());
    clusters_.clear();
    return all;
  }
  std::vector<HypothesisCluster> taking, others;
  for (HypothesisCluster& c : clusters_) {
    const bool holds_tracks =
        std::any_of(c.hypotheses.begin(), c.hypotheses.end(), [](const Hypothesis& h) { return !h.tracks.empty(); });
    if (!holds_tracks) continue;  // the empty start, or all its tracks ended
    if (step.may_have_produced(c.hypotheses)) {
      taking.push_back(std::move(c));
    } else {
      step.predict_untouched(c.hypotheses);
      prune_hypotheses(c.hypotheses);
      others.push_back(std::move(c));
    }
  }
  clusters_ = std::move(others);
  if (taking.size() == 1) return std::move(taking.front());
  return joined(taking, static_cast<std::size_t>(options_.budgets.max_hypotheses));
}

const std::vector<Hypothesis>& MultiBernoulliMixtureTracker::hypotheses() const {
  return options_.association.clusters ? joint_ : clusters_.front().hypotheses;
}

void MultiBernoulliMixtureTracker::prune_hypotheses(std::vector<Hypothesis>& hypotheses) {
  std::vector<double> logs;
  for (const auto& h : hypotheses) logs.push_back(h.log_weight);
  const double total = log_sum_exp(logs);
  if (!std::isfinite(total)) throw NumericalError("tracker: every hypothesis has zero probability");
  for (auto& h : hypotheses) h.log_weight -= total;
  std::stable_sort(hypotheses.begin(), hypotheses.end(),
                   [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
  counts_.merged_hypotheses += static_cast<std::int64_t>(
      merge_similar_hypotheses(hypotheses, options_.merge.hypothesis_distance, options_.merge.hypothesis_existence,
                               [this](GaussianMixture& density) { tidy(density); }));
  if (hypotheses.size() > static_cast<std::size_t>(options_.budgets.max_hypotheses)) {
    hypotheses.resize(static_cast<std::size_t>(options_.budgets.max_hypotheses));
  }
  if (options_.budgets.hypothesis_ratio > 0.0) {
    const double floor = hypotheses.front().log_weight + std::log(options_.budgets.hypothesis_ratio);
    std::erase_if(hypotheses, [&](const Hypothesis& h) { return h.log_weight < floor; });
  }
  logs.clear();
  for (const auto& h : hypotheses) logs.push_back(h.log_weight);
  const double kept = log_sum_exp(logs);
  for (auto& h : hypotheses) h.log_weight -= kept;
}

BeliefView MultiBernoulliMixtureTracker::belief(double t) const {
  BeliefView view;
  view.time_s = t;
  view.process_noise_q = options_.model.process_noise_q;
  // Hypotheses share unchanged tracks; a shared track's components appear once
  // with the summed share (rewards are linear in the component weights), under
  // the hypothesis and target index of its first occurrence. A track's share
  // of its hypothesis is its existence over the hypothesis' expected number
  // of targets; tracks below the existence floor are left out.
  struct Entry {
    const Track* track;
    int hypothesis;
    int target;
    double share;
  };
  std::vector<Entry> seen;
  std::unordered_map<const Track*, std::size_t> index_of;  // into seen
  const std::vector<Hypothesis>& joint = hypotheses();
  for (std::size_t h = 0; h < joint.size(); ++h) {
    const Hypothesis& hyp = joint[h];
    const double p = std::exp(hyp.log_weight);
    view.hypothesis_probabilities.push_back(p);
    double expected_targets = 0.0;
    for (const auto& track : hyp.tracks) {
      if (track->existence >= options_.belief.min_existence) expected_targets += track->existence;
    }
    int target = 0;
    for (const auto& track_ptr : hyp.tracks) {
      const Track* track = track_ptr.get();
      if (track->existence < options_.belief.min_existence) continue;
      const double share = target_share(p, track->existence, expected_targets);
      const int index = target++;
      const auto [it, first] = index_of.try_emplace(track, seen.size());
      if (first) {
        seen.push_back(Entry{track, static_cast<int>(h), index, share});
      } else {
        seen[it->second].share += share;
      }
    }
  }
  // Only the components heavy enough to be kept are predicted.
  for (const Entry& entry : seen) {
    for (const auto& c : entry.track->density.components()) {
      const double weight = c.weight * entry.share;
      if (weight < options_.belief.min_weight) continue;
      const GaussianComponent pc = predict_component(c, options_.model.process_noise_q, t - entry.track->time_s);
      view.components.push_back(
          BeliefComponent{weight, pc.mean, pc.covariance, entry.hypothesis, entry.target, entry.track->existence});
    }
  }
  // A bounded belief, so a decision costs about the same whatever the
  // clutter (the rewards are sums over components): negligible components
  // left out above, then each target's merged down to its share of the cap.
  reduce_belief(view, static_cast<std::size_t>(options_.belief.max_components));
  if (undetected_.cells() > 0) add_undetected(view, t);
  return view;
}

std::vector<TrackEstimate> MultiBernoulliMixtureTracker::estimates(double t) const {
  const std::vector<Hypothesis>& joint = hypotheses();
  if (joint.empty()) return {};
  // The silent interval to t may reorder the hypotheses.
  std::vector<double> log_weights(joint.size());
  std::vector<std::vector<TrackPtr>> advanced(joint.size());
  std::unordered_map<const Track*, Advanced> cache;
  for (std::size_t h = 0; h < joint.size(); ++h) {
    double log_w = joint[h].log_weight;
    for (const auto& track : joint[h].tracks) {
      auto it = cache.find(track.get());
      if (it == cache.end()) it = cache.emplace(track.get(), advance(track, t)).first;
      log_w += it->second.log_likelihood;
      advanced[h].push_back(it->second.track);
    }
    log_weights[h] = log_w;
  }
  return report_.report(log_weights, advanced);
}

double MultiBernoulliMixtureTracker::best_probability() const {
  double log_best = 0.0;
  for (const HypothesisCluster& c : clusters_)
    log_best += c.hypotheses.empty() ? kMinusInfinity : c.hypotheses.front().log_weight;
  return std::exp(log_best);
}

}  // namespace infosched
