#pragma once
/// \file console.hpp  A progress line with rate and ETA on stderr when it is a terminal (silent
///                    otherwise, so logs and CI stay clean), and the stages' report on stdout.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

#include "tdflutter/core/config.hpp"

namespace tdflutter::study {

/// Thread-safe: runs on two workers may report at once.
class progress_line {
 public:
  progress_line() : tty_(isatty(2) != 0) {}

  /// `done` of `total` units of `label`; redraws at most ~10 times a second.
  void update(const std::string& label, long done, long total) {
    if (!tty_) return;
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (label != label_) label_ = label, start_ = now;
    if (now - last_ < std::chrono::milliseconds(100) && done < total) return;
    last_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const double rate = done > 0 && seconds > 0 ? done / seconds : 0.0, eta = rate > 0 ? (total - done) / rate : 0.0;
    std::fprintf(stderr, "\r  %-34s %5.1f%%  %ld/%ld  %.0f/s  ETA %4.0f s ", label_.c_str(), 100.0 * done / total, done, total,
                 rate, eta);
    std::fflush(stderr);
  }
  /// Clears the line (before a report line is printed).
  void clear() {
    if (!tty_) return;
    std::lock_guard lock(mutex_);
    std::fprintf(stderr, "\r%90s\r", "");
  }

 private:
  bool tty_;
  std::mutex mutex_;
  std::string label_;
  std::chrono::steady_clock::time_point start_{}, last_{};
};

/// A report line on stdout (line-buffered, so stages appear as they happen in logs too).
TDFLUTTER_INLINE void print_line(progress_line& bar, const std::string& text)
#if TDFLUTTER_DEFINITIONS
{
  bar.clear();
  std::printf("%s\n", text.c_str());
  std::fflush(stdout);
}
#else
;
#endif

}  // namespace tdflutter::study
