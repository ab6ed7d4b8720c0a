#include "infosched/tracking/mht_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "infosched/errors.hpp"
#include "infosched/tracking/ukf_update.hpp"

namespace infosched {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

double log_sum_exp(const std::vector<double>& v) {
  double top = kMinusInfinity;
  for (double x : v) top = std::max(top, x);
  if (!std::isfinite(top)) return top;
  double sum = 0.0;
  for (double x : v) sum += std::exp(x - top);
  return top + std::log(sum);
}

}  // namespace

MhtTracker::MhtTracker(TrackerOptions options)
    : options_(std::move(options)), ut_(options_.unscented) {
  const std::string problem = options_.validate();
  if (!problem.empty()) throw ParameterError("tracker: " + problem);
  Hypothesis start{0.0, {}};
  for (const auto& mixture : options_.initial_tracks) {
    auto t = std::make_shared<Track>();
    t->id = next_id_++;
    t->density = mixture;
    t->density.normalise();
    start.tracks.push_back(std::move(t));
  }
  hypotheses_.push_back(std::move(start));
}

TrackPtr MhtTracker::predicted(const TrackPtr& track, double t) const {
  if (t <= track->time_s) return track;
  auto out = std::make_shared<Track>(*track);
  for (auto& c : out->density.components()) {
    c = predict_component(c, options_.process_noise_q, t - track->time_s);
  }
  out->time_s = t;
  return out;
}

void MhtTracker::update(const Measurement& m, const SensorModel& sensor, double false_alarm_rate_hz) {
  if (m.time_s < time_s_) throw ParameterError("tracker: measurements must come in time order");
  if (!m.value.allFinite()) throw NumericalError("tracker: measurement value is not finite");
  remove_dead_tracks(m.time_s);
  time_s_ = m.time_s;
  const MeasurementSpace space = sensor.measurement_space(m.pose, m.setting);
  const double log_uniform = -std::log(space.volume());

  // The birth density depends only on the measurement: one for all children.
  TrackPtr birth;
  if (options_.birth_rate_hz > 0.0) {
    try {
      auto t = std::make_shared<Track>();
      t->id = next_id_++;
      t->density = sensor.birth_density(m.value, m.pose, m.setting, options_.birth);
      t->time_s = t->last_update_s = m.time_s;
      birth = t;
    } catch (const DegenerateGeometryError&) {
      // The measurement cannot start a target (e.g. beyond a TDOA limit).
    }
  }

  std::vector<Hypothesis> children;
  for (const Hypothesis& parent : hypotheses_) {
    std::vector<TrackPtr> tracks;
    tracks.reserve(parent.tracks.size());
    for (const auto& t : parent.tracks) tracks.push_back(predicted(t, m.time_s));

    if (false_alarm_rate_hz > 0.0) {
      children.push_back({parent.log_weight + std::log(false_alarm_rate_hz) + log_uniform, tracks});
    }
    if (birth) {
      Hypothesis h{parent.log_weight + std::log(options_.birth_rate_hz) + log_uniform, tracks};
      h.tracks.push_back(birth);
      children.push_back(std::move(h));
    }
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      auto updated = std::make_shared<Track>(*tracks[i]);
      std::vector<double> log_terms;
      std::vector<GaussianComponent> posterior;
      double log_detect = kMinusInfinity;
      for (const auto& c : tracks[i]->density.components()) {
        try {
          const UkfUpdate u = ukf_update(c, m.value, sensor, m.pose, m.setting, ut_);
          const double pd = sensor.detection_probability(c.mean, m.pose, m.setting);
          if (pd <= 0.0) continue;
          const double term = std::log(c.weight) + std::log(pd) + u.log_likelihood;
          log_terms.push_back(term);
          posterior.push_back(u.posterior);
          posterior.back().weight = term;  // log, normalised below
        } catch (const NumericalError&) {
          // A component the sensor cannot see (sigma point at the sensor,
          // degenerate covariance) cannot have produced the measurement.
        }
      }
      if (posterior.empty()) continue;
      log_detect = log_sum_exp(log_terms);
      if (!std::isfinite(log_detect)) continue;
      for (auto& c : posterior) c.weight = std::exp(c.weight - log_detect);
      updated->density = GaussianMixture(std::move(posterior));
      updated->density.normalise();
      updated->density.prune(options_.component_prune_weight);
      if (options_.component_merge_distance > 0.0) updated->density.merge(options_.component_merge_distance);
      updated->density.cap(static_cast<std::size_t>(options_.max_components));
      updated->last_update_s = m.time_s;
      Hypothesis h{parent.log_weight + std::log(options_.pulse_rate_hz) + log_detect, tracks};
      h.tracks[i] = std::move(updated);
      children.push_back(std::move(h));
    }
  }
  if (children.empty()) {
    // Nothing can explain it (no birth, no clutter, no reachable track): keep
    // the prediction and ignore the measurement.
    for (auto& h : hypotheses_)
      for (auto& t : h.tracks) t = predicted(t, m.time_s);
    return;
  }
  hypotheses_ = std::move(children);
  prune_hypotheses();
}

