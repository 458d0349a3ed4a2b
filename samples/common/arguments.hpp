#pragma once
// samples/common/arguments.hpp — the one piece of flag parsing the samples share (the
// `tdflutter` command line of the CLI issue replaces it with CLI11).

#include <cmath>
#include <cstdlib>
#include <string>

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

}  // namespace samples
