#pragma once
/// \file gas_dynamics.hpp  Exact relations of steady supersonic flow used to verify the solver:
///                         oblique shocks (θ–β–M) and Prandtl–Meyer expansions.

#include <cmath>
#include <numbers>
#include <string>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::analysis {

/// Flow deflection θ produced by an oblique shock of angle β at upstream Mach M:
/// tan θ = 2 cot β (M² sin²β − 1) / (M² (γ + cos 2β) + 2).
[[nodiscard]] TDFLUTTER_INLINE double oblique_shock_deflection(double mach, double beta, double gamma)
#if TDFLUTTER_DEFINITIONS
{
  const double m2s2 = mach * mach * std::sin(beta) * std::sin(beta);
  return std::atan(2.0 / std::tan(beta) * (m2s2 - 1.0) / (mach * mach * (gamma + std::cos(2.0 * beta)) + 2.0));
}
#else
;
#endif

/// Weak-solution shock angle β for deflection θ (radians) at Mach M, by bisection between the
/// Mach angle and the angle of maximum deflection. Throws if θ exceeds the detachment angle.
[[nodiscard]] TDFLUTTER_INLINE double oblique_shock_angle(double mach, double theta, double gamma)
#if TDFLUTTER_DEFINITIONS
{
  if (!(mach > 1.0)) throw invalid_input("oblique_shock_angle: Mach number must be > 1");
  double lo = std::asin(1.0 / mach), hi = lo;
  // Locate the maximum-deflection angle by golden-section search on (μ, π/2).
  {
    double a = lo, b = std::numbers::pi / 2.0;
    for (int k = 0; k < 200; ++k) {
      const double c = b - (b - a) / std::numbers::phi, d = a + (b - a) / std::numbers::phi;
      if (oblique_shock_deflection(mach, c, gamma) > oblique_shock_deflection(mach, d, gamma)) b = d; else a = c;
    }
    hi = 0.5 * (a + b);
  }
  if (theta > oblique_shock_deflection(mach, hi, gamma))
    throw invalid_input("oblique_shock_angle: deflection " + std::to_string(theta * 180.0 / std::numbers::pi) +
                        " deg exceeds the detachment angle at M = " + std::to_string(mach));
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (oblique_shock_deflection(mach, mid, gamma) < theta) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}
#else
;
#endif

/// Static pressure ratio p₂/p₁ across a shock with normal Mach number M sin β.
[[nodiscard]] TDFLUTTER_INLINE double shock_pressure_ratio(double mach, double beta, double gamma)
#if TDFLUTTER_DEFINITIONS
{
  const double mn2 = std::pow(mach * std::sin(beta), 2);
  return 1.0 + 2.0 * gamma / (gamma + 1.0) * (mn2 - 1.0);
}
#else
;
#endif

/// Mach number behind an oblique shock of angle β deflecting the flow by θ.
[[nodiscard]] TDFLUTTER_INLINE double shock_downstream_mach(double mach, double beta, double theta, double gamma)
#if TDFLUTTER_DEFINITIONS
{
  const double mn1 = mach * std::sin(beta);
  const double mn2 = std::sqrt((1.0 + 0.5 * (gamma - 1.0) * mn1 * mn1) / (gamma * mn1 * mn1 - 0.5 * (gamma - 1.0)));
  return mn2 / std::sin(beta - theta);
}
#else
;
#endif

/// Prandtl–Meyer function ν(M) = √((γ+1)/(γ−1)) atan √((γ−1)(M²−1)/(γ+1)) − atan √(M²−1).
[[nodiscard]] TDFLUTTER_INLINE double prandtl_meyer(double mach, double gamma)
#if TDFLUTTER_DEFINITIONS
{
  const double g = (gamma + 1.0) / (gamma - 1.0);
  const double m = std::sqrt(mach * mach - 1.0);
  return std::sqrt(g) * std::atan(m / std::sqrt(g)) - std::atan(m);
}
#else
;
#endif

/// Inverse of ν(M) by bisection on M ∈ (1, 100].
[[nodiscard]] TDFLUTTER_INLINE double prandtl_meyer_mach(double nu, double gamma)
#if TDFLUTTER_DEFINITIONS
{
  double lo = 1.0, hi = 100.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (prandtl_meyer(mid, gamma) < nu) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}
#else
;
#endif

/// Isentropic p/p₀ at Mach M.
[[nodiscard]] TDFLUTTER_INLINE double isentropic_pressure_ratio(double mach, double gamma)
#if TDFLUTTER_DEFINITIONS
{
  return std::pow(1.0 + 0.5 * (gamma - 1.0) * mach * mach, -gamma / (gamma - 1.0));
}
#else
;
#endif

}  // namespace tdflutter::analysis