void MhtTracker::prune_hypotheses() {
  std::vector<double> logs;
  for (const auto& h : hypotheses_) logs.push_back(h.log_weight);
  const double total = log_sum_exp(logs);
  if (!std::isfinite(total)) throw NumericalError("tracker: every hypothesis has zero probability");
  for (auto& h : hypotheses_) h.log_weight -= total;
  std::sort(hypotheses_.begin(), hypotheses_.end(),
            [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
  if (hypotheses_.size() > static_cast<std::size_t>(options_.max_hypotheses)) {
    hypotheses_.resize(static_cast<std::size_t>(options_.max_hypotheses));
  }
  if (options_.hypothesis_ratio > 0.0) {
    const double floor = hypotheses_.front().log_weight + std::log(options_.hypothesis_ratio);
    std::erase_if(hypotheses_, [&](const Hypothesis& h) { return h.log_weight < floor; });
  }
  logs.clear();
  for (const auto& h : hypotheses_) logs.push_back(h.log_weight);
  const double kept = log_sum_exp(logs);
  for (auto& h : hypotheses_) h.log_weight -= kept;
}

void MhtTracker::remove_dead_tracks(double t) {
  for (auto& h : hypotheses_) {
    std::erase_if(h.tracks, [&](const TrackPtr& track) {
      return t - track->last_update_s > options_.death_after_s;
    });
  }
}

BeliefView MhtTracker::belief(double t) const {
  BeliefView view;
  view.time_s = t;
  // Hypotheses share unchanged tracks; a shared track's components appear once
  // with the summed share (rewards are linear in the component weights), under
  // the hypothesis and target index of its first occurrence.
  struct Entry {
    std::size_t first_component;
    double share;
  };
  std::vector<std::pair<const Track*, Entry>> seen;
  std::vector<double> shares;
  for (std::size_t h = 0; h < hypotheses_.size(); ++h) {
    const Hypothesis& hyp = hypotheses_[h];
    const double p = std::exp(hyp.log_weight);
    view.hypothesis_probabilities.push_back(p);
    const double per_target = hyp.tracks.empty() ? 0.0 : p / static_cast<double>(hyp.tracks.size());
    for (std::size_t i = 0; i < hyp.tracks.size(); ++i) {
      const Track* track = hyp.tracks[i].get();
      auto it = std::find_if(seen.begin(), seen.end(), [&](const auto& e) { return e.first == track; });
      if (it != seen.end()) {
        it->second.share += per_target;
        continue;
      }
      seen.push_back({track, Entry{view.components.size(), per_target}});
      for (const auto& c : track->density.components()) {
        const GaussianComponent pc = predict_component(c, options_.process_noise_q, t - track->time_s);
        view.components.push_back(BeliefComponent{c.weight, pc.mean, pc.covariance, static_cast<int>(h),
                                                  static_cast<int>(i)});
      }
    }
  }
  for (const auto& [track, entry] : seen) {
    for (std::size_t k = 0; k < track->density.size(); ++k) view.components[entry.first_component + k].weight *= entry.share;
  }
  return view;
}

std::vector<TrackEstimate> MhtTracker::estimates(double t) const {
  std::vector<TrackEstimate> out;
  if (hypotheses_.empty()) return out;
  for (const auto& track : hypotheses_.front().tracks) {
    const TrackPtr p = predicted(track, t);
    out.push_back(TrackEstimate{p->id, p->density.mean(), p->density.covariance()});
  }
  return out;
}

double MhtTracker::best_probability() const {
  return hypotheses_.empty() ? 0.0 : std::exp(hypotheses_.front().log_weight);
}

}  // namespace infosched
