#include "measurement_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>
#include <utility>

#include "infosched/math/log_sum_exp.hpp"
#include "infosched/tracking/association_gate.hpp"
#include "taken_with_share.hpp"

namespace infosched {

MultiBernoulliMixtureTracker::MeasurementStep::MeasurementStep(MultiBernoulliMixtureTracker& tracker,
                                                               const Measurement& m, const SensorModel& sensor,
                                                               double false_alarm_rate_hz)
    : tracker_(tracker),
      options_(tracker.options_),
      m_(m),
      sensor_(sensor),
      false_alarm_rate_hz_(false_alarm_rate_hz),
      birth_rate_hz_(tracker.birth_rate_at(m, sensor)),
      emitter_reading_(tracker.emitter_.read(m, sensor, false_alarm_rate_hz, birth_rate_hz_)) {
  const MeasurementSpace space = sensor.measurement_space(m.pose, m.setting);
  log_uniform_ = -std::log(space.volume());
  pulse_rate_ = options_.model.pulse_rate_at(m.platform, m.sensor);
  // A measurement not from a tracked target starts a track whose existence is
  // the odds of a new target against a false alarm (and against the
  // tentative tracks that may have produced it). A sensor that does not
  // initiate tracks only updates existing ones: what no track explains is a
  // false alarm.
  const bool may_start = birth_rate_hz_ > 0.0 && sensor.initiates_tracks();
  unexplained_rate_ = (may_start ? birth_rate_hz_ : 0.0) + false_alarm_rate_hz;
  if (may_start && birth_rate_hz_ / unexplained_rate_ >= options_.budgets.existence_prune_threshold) {
    birth_id_ = tracker.next_id_++;
    try {
      birth_density_ = sensor.birth_density(m.value, m.pose, m.setting, options_.model.birth);
    } catch (const DegenerateGeometryError&) {
      // The measurement cannot start a target (e.g. beyond a TDOA limit).
    }
  }
  base_rate_ = birth_density_ ? unexplained_rate_ : false_alarm_rate_hz;
  log_unexplained_ = std::log(base_rate_) + log_uniform_;
  // A track whose child would fall far below the hypothesis ratio of its
  // unexplained sibling (the parent's weight cancels in that ratio) is not
  // updated at all.
  log_gate_ = options_.budgets.hypothesis_ratio > 0.0 ? std::log(options_.budgets.hypothesis_ratio)
                                                      : -std::numeric_limits<double>::infinity();
  gating_ = base_rate_ > 0.0 && options_.association.gate_margin > 0.0 && std::isfinite(log_gate_);
  log_gated_below_ = log_unexplained_ + log_gate_ + std::log(options_.association.gate_margin);
  bearing_ = tracker.ray_receiver(m, sensor);
}

TrackPtr MultiBernoulliMixtureTracker::MeasurementStep::new_track(double existence) {
  auto t = std::make_shared<Track>();
  t->id = birth_id_;
  t->existence = existence;
  t->density = *birth_density_;
  t->time_s = t->last_update_s = m_.time_s;
  t->emitter = tracker_.emitter_.born(emitter_reading_);
  t->confirmed = existence >= options_.existence_report_threshold && tracker_.may_confirm(*t);
  return TrackPtr(std::move(t));
}

const MultiBernoulliMixtureTracker::Advanced& MultiBernoulliMixtureTracker::MeasurementStep::advance_once(
    const TrackPtr& t) {
  auto it = advanced_.find(t.get());
  if (it == advanced_.end()) it = advanced_.emplace(t.get(), tracker_.advance(t, m_.time_s)).first;
  return it->second;
}

const MultiBernoulliMixtureTracker::MeasurementStep::Detected&
MultiBernoulliMixtureTracker::MeasurementStep::detect_once(const TrackPtr& t) {
  auto it = detected_.find(t.get());
  if (it != detected_.end()) return it->second;
  Detected d;
  const double log_timing = tracker_.emitter_.log_timing_factor(*t, emitter_reading_);
  if (gating_) {
    const std::optional<double> log_detect = linearised_log_detection(
        t->density, m_.value, sensor_, m_.pose, m_.setting, options_.split.nonlinearity_threshold);
    if (log_detect && std::log(t->existence) + std::log(pulse_rate_) + *log_detect + log_timing < log_gated_below_) {
      ++tracker_.counts_.gated_updates;
      return detected_.emplace(t.get(), std::move(d)).first->second;
    }
  }
  MixtureUpdate posterior = tracker_.update_components(t->density, m_, sensor_, bearing_);
  const double log_detect = posterior.log_position + log_timing;
  if (std::isfinite(log_detect)) {
    auto updated = std::make_shared<Track>(*t);
    updated->density = GaussianMixture(std::move(posterior.components));
    tracker_.tidy(updated->density);
    updated->existence = 1.0;
    updated->last_update_s = m_.time_s;
    tracker_.emitter_.detected(*t, *updated, emitter_reading_, posterior.log_position, tracker_, tracker_.counts_);
    updated->confirmed = t->confirmed || tracker_.may_confirm(*updated);
    d.track = std::move(updated);
    d.log_likelihood = log_detect;
    d.log_position = posterior.log_position;
  }
  return detected_.emplace(t.get(), std::move(d)).first->second;
}

TrackPtr MultiBernoulliMixtureTracker::MeasurementStep::absorb(const TrackPtr& prior, const Detected& detection,
                                                               double p) {
  const Track& updated = *detection.track;
  const double existence = p + (1.0 - p) * prior->existence;
  const double updated_share = p / existence;
  // The update's components would be pruned, and the existence moves by
  // less than that share of itself.
  if (!(updated_share >= options_.budgets.component_prune_weight)) return prior;
  auto out = std::make_shared<Track>(*prior);
  out->density = taken_with_share(updated.density.components(), prior->density, updated_share);
  tracker_.tidy(out->density);
  out->existence = existence;
  // The measurement is its last update if it more likely came from it than not.
  if (p >= 0.5) out->last_update_s = m_.time_s;
  tracker_.emitter_.absorbed(*prior, updated, *out, emitter_reading_, p, updated_share, detection.log_position,
                             tracker_, tracker_.counts_);
  // A confirmed track stays confirmed (and held per hypothesis).
  out->confirmed = prior->confirmed || (existence >= options_.existence_report_threshold && tracker_.may_confirm(*out));
  return out;
}

std::vector<TrackPtr> MultiBernoulliMixtureTracker::MeasurementStep::surviving(const Hypothesis& parent,
                                                                               double& log_parent) {
  log_parent = parent.log_weight;
  std::vector<TrackPtr> tracks;
  tracks.reserve(parent.tracks.size() + 1);
  for (const auto& t : parent.tracks) {
    const Advanced& a = advance_once(t);
    log_parent += a.log_likelihood;
    if (a.track->existence < options_.budgets.existence_prune_threshold) continue;
    if (m_.time_s - a.track->last_update_s > options_.budgets.death_after_s) continue;
    tracks.push_back(a.track);
  }
  return tracks;
}

MultiBernoulliMixtureTracker::MeasurementStep::SharedTentative
MultiBernoulliMixtureTracker::MeasurementStep::shared_tentative(const std::vector<Hypothesis>& parents) {
  // Tentative tracks are the same objects in every hypothesis, so their
  // rates, and the total rate of the explanations other than a confirmed
  // track, are the same for every parent: they are read from the first.
  SharedTentative shared;
  shared.unexplained_total = base_rate_;
  double log_first_parent = 0.0;
  for (const auto& t : surviving(parents.front(), log_first_parent)) {
    if (!tracker_.is_tentative(*t)) continue;
    const Detected& d = detect_once(t);
    if (!d.track) continue;
    const double rate = std::exp(std::log(t->existence) + std::log(pulse_rate_) + d.log_likelihood - log_uniform_);
    shared.tracks.push_back({t, &d, rate});
    shared.unexplained_total += rate;
  }
  return shared;
}

MultiBernoulliMixtureTracker::MeasurementStep::Birth MultiBernoulliMixtureTracker::MeasurementStep::birth(
    const SharedTentative& shared) {
  // The new track's existence where the measurement came from no confirmed
  // track: a new target against every other explanation. Confirmed from the
  // start (no clutter), it is held by those children; tentative, it is shared
  // by every hypothesis (share_tentative).
  Birth b;
  b.existence_unexplained = birth_density_ ? birth_rate_hz_ / shared.unexplained_total : 0.0;
  b.tentative =
      birth_density_ && tracker_.marginal_tentative_ &&
      (b.existence_unexplained < options_.existence_report_threshold || options_.association.tentative_until_beam);
  if (birth_density_ && !b.tentative && b.existence_unexplained >= options_.budgets.existence_prune_threshold) {
    b.branching = new_track(b.existence_unexplained);
  }
  return b;
}

MultiBernoulliMixtureTracker::MeasurementStep::Children MultiBernoulliMixtureTracker::MeasurementStep::children(
    const std::vector<Hypothesis>& parents, const SharedTentative& shared, const Birth& birth) {
  Children out;
  const bool unexplained_possible = shared.unexplained_total > 0.0;
  for (const Hypothesis& parent : parents) {
    double log_parent = 0.0;
    std::vector<TrackPtr> tracks = surviving(parent, log_parent);
    const double log_unexplained_child = log_parent + (std::log(shared.unexplained_total) + log_uniform_);
    const std::size_t first_child = out.hypotheses.size();
    std::size_t taker = 0;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      if (tracker_.is_tentative(*tracks[i])) continue;
      const Detected& d = detect_once(tracks[i]);
      if (!d.track) continue;
      const double log_child = log_parent + std::log(tracks[i]->existence) + std::log(pulse_rate_) + d.log_likelihood;
      // A child below the ratio of its unexplained sibling would be dropped anyway.
      if (unexplained_possible && log_child < log_unexplained_child + log_gate_) continue;
      Hypothesis h{log_child, tracks};
      h.tracks[i] = d.track;
      out.hypotheses.push_back(std::move(h));
      out.unexplained.push_back(false);
      taker = i;
    }
    const bool one_taker = out.hypotheses.size() == first_child + 1;
    if (unexplained_possible) {
      if (tracker_.marginal_uncontested_ && one_taker && !birth.branching) {
        out.uncontested.push_back({first_child, out.hypotheses.size(), taker});
      }
      Hypothesis h{log_unexplained_child, std::move(tracks)};
      if (birth.branching) h.tracks.push_back(birth.branching);
      out.hypotheses.push_back(std::move(h));
      out.unexplained.push_back(true);
    }
  }
  return out;
}

