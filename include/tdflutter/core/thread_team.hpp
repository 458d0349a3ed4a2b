#pragma once
/// \file thread_team.hpp  A small fork–join team of persistent threads: run(n, f) calls f(0 … n−1)
///                        across the team and returns when all are done. Used to advance the
///                        passages of a group in parallel between two interface exchanges.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tdflutter {

/// `threads` − 1 workers plus the calling thread. Tasks are claimed from an atomic counter, so
/// which thread runs which task varies, but each task's work is the same sequential code: results
/// do not depend on the number of threads. run() allocates nothing; the first exception thrown by
/// a task is rethrown by run() after every task has finished.
///
/// Waiting spins for up to `spin` before it sleeps on a condition variable: a passage's step takes
/// a few hundred µs and a group forks twice per step, while waking a sleeping thread on this VM
/// takes tens of µs (measured: 2 threads gave 1.26× on the two-blade group with sleeping workers).
class thread_team {
 public:
  explicit thread_team(int threads) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { work(); });
  }
  thread_team(const thread_team&) = delete;
  thread_team& operator=(const thread_team&) = delete;
  ~thread_team() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
      ++generation_;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }

  [[nodiscard]] int size() const { return static_cast<int>(workers_.size()) + 1; }

  template <class F>
  void run(int tasks, F& f) {
    if (workers_.empty() || tasks < 2) {
      for (int k = 0; k < tasks; ++k) f(k);
      return;
    }
    {
      std::lock_guard lock(mutex_);
      invoke_ = [](void* context, int k) { (*static_cast<F*>(context))(k); };
      context_ = &f;
      pending_ = tasks;
      failure_ = nullptr;
      // Last, in one word: a worker still leaving the previous run's claim() may take a task the
      // moment it is stored, which is then a claim of this run with everything above in place
      // (the count and the next index change together, so no claim mixes two runs).
      work_.store(static_cast<std::uint64_t>(tasks) << index_bits, std::memory_order_release);
      ++generation_;
    }
    wake_.notify_all();
    claim();
    if (!spin_until([this] { return pending_.load(std::memory_order_acquire) == 0; })) {
      std::unique_lock lock(mutex_);
      done_.wait(lock, [this] { return pending_ == 0; });
    }
    std::lock_guard lock(mutex_);
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  void claim() {
    for (;;) {
      std::uint64_t v = work_.load(std::memory_order_acquire);
      do {
        if ((v & index_mask) >= (v >> index_bits)) return;  // every task of the run is taken
      } while (!work_.compare_exchange_weak(v, v + 1, std::memory_order_acq_rel, std::memory_order_acquire));
      const int k = static_cast<int>(v & index_mask);
      try {
        invoke_(context_, k);
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!failure_) failure_ = std::current_exception();
      }
      std::lock_guard lock(mutex_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
  /// Polls `ready` for up to spin; true once it holds.
  template <class Ready>
  static bool spin_until(Ready&& ready) {
    const auto until = std::chrono::steady_clock::now() + spin;
    for (int k = 0;; ++k) {
      if (ready()) return true;
      if (k % 64 == 63 && std::chrono::steady_clock::now() > until) return false;
    }
  }
  void work() {
    unsigned long seen = 0;
    for (;;) {
      if (!spin_until([&] { return generation_.load(std::memory_order_acquire) != seen; })) {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return generation_ != seen; });
      }
      {
        std::lock_guard lock(mutex_);
        seen = generation_;
        if (stop_) return;
      }
      claim();
    }
  }

  static constexpr std::chrono::microseconds spin{200};

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::atomic<unsigned long> generation_{0};
  bool stop_ = false;
  void (*invoke_)(void*, int) = nullptr;
  void* context_ = nullptr;
  /// The running task set: (task count << index_bits) | next task index.
  static constexpr int index_bits = 32;
  static constexpr std::uint64_t index_mask = (std::uint64_t{1} << index_bits) - 1;
  std::atomic<std::uint64_t> work_{0};
  std::atomic<int> pending_{0};
  std::exception_ptr failure_;
};

}  // namespace tdflutter
