#pragma once
/// \file report.hpp  A stage's report lines (log_line events) and its clock.

#include <chrono>
#include <cstdio>
#include <string>

#include "tdflutter/study/events.hpp"

namespace tdflutter::study {

/// printf-style: one log_line to the observer, formatted only if it takes log lines.
template <class Observer, class... Args>
void report(Observer& o, const char* format, Args... args) {
  if constexpr (requires { o.on(std::declval<const log_line&>()); }) {
    char line[1024];
    std::snprintf(line, sizeof line, format, args...);
    o.on(log_line{line});
  }
}

/// Seconds since construction (stage timings).
class stopwatch {
 public:
  [[nodiscard]] double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace tdflutter::study
