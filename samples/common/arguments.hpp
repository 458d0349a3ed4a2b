#pragma once
// samples/common/arguments.hpp — the flag parsing the small samples share (the `tdflutter`
// command line uses CLI11): one cursor over argv, so each sample lists only its flags.

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace samples {

/// The number in `text` for flag `key`; anything else (trailing characters, NaN, Inf) goes to
/// `fail`, which must not return (it prints the usage and exits with status 2).
template <class Fail>
double parse_number(const std::string& key, const char* text, Fail&& fail) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) fail(key + ": '" + text + "' is not a number");
  return v;
}

/// Positive numbers separated by commas ("0.5,1,2"); anything else goes to `fail` with the flag.
template <class Fail>
std::vector<double> parse_list(const std::string& flag, const std::string& text, Fail&& fail) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !std::isfinite(x) || !(x > 0.0))
      fail(flag + " needs positive numbers separated by commas, got '" + item + "'");
    v.push_back(x);
  }
  if (v.empty()) fail(flag + " needs at least one number");
  return v;
}

/// argv read flag by flag from argv[first]:
///   samples::arguments args(argc, argv, 2, usage);
///   while (args.next())
///     if (args.key() == "--kb") o.kb = args.number();
///     else args.unknown();
/// A flag's value is the next word; a missing or malformed one goes to `fail` with the flag
/// named, as above.
template <class Fail>
class arguments {
 public:
  arguments(int argc, char** argv, int first, Fail fail) : argc_(argc), argv_(argv), k_(first - 1), fail_(std::move(fail)) {}

  /// Moves to the next flag; false when none is left.
  bool next() {
    if (++k_ >= argc_) return false;
    key_ = argv_[k_];
    return true;
  }
  [[nodiscard]] const std::string& key() const { return key_; }
  /// The word after the flag (consumed).
  const char* value() {
    if (k_ + 1 >= argc_) fail_(key_ + ": missing value");
    return argv_[++k_];
  }
  double number() { return parse_number(key_, value(), fail_); }
  /// A whole number ≥ minimum.
  int integer(int minimum) {
    const double v = number();
    if (v != std::floor(v) || v < minimum || v > 2e9) fail_(key_ + " must be an integer >= " + std::to_string(minimum));
    return static_cast<int>(v);
  }
  [[noreturn]] void unknown() {
    fail_("unknown option '" + key_ + "'");
    std::exit(2);  // fail_ does not return; this keeps [[noreturn]] true if it did
  }

 private:
  int argc_;
  char** argv_;
  int k_;
  Fail fail_;
  std::string key_;
};

}  // namespace samples
