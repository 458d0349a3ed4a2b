#pragma once
/// \file isolated_plate.hpp  The three limits the cascade theory must reach, each computed its own
///                           way: the isolated flat plate oscillating in supersonic flow (Garrick
///                           & Rubinow 1946) by direct quadrature of its closed-form potential,
///                           Ackeret's quasi-steady plate (k_b → 0) and first-order piston
///                           theory (k_b → ∞, or M → ∞).
///
/// Isolated plate (lengths in semichords, time in b/U, motion and loads as in
/// supersonic_cascade.hpp): with w = ikz + z_x the upper surface's normal velocity, the upper
/// surface's potential is the superposition of the waves sent by every point ahead of it,
///   Φ(x) = −(1/B) ∫₀ˣ w(ξ) e^{−iμ(x−ξ)} J₀(λ(x−ξ)) dξ,  μ = kM²/B², λ = kM/B²,
/// the lower surface's is −Φ, and ΔCp = Cp_lower − Cp_upper = 4(ikΦ + Φ′). Here both integrals
/// (Φ and the loads) are composite Gauss–Legendre on smooth integrands with std::cyl_bessel_j, so
/// nothing is shared with the cascade's march: no channel, no kernel table, no Richardson.

#include <array>
#include <cmath>
#include <complex>

#include "tdflutter/core/config.hpp"
#include "tdflutter/theory/supersonic_cascade.hpp"

namespace tdflutter::theory {

namespace detail {

/// 8-point Gauss–Legendre on [−1, 1].
inline constexpr std::array<double, 8> gauss_nodes{-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                                   -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                                   0.7966664774136267,  0.9602898564975363};
inline constexpr std::array<double, 8> gauss_weights{0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                                     0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                                     0.2223810344533745, 0.1012285362903763};

/// ∫ₐᵇ f by `panels` panels of 8-point Gauss–Legendre.
template <class F>
complex gauss_integral(F&& f, double a, double b, int panels) {
  complex sum = 0.0;
  const double h = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h;
    for (std::size_t n = 0; n < gauss_nodes.size(); ++n) sum += gauss_weights[n] * f(mid + 0.5 * h * gauss_nodes[n]);
  }
  return 0.5 * h * sum;
}

/// Normal velocity w = ikz + z_x of a rigid motion: pitch α about x_a (semichords), plunge h₀ down.
TDFLUTTER_INLINE complex surface_velocity(double k, const section_motion& m, double x)
#if TDFLUTTER_DEFINITIONS
{
  const double xa = 2.0 * m.pivot;
  const complex i(0.0, 1.0);
  return -m.pitch * (i * k * (x - xa) + 1.0) - i * k * m.plunge;
}
#else
;
#endif

/// Lift and nose-up moment about the pivot from ΔCp(x) on [0, 2] semichords.
template <class DeltaCp>
load_coefficients loads_from_jump(DeltaCp&& delta_cp, double pivot, int panels) {
  const double xa = 2.0 * pivot;
  load_coefficients c;
  c.lift = 0.5 * gauss_integral(delta_cp, 0.0, 2.0, panels);  // per ½ρU²c, c = 2b
  c.moment = -0.25 * gauss_integral([&](double x) { return delta_cp(x) * (x - xa); }, 0.0, 2.0, panels);  // per ½ρU²c²
  return c;
}

}  // namespace detail

/// Garrick & Rubinow's isolated plate at Mach `mach`, k_b = k: lift and moment of motion m.
/// `panels` per integral (8 points each); the integrands are entire, so 24 panels give ~1e-12
/// for k_b ≲ 5.
[[nodiscard]] TDFLUTTER_INLINE load_coefficients isolated_plate(double mach, double k, const section_motion& m, int panels = 24)
#if TDFLUTTER_DEFINITIONS
{
  const double b2 = mach * mach - 1.0, beta = std::sqrt(b2);
  const double mu = k * mach * mach / b2, lambda = k * mach / b2;
  const complex i(0.0, 1.0);
  const auto kernel = [&](double s) { return std::exp(-i * mu * s) * std::cyl_bessel_j(0.0, lambda * s); };
  // Φ and Φ′ by differentiating under the integral: Φ′ = −(1/B)[w(x) + ∫ w(ξ) ∂ₓK(x−ξ) dξ].
  const auto dkernel = [&](double s) {
    return std::exp(-i * mu * s) * (-i * mu * std::cyl_bessel_j(0.0, lambda * s) - lambda * std::cyl_bessel_j(1.0, lambda * s));
  };
  const auto delta_cp = [&](double x) {
    const auto w = [&](double xi) { return detail::surface_velocity(k, m, xi); };
    const complex phi = -detail::gauss_integral([&](double xi) { return w(xi) * kernel(x - xi); }, 0.0, x, panels) / beta;
    const complex dphi =
        -(w(x) + detail::gauss_integral([&](double xi) { return w(xi) * dkernel(x - xi); }, 0.0, x, panels)) / beta;
    return 4.0 * (i * k * phi + dphi);
  };
  return detail::loads_from_jump(delta_cp, m.pivot, panels);
}
#else
;
#endif

/// Ackeret's plate (k_b → 0): ΔCp = −4w/B with w = z_x only (quasi-steady pitch), per radian.
[[nodiscard]] TDFLUTTER_INLINE load_coefficients ackeret_plate(double mach, const section_motion& m)
#if TDFLUTTER_DEFINITIONS
{
  const double beta = std::sqrt(mach * mach - 1.0);
  return {4.0 * m.pitch / beta, -4.0 * m.pitch / beta * (0.5 - m.pivot)};
}
#else
;
#endif

/// First-order piston theory: the local pressure ρa·w on each side, ΔCp = −4w/M, with the full
/// w = ikz + z_x (exact as k_b → ∞ at any M, and as M → ∞).
[[nodiscard]] TDFLUTTER_INLINE load_coefficients piston_plate(double mach, double k, const section_motion& m)
#if TDFLUTTER_DEFINITIONS
{
  return detail::loads_from_jump([&](double x) { return -4.0 * detail::surface_velocity(k, m, x) / mach; }, m.pivot, 2);
}
#else
;
#endif

}  // namespace tdflutter::theory
