#pragma once
/// \file dissipation.hpp  Artificial dissipation: blended second and fourth differences with a
///                        pressure switch (Jameson, Schmidt & Turkel 1981; Pulliam 1986), scaled
///                        by the spectral radius (scalar) or by |Â| (matrix; Swanson & Turkel 1992).

#include <Eigen/Core>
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

/// What a dissipation policy returns for one face: the explicit dissipative flux d and the
/// coefficients of the scalar implicit operator that goes with it (λ̄ times the second- and
/// fourth-difference coefficients).
template <class State>
struct face_dissipation {
  State flux;
  double implicit_second;
  double implicit_fourth;
};

/// The four states and two faces around a face i+½, and the switch values there.
template <class Flux>
struct face_stencil {
  const typename Flux::state_type& q_m;  ///< q_{i−1}
  const typename Flux::state_type& q_0;  ///< q_i
  const typename Flux::state_type& q_1;  ///< q_{i+1}
  const typename Flux::state_type& q_2;  ///< q_{i+2}
  const typename Flux::face_type& face_0;
  const typename Flux::face_type& face_1;
  double lambda_bar;  ///< (λ_i + λ_{i+1})/2
  double eps2, eps4;  ///< from dissipation_coefficients::face_coefficients
};

/// ε₂Δq − ε₄Δ³q of a stencil, the third difference written as differences of neighbours so
/// that it is exactly zero for a uniform state in floating point.
template <class Flux>
[[nodiscard]] typename Flux::state_type jst_difference(const face_stencil<Flux>& s) {
  const typename Flux::state_type d = s.q_1 - s.q_0;
  return s.eps2 * d - s.eps4 * ((s.q_2 - s.q_1) - 2.0 * d + (s.q_0 - s.q_m));
}

/// Scalar JST dissipation (model of `dissipation_policy`): M = λ̄. Cheapest; every wave is
/// damped at the rate of the fastest one.
struct scalar_dissipation {
  template <class Flux>
  [[nodiscard]] static face_dissipation<typename Flux::state_type> apply(const Flux&, const dissipation_coefficients&,
                                                                         const face_stencil<Flux>& s) {
    return {s.lambda_bar * jst_difference(s), s.lambda_bar * s.eps2, s.lambda_bar * s.eps4};
  }
};

/// Fluxes that offer the closed-form characteristic_frame (flux::euler) skip the matrices.
template <class Flux>
concept has_characteristic_frame = requires(const Flux& f, const typename Flux::state_type& q,
                                            const typename Flux::face_type& k) { f.characteristics(q, k); };

namespace detail {
/// Arithmetic-mean state and face of a stencil.
template <class Flux>
std::pair<typename Flux::state_type, typename Flux::face_type> face_average(const face_stencil<Flux>& s) {
  typename Flux::face_type f;
  f.normal = 0.5 * (s.face_0.normal + s.face_1.normal);
  f.speed = 0.5 * (s.face_0.speed + s.face_1.speed);
  return {0.5 * (s.q_0 + s.q_1), f};
}
/// Swanson–Turkel floors on |λ| (in R's column order: Dim convective, then the two acoustic).
template <int Dim, class State>
State floored(State lambda, const dissipation_coefficients& c, double lambda_bar) {
  for (int k = 0; k < Dim; ++k) lambda[k] = std::max(lambda[k], c.convective_floor * lambda_bar);
  lambda[Dim] = std::max(lambda[Dim], c.acoustic_floor * lambda_bar);
  lambda[Dim + 1] = std::max(lambda[Dim + 1], c.acoustic_floor * lambda_bar);
  return lambda;
}
/// |λ| with the floors, from the flux's eigenvalues or from a characteristic frame.
template <class Flux>
typename Flux::state_type limited_abs_eigenvalues(const Flux& flux, const dissipation_coefficients& c,
                                                  const typename Flux::state_type& q, const typename Flux::face_type& f,
                                                  double lambda_bar) {
  return floored<Flux::dim>(flux.eigenvalues(q, f).cwiseAbs().eval(), c, lambda_bar);
}
template <int Dim, class Frame>
auto limited_abs_eigenvalues(const Frame& frame, const dissipation_coefficients& c, double lambda_bar) {
  return floored<Dim>(frame.abs_eigenvalues(), c, lambda_bar);
}
}  // namespace detail

