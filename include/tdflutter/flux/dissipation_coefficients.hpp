#pragma once
/// \file dissipation_coefficients.hpp  The run-time coefficients of the dissipation policies
///                                     (flux/dissipation.hpp), alone so that settings can hold them.

#include <algorithm>
#include <cmath>
#include <utility>

namespace tdflutter::flux {

/// Coefficients shared by both dissipation policies. At a face i+½ the explicit dissipation is
///   d = M [ε₂ (q_{i+1} − q_i) − ε₄ (q_{i+2} − 3q_{i+1} + 3q_i − q_{i−1})],
///   ε₂ = κ₂ max(ν_{i−1}, ν_i, ν_{i+1}, ν_{i+2}),  ε₄ = max(0, κ₄ − ε₂),
///   ν_i = |p_{i+1} − 2p_i + p_{i−1}| / [(1−ω)(|p_{i+1} − p_i| + |p_i − p_{i−1}|) + ω(p_{i+1} + 2p_i + p_{i−1})],
/// with M = λ̄ (scalar) or |Â| (matrix). ω = 1 is the JST switch; ω < 1 (Swanson & Turkel's
/// blend) lifts ν towards 1 at a shock, so ε₂ reaches the upwind value there, while in smooth
/// flow the ω-term keeps ν = O(h²) and the scheme second order. Differences act on q, not on
/// q̂ = q/J, so a uniform flow gets no dissipation on any grid (Pulliam 1986).
struct dissipation_coefficients {
  double second = 1.0;           ///< κ₂
  double fourth = 1.0 / 32.0;    ///< κ₄
  double blend = 0.5;            ///< ω
  double implicit_second = 2.5;  ///< tridiagonal implicit operator uses λ̄(ε₂ + this·ε₄)
  double acoustic_floor = 0.25;  ///< matrix: |U ± c|k|| ≥ this·λ̄   (Swanson–Turkel V_n)
  double convective_floor = 0.25;  ///< matrix: |U| ≥ this·λ̄        (Swanson–Turkel V_l)
  /// limited: characteristic differences below this size (nondimensional, i.e. relative to the
  /// inlet state) count as smooth, so round-off and O(h²) extrema never switch the limiter on.
  double limiter_threshold = 1e-4;

  [[nodiscard]] double pressure_sensor(double p_minus, double p, double p_plus) const {
    const double denominator =
        (1.0 - blend) * (std::abs(p_plus - p) + std::abs(p - p_minus)) + blend * (p_plus + 2.0 * p + p_minus);
    return denominator > 0.0 ? std::abs(p_plus - 2.0 * p + p_minus) / denominator : 0.0;
  }
  /// (ε₂, ε₄) for a face from the switch values of the four nodes around it.
  [[nodiscard]] std::pair<double, double> face_coefficients(double nu_m, double nu_0, double nu_1, double nu_2) const {
    const double eps2 = second * std::max(std::max(nu_m, nu_0), std::max(nu_1, nu_2));
    return {eps2, std::max(0.0, fourth - eps2)};
  }
};

}  // namespace tdflutter::flux
