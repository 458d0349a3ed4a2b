#pragma once
/// \file parallel.hpp  Independent runs of a stage on worker threads.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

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

}  // namespace tdflutter::study
