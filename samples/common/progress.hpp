#pragma once
// samples/common/progress.hpp — a progress line with rate and ETA on stderr when it is a
// terminal; silent otherwise (logs and CI stay clean). Thread-safe: runs on two workers may
// report at once.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace samples {

class progress {
 public:
  progress(std::string label, long total)
      : label_(std::move(label)), total_(total), start_(std::chrono::steady_clock::now()), tty_(isatty(2) != 0) {}
  ~progress() { finish(); }

  /// Work units done so far (monotone); redraws at most ~10 times a second.
  void update(long done) {
    done_ = done;
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex());
    if (now - last_ < std::chrono::milliseconds(100) && done < total_) return;
    last_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const double rate = done > 0 ? done / seconds : 0.0, eta = rate > 0 ? (total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r  %-34s %5.1f%%  %ld/%ld  %.0f/s  ETA %4.0f s ", label_.c_str(), 100.0 * done / total_, done,
                 total_, rate, eta);
    std::fflush(stderr);
  }
  void finish() {
    if (tty_ && !finished_) {
      std::lock_guard lock(mutex());
      std::fprintf(stderr, "\r%90s\r", "");
    }
    finished_ = true;
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::string label_;
  long total_;
  std::atomic<long> done_{0};
  std::chrono::steady_clock::time_point start_, last_{};
  bool tty_;
  bool finished_ = false;
};

}  // namespace samples
