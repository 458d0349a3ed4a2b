#pragma once
/// \file concepts.hpp  The flux and dissipation roles (table in core/concepts.hpp).

#include <concepts>

#include "tdflutter/core/concepts.hpp"
#include "tdflutter/flux/dissipation.hpp"

namespace tdflutter {

/// A flux through a moving metric-weighted face, with what the solver, the sweeps and the
/// boundary conditions call on it. Lane kernels (flux_of, spectral_radius_of,
/// characteristics_of, jacobian_entries on packs) are optional: detected, not required.
template <class F>
concept flux_policy = requires(const F& f, const typename F::state_type& q, const typename F::face_type& k) {
  { F::dim } -> std::convertible_to<int>;
  { F::nvars } -> std::convertible_to<int>;
  requires F::nvars == F::dim + 2;
  requires gas_model<std::remove_cvref_t<decltype(f.gas)>>;
  { f.flux(q, k) } -> std::convertible_to<typename F::state_type>;
  { f.jacobian(q, k) } -> std::convertible_to<typename F::matrix_type>;
  { f.eigenvalues(q, k) } -> std::convertible_to<typename F::state_type>;
  { f.right_eigenvectors(q, k) } -> std::convertible_to<typename F::matrix_type>;
  { f.left_eigenvectors(q, k) } -> std::convertible_to<typename F::matrix_type>;
  { f.spectral_radius(q, k) } -> std::convertible_to<double>;
  { f.pressure(q) } -> std::convertible_to<double>;
  { f.sound_speed(q) } -> std::convertible_to<double>;
  { f.contravariant_velocity(q, k) } -> std::convertible_to<double>;
};

/// The explicit dissipation flux at a face i+½ and its implicit coefficients.
template <class D, class Flux>
concept dissipation_policy = requires(const Flux& f, const flux::dissipation_coefficients& c,
                                      const flux::face_stencil<Flux>& s) {
  { D::apply(f, c, s) } -> std::convertible_to<flux::face_dissipation<typename Flux::state_type>>;
};

}  // namespace tdflutter
