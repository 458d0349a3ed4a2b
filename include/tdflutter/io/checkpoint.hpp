#pragma once
/// \file checkpoint.hpp  Binary checkpoints: a versioned header, the payload, and a 64-bit
///                       FNV-1a checksum of both; written to a temporary file and renamed, so a
///                       checkpoint on disk is always complete (an interrupted write leaves the
///                       previous one).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/io/atomic_file.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <Eigen/Core>

#include "tdflutter/core/error.hpp"
#include "tdflutter/core/structured_field.hpp"

namespace tdflutter::io {

inline constexpr char checkpoint_magic[8] = {'T', 'D', 'F', 'L', 'C', 'K', 'P', 'T'};
inline constexpr std::uint32_t checkpoint_version = 2;  // 2: blade poses (pitch, plunge) and section loads (lift, moment)

/// Collects a checkpoint in memory; commit() writes it atomically.
class checkpoint_writer {
 public:
  checkpoint_writer() { raw(checkpoint_magic, sizeof checkpoint_magic), value(checkpoint_version); }

  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(&v, sizeof v);
  }
  template <class T>
  void field(const structured_field<T>& f) {
    value(f.ni()), value(f.nj());
    raw(f.data(), f.size() * sizeof(T));
  }
  void array(const Eigen::ArrayXXd& a) {
    value(static_cast<std::int64_t>(a.rows())), value(static_cast<std::int64_t>(a.cols()));
    raw(a.data(), static_cast<std::size_t>(a.size()) * sizeof(double));
  }
  void doubles(const std::vector<double>& v) {
    value(static_cast<std::int64_t>(v.size()));
    raw(v.data(), v.size() * sizeof(double));
  }

  /// Writes path.tmp, flushes it, then renames it over path.
  void commit(const std::filesystem::path& path) {
    std::uint64_t h = fnv1a(bytes_.data(), bytes_.size());
    const auto tmp = temporary_for(path);
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out.write(bytes_.data(), static_cast<std::streamsize>(bytes_.size()));
      out.write(reinterpret_cast<const char*>(&h), sizeof h);
      out.flush();
      if (!out) throw invalid_input("checkpoint: writing '" + tmp.string() + "' failed");
    }
    publish(tmp, path);
  }

  static std::uint64_t fnv1a(const char* p, std::size_t n) {
    std::uint64_t h = 14695981039346656037ull;
    for (std::size_t k = 0; k < n; ++k) h = (h ^ static_cast<unsigned char>(p[k])) * 1099511628211ull;
    return h;
  }

 private:
  // resize + memcpy rather than insert: GCC 12 at -O1/-O2 reports a false -Wstringop-overflow
  // for a range insert into the empty vector of the constructor.
  void raw(const void* p, std::size_t n) {
    if (n == 0) return;
    const std::size_t at = bytes_.size();
    bytes_.resize(at + n);
    std::memcpy(bytes_.data() + at, p, n);
  }
  std::vector<char> bytes_;
};

/// Reads a checkpoint; the header, version, sizes and checksum are checked with messages that
/// name the file.
class checkpoint_reader {
 public:
  explicit checkpoint_reader(const std::filesystem::path& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw invalid_input("checkpoint: cannot open '" + path.string() + "'");
    bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (bytes_.size() < sizeof checkpoint_magic + 4 + 8 || std::memcmp(bytes_.data(), checkpoint_magic, 8) != 0)
      fail("not a tdflutter checkpoint");
    std::uint64_t stored = 0;
    std::memcpy(&stored, bytes_.data() + bytes_.size() - 8, 8);
    bytes_.resize(bytes_.size() - 8);
    if (checkpoint_writer::fnv1a(bytes_.data(), bytes_.size()) != stored) fail("checksum mismatch (corrupt or truncated)");
    at_ = sizeof checkpoint_magic;
    if (value<std::uint32_t>() != checkpoint_version) fail("unsupported checkpoint version");
  }

  template <class T>
  T value() {
    T v;
    raw(&v, sizeof v);
    return v;
  }
  template <class T>
  void field(structured_field<T>& f) {
    const int ni = value<int>(), nj = value<int>();
    if (ni != f.ni() || nj != f.nj()) fail("field of " + std::to_string(ni) + " x " + std::to_string(nj) + ", expected " +
                                           std::to_string(f.ni()) + " x " + std::to_string(f.nj()));
    raw(f.data(), f.size() * sizeof(T));
  }
  void array(Eigen::ArrayXXd& a) {
    const auto rows = value<std::int64_t>(), cols = value<std::int64_t>();
    if (rows != a.rows() || cols != a.cols()) fail("array size differs from this run's");
    raw(a.data(), static_cast<std::size_t>(a.size()) * sizeof(double));
  }
  void doubles(std::vector<double>& v) {
    const auto n = value<std::int64_t>();
    if (n < 0 || static_cast<std::size_t>(n) * sizeof(double) > bytes_.size() - at_) fail("bad vector length");
    v.resize(static_cast<std::size_t>(n));
    raw(v.data(), v.size() * sizeof(double));
  }
  [[nodiscard]] bool finished() const { return at_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& why) const { throw invalid_input("checkpoint '" + path_.string() + "': " + why); }

 private:
  void raw(void* p, std::size_t n) {
    if (n > bytes_.size() - at_) fail("truncated");
    std::memcpy(p, bytes_.data() + at_, n);
    at_ += n;
  }
  std::filesystem::path path_;
  std::vector<char> bytes_;
  std::size_t at_ = 0;
};

}  // namespace tdflutter::io
