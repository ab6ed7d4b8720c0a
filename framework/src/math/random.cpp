#include "infosched/math/random.hpp"

#include <cmath>

#include "infosched/math/angles.hpp"

namespace infosched {

namespace {
// splitmix64: a strong 64-bit mixer, so nearby keys give unrelated seeds.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
}  // namespace

RandomGenerator::RandomGenerator(std::uint64_t seed) {
  // SplitMix64 outputs seed + k gamma, mixed: consecutive outputs of one
  // sequence, so the four words are distinct and not all zero.
  for (std::size_t k = 0; k < state_.size(); ++k) state_[k] = mix(seed + k * 0x9e3779b97f4a7c15ull);
}

RandomGenerator make_keyed_generator(std::uint64_t seed, std::uint64_t a, std::uint64_t b,
                                     std::uint64_t c, std::uint64_t d) {
  std::uint64_t h = mix(seed);
  for (std::uint64_t k : {a, b, c, d}) h = mix(h ^ mix(k));
  return RandomGenerator(h);
}

double uniform01(RandomGenerator& rng) {
  // 53 random bits -> [0, 1).
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double standard_normal(RandomGenerator& rng) {
  // Box-Muller; one draw per call keeps the stream position simple to reason about.
  double u1 = uniform01(rng);
  while (u1 <= 0.0) u1 = uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

}  // namespace infosched
