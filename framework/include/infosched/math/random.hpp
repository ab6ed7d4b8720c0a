#pragma once
// The one random generator type of the framework. Searches and sensors receive
// a generator from the engine; none owns a global one, so runs are repeatable
// and independent of thread scheduling.

#include <cstdint>
#include <random>

namespace infosched {

using RandomGenerator = std::mt19937_64;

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
