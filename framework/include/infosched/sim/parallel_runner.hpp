#pragma once
// Runs independent realisations on a pool of threads. All randomness is keyed
// by realisation, so the results are bit-identical for any thread count.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace infosched {

// Calls `run(r)` for r in [0, count) on `threads` threads and hands each
// result to `consume(r, result)` in realisation order (serialised), as soon as
// every earlier realisation has been consumed. At most `window` results wait
// for an earlier one (a thread that would get further ahead waits), so memory
// is bounded by the window, not by `count`. The first exception thrown by
// `run` or `consume` is rethrown after all threads stop; no later realisation
// is consumed.
template <typename Result>
void run_realisations_in_order(std::size_t count, int threads, const std::function<Result(std::size_t)>& run,
                               const std::function<void(std::size_t, Result&&)>& consume,
                               std::size_t window = 0) {
  const int n = std::max(1, threads);
  if (window == 0) window = 4 * static_cast<std::size_t>(n);
  std::mutex mutex;
  std::condition_variable progressed;
  std::map<std::size_t, Result> waiting;
  std::size_t next_to_start = 0, next_to_consume = 0;
  bool failed = false;
  std::exception_ptr error;
  const auto worker = [&] {
    while (true) {
      std::size_t r = 0;
      {
        std::unique_lock<std::mutex> lock(mutex);
        progressed.wait(lock, [&] { return failed || next_to_start >= count || next_to_start < next_to_consume + window; });
        if (failed || next_to_start >= count) return;
        r = next_to_start++;
      }
      try {
        Result result = run(r);
        std::lock_guard<std::mutex> lock(mutex);
        if (failed) return;
        waiting.emplace(r, std::move(result));
        for (auto it = waiting.find(next_to_consume); it != waiting.end(); it = waiting.find(next_to_consume)) {
          consume(it->first, std::move(it->second));
          waiting.erase(it);
          ++next_to_consume;
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
      progressed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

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
