#include "infosched/tracking/mht_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <unordered_map>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/log_sum_exp.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "infosched/tracking/association_gate.hpp"
#include "infosched/tracking/belief_reduction.hpp"
#include "infosched/tracking/component_split.hpp"
#include "infosched/tracking/hypothesis_merge.hpp"
#include "infosched/tracking/ray_bearing_update.hpp"
#include "infosched/tracking/retrodict_component.hpp"
#include "infosched/tracking/silent_interval.hpp"
#include "infosched/tracking/timed_bearing.hpp"
#include "infosched/tracking/ukf_update.hpp"

namespace infosched {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

// A Bernoulli that took a measurement with probability `share` (given that
// it exists): its update's components weighted by share, its own by 1 - share.
GaussianMixture taken_with_share(std::vector<GaussianComponent> updated, const GaussianMixture& prior, double share) {
  for (auto& c : updated) c.weight *= share;
  if (share < 1.0) {
    updated.reserve(updated.size() + prior.size());
    for (auto c : prior.components()) {
      c.weight *= 1.0 - share;
      updated.push_back(std::move(c));
    }
  }
  return GaussianMixture(std::move(updated));
}

TrackerOptions validated(TrackerOptions options) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw ParameterError("tracker: " + problem);
  return options;
}

}  // namespace

MhtTracker::MhtTracker(TrackerOptions options)
    : options_(validated(std::move(options))),
      ut_(options_.unscented),
      marginal_tentative_(options_.tentative_update == "marginal"),
      marginal_uncontested_(options_.uncontested_update == "marginal"),
      report_(options_.existence_report_threshold) {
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

std::optional<BeamObservation> MhtTracker::beam_reading_of(const Measurement& m, const SensorModel& sensor) const {
  return beam_reading(options_.scan_timing, options_.fixed_rate_at(m.platform, m.sensor), sensor, m);
}

std::optional<BearingGeometry> MhtTracker::ray_receiver(const Measurement& m, const SensorModel& sensor) const {
  return options_.ray_update.enabled ? sensor.bearing_geometry(m.pose, m.setting) : std::nullopt;
}

MhtTracker::Posterior MhtTracker::update_components(const GaussianMixture& density, const Measurement& m,
                                                    const SensorModel& sensor,
                                                    const std::optional<BearingGeometry>& bearing) {
  std::vector<double> log_terms;
  Posterior out;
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
      if (bearing && holds_receiver(c, bearing->receiver, ray_update_reach(options_.ray_update, bearing->noise_std_rad))) {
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
      ++rejected_updates_;
    }
  }
  out.log_position = out.components.empty() ? kMinusInfinity : log_sum_exp(log_terms);
  if (std::isfinite(out.log_position)) {
    for (auto& c : out.components) c.weight = std::exp(c.weight - out.log_position);
  }
  return out;
}

std::optional<GaussianMixture> MhtTracker::run_again(const std::vector<const EarlyUpdate*>& chain,
                                                    const std::vector<bool>& kept,
                                                    const std::vector<double>& log_timing, std::size_t from,
                                                    double until_s) {
  const EarlyUpdate& birth = *chain[from];
  const Measurement& b = birth.measurement;
  GaussianMixture density;
  try {
    density = birth.sensor->birth_density(b.value, b.pose, b.setting, options_.birth);
  } catch (const DegenerateGeometryError&) {
    return std::nullopt;
  }
  density.normalise();
  double time = b.time_s;
  // Each later one kept. A measurement the track took as a mixture (share
  // below 1) is taken again with the odds it had then, times the ratio of
  // its likelihood under this run to that under the track then, times its
  // timing factor (the beam was not known then). (The prediction leaves out
  // the silent intervals' missed detections: the receivers' positions then
  // are not kept.)
  for (std::size_t k = from + 1; k < chain.size(); ++k) {
    if (!kept[k]) continue;
    const EarlyUpdate& e = *chain[k];
    const Measurement& m = e.measurement;
    for (auto& c : density.components()) c = predict_component(c, options_.process_noise_q, m.time_s - time);
    time = m.time_s;
    Posterior posterior = update_components(density, m, *e.sensor, ray_receiver(m, *e.sensor));
    if (!std::isfinite(posterior.log_position)) continue;
    double share = e.share;
    if (share < 1.0) {
      const double log_odds =
          std::log(share) - std::log1p(-share) + posterior.log_position - e.log_position + log_timing[k];
      share = 1.0 / (1.0 + std::exp(-log_odds));
    }
    density = taken_with_share(std::move(posterior.components), density, share);
    tidy(density);
  }
  for (auto& c : density.components()) c = predict_component(c, options_.process_noise_q, until_s - time);
  return density;
}

