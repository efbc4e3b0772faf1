#pragma once
// The validations' simulated rides, run side by side: job(i, keep_going) for every i in
// [0, count) on up to `threads` threads (0: all cores). keep_going() turns false once a job
// failed or progress() asked to stop; the simulator is handed it as its cancel test.
// A failure of one ride stops the others (they then end in SimulationCanceled): the first
// real failure is rethrown, the cancellation only when there is nothing else.

#include "ridescope/engine/sim/simulation.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ridescope::validation::detail {

inline void runRidesInParallel(std::size_t count, unsigned threads,
                               const std::function<bool(double)>& progress,
                               const std::function<void(std::size_t, const std::function<bool()>&)>& job) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const std::function<bool()> keep_going = [&stop] { return !stop.load(); };
  std::mutex progress_mutex;
  std::size_t done = 0;
  auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        if (stop) throw sim::SimulationCanceled();
        job(i, keep_going);
      } catch (...) {
        errors[i] = std::current_exception();
        stop = true;
      }
      std::lock_guard lock(progress_mutex);
      ++done;
      if (progress && !progress(static_cast<double>(done) / static_cast<double>(count))) stop = true;
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(count, 1)));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();

  std::exception_ptr canceled;
  for (const std::exception_ptr& e : errors) {
    if (!e) continue;
    try {
      std::rethrow_exception(e);
    } catch (const sim::SimulationCanceled&) {
      if (!canceled) canceled = e;
    }
  }
  if (canceled) std::rethrow_exception(canceled);
}

}  // namespace ridescope::validation::detail
