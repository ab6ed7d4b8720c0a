#include "infosched/math/random.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <random>

namespace infosched {
namespace {

TEST(KeyedGenerator, SameKeySameStreamRegardlessOfOrder) {
  auto a1 = make_keyed_generator(5, 1, 2);
  auto b = make_keyed_generator(5, 2, 1);
  auto a2 = make_keyed_generator(5, 1, 2);
  EXPECT_EQ(a1(), a2());
  EXPECT_NE(make_keyed_generator(5, 1, 2)(), b());
  EXPECT_NE(make_keyed_generator(5, 1, 2)(), make_keyed_generator(6, 1, 2)());
}

TEST(StandardNormal, HasUnitMomentsAndNormalTails) {
  auto rng = make_keyed_generator(11);
  const int n = 400000;
  double sum = 0, sq = 0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = standard_normal(rng);
    sum += x;
    sq += x * x;
    beyond2 += std::abs(x) > 2.0;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * std::sqrt(1.0 / n));
  EXPECT_NEAR(sq / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(static_cast<double>(beyond2) / n, 0.0455, 0.002);
}

TEST(Uniform01, StaysInHalfOpenUnitInterval) {
  auto rng = make_keyed_generator(1);
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

// Known answers from a second implementation, written in Python from the
// published algorithms (SplitMix64 seeding, xoshiro256**), not from this code.
TEST(RandomGenerator, MatchesAnIndependentImplementation) {
  RandomGenerator g(12345);
  EXPECT_EQ(g(), 0xbe6a36374160d49bull);
  EXPECT_EQ(g(), 0x214aaa0637a688c6ull);
  EXPECT_EQ(g(), 0xf69d16de9954d388ull);
  auto k = make_keyed_generator(5, 1, 2);
  EXPECT_EQ(k(), 0x3dbef220fd540601ull);
  EXPECT_EQ(k(), 0xcf194f4133f82addull);
  EXPECT_EQ(k(), 0x002a2994fc96f6a8ull);
}

TEST(RandomGenerator, IsAUniformRandomBitGenerator) {
  static_assert(std::uniform_random_bit_generator<RandomGenerator>);
  RandomGenerator g(3);
  std::uniform_int_distribution<int> die(1, 6);
  for (int i = 0; i < 1000; ++i) {
    const int v = die(g);
    ASSERT_GE(v, 1);
    ASSERT_LE(v, 6);
  }
}

// Chi-square of 64 equiprobable bins; the bound is the 1 - 1e-6 quantile for
// 63 degrees of freedom (Wilson-Hilferty), so a sound generator fails about
// once in a million seeds and a biased one fails.
double chi_square_64(const std::array<int, 64>& counts, int n) {
  double chi2 = 0.0;
  const double expected = n / 64.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}
constexpr double kChiSquare63Bound = 131.7;

TEST(RandomGenerator, OneStreamIsUniformInItsHighAndLowBits) {
  RandomGenerator g(42);
  const int n = 1 << 20;
  std::array<int, 64> high{}, low{};
  std::array<int, 64> bit_ones{};
  for (int i = 0; i < n; ++i) {
    const std::uint64_t v = g();
    ++high[v >> 58];
    ++low[v & 63u];
    for (int b = 0; b < 64; ++b) bit_ones[b] += (v >> b) & 1u;
  }
  EXPECT_LT(chi_square_64(high, n), kChiSquare63Bound);
  EXPECT_LT(chi_square_64(low, n), kChiSquare63Bound);
  // Each bit is set half the time, within 5 standard deviations.
  for (int b = 0; b < 64; ++b) EXPECT_NEAR(bit_ones[b], n / 2.0, 5.0 * std::sqrt(n / 4.0)) << "bit " << b;
}

TEST(RandomGenerator, ConsecutiveDrawsAreUncorrelated) {
  RandomGenerator g(7);
  const int n = 1 << 20;
  double previous = uniform01(g), sum = 0.0;
  std::array<int, 64> pairs{};  // the high 3 bits of two consecutive draws
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(g);
    sum += (previous - 0.5) * (u - 0.5);
    ++pairs[static_cast<int>(previous * 8) * 8 + static_cast<int>(u * 8)];
    previous = u;
  }
  // Var((u - 1/2)(v - 1/2)) = 1/144 for independent uniforms.
  EXPECT_NEAR(sum / n, 0.0, 5.0 * std::sqrt(1.0 / 144.0 / n));
  EXPECT_LT(chi_square_64(pairs, n), kChiSquare63Bound);
}

TEST(KeyedGenerator, StreamsOfNeighbouringKeysAreIndependent) {
  // A run starts one short stream per (realisation, receiver, pulse): the
  // first draws of streams whose keys differ by one must look independent.
  const int n = 1 << 18;
  std::array<int, 64> first{}, pairs{};
  double sum = 0.0;
  auto first_stream = make_keyed_generator(9, 4, 0);
  double previous = uniform01(first_stream);
  for (int k = 1; k <= n; ++k) {
    auto g = make_keyed_generator(9, 4, static_cast<std::uint64_t>(k));
    const double u = uniform01(g);
    ++first[static_cast<int>(u * 64)];
    ++pairs[static_cast<int>(previous * 8) * 8 + static_cast<int>(u * 8)];
    sum += (previous - 0.5) * (u - 0.5);
    previous = u;
  }
  EXPECT_LT(chi_square_64(first, n), kChiSquare63Bound);
  EXPECT_LT(chi_square_64(pairs, n), kChiSquare63Bound);
  EXPECT_NEAR(sum / n, 0.0, 5.0 * std::sqrt(1.0 / 144.0 / n));
}

}  // namespace
}  // namespace infosched