void MhtTracker::take_back_off_beam(Track& track) {
  // Held here: the track lets go of it.
  const EarlyUpdates latest = std::move(track.early);
  track.early = nullptr;
  if (!latest) return;
  std::vector<const EarlyUpdate*> chain;  // oldest first below
  for (const EarlyUpdate* link = latest.get(); link != nullptr; link = link->previous.get()) chain.push_back(link);
  std::reverse(chain.begin(), chain.end());
  // The bearings that arrived when the beam was not pointing along them are
  // taken back.
  std::vector<bool> kept(chain.size(), true);
  std::vector<std::optional<BeamObservation>> readings(chain.size());
  std::vector<double> log_timing(chain.size(), 0.0);
  int taken_back = 0;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    readings[k] = beam_reading_of(chain[k]->measurement, *chain[k]->sensor);
    if (!readings[k]) continue;
    kept[k] = track.beam.follows(*readings[k]);
    log_timing[k] = track.beam.log_timing_factor(*readings[k], options_.scan_timing.outlier_share);
    if (!kept[k]) ++taken_back;
  }
  // A track is born again only from a bearing the beam confirms and that it
  // more likely took than not (given that it exists): a measurement the beam
  // cannot check (TDOA) is as doubtful as the birth it would replace.
  const auto next_start = [&](std::size_t from) {
    std::size_t k = from;
    while (k < chain.size() && !(kept[k] && readings[k] && chain[k]->share >= 0.5 &&
                                 chain[k]->sensor->initiates_tracks())) {
      ++k;
    }
    return k;
  };
  const auto born_again = [&](std::size_t from, int count) {
    if (from >= chain.size()) return;
    if (auto density = run_again(chain, kept, log_timing, from, track.time_s)) {
      track.density = std::move(*density);
      counts_.taken_back += count;
    }
  };
  if (!kept[0]) {
    born_again(next_start(1), taken_back);
    return;
  }
  // The birth passed the beam's gate (or is no bearing, and stands). No gate
  // of the track chose it, and under clutter most births are false alarms.
  // Where its timing factor says it is less likely the emitter's than not
  // (below 1), it is weighed against the track run from the next
  // measurement and predicted back to it: the odds pulse rate x likelihood
  // x timing factor against (false-alarm rate + birth rate) / volume. Below
  // 1 the track is that run. With a factor of 1 or more the timing is
  // trusted and nothing is run (before the shares were re-weighed, such a
  // run lost a track whose next measurement was a false alarm).
  if (readings[0]) {
    const std::size_t next = next_start(1);
    if (log_timing[0] < 0.0 && next < chain.size()) {
      if (auto later = run_again(chain, kept, log_timing, next, track.time_s)) {
        const EarlyUpdate& birth = *chain[0];
        const Measurement& b = birth.measurement;
        GaussianMixture back = *later;
        for (auto& c : back.components()) {
          c = retrodict_component(c, options_.process_noise_q, track.time_s - b.time_s);
        }
        const double log_position =
            update_components(back, b, *birth.sensor, ray_receiver(b, *birth.sensor)).log_position;
        const double volume = birth.sensor->measurement_space(b.pose, b.setting).volume();
        const double log_odds = std::log(options_.pulse_rate_at(b.platform, b.sensor)) + log_position + log_timing[0] -
                                std::log((birth.false_alarm_rate_hz + options_.birth_rate_hz) / volume);
        if (!(log_odds >= 0.0)) {
          track.density = std::move(*later);
          counts_.taken_back += taken_back + 1;
          return;
        }
      }
    }
  }
  if (taken_back > 0) born_again(0, taken_back);
}

