#pragma once
/// \file concepts.hpp  Every policy role of tdflutter, as a table and as a C++20 concept.
///
/// | concept              | associated types / facts                       | valid expressions (semantics)                                  |
/// |----------------------|------------------------------------------------|----------------------------------------------------------------|
/// | flux_policy          | F::dim, F::nvars = dim + 2, state_type,         | f.flux(q, k): F̂ through face k (normal, speed);                |
/// |                      | face_type, matrix_type                          | f.jacobian(q, k) = ∂F̂/∂q; f.eigenvalues(q, k);                 |
/// |                      |                                                 | f.right_eigenvectors / left_eigenvectors(q, k): A = R Λ L;      |
/// |                      |                                                 | f.spectral_radius(q, k) = max |λ|; f.pressure(q)                |
/// | boundary_condition   | —                                               | b.validate(grid, flux) throws invalid_input on a misfit;        |
/// |                      |                                                 | b.apply(q_field, grid, flux) sets boundary nodes from interior  |
/// | sweep_policy         | S::solver<Flux> with resize(ni, nj)             | solver.solve(system, rhs): rhs ← Δq of the factored operator    |
/// | mesh_motion          | M::moves (bool, compile time)                   | m.attach(reference grid); m.displace(grid, τ) sets positions    |
/// | time_scheme          | T::order                                        | T::coefficients(step) → a₀, a₁, a₂ of the backward difference   |
/// | dissipation_policy   | —                                               | D::apply(flux, coefficients, face_stencil) → explicit face flux |
/// |                      |                                                 | d and the scalar implicit coefficients that go with it          |
/// | structural_model     | S::dofs (N)                                     | s.mass(), s.damping(), s.stiffness(): N×N; s.forces(c_l, c_m):  |
/// |                      |                                                 | generalized loads (N); S::pitch(x): the pitch coordinate of x   |
/// | structural_integrator| I::stepper<N>(M, C, K, Δτ)                      | st.start(x, v, f) → state with a from the equation of motion;   |
/// |                      |                                                 | st.step(state, fⁿ⁺¹) advances one Δτ                            |

#include <Eigen/Core>
#include <concepts>
#include <utility>

#include "tdflutter/adi/implicit_system.hpp"
#include "tdflutter/adi/time_scheme.hpp"
#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/flux/dissipation.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter {

template <class F>
concept flux_policy = requires(const F& f, const typename F::state_type& q, const typename F::face_type& k) {
  { F::dim } -> std::convertible_to<int>;
  { F::nvars } -> std::convertible_to<int>;
  requires F::nvars == F::dim + 2;
  { f.flux(q, k) } -> std::convertible_to<typename F::state_type>;
  { f.jacobian(q, k) } -> std::convertible_to<typename F::matrix_type>;
  { f.eigenvalues(q, k) } -> std::convertible_to<typename F::state_type>;
  { f.right_eigenvectors(q, k) } -> std::convertible_to<typename F::matrix_type>;
  { f.left_eigenvectors(q, k) } -> std::convertible_to<typename F::matrix_type>;
  { f.spectral_radius(q, k) } -> std::convertible_to<double>;
  { f.pressure(q) } -> std::convertible_to<double>;
};

template <class B, class Flux>
concept boundary_condition =
    requires(const B& b, structured_field<typename Flux::state_type>& q, const grid::curvilinear_grid& g, const Flux& f) {
      b.validate(g, f);
      b.apply(q, g, f);
    };

template <class S, class Flux>
concept sweep_policy = requires(typename S::template solver<Flux> s, const adi::implicit_system<Flux>& sys,
                                structured_field<typename Flux::state_type>& rhs) {
  s.resize(1, 1);
  s.solve(sys, rhs);
};

template <class M>
concept mesh_motion = requires(M m, const M& cm, grid::curvilinear_grid& g) {
  { M::moves } -> std::convertible_to<bool>;
  m.attach(g);
  cm.displace(g, 0.0);
};

template <class T>
concept time_scheme = requires {
  { T::order } -> std::convertible_to<int>;
  { T::coefficients(0L) } -> std::convertible_to<adi::time_coefficients>;
};

template <class D, class Flux>
concept dissipation_policy = requires(const Flux& f, const flux::dissipation_coefficients& c,
                                      const flux::face_stencil<Flux>& s) {
  { D::apply(f, c, s) } -> std::convertible_to<flux::face_dissipation<typename Flux::state_type>>;
};

template <class S>
concept structural_model = requires(const S& s, const Eigen::Matrix<double, S::dofs, 1>& x) {
  { S::dofs } -> std::convertible_to<int>;
  { s.mass() } -> std::convertible_to<Eigen::Matrix<double, S::dofs, S::dofs>>;
  { s.damping() } -> std::convertible_to<Eigen::Matrix<double, S::dofs, S::dofs>>;
  { s.stiffness() } -> std::convertible_to<Eigen::Matrix<double, S::dofs, S::dofs>>;
  { s.forces(0.0, 0.0) } -> std::convertible_to<Eigen::Matrix<double, S::dofs, 1>>;
  { S::pitch(x) } -> std::convertible_to<double>;
};

template <class I, int N = 1>
concept structural_integrator =
    std::constructible_from<typename I::template stepper<N>, Eigen::Matrix<double, N, N>, Eigen::Matrix<double, N, N>,
                            Eigen::Matrix<double, N, N>, double> &&
    requires(const typename I::template stepper<N>& st, const Eigen::Matrix<double, N, 1>& f) {
  { st.start(f, f, f) };
  st.step(std::declval<decltype(st.start(f, f, f))&>(), f);
};

}  // namespace tdflutter
