#pragma once
/// \file parallel.hpp  Independent runs of a stage on worker threads.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>
#if defined(__linux__)
#include <sched.h>
#include <unistd.h>

#include "tdflutter/core/config.hpp"
#endif

namespace tdflutter::study {

/// Runs task(0) … task(n − 1) on `threads` workers (the caller is one of them), each task
/// exactly once; the first exception is rethrown after all workers finished. Results that each
/// task writes to its own slot do not depend on the thread count.
template <class Task>
void parallel_for(int n, int threads, Task&& task) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex m;
  const auto worker = [&] {
    for (int k; (k = next++) < n;) try {
        task(k);
      } catch (...) {
        std::lock_guard lock(m);
        if (!failure) failure = std::current_exception();
      }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, n); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

/// Gives the calling thread the lowest scheduling priority (Linux: SCHED_IDLE for this thread
/// alone, which any thread runnable at normal priority preempts at once), so that work on it runs
/// on core time the others leave idle. Elsewhere a no-op.
TDFLUTTER_INLINE void lower_this_threads_priority()
#if TDFLUTTER_DEFINITIONS
{
#if defined(__linux__)
  const sched_param none{};
  (void)sched_setscheduler(gettid(), SCHED_IDLE, &none);  // failure: it runs at normal priority
#endif
}
#else
;
#endif

}  // namespace tdflutter::study
