#pragma once
// The one random generator type of the framework. Searches and sensors receive
// a generator from the engine; none owns a global one, so runs are repeatable
// and independent of thread scheduling.
//
// Every draw of a run comes from a short stream keyed by integers
// (realisation, target, receiver, pulse, ...), so starting a stream must be
// cheap: the key is hashed with SplitMix64 into the 256-bit state of
// xoshiro256** (Blackman and Vigna 2018), four words, where a Mersenne Twister
// needs 312 and a seed_seq pass.

#include <array>
#include <cstdint>

namespace infosched {

// xoshiro256**: a UniformRandomBitGenerator (usable with <random>'s
// distributions) with period 2^256 - 1. The constructor expands a 64-bit seed
// with SplitMix64, as its authors recommend, so no state is all zero.
class RandomGenerator {
 public:
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  explicit RandomGenerator(std::uint64_t seed = 0);

  result_type operator()() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  friend bool operator==(const RandomGenerator&, const RandomGenerator&) = default;

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> state_;
};

// A generator for a stream keyed by several integers (realisation, target,
// receiver, event, ...): the same key gives the same stream regardless of the
// order in which streams are created.
RandomGenerator make_keyed_generator(std::uint64_t seed, std::uint64_t a = 0,
                                     std::uint64_t b = 0, std::uint64_t c = 0,
                                     std::uint64_t d = 0);

// A standard normal draw. Implemented here (not std::normal_distribution) so
// that the stream is identical across standard libraries.
double standard_normal(RandomGenerator& rng);

// A uniform draw in [0, 1).
double uniform01(RandomGenerator& rng);

}  // namespace infosched
