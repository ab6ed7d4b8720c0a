// What lets a run's memory stay flat: realisations consumed in order with a
// bounded window whatever the thread count, quantiles from a histogram,
// streamed files that appear whole or not at all.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <random>
#include <stdexcept>
#include <thread>

#include "infosched/io/atomic_file.hpp"
#include "infosched/metrics/latency_histogram.hpp"
#include "infosched/sim/parallel_runner.hpp"

namespace infosched {
namespace {

TEST(RunRealisationsInOrder, ConsumesInOrderWithABoundedWindowForAnyThreadCount) {
  for (int threads : {1, 2, 5}) {
    std::vector<std::size_t> consumed;
    std::size_t max_ahead = 0;
    std::mutex m;
    const std::size_t window = 3;
    run_realisations_in_order<std::size_t>(
        40, threads,
        [&](std::size_t r) {
          {
            std::lock_guard<std::mutex> lock(m);
            max_ahead = std::max(max_ahead, r - std::min(r, consumed.size()));
          }
          // Uneven work, so later realisations often finish first.
          std::this_thread::sleep_for(std::chrono::microseconds((r * 7919) % 13 * 50));
          return r * r;
        },
        [&](std::size_t r, std::size_t&& value) {
          std::lock_guard<std::mutex> lock(m);
          EXPECT_EQ(r, consumed.size());
          EXPECT_EQ(value, r * r);
          consumed.push_back(r);
        },
        window);
    EXPECT_EQ(consumed.size(), 40u) << threads;
    EXPECT_LT(max_ahead, window) << "a realisation started more than the window ahead of consumption";
  }
}

TEST(RunRealisationsInOrder, RethrowsTheFirstErrorAndConsumesNothingAfterIt) {
  std::vector<std::size_t> consumed;
  EXPECT_THROW(run_realisations_in_order<int>(
                   20, 2,
                   [](std::size_t r) -> int {
                     if (r == 7) throw std::runtime_error("realisation 7 failed");
                     return static_cast<int>(r);
                   },
                   [&](std::size_t r, int&&) { consumed.push_back(r); }),
               std::runtime_error);
  ASSERT_LE(consumed.size(), 7u);
  for (std::size_t i = 0; i < consumed.size(); ++i) EXPECT_EQ(consumed[i], i);
}

TEST(LatencyHistogram, QuantilesWithinTheBinWidthOfTheExactSampleQuantile) {
  std::mt19937_64 rng(3);
  std::lognormal_distribution<double> latency(std::log(300.0), 1.5);  // heavy tail, as decisions are
  std::vector<double> sample;
  LatencyHistogram h;
  for (int i = 0; i < 20000; ++i) {
    sample.push_back(latency(rng));
    h.add(sample.back());
  }
  std::sort(sample.begin(), sample.end());
  for (double q : {0.01, 0.5, 0.9, 0.99}) {
    const double exact = sample[static_cast<std::size_t>(q * (sample.size() - 1))];
    EXPECT_NEAR(h.quantile(q) / exact, 1.0, 0.012) << q;  // one bin: 10^(1/200) - 1 = 1.16%
  }
  EXPECT_EQ(h.count(), 20000u);
  EXPECT_TRUE(std::isnan(LatencyHistogram().quantile(0.5)));
  LatencyHistogram one;
  one.add(42.0);
  EXPECT_NEAR(one.quantile(0.5), 42.0, 42.0 * 0.012);
}

TEST(AtomicFileStream, AppearsOnlyWhenCommitted) {
  const auto dir = std::filesystem::temp_directory_path() / "infosched_stream_test";
  std::filesystem::remove_all(dir);
  {
    AtomicFileStream f(dir / "rows.csv");
    f.write("a,b\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "rows.csv"));
  }  // destroyed without commit: an interrupted run
  EXPECT_FALSE(std::filesystem::exists(dir / "rows.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "rows.csv.partial"));
  {
    AtomicFileStream f(dir / "rows.csv");
    f.write("a,b\n");
    f.write("1,2\n");
    f.commit();
  }
  std::ifstream in(dir / "rows.csv");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "a,b\n1,2\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "rows.csv.partial"));
}

}  // namespace
}  // namespace infosched
