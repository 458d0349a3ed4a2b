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

/// `threads` − 1 workers plus the calling thread. A run's n tasks are split into one contiguous
/// block per thread, the same in every run of that count: thread t (the caller is t = 0) runs tasks
/// t·n/T … (t+1)·n/T − 1. Why fixed blocks: a group's tasks are its passages, and a passage's
/// fields (1.6 MB at 199 × 22) stay in the caches of the core that stepped it last. Claimed from a
/// shared counter, the passages moved between the cores every fork and each task took about 20 %
/// longer on two threads than on one (bench/RESULTS.md). The price: a thread the system does not
/// run (more threads than free cores) holds its block up, where with a shared counter the others
/// took its tasks; give the team no more threads than free cores. Each task's work is the same
/// sequential code, so results do not depend on the number of threads. run() allocates nothing; the
/// first exception thrown by a task is rethrown by run() after every task finished.
///
/// Waiting spins for up to `spin` before it sleeps on a condition variable: a passage's step takes
/// a few hundred µs and a group forks twice per step, while waking a sleeping thread on this VM
/// takes tens of µs (measured: 2 threads gave 1.26× on the two-blade group with sleeping workers).
/// The spin yields the core every 64 polls: with more runnable threads than cores (two 2-thread
/// runs on 2 cores, as ctest -j2 runs the suite) a spinning thread held the core that a working
/// thread of the other run was waiting for (study.wheel: 17 s → 10 s under ctest -j2; on an idle
/// machine the same, 0.0336 µs per point and step for the two-blade group on 2 threads).
class thread_team {
 public:
  explicit thread_team(int threads) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
  }
  thread_team(const thread_team&) = delete;
  thread_team& operator=(const thread_team&) = delete;
  ~thread_team() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }

  [[nodiscard]] int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// The first task of thread t's block of a run of `tasks` tasks (t = size(): one past the last).
  [[nodiscard]] int first_task(int t, int tasks) const {
    return static_cast<int>(static_cast<std::int64_t>(tasks) * t / size());
  }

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
      tasks_ = tasks;
      failure_ = nullptr;
      // Every thread takes part in every run (possibly with an empty block), and the next run
      // starts only when all have: no thread can miss a run or see two at once.
      participants_left_.store(size(), std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    run_block(0);
    if (!spin_until([this] { return participants_left_.load(std::memory_order_acquire) == 0; })) {
      std::unique_lock lock(mutex_);
      done_.wait(lock, [this] { return participants_left_.load(std::memory_order_acquire) == 0; });
    }
    std::lock_guard lock(mutex_);
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  /// Thread t's block of the current run; then it leaves the run.
  void run_block(int t) {
    for (int k = first_task(t, tasks_), last = first_task(t + 1, tasks_); k < last; ++k) {
      try {
        invoke_(context_, k);
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!failure_) failure_ = std::current_exception();
      }
    }
    if (participants_left_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard lock(mutex_);  // the caller may be between its check and its wait
      done_.notify_one();
    }
  }
  /// Polls `ready` for up to spin; true once it holds.
  template <class Ready>
  static bool spin_until(Ready&& ready) {
    const auto until = std::chrono::steady_clock::now() + spin;
    for (int k = 0;; ++k) {
      if (ready()) return true;
      if (k % 64 == 63) {
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::yield();
      }
    }
  }
  void work(int t) {
    unsigned long seen = 0;
    for (;;) {
      if (!spin_until([&] { return generation_.load(std::memory_order_acquire) != seen; })) {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
      }
      {
        std::lock_guard lock(mutex_);
        seen = generation_.load(std::memory_order_relaxed);
        if (stop_) return;
      }
      run_block(t);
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
  int tasks_ = 0;
  std::atomic<int> participants_left_{0};
  std::exception_ptr failure_;
};

}  // namespace tdflutter