void MultiBernoulliMixtureTracker::MeasurementStep::share_tentative(Children& children, const SharedTentative& shared,
                                                                    const Birth& birth) {
  if (shared.tracks.empty() && !birth.tentative) return;
  // The shared tentative tracks take the measurement with its probability
  // over all hypotheses: P(no confirmed track produced it) x their share
  // of the rest (the track-oriented multi-Bernoulli approximation).
  std::vector<double> all, unexplained;
  for (std::size_t c = 0; c < children.hypotheses.size(); ++c) {
    all.push_back(children.hypotheses[c].log_weight);
    if (children.unexplained[c]) unexplained.push_back(children.hypotheses[c].log_weight);
  }
  const double p_unexplained = std::exp(log_sum_exp(unexplained) - log_sum_exp(all));
  std::unordered_map<const Track*, TrackPtr> absorbed;
  for (const Tentative& t : shared.tracks) {
    const double p = p_unexplained * t.rate / shared.unexplained_total;
    if (p >= options_.budgets.hypothesis_ratio) tentative_takers_.push_back(t.prior->id);
    TrackPtr now = absorb(t.prior, *t.detection, p);
    if (now != t.prior) absorbed.emplace(t.prior.get(), std::move(now));
  }
  const double birth_existence = p_unexplained * birth.existence_unexplained;
  const TrackPtr born = birth.tentative && birth_existence >= options_.budgets.existence_prune_threshold
                            ? new_track(birth_existence)
                            : nullptr;
  for (Hypothesis& h : children.hypotheses) {
    for (TrackPtr& t : h.tracks) {
      if (const auto it = absorbed.find(t.get()); it != absorbed.end()) t = it->second;
    }
    if (born) h.tracks.push_back(born);
  }
}

