#pragma once
/// \file time_scheme.hpp  Implicit time discretizations for the ADI solver's time slot.

namespace tdflutter::adi {

/// Coefficients of (a₀ q̂ⁿ⁺¹ + a₁ q̂ⁿ + a₂ q̂ⁿ⁻¹)/Δτ + R(qⁿ⁺¹) = 0.
struct time_coefficients {
  double a0, a1, a2;
};

/// First-order Euler implicit, the paper's scheme (Beam & Warming 1978 with θ = 1).
struct euler_implicit {
  static constexpr int order = 1;
  [[nodiscard]] static constexpr time_coefficients coefficients(long /*step*/) { return {1.0, -1.0, 0.0}; }
};

/// Second-order three-level backward differencing (Beam & Warming's θ = 1, ξ = 1/2 member).
/// The first step has no level n−1 and is taken with Euler implicit; with Newton
/// sub-iterations (numerics::subiterations) boundary conditions and factorization error are
/// iterated out and the scheme is second order overall.
struct bdf2 {
  static constexpr int order = 2;
  [[nodiscard]] static constexpr time_coefficients coefficients(long step) {
    return step == 0 ? time_coefficients{1.0, -1.0, 0.0} : time_coefficients{1.5, -2.0, 0.5};
  }
};

/// The time schemes by name, for run-time choices (case files) that dispatch to the policies.
enum class time_scheme_kind { euler_implicit, bdf2 };

}  // namespace tdflutter::adi
