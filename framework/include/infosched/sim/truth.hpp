#pragma once
// Everything random about one realisation that does not depend on the policy:
// target trajectories, emitter phases and false-alarm times. Every policy of a
// realisation runs against the same Truth (common random numbers), and the
// draws made during a run are keyed by (realisation, target, receiver, pulse),
// never by the order of calls.

#include <cstdint>
#include <vector>

#include "infosched/math/random.hpp"
#include "infosched/sensing/emitter_scan.hpp"
#include "infosched/sim/scenario.hpp"

namespace infosched {

// Stream names of the keyed generators (the second key after the realisation).
enum class Stream : std::uint64_t {
  kTrajectory = 1,
  kEmitterPhase = 2,
  kDetection = 3,
  kMeasurementNoise = 4,
  kClutterTimes = 5,
  kClutterValue = 6,
  kSearch = 7,
  kArrivalJitter = 8,
};

class Truth {
 public:
  Truth(const Scenario& scenario, std::uint64_t seed, std::uint64_t realisation);
  // A truth given as its targets' trajectories (io/truth_file.hpp): what
  // scoring reads; no emitters and no clutter, so it cannot drive a
  // simulation.
  Truth(std::uint64_t seed, std::uint64_t realisation, std::vector<TargetTrajectory> targets);

  std::uint64_t seed() const { return seed_; }
  std::uint64_t realisation() const { return realisation_; }
  const std::vector<TargetTrajectory>& targets() const { return targets_; }
  const std::vector<EmitterScan>& emitters() const { return emitters_; }
  // Candidate false-alarm times of each platform at the highest rate among its
  // sensors; the engine thins them to the active sensor's rate.
  const std::vector<std::vector<double>>& clutter_times() const { return clutter_times_; }
  const std::vector<double>& clutter_max_rate_hz() const { return clutter_max_rate_hz_; }

  // The keyed generator for a draw of this realisation.
  RandomGenerator generator(Stream stream, std::uint64_t a = 0, std::uint64_t b = 0,
                            std::uint64_t c = 0) const;

 private:
  std::uint64_t seed_;
  std::uint64_t realisation_;
  std::vector<TargetTrajectory> targets_;
  std::vector<EmitterScan> emitters_;
  std::vector<std::vector<double>> clutter_times_;
  std::vector<double> clutter_max_rate_hz_;
};

}  // namespace infosched
