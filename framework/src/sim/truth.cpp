#include "infosched/sim/truth.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "infosched/math/angles.hpp"

namespace infosched {

RandomGenerator Truth::generator(Stream stream, std::uint64_t a, std::uint64_t b,
                                 std::uint64_t c) const {
  return make_keyed_generator(seed_, realisation_, static_cast<std::uint64_t>(stream), a,
                              b * 0x100000001b3ull + c);
}

Truth::Truth(std::uint64_t seed, std::uint64_t realisation, std::vector<TargetTrajectory> targets)
    : seed_(seed), realisation_(realisation), targets_(std::move(targets)) {}

Truth::Truth(const Scenario& scenario, std::uint64_t seed, std::uint64_t realisation)
    : seed_(seed), realisation_(realisation) {
  for (std::size_t i = 0; i < scenario.targets.size(); ++i) {
    auto rng = generator(Stream::kTrajectory, i);
    targets_.emplace_back(scenario.targets[i].spec, scenario.duration_s, scenario.truth_step_s, rng);
    auto phase_rng = generator(Stream::kEmitterPhase, i);
    emitters_.emplace_back(2.0 * kPi * uniform01(phase_rng), scenario.targets[i].spec.scan_period_s);
  }
  for (std::size_t p = 0; p < scenario.platforms.size(); ++p) {
    double rate = 0.0;
    for (const auto& s : scenario.platforms[p].sensors) rate = std::max(rate, s.false_alarm_rate_hz);
    clutter_max_rate_hz_.push_back(rate);
    std::vector<double> times;
    if (rate > 0.0) {
      auto rng = generator(Stream::kClutterTimes, p);
      for (double t = 0.0;;) {
        t += -std::log(1.0 - uniform01(rng)) / rate;
        if (t > scenario.duration_s) break;
        times.push_back(t);
      }
    }
    clutter_times_.push_back(std::move(times));
  }
}

}  // namespace infosched