/// Matrix JST dissipation (model of `dissipation_policy`; Swanson & Turkel 1992): M = R|Λ|L at
/// the arithmetic-mean state and face, each |λ| bounded below by a fraction of λ̄.
struct matrix_dissipation {
  template <class Flux>
  [[nodiscard]] static face_dissipation<typename Flux::state_type> apply(const Flux& flux, const dissipation_coefficients& c,
                                                                         const face_stencil<Flux>& s) {
    const auto [q, f] = detail::face_average(s);
    if constexpr (has_characteristic_frame<Flux>) {
      const auto frame = flux.characteristics(q, f);
      const auto lambda = detail::limited_abs_eigenvalues<Flux::dim>(frame, c, s.lambda_bar);
      const typename Flux::state_type w = lambda.cwiseProduct(frame.to_characteristic(jst_difference(s)));
      return {frame.from_characteristic(w), s.lambda_bar * s.eps2, s.lambda_bar * s.eps4};
    } else {
      const auto lambda = detail::limited_abs_eigenvalues(flux, c, q, f, s.lambda_bar);
      const typename Flux::state_type w = lambda.cwiseProduct(flux.left_eigenvectors(q, f) * jst_difference(s));
      return {flux.right_eigenvectors(q, f) * w, s.lambda_bar * s.eps2, s.lambda_bar * s.eps4};
    }
  }
};

/// Symmetric limited dissipation (model of `dissipation_policy`; Jameson's SLIP 1995 in
/// characteristic variables, i.e. Yee's symmetric TVD form): with w_k = L Δq_k the
/// characteristic differences across faces i−½, i+½, i+3/2,
///   d = ½ R |Λ| [w_{i+½} − L(w_{i+3/2}, w_{i−½})],  L(u, v) = ½ D(u, v)(u + v),
///   D(u, v) = 1 − |(u − v)/(|u| + |v| + δ)|³,  δ = limiter_threshold.
/// In smooth flow u ≈ v and L(u, v) − w_{i+½} is a third difference (second order); at a shock
/// or extremum u, v have opposite signs, D → 0 and d is Roe's first-order flux. It needs no
/// switch and captures supersonic shocks in three to four cells without overshoot, which the
/// pressure-switched JST forms did not do on the corner-flow grids (overshoots of 5–23 % behind
/// a 10° ramp shock at M = 2.61; README, "Dissipation"). It is the solver's default.
struct limited_dissipation {
  template <class Flux>
  [[nodiscard]] static face_dissipation<typename Flux::state_type> apply(const Flux& flux, const dissipation_coefficients& c,
                                                                         const face_stencil<Flux>& s) {
    using state = typename Flux::state_type;
    const auto [q, f] = detail::face_average(s);
    // Whole-vector arithmetic: the N quotients of D(u, v) become one vector division.
    const auto limit = [&](const state& lambda, const state& w_minus, const state& w_face, const state& w_plus) -> state {
      const auto u = w_plus.array(), v = w_minus.array();
      const auto r = ((u - v).abs() / (u.abs() + v.abs() + c.limiter_threshold)).eval();
      const auto limited = 0.5 * (1.0 - r * r * r) * (u + v);
      return (0.5 * lambda.array() * (w_face.array() - limited)).matrix();
    };
    if constexpr (has_characteristic_frame<Flux>) {
      const auto frame = flux.characteristics(q, f);
      const state w = limit(detail::limited_abs_eigenvalues<Flux::dim>(frame, c, s.lambda_bar),
                            frame.to_characteristic(s.q_0 - s.q_m), frame.to_characteristic(s.q_1 - s.q_0),
                            frame.to_characteristic(s.q_2 - s.q_1));
      return {frame.from_characteristic(w), 0.5 * s.lambda_bar, 0.0};
    } else {
      const auto left = flux.left_eigenvectors(q, f);
      const state w = limit(detail::limited_abs_eigenvalues(flux, c, q, f, s.lambda_bar), left * (s.q_0 - s.q_m),
                            left * (s.q_1 - s.q_0), left * (s.q_2 - s.q_1));
      return {flux.right_eigenvectors(q, f) * w, 0.5 * s.lambda_bar, 0.0};
    }
  }
};

}  // namespace tdflutter::flux
