#pragma once
/// \file numerics.hpp  Run-time numerical parameters of the ADI Euler solver.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/flux/dissipation_coefficients.hpp"

#include <string>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::adi {

/// Run-time values (the scheme's structure is fixed at compile time by the policies).
struct numerics {
  double cfl = 5.0;   ///< local time stepping: Δτ_ij = cfl · V / (λ_ξ + λ_η), steady runs only
  flux::dissipation_coefficients dissipation{};
  int subiterations = 1;  ///< Newton sub-iterations per physical step (1 = the paper's scheme)
  double subiteration_tolerance = 0.0;  ///< stop sub-iterating when max|Δq| falls below this

  void validate() const;
};

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE void numerics::validate() const {
  if (!(cfl > 0.0)) throw invalid_input("numerics.cfl = " + std::to_string(cfl) + " must be > 0");
  if (!(dissipation.second >= 0.0 && dissipation.fourth >= 0.0 && dissipation.implicit_second >= 0.0))
    throw invalid_input("numerics.dissipation: coefficients must be >= 0");
  if (subiterations < 1)
    throw invalid_input("numerics.subiterations = " + std::to_string(subiterations) + " must be >= 1");
}
#endif

}  // namespace tdflutter::adi
