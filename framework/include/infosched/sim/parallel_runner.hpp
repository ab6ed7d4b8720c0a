#pragma once
// Runs independent realisations on a pool of threads. Each realisation's
// result lands at its own index, and all randomness is keyed by realisation,
// so the results are bit-identical for any thread count.

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace infosched {

// Calls `run(r)` for r in [0, count) on `threads` threads and returns the
// results in realisation order. `done(r)` (optional) is called after each one,
// serialised. The first exception thrown by a run is rethrown after all
// threads stop; the remaining realisations are not started.
template <typename Result>
std::vector<Result> run_realisations(std::size_t count, int threads,
                                     const std::function<Result(std::size_t)>& run,
                                     const std::function<void(std::size_t)>& done = {}) {
  std::vector<std::optional<Result>> slots(count);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;
  const auto worker = [&] {
    while (!failed) {
      const std::size_t r = next++;
      if (r >= count) return;
      try {
        slots[r].emplace(run(r));
        if (done) {
          std::lock_guard<std::mutex> lock(mutex);
          done(r);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  const int n = std::max(1, threads);
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  std::vector<Result> results;
  results.reserve(count);
  for (auto& s : slots) results.push_back(std::move(*s));
  return results;
}

}  // namespace infosched
