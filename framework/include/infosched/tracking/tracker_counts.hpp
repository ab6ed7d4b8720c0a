#pragma once
// What the tracker did over a run, one counter per kind of event, each under
// its name in the realisation records and summary.json. A new counter is a
// member, a line in fields() and an increment where the event happens.

#include <array>
#include <cstdint>
#include <string_view>

namespace infosched {

struct TrackerCounts {
  // Component updates along the rays from a bearing's receiver inside the
  // component (TrackerOptions::ray_update).
  std::int64_t ray_updates = 0;
  // Measurements one confirmed track alone could explain that it took as a
  // mixture instead of a hypothesis each (TrackerOptions::association.uncontested);
  // one per parent hypothesis.
  std::int64_t uncontested_mixtures = 0;
  // Hypotheses merged into a heavier one that says the same
  // (TrackerOptions::merge.hypothesis_distance).
  std::int64_t merged_hypotheses = 0;
  // Track versions whose emitter's beam was fitted (TrackerOptions::scan_timing).
  std::int64_t beams_fitted = 0;
  // Measurements taken back from tracks on the fit of their beam.
  std::int64_t taken_back = 0;
  // Component posteriors whose covariance an update left outside the
  // positive-definite cone, lifted back into it before the tracker kept them.
  // Non-zero means an update lost its numerical accuracy somewhere: a
  // figure to look at, not a routine event.
  std::int64_t covariance_repairs = 0;
  // Component updates refused for numerical trouble (a sigma point at the
  // receiver, a covariance that is not positive definite); the density's
  // other components still took the measurement.
  std::int64_t rejected_updates = 0;
  // (track, measurement) pairs the association gate spared a full update
  // (TrackerOptions::association.gate_margin).
  std::int64_t gated_updates = 0;

  struct Field {
    std::string_view name;
    std::int64_t TrackerCounts::*value;
  };
  static constexpr std::array<Field, 8> fields() {
    return {{{"ray_updates", &TrackerCounts::ray_updates},
             {"uncontested_mixtures", &TrackerCounts::uncontested_mixtures},
             {"merged_hypotheses", &TrackerCounts::merged_hypotheses},
             {"beams_fitted", &TrackerCounts::beams_fitted},
             {"taken_back", &TrackerCounts::taken_back},
             {"covariance_repairs", &TrackerCounts::covariance_repairs},
             {"rejected_updates", &TrackerCounts::rejected_updates},
             {"gated_updates", &TrackerCounts::gated_updates}}};
  }

  TrackerCounts& operator+=(const TrackerCounts& o) {
    for (const Field& f : fields()) this->*f.value += o.*f.value;
    return *this;
  }
};

}  // namespace infosched
