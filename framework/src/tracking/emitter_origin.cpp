#include "infosched/tracking/emitter_origin.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "infosched/errors.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "infosched/tracking/retrodict_component.hpp"
#include "infosched/tracking/timed_bearing.hpp"
#include "taken_with_share.hpp"

namespace infosched {

namespace {

TrackerModel without_initial_tracks(TrackerModel model) {
  model.initial_tracks.clear();
  return model;
}

BeamEstimate beam_after(const BeamEstimate& beam, const std::optional<BeamObservation>& reading, double min_rate,
                        double max_rate, const ScanTimingOptions& timing) {
  return reading ? beam.observed(*reading, min_rate, max_rate, timing) : beam;
}

bool learnt_beam(const Track& before, const Track& after) {
  return after.emitter.beam.locked() && !before.emitter.beam.locked();
}

}  // namespace

EmitterOrigin::EmitterOrigin(const TrackerOptions& options)
    : timing_(options.scan_timing),
      min_beam_rate_(options.min_beam_rate()),
      max_beam_rate_(options.max_beam_rate()),
      model_(without_initial_tracks(options.model)) {}

EmitterOrigin::Reading EmitterOrigin::read(const Measurement& m, const SensorModel& sensor, double false_alarm_rate_hz,
                                           double birth_rate_hz) const {
  Reading r(m, sensor);
  r.beam_ = beam_reading(timing_, model_.fixed_rate_at(m.platform, m.sensor), sensor, m);
  r.pulse_rate_hz_ = model_.pulse_rate_at(m.platform, m.sensor);
  r.false_alarm_rate_hz_ = false_alarm_rate_hz;
  r.birth_rate_hz_ = birth_rate_hz;
  return r;
}

double EmitterOrigin::log_timing_factor(const Track& track, const Reading& r) const {
  return r.beam_ ? track.emitter.beam.log_timing_factor(*r.beam_, timing_.outlier_share) : 0.0;
}

EmitterTiming EmitterOrigin::born(const Reading& r) const {
  EmitterTiming e;
  // A track that can take its birth back on the fit of its beam keeps it out
  // of the fit, to test it against a beam it did not shape.
  if (timing_.enabled && timing_.take_back) {
    e.early = kept(nullptr, r, 1.0, 0.0);
  } else {
    e.beam = beam_after(BeamEstimate{}, r.beam_, min_beam_rate_, max_beam_rate_, timing_);
  }
  if (r.beam_) e.taken.add(r.m_.platform, r.m_.time_s);
  return e;
}

void EmitterOrigin::detected(const Track& prior, Track& updated, const Reading& r, double log_position, Filter& filter,
                             TrackerCounts& counts) const {
  updated.emitter.beam = beam_after(prior.emitter.beam, r.beam_, min_beam_rate_, max_beam_rate_, timing_);
  if (r.beam_) updated.emitter.taken.add(r.m_.platform, r.m_.time_s);
  if (prior.emitter.early) updated.emitter.early = kept(prior.emitter.early, r, 1.0, log_position);
  if (learnt_beam(prior, updated)) {
    ++counts.beams_fitted;
    take_back(updated, filter, counts);
  }
}

void EmitterOrigin::absorbed(const Track& prior, const Track& detection, Track& out, const Reading& r, double p,
                             double share, double log_position, Filter& filter, TrackerCounts& counts) const {
  // Kept whatever its share, so that the run again on the fit sees all the
  // track took, each measurement with its share.
  if (prior.emitter.early) out.emitter.early = kept(prior.emitter.early, r, share, log_position);
  if (p >= 0.5) {
    out.emitter.beam = detection.emitter.beam;
    out.emitter.taken = detection.emitter.taken;
    if (learnt_beam(prior, out)) take_back(out, filter, counts);
  }
}

EarlyUpdates EmitterOrigin::kept(const EarlyUpdates& chain, const Reading& r, double share, double log_position) const {
  EarlyUpdate link;
  link.measurement = r.m_;
  link.sensor = r.sensor_;
  link.beam_reading = r.beam_;
  link.pulse_rate_hz = r.pulse_rate_hz_;
  link.share = share;
  link.false_alarm_rate_hz = r.false_alarm_rate_hz_;
  link.birth_rate_hz = r.birth_rate_hz_;
  link.log_position = log_position;
  return appended(chain, std::move(link));
}

std::optional<GaussianMixture> EmitterOrigin::run_again(const std::vector<const EarlyUpdate*>& chain,
                                                        const std::vector<bool>& kept,
                                                        const std::vector<double>& log_timing, std::size_t from,
                                                        double until_s, Filter& filter) const {
  const EarlyUpdate& birth = *chain[from];
  const Measurement& b = birth.measurement;
  GaussianMixture density;
  try {
    density = birth.sensor->birth_density(b.value, b.pose, b.setting, model_.birth);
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
    for (auto& c : density.components()) c = predict_component(c, model_.process_noise_q, m.time_s - time);
    time = m.time_s;
    MixtureUpdate posterior = filter.update_density(density, m, *e.sensor);
    if (!std::isfinite(posterior.log_position)) continue;
    double share = e.share;
    if (share < 1.0) {
      const double log_odds =
          std::log(share) - std::log1p(-share) + posterior.log_position - e.log_position + log_timing[k];
      share = 1.0 / (1.0 + std::exp(-log_odds));
    }
    density = taken_with_share(std::move(posterior.components), density, share);
    filter.tidy(density);
  }
  for (auto& c : density.components()) c = predict_component(c, model_.process_noise_q, until_s - time);
  return density;
}

void EmitterOrigin::take_back(Track& track, Filter& filter, TrackerCounts& counts) const {
  // Held here: the track lets go of it.
  const EarlyUpdates latest = std::move(track.emitter.early);
  track.emitter.early = nullptr;
  if (!latest) return;
  std::vector<const EarlyUpdate*> chain;  // oldest first below
  for (const EarlyUpdate* link = latest.get(); link != nullptr; link = link->previous.get()) chain.push_back(link);
  std::reverse(chain.begin(), chain.end());
  // The bearings that arrived when the beam was not pointing along them are
  // taken back.
  std::vector<bool> kept(chain.size(), true);
  std::vector<double> log_timing(chain.size(), 0.0);
  int taken_back = 0;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const auto& reading = chain[k]->beam_reading;
    if (!reading) continue;
    kept[k] = track.emitter.beam.follows(*reading);
    log_timing[k] = track.emitter.beam.log_timing_factor(*reading, timing_.outlier_share);
    if (!kept[k]) ++taken_back;
  }
  // A track is born again only from a bearing the beam confirms and that it
  // more likely took than not (given that it exists): a measurement the beam
  // cannot check (TDOA) is as doubtful as the birth it would replace.
  const auto next_start = [&](std::size_t from) {
    std::size_t k = from;
    while (k < chain.size() &&
           !(kept[k] && chain[k]->beam_reading && chain[k]->share >= 0.5 && chain[k]->sensor->initiates_tracks())) {
      ++k;
    }
    return k;
  };
  const auto born_again = [&](std::size_t from, int count) {
    if (from >= chain.size()) return;
    if (auto density = run_again(chain, kept, log_timing, from, track.time_s, filter)) {
      track.density = std::move(*density);
      counts.taken_back += count;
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
  // trusted and nothing is run (such a run would lose a track whose next
  // measurement was a false alarm).
  if (chain[0]->beam_reading) {
    const std::size_t next = next_start(1);
    if (log_timing[0] < 0.0 && next < chain.size()) {
      if (auto later = run_again(chain, kept, log_timing, next, track.time_s, filter)) {
        const EarlyUpdate& birth = *chain[0];
        const Measurement& b = birth.measurement;
        GaussianMixture back = *later;
        for (auto& c : back.components()) {
          c = retrodict_component(c, model_.process_noise_q, track.time_s - b.time_s);
        }
        const double log_position = filter.update_density(back, b, *birth.sensor).log_position;
        const double volume = birth.sensor->measurement_space(b.pose, b.setting).volume();
        const double log_odds = std::log(birth.pulse_rate_hz) + log_position + log_timing[0] -
                                std::log((birth.false_alarm_rate_hz + birth.birth_rate_hz) / volume);
        if (!(log_odds >= 0.0)) {
          track.density = std::move(*later);
          counts.taken_back += taken_back + 1;
          return;
        }
      }
    }
  }
  if (taken_back > 0) born_again(0, taken_back);
}

}  // namespace infosched
