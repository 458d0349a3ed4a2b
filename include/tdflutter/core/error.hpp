#pragma once
/// \file error.hpp  Typed exceptions: a user can tell bad input from a diverging run.

#include <stdexcept>
#include <string>

namespace tdflutter {

/// Thrown when an argument (grid size, gas constant, Mach number, ...) is outside what the
/// component can handle. The message names the offending quantity and the allowed range.
class invalid_input : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Thrown when a time-marching run produces a non-physical state (NaN, ρ ≤ 0, p ≤ 0).
/// The message names the step, τ and the grid point.
class divergence_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown when a run was asked to stop (SIGINT/SIGTERM): its state was checkpointed first, and
/// the message names the checkpoint to restart from.
class run_interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tdflutter
