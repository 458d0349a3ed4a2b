#pragma once
/// \file dissipation.hpp  Artificial dissipation: blended second and fourth differences with a
///                        pressure switch (Jameson, Schmidt & Turkel 1981; Pulliam 1986), scaled
///                        by the spectral radius (scalar) or by |Â| (matrix; Swanson & Turkel 1992).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <concepts>
#include <utility>

#include "tdflutter/core/lanes.hpp"
#include "tdflutter/flux/dissipation_coefficients.hpp"

namespace tdflutter::flux {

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
/// Swanson–Turkel floors on |λ| in place, for a state vector or an array of doubles or packs (in
/// R's column order: Dim convective, then the two acoustic).
template <int Dim, class Lambda, class T>
void floor_eigenvalues(Lambda& lambda, const dissipation_coefficients& c, T lambda_bar) {
  const T convective = c.convective_floor * lambda_bar, acoustic = c.acoustic_floor * lambda_bar;
  for (int k = 0; k < Dim + 2; ++k) lambda[k] = lanes::max<T>(lambda[k], k < Dim ? convective : acoustic);
}
template <int Dim, class State>
State floored(State lambda, const dissipation_coefficients& c, double lambda_bar) {
  floor_eigenvalues<Dim>(lambda, c, lambda_bar);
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

/// The stencils of W faces side by side, lane w holding face w (core/lanes.hpp): q_{i−1} … q_{i+2}
/// component by component, the two nodes' faces and λ̄. For a dissipation policy that needs no
/// pressure switch, so that a solver can evaluate whole groups of faces at once.
template <int Dim, int W>
struct lane_face_stencil {
  using pack = lanes_t<W>;
  pack q_m[Dim + 2], q_0[Dim + 2], q_1[Dim + 2], q_2[Dim + 2];
  pack normal_0[Dim], normal_1[Dim], speed_0, speed_1;
  pack lambda_bar;
};

/// What apply_lanes returns: the W faces' explicit fluxes d and implicit coefficients.
template <int Dim, int W>
struct lane_face_dissipation {
  lanes_t<W> flux[Dim + 2];
  lanes_t<W> implicit_second, implicit_fourth;
};

/// Fluxes whose characteristic frame can be built on packs of faces (flux::euler).
template <class Flux>
concept has_lane_characteristics = requires(const Flux& f, const lanes_t<8>* v, lanes_t<8> t) {
  f.characteristics_of(v, v, t);
};

/// A dissipation policy that evaluates W faces at once (limited_dissipation).
template <class D, class Flux>
concept has_lane_dissipation =
    has_lane_characteristics<Flux> && requires(const Flux& f, const dissipation_coefficients& c,
                                               const lane_face_stencil<Flux::dim, 8>& s) {
      { D::apply_lanes(f, c, s) } -> std::convertible_to<lane_face_dissipation<Flux::dim, 8>>;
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
///
/// With a flux that has the closed-form frame, one face (apply) and W faces at once
/// (apply_lanes, one face per lane) are the same code, face_flux, on doubles or on packs.
struct limited_dissipation {
  template <class Flux>
  [[nodiscard]] static face_dissipation<typename Flux::state_type> apply(const Flux& flux, const dissipation_coefficients& c,
                                                                         const face_stencil<Flux>& s) {
    using state = typename Flux::state_type;
    if constexpr (has_characteristic_frame<Flux>) {
      constexpr int dim = Flux::dim;
      double normal[dim];
      for (int d = 0; d < dim; ++d) normal[d] = 0.5 * (s.face_0.normal[d] + s.face_1.normal[d]);
      state d;
      face_flux<dim>(flux, c, s.q_m.data(), s.q_0.data(), s.q_1.data(), s.q_2.data(), normal,
                     0.5 * (s.face_0.speed + s.face_1.speed), s.lambda_bar, d.data());
      return {d, 0.5 * s.lambda_bar, 0.0};
    } else {
      const auto [q, f] = detail::face_average(s);
      const auto left = flux.left_eigenvectors(q, f);
      const state w = limit<state>(detail::limited_abs_eigenvalues(flux, c, q, f, s.lambda_bar), left * (s.q_0 - s.q_m),
                                   left * (s.q_1 - s.q_0), left * (s.q_2 - s.q_1), c.limiter_threshold);
      return {flux.right_eigenvectors(q, f) * w, 0.5 * s.lambda_bar, 0.0};
    }
  }

  /// W faces at once (one per lane), the same arithmetic as apply(); defined below the class.
  template <class Flux, int W>
  [[nodiscard]] static lane_face_dissipation<Flux::dim, W> apply_lanes(const Flux& flux, const dissipation_coefficients& c,
                                                                       const lane_face_stencil<Flux::dim, W>& s);

 private:
  /// d at a face, T = double or a pack of faces: the frame at the arithmetic-mean state, the
  /// three characteristic differences, the limiter and the back-projection.
  template <int Dim, class Flux, class T>
  static void face_flux(const Flux& flux, const dissipation_coefficients& c, const T* q_m, const T* q_0, const T* q_1,
                        const T* q_2, const T* normal, T speed, T lambda_bar, T* d) {
    constexpr int n = Dim + 2;
    T q[n], minus[n], centre[n], plus[n];
    for (int a = 0; a < n; ++a) {
      q[a] = 0.5 * (q_0[a] + q_1[a]);
      minus[a] = q_0[a] - q_m[a];
      centre[a] = q_1[a] - q_0[a];
      plus[a] = q_2[a] - q_1[a];
    }
    const auto frame = flux.characteristics_of(q, normal, speed);
    T w_minus[n], w_face[n], w_plus[n], lambda[n];
    frame.to_characteristic(minus, w_minus);
    frame.to_characteristic(centre, w_face);
    frame.to_characteristic(plus, w_plus);
    frame.abs_eigenvalues(lambda);
    detail::floor_eigenvalues<Dim>(lambda, c, lambda_bar);
    T w[n];
    for (int k = 0; k < n; ++k) {
      const T u = w_plus[k], v = w_minus[k];
      const T r = lanes::abs(u - v) / (lanes::abs(u) + lanes::abs(v) + c.limiter_threshold);
      w[k] = 0.5 * lambda[k] * (w_face[k] - 0.5 * (1.0 - r * r * r) * (u + v));
    }
    frame.from_characteristic(w, d);
  }

  /// The limiter on whole state vectors (the path for fluxes without the closed-form frame).
  template <class State>
  static State limit(const State& lambda, const State& w_minus, const State& w_face, const State& w_plus, double threshold) {
    const auto u = w_plus.array(), v = w_minus.array();
    const auto r = ((u - v).abs() / (u.abs() + v.abs() + threshold)).eval();
    const auto limited = 0.5 * (1.0 - r * r * r) * (u + v);
    return (0.5 * lambda.array() * (w_face.array() - limited)).matrix();
  }
};

// Out of the class so that the lane kernel can be declared `extern template` (adi/instances.hpp):
// every solver type that uses it then shares one compiled copy.
template <class Flux, int W>
lane_face_dissipation<Flux::dim, W> limited_dissipation::apply_lanes(const Flux& flux, const dissipation_coefficients& c,
                                                                     const lane_face_stencil<Flux::dim, W>& s) {
  constexpr int dim = Flux::dim;
  lanes_t<W> normal[dim];
  for (int d = 0; d < dim; ++d) normal[d] = 0.5 * (s.normal_0[d] + s.normal_1[d]);
  lane_face_dissipation<dim, W> r;
  face_flux<dim>(flux, c, s.q_m, s.q_0, s.q_1, s.q_2, normal, 0.5 * (s.speed_0 + s.speed_1), s.lambda_bar, r.flux);
  r.implicit_second = 0.5 * s.lambda_bar;
  r.implicit_fourth = lanes_t<W>{};
  return r;
}

}  // namespace tdflutter::flux