void MultiBernoulliMixtureTracker::MeasurementStep::merge_uncontested(Children& children) {
  if (children.uncontested.empty()) return;
  // Where one confirmed track is the only one that may have produced the
  // measurement, its two children become one: the track is the mixture of
  // its update and itself, weighted by the probability that it produced
  // the measurement, and every other track is the same in both. That is
  // exact for the parent (the new target, if any, is the tentative track
  // all hypotheses share), and false alarms near a track no longer
  // multiply hypotheses.
  std::vector<bool> merged_away(children.hypotheses.size(), false);
  for (const Children::Uncontested& u : children.uncontested) {
    Hypothesis& with_track = children.hypotheses[u.track_child];
    Hypothesis& without = children.hypotheses[u.unexplained_child];
    const double high = std::max(with_track.log_weight, without.log_weight);
    const double log_total = high + std::log1p(std::exp(std::min(with_track.log_weight, without.log_weight) - high));
    const double p = std::exp(with_track.log_weight - log_total);
    // The track's share of not having produced it is dropped where its
    // child would have been (below the hypothesis ratio of its sibling).
    const bool certain = options_.budgets.hypothesis_ratio > 0.0 && 1.0 - p < options_.budgets.hypothesis_ratio * p;
    // The sibling without it holds the track as it was (confirmed tracks
    // are not among the shared tentative ones replaced above).
    TrackPtr& held = without.tracks[u.track];
    held = certain ? with_track.tracks[u.track] : absorb(held, detected_.at(held.get()), p);
    without.log_weight = log_total;
    merged_away[u.track_child] = true;
    ++tracker_.counts_.uncontested_mixtures;
  }
  std::vector<Hypothesis> kept;
  kept.reserve(children.hypotheses.size() - children.uncontested.size());
  for (std::size_t c = 0; c < children.hypotheses.size(); ++c) {
    if (!merged_away[c]) kept.push_back(std::move(children.hypotheses[c]));
  }
  children.hypotheses = std::move(kept);
}