MhtTracker::Advanced MhtTracker::advance(const TrackPtr& track, double t) const {
  if (t <= track->time_s) return {track, 0.0};
  const double tau = t - track->time_s;
  auto out = std::make_shared<Track>(*track);
  auto& components = out->density.components();
  for (auto& c : components) c = predict_component(c, options_.process_noise_q, tau);
  out->time_s = t;
  // Detection rate of each component (at mid-interval) at the known receivers.
  const StateMatrix to_mid = cv_transition(0.5 * tau);
  std::vector<double> weights, rates, posterior(components.size());
  weights.reserve(components.size());
  rates.reserve(components.size());
  for (std::size_t a = 0; a < components.size(); ++a) {
    weights.push_back(track->density.components()[a].weight);
    const StateVector x = to_mid * track->density.components()[a].mean;
    double rate = 0.0;
    for (const Receiver& r : receivers_) {
      if (r.model == nullptr) continue;
      try {
        rate += r.pulse_rate_hz * r.model->detection_probability(x, r.pose, r.setting);
      } catch (const NumericalError&) {
        // A component at the receiver: it cannot be detected there.
      }
    }
    rates.push_back(rate);
  }
  const SilentIntervalResult silent =
      silent_interval(track->existence, 1.0 / options_.target_lifetime_s, weights, rates, tau, posterior);
  for (std::size_t a = 0; a < components.size(); ++a) components[a].weight = posterior[a];
  out->existence = silent.existence;
  return {out, silent.log_likelihood};
}

void MhtTracker::tidy(GaussianMixture& density) const {
  density.normalise();
  density.prune(options_.component_prune_weight);
  if (options_.component_merge_distance > 0.0) density.merge(options_.component_merge_distance);
  density.reduce(static_cast<std::size_t>(options_.max_components));
}

bool MhtTracker::is_tentative(const Track& track) const { return marginal_tentative_ && !track.confirmed; }

void MhtTracker::remember_receiver(const Measurement& m, const SensorModel& sensor) {
  if (m.platform < 0) return;
  const auto p = static_cast<std::size_t>(m.platform);
  if (receivers_.size() <= p) receivers_.resize(p + 1);
  Receiver& r = receivers_[p];
  r.platform = m.platform;
  r.sensor = m.sensor;
  r.model = &sensor;
  r.setting = m.setting;
  r.pose = m.pose;
  r.pose.time_s = m.time_s;
  r.pulse_rate_hz = options_.pulse_rate_at(m.platform, m.sensor);
}

