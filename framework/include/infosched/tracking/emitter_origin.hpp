#pragma once
// The origin model's emitter extension: what a measurement's arrival time
// says of which track it came from, and what a track does once it knows.
// An emitter's beam turns, and a receiver hears it when the beam points at
// it (paper §II), so a bearing's time is evidence of its origin besides its
// value (scan_timing.hpp). The tracker's association stages ask this object
// for that evidence and hand it every track they update; the state it keeps
// per track is the track's EmitterTiming (emitter_timing.hpp), which only
// this object reads or writes:
//  - a track's beam, learnt from the bearings it took, weighs each later
//    measurement (log_timing_factor);
//  - until the beam is known the track keeps its measurements; on the fit it
//    is run again from them without those the beam rejects ("taken back":
//    scan_timing.take_back), so a false alarm taken early does not set its
//    motion for good.
//
// Running a track again needs the tracker's own update of a density by one
// measurement, which it lends through Filter.

#include <cstddef>
#include <optional>
#include <vector>

#include "infosched/sensing/measurement.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/tracking/mixture_update.hpp"
#include "infosched/tracking/track.hpp"
#include "infosched/tracking/tracker_counts.hpp"
#include "infosched/tracking/tracker_options.hpp"

namespace infosched {

class EmitterOrigin {
 public:
  // The tracker's filter as the take-back uses it.
  class Filter {
   public:
    // The density updated by one measurement (the tracker's component
    // update chain).
    virtual MixtureUpdate update_density(const GaussianMixture& density, const Measurement& m,
                                         const SensorModel& sensor) = 0;
    // Normalised, pruned, merged and reduced as after every update.
    virtual void tidy(GaussianMixture& density) const = 0;

   protected:
    ~Filter() = default;
  };

  // One measurement as the extension reads it, the same for every track it
  // may update: a copy of the measurement, and its sensor (owned by the
  // scenario, which outlives the run).
  class Reading {
   public:
    // The bearing's reading of an emitter's beam, where its arrival time is
    // the beam's (timed_bearing.hpp); none elsewhere.
    const std::optional<BeamObservation>& beam() const { return beam_; }

   private:
    friend class EmitterOrigin;
    Reading(const Measurement& m, const SensorModel& sensor) : m_(m), sensor_(&sensor) {}
    Measurement m_;
    const SensorModel* sensor_;
    std::optional<BeamObservation> beam_;
    double pulse_rate_hz_ = 0.0;
    double false_alarm_rate_hz_ = 0.0;
    double birth_rate_hz_ = 0.0;
  };

  // Reads the timing options and what the take-back runs a track with (the
  // birth's parameterisation, the motion, the birth and pulse rates).
  explicit EmitterOrigin(const TrackerOptions& options);

  // `birth_rate_hz`: the rate the tracker gives measurements like m from
  // targets not yet tracked (MultiBernoulliMixtureTracker::birth_rate_at).
  Reading read(const Measurement& m, const SensorModel& sensor, double false_alarm_rate_hz, double birth_rate_hz) const;

  // log of the factor the measurement's arrival time puts on the odds that
  // the track produced it (0 where the timing says nothing:
  // BeamEstimate::log_timing_factor).
  double log_timing_factor(const Track& track, const Reading& r) const;

  // The state of a track born of the measurement.
  EmitterTiming born(const Reading& r) const;

  // `updated` is `prior` after its own update by the measurement (density
  // and existence already set; log_position its likelihood of the position
  // alone): its beam takes the bearing, and where that fits the beam the
  // track is run again without what the beam rejects.
  void detected(const Track& prior, Track& updated, const Reading& r, double log_position, Filter& filter,
                TrackerCounts& counts) const;

  // `out` is `prior` that took the measurement with probability p, its
  // update `detection` (from detected()) with the share `share` of its
  // density. The measurement is its beam's if it more likely came from it
  // than not.
  void absorbed(const Track& prior, const Track& detection, Track& out, const Reading& r, double p, double share,
                double log_position, Filter& filter, TrackerCounts& counts) const;

 private:
  EarlyUpdates kept(const EarlyUpdates& chain, const Reading& r, double share, double log_position) const;
  void take_back(Track& track, Filter& filter, TrackerCounts& counts) const;
  // The density from chain[from]'s birth and the later ones kept, at until_s
  // (none if chain[from] cannot start one).
  std::optional<GaussianMixture> run_again(const std::vector<const EarlyUpdate*>& chain, const std::vector<bool>& kept,
                                           const std::vector<double>& log_timing, std::size_t from, double until_s,
                                           Filter& filter) const;

  ScanTimingOptions timing_;
  double min_beam_rate_, max_beam_rate_;
  // The tracker's model, without the initial tracks (the take-back runs a
  // track from its birth, and reads pulse rates and fixed-rate receivers).
  TrackerModel model_;
};

}  // namespace infosched
