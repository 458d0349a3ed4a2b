#pragma once
/// \file atomic_file.hpp  Output files that appear complete or not at all: written to
///                        "name.tmp" beside the target and renamed over it by commit(). A run
///                        killed mid-write leaves the previous file (or none) and a stray .tmp.

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::io {

/// The temporary name used for `target`: same folder, ".tmp" inserted before the extension so
/// that tools choosing a format by extension (OpenCV, FFmpeg) still recognise it.
/// Inline in both views of core/config.hpp: the render module, compiled in the declaration view, calls it.
[[nodiscard]] inline std::filesystem::path temporary_for(const std::filesystem::path& target) {
  return target.parent_path() / (target.stem().string() + ".tmp" + target.extension().string());
}

/// Renames a finished temporary over the target.
/// Inline in both views of core/config.hpp: the render module, compiled in the declaration view, calls it.
inline void publish(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) throw invalid_input("cannot rename '" + temporary.string() + "' to '" + target.string() + "': " + ec.message());
}

/// An ofstream onto temporary_for(target); commit() closes, checks and renames it. Destroyed
/// without commit() (an exception on the way), it removes the temporary.
class atomic_ofstream : public std::ofstream {
 public:
  explicit atomic_ofstream(const std::filesystem::path& target, std::ios::openmode mode = std::ios::out)
      : std::ofstream(temporary_for(target), mode | std::ios::trunc), target_(target) {
    if (!is_open()) throw invalid_input("cannot open '" + temporary_for(target).string() + "' for writing");
  }
  atomic_ofstream(const atomic_ofstream&) = delete;
  atomic_ofstream& operator=(const atomic_ofstream&) = delete;
  ~atomic_ofstream() override {
    if (!committed_) {
      close();
      std::error_code ec;
      std::filesystem::remove(temporary_for(target_), ec);
    }
  }
  void commit() {
    flush();
    if (!*this) throw invalid_input("writing '" + target_.string() + "' failed");
    close();
    publish(temporary_for(target_), target_);
    committed_ = true;
  }

 private:
  std::filesystem::path target_;
  bool committed_ = false;
};

}  // namespace tdflutter::io