void MhtTracker::update(const Measurement& m, const SensorModel& sensor, double false_alarm_rate_hz) {
  if (m.time_s < time_s_) throw ParameterError("tracker: measurements must come in time order");
  if (!m.value.allFinite()) throw NumericalError("tracker: measurement value is not finite");
  time_s_ = m.time_s;
  const MeasurementSpace space = sensor.measurement_space(m.pose, m.setting);
  const double log_uniform = -std::log(space.volume());
  const double pulse_rate = options_.pulse_rate_at(m.platform, m.sensor);
  // The bearing's reading of an emitter's beam, where its arrival time is the
  // beam's (scan_timing.hpp).
  const std::optional<BeamObservation> beam_reading = beam_reading_of(m, sensor);
  const double min_beam_rate = options_.min_beam_rate(), max_beam_rate = options_.max_beam_rate();
  const auto beam_after = [&](const BeamEstimate& beam) {
    return beam_reading ? beam.observed(*beam_reading, min_beam_rate, max_beam_rate, options_.scan_timing) : beam;
  };

  // A measurement not from a tracked target starts a track whose existence is
  // the odds of a new target against a false alarm (and against the
  // tentative tracks that may have produced it).
  // A sensor that does not initiate tracks only updates existing ones: what no
  // track explains is a false alarm.
  std::optional<GaussianMixture> birth_density;
  int birth_id = -1;
  const bool may_start = options_.birth_rate_hz > 0.0 && sensor.initiates_tracks();
  const double unexplained_rate = (may_start ? options_.birth_rate_hz : 0.0) + false_alarm_rate_hz;
  if (may_start && options_.birth_rate_hz / unexplained_rate >= options_.existence_prune_threshold) {
    birth_id = next_id_++;
    try {
      birth_density = sensor.birth_density(m.value, m.pose, m.setting, options_.birth);
    } catch (const DegenerateGeometryError&) {
      // The measurement cannot start a target (e.g. beyond a TDOA limit).
    }
  }
  // Rate (per second, per receiver) of the explanations other than a
  // confirmed track: a new target or a false alarm.
  const double base_rate = birth_density ? unexplained_rate : false_alarm_rate_hz;
  const double log_unexplained = std::log(base_rate) + log_uniform;
  // The measurement's new track: the same density and id wherever it is held.
  const auto new_track = [&](double existence) {
    auto t = std::make_shared<Track>();
    t->id = birth_id;
    t->existence = existence;
    t->density = *birth_density;
    t->time_s = t->last_update_s = m.time_s;
    t->confirmed = existence >= options_.existence_report_threshold;
    // A track that can take its birth back on the fit of its beam keeps it out
    // of the fit, to test it against a beam it did not shape.
    if (options_.scan_timing.enabled && options_.scan_timing.take_back) {
      t->early = appended(nullptr, m, sensor, false_alarm_rate_hz, 1.0, 0.0);
    } else {
      t->beam = beam_after(BeamEstimate{});
    }
    return TrackPtr(std::move(t));
  };

  // Hypotheses share tracks: each distinct track is advanced and updated once.
  std::unordered_map<const Track*, Advanced> advanced;
  struct Detected {
    TrackPtr track;  // null: this measurement cannot come from the track
    double log_likelihood = kMinusInfinity;
    double log_position = kMinusInfinity;  // of the position alone (no timing factor)
  };
  std::unordered_map<const Track*, Detected> detected;
  const auto advance_once = [&](const TrackPtr& t) -> const Advanced& {
    auto it = advanced.find(t.get());
    if (it == advanced.end()) it = advanced.emplace(t.get(), advance(t, m.time_s)).first;
    return it->second;
  };
  // A track whose child would fall far below the hypothesis ratio of its
  // unexplained sibling (the parent's weight cancels in that ratio) is not
  // updated at all.
  const double log_gate = options_.hypothesis_ratio > 0.0 ? std::log(options_.hypothesis_ratio) : kMinusInfinity;
  const bool gating = base_rate > 0.0 && options_.gate_margin > 0.0 && std::isfinite(log_gate);
  const double log_gated_below = log_unexplained + log_gate + std::log(options_.gate_margin);
  // A bearing's receiver, for the exact update of components that hold it.
  const std::optional<BearingGeometry> bearing = ray_receiver(m, sensor);
  const auto detect_once = [&](const TrackPtr& t) -> const Detected& {
    auto it = detected.find(t.get());
    if (it != detected.end()) return it->second;
    Detected d;
    const double log_timing =
        beam_reading ? t->beam.log_timing_factor(*beam_reading, options_.scan_timing.outlier_share) : 0.0;
    if (gating) {
      const std::optional<double> log_detect = linearised_log_detection(
          t->density, m.value, sensor, m.pose, m.setting, options_.split.nonlinearity_threshold);
      if (log_detect && std::log(t->existence) + std::log(pulse_rate) + *log_detect + log_timing < log_gated_below) {
        ++gated_updates_;
        return detected.emplace(t.get(), std::move(d)).first->second;
      }
    }
    Posterior posterior = update_components(t->density, m, sensor, bearing);
    const double log_detect = posterior.log_position + log_timing;
    if (std::isfinite(log_detect)) {
      auto updated = std::make_shared<Track>(*t);
      updated->density = GaussianMixture(std::move(posterior.components));
      tidy(updated->density);
      updated->existence = 1.0;
      updated->confirmed = true;
      updated->last_update_s = m.time_s;
      updated->beam = beam_after(t->beam);
      if (t->early) updated->early = appended(t->early, m, sensor, false_alarm_rate_hz, 1.0, posterior.log_position);
      if (updated->beam.locked() && !t->beam.locked()) {
        ++counts_.beams_fitted;
        take_back_off_beam(*updated);
      }
      d.track = std::move(updated);
      d.log_likelihood = log_detect;
      d.log_position = posterior.log_position;
    }
    return detected.emplace(t.get(), std::move(d)).first->second;
  };
  // A tentative track that produced the measurement with probability p: one
  // Bernoulli, the mixture of its update (weight p) and of itself had the
  // measurement come from elsewhere.
  const auto absorb = [&](const TrackPtr& prior, const Detected& detection, double p) -> TrackPtr {
    const Track& updated = *detection.track;
    const double existence = p + (1.0 - p) * prior->existence;
    const double updated_share = p / existence;
    // The update's components would be pruned, and the existence moves by
    // less than that share of itself.
    if (!(updated_share >= options_.component_prune_weight)) return prior;
    auto out = std::make_shared<Track>(*prior);
    out->density = taken_with_share(updated.density.components(), prior->density, updated_share);
    tidy(out->density);
    out->existence = existence;
    // A confirmed track stays confirmed (and held per hypothesis).
    out->confirmed = prior->confirmed || existence >= options_.existence_report_threshold;
    // Kept whatever its share, so that the run again on the fit sees all the
    // track took, each measurement with its share.
    if (prior->early) {
      out->early = appended(prior->early, m, sensor, false_alarm_rate_hz, updated_share, detection.log_position);
    }
    // The measurement is its last update if it more likely came from it than not.
    if (p >= 0.5) {
      out->last_update_s = m.time_s;
      out->beam = updated.beam;
      if (out->beam.locked() && !prior->beam.locked()) take_back_off_beam(*out);
    }
    return out;
  };

  // A parent's tracks after the silent interval since the last measurement,
  // without those that end, and the parent's weight times that interval's
  // likelihood.
  const auto surviving = [&](const Hypothesis& parent, double& log_parent) {
    log_parent = parent.log_weight;
    std::vector<TrackPtr> tracks;
    tracks.reserve(parent.tracks.size() + 1);
    for (const auto& t : parent.tracks) {
      const Advanced& a = advance_once(t);
      log_parent += a.log_likelihood;
      if (a.track->existence < options_.existence_prune_threshold) continue;
      if (m.time_s - a.track->last_update_s > options_.death_after_s) continue;
      tracks.push_back(a.track);
    }
    return tracks;
  };

  // Tentative tracks are the same objects in every hypothesis: a multi-
  // Bernoulli all hypotheses share, updated once below. So their rates, and
  // the total rate of the explanations other than a confirmed track, are the
  // same for every parent: they are read from the first.
  struct Tentative {
    TrackPtr prior;
    const Detected* detection;
    double rate;  // r * pulse rate * likelihood, relative to the uniform density
  };
  std::vector<Tentative> tentative;
  double unexplained_total = base_rate;
  double log_first_parent = 0.0;
  for (const auto& t : surviving(hypotheses_.front(), log_first_parent)) {
    if (!is_tentative(*t)) continue;
    const Detected& d = detect_once(t);
    if (!d.track) continue;
    const double rate = std::exp(std::log(t->existence) + std::log(pulse_rate) + d.log_likelihood - log_uniform);
    tentative.push_back({t, &d, rate});
    unexplained_total += rate;
  }
  const bool unexplained_possible = unexplained_total > 0.0;
  // The new track's existence where the measurement came from no confirmed
  // track: a new target against every other explanation. Confirmed from the
  // start (no clutter), it is held by those children; tentative, it is shared
  // by every hypothesis, added below.
  const double birth_existence_unexplained = birth_density ? options_.birth_rate_hz / unexplained_total : 0.0;
  const bool tentative_birth =
      birth_density && marginal_tentative_ && birth_existence_unexplained < options_.existence_report_threshold;
  const TrackPtr branching_birth =
      birth_density && !tentative_birth && birth_existence_unexplained >= options_.existence_prune_threshold
          ? new_track(birth_existence_unexplained)
          : nullptr;

  std::vector<Hypothesis> children;
  std::vector<bool> unexplained_children;
  // A parent whose only explanations are one confirmed track and no track:
  // its two children, and the track's place in them.
  struct Uncontested {
    std::size_t track_child, unexplained_child, track;
  };
  std::vector<Uncontested> uncontested;
  for (const Hypothesis& parent : hypotheses_) {
    double log_parent = 0.0;
    std::vector<TrackPtr> tracks = surviving(parent, log_parent);
    const double log_unexplained_child = log_parent + (std::log(unexplained_total) + log_uniform);
    const std::size_t first_child = children.size();
    std::size_t taker = 0;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      if (is_tentative(*tracks[i])) continue;
      const Detected& d = detect_once(tracks[i]);
      if (!d.track) continue;
      const double log_child = log_parent + std::log(tracks[i]->existence) + std::log(pulse_rate) + d.log_likelihood;
      // A child below the ratio of its unexplained sibling would be dropped anyway.
      if (unexplained_possible && log_child < log_unexplained_child + log_gate) continue;
      Hypothesis h{log_child, tracks};
      h.tracks[i] = d.track;
      children.push_back(std::move(h));
      unexplained_children.push_back(false);
      taker = i;
    }
    const bool one_taker = children.size() == first_child + 1;
    if (unexplained_possible) {
      if (marginal_uncontested_ && one_taker && !branching_birth) {
        uncontested.push_back({first_child, children.size(), taker});
      }
      Hypothesis h{log_unexplained_child, std::move(tracks)};
      if (branching_birth) h.tracks.push_back(branching_birth);
      children.push_back(std::move(h));
      unexplained_children.push_back(true);
    }
  }
  if (!tentative.empty() || tentative_birth) {
    // The shared tentative tracks take the measurement with its probability
    // over all hypotheses: P(no confirmed track produced it) x their share
    // of the rest (the track-oriented multi-Bernoulli approximation).
    std::vector<double> all, unexplained;
    for (std::size_t c = 0; c < children.size(); ++c) {
      all.push_back(children[c].log_weight);
      if (unexplained_children[c]) unexplained.push_back(children[c].log_weight);
    }
    const double p_unexplained = std::exp(log_sum_exp(unexplained) - log_sum_exp(all));
    std::unordered_map<const Track*, TrackPtr> absorbed;
    for (const Tentative& t : tentative) {
      TrackPtr now = absorb(t.prior, *t.detection, p_unexplained * t.rate / unexplained_total);
      if (now != t.prior) absorbed.emplace(t.prior.get(), std::move(now));
    }
    const double birth_existence = p_unexplained * birth_existence_unexplained;
    const TrackPtr birth =
        tentative_birth && birth_existence >= options_.existence_prune_threshold ? new_track(birth_existence) : nullptr;
    for (Hypothesis& h : children) {
      for (TrackPtr& t : h.tracks) {
        if (const auto it = absorbed.find(t.get()); it != absorbed.end()) t = it->second;
      }
      if (birth) h.tracks.push_back(birth);
    }
  }
  if (!uncontested.empty()) {
    // Where one confirmed track is the only one that may have produced the
    // measurement, its two children become one: the track is the mixture of
    // its update and itself, weighted by the probability that it produced
    // the measurement, and every other track is the same in both. That is
    // exact for the parent (the new target, if any, is the tentative track
    // all hypotheses share), and false alarms near a track no longer
    // multiply hypotheses.
    std::vector<bool> merged_away(children.size(), false);
    for (const Uncontested& u : uncontested) {
      Hypothesis& with_track = children[u.track_child];
      Hypothesis& without = children[u.unexplained_child];
      const double high = std::max(with_track.log_weight, without.log_weight);
      const double log_total =
          high + std::log1p(std::exp(std::min(with_track.log_weight, without.log_weight) - high));
      const double p = std::exp(with_track.log_weight - log_total);
      // The track's share of not having produced it is dropped where its
      // child would have been (below the hypothesis ratio of its sibling).
      const bool certain = options_.hypothesis_ratio > 0.0 && 1.0 - p < options_.hypothesis_ratio * p;
      // The sibling without it holds the track as it was (confirmed tracks
      // are not among the shared tentative ones replaced above).
      TrackPtr& held = without.tracks[u.track];
      held = certain ? with_track.tracks[u.track] : absorb(held, detected.at(held.get()), p);
      without.log_weight = log_total;
      merged_away[u.track_child] = true;
      ++counts_.uncontested_mixtures;
    }
    std::vector<Hypothesis> kept;
    kept.reserve(children.size() - uncontested.size());
    for (std::size_t c = 0; c < children.size(); ++c) {
      if (!merged_away[c]) kept.push_back(std::move(children[c]));
    }
    children = std::move(kept);
  }
  remember_receiver(m, sensor);
  if (children.empty()) {
    // Nothing can explain it (no birth, no clutter, no reachable track): keep
    // the prediction and ignore the measurement.
    for (auto& h : hypotheses_) {
      for (auto& t : h.tracks) {
        const Advanced& a = advance_once(t);
        h.log_weight += a.log_likelihood;
        t = a.track;
      }
    }
    prune_hypotheses();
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
  std::stable_sort(hypotheses_.begin(), hypotheses_.end(),
                   [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
  counts_.merged_hypotheses += static_cast<std::int64_t>(merge_similar_hypotheses(
      hypotheses_, options_.hypothesis_merge_distance, options_.hypothesis_merge_existence,
      [this](GaussianMixture& density) { tidy(density); }));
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

BeliefView MhtTracker::belief(double t) const {
  BeliefView view;
  view.time_s = t;
  view.process_noise_q = options_.process_noise_q;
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
  for (std::size_t h = 0; h < hypotheses_.size(); ++h) {
    const Hypothesis& hyp = hypotheses_[h];
    const double p = std::exp(hyp.log_weight);
    view.hypothesis_probabilities.push_back(p);
    double expected_targets = 0.0;
    for (const auto& track : hyp.tracks) {
      if (track->existence >= options_.belief_min_existence) expected_targets += track->existence;
    }
    int target = 0;
    for (const auto& track_ptr : hyp.tracks) {
      const Track* track = track_ptr.get();
      if (track->existence < options_.belief_min_existence) continue;
      const double share = p * track->existence / expected_targets;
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
      if (weight < options_.belief_min_weight) continue;
      const GaussianComponent pc = predict_component(c, options_.process_noise_q, t - entry.track->time_s);
      view.components.push_back(
          BeliefComponent{weight, pc.mean, pc.covariance, entry.hypothesis, entry.target, entry.track->existence});
    }
  }
  // A bounded belief, so a decision costs about the same whatever the
  // clutter (the rewards are sums over components): negligible components
  // left out above, then each target's merged down to its share of the cap.
  reduce_belief(view, static_cast<std::size_t>(options_.belief_max_components));
  return view;
}

std::vector<TrackEstimate> MhtTracker::estimates(double t) const {
  if (hypotheses_.empty()) return {};
  // The silent interval to t may reorder the hypotheses.
  std::vector<double> log_weights(hypotheses_.size());
  std::vector<std::vector<TrackPtr>> advanced(hypotheses_.size());
  std::unordered_map<const Track*, Advanced> cache;
  for (std::size_t h = 0; h < hypotheses_.size(); ++h) {
    double log_w = hypotheses_[h].log_weight;
    for (const auto& track : hypotheses_[h].tracks) {
      auto it = cache.find(track.get());
      if (it == cache.end()) it = cache.emplace(track.get(), advance(track, t)).first;
      log_w += it->second.log_likelihood;
      advanced[h].push_back(it->second.track);
    }
    log_weights[h] = log_w;
  }
  return report_.report(log_weights, advanced);
}

double MhtTracker::best_probability() const {
  return hypotheses_.empty() ? 0.0 : std::exp(hypotheses_.front().log_weight);
}

}  // namespace infosched