bool MultiBernoulliMixtureTracker::MeasurementStep::may_have_produced(const std::vector<Hypothesis>& hypotheses) {
  const bool unexplained_possible = base_rate_ > 0.0;
  for (const Hypothesis& parent : hypotheses) {
    double log_parent = 0.0;
    for (const TrackPtr& t : surviving(parent, log_parent)) {
      const Detected& d = detect_once(t);
      if (!d.track) continue;
      const double log_rate = std::log(t->existence) + std::log(pulse_rate_) + d.log_likelihood;
      if (!unexplained_possible || log_rate >= log_unexplained_ + log_gate_) return true;
    }
  }
  return false;
}

std::vector<int> MultiBernoulliMixtureTracker::MeasurementStep::competitors(const std::vector<Hypothesis>& kept) const {
  std::unordered_set<const Track*> updates;
  for (const auto& [prior, d] : detected_) {
    if (d.track) updates.insert(d.track.get());
  }
  std::vector<int> ids = tentative_takers_;
  for (const Hypothesis& h : kept) {
    for (const TrackPtr& t : h.tracks) {
      if (t->id == birth_id_ || updates.contains(t.get())) ids.push_back(t->id);
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

void MultiBernoulliMixtureTracker::MeasurementStep::predict_untouched(std::vector<Hypothesis>& hypotheses) {
  for (Hypothesis& h : hypotheses) {
    double log_weight = 0.0;
    h.tracks = surviving(h, log_weight);
    h.log_weight = log_weight;
  }
}

void MultiBernoulliMixtureTracker::MeasurementStep::keep_prediction(std::vector<Hypothesis>& hypotheses) {
  for (auto& h : hypotheses) {
    for (auto& t : h.tracks) {
      const Advanced& a = advance_once(t);
      h.log_weight += a.log_likelihood;
      t = a.track;
    }
  }
}

}  // namespace infosched
