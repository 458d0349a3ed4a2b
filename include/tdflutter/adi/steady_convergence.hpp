#pragma once
/// \file steady_convergence.hpp  The steady-state loop shared by single solvers and groups.

#include <cmath>
#include <string>

#include "tdflutter/core/error.hpp"

namespace tdflutter {

/// Result of a steady-state run.
struct steady_convergence {
  long iterations = 0;
  double initial_residual = 0.0;
  double final_residual = 0.0;
  [[nodiscard]] double orders_dropped() const { return std::log10(initial_residual / final_residual); }
};

/// Calls iterate() (which returns the residual norm before its update) until the residual has
/// dropped by `orders` decades or `max_iterations` is reached; a non-finite residual throws
/// divergence_error naming `who` and the iteration.
template <class Iterate>
steady_convergence converge_steady(Iterate&& iterate, long max_iterations, double orders, const char* who) {
  steady_convergence result;
  for (long n = 0; n < max_iterations; ++n) {
    const double r = iterate();
    if (n == 0) result.initial_residual = r;
    result.final_residual = r;
    result.iterations = n + 1;
    if (!std::isfinite(r)) throw divergence_error(std::string(who) + ": residual is not finite at iteration " + std::to_string(n));
    if (r <= result.initial_residual * std::pow(10.0, -orders) || r == 0.0) break;
  }
  return result;
}

}  // namespace tdflutter
