#pragma once
/// \file euler.hpp  Inviscid flux of the Euler equations in Dim dimensions, with its
///                  Jacobian and eigen-system, through a moving metric-weighted face.

#include <Eigen/Core>
#include <cmath>

#include "tdflutter/core/ideal_gas.hpp"
#include "tdflutter/core/state.hpp"
#include "tdflutter/flux/face.hpp"
#include "tdflutter/flux/finite_difference_jacobian.hpp"

namespace tdflutter::flux {

/// Euler flux policy (model of `flux_policy`).
///
/// Through a face k = (k_x, k_y[, k_z]) moving with speed k_t, with contravariant velocity
/// U = k_t + k·u (paper eqs. 8, for k = ∇ξ/J):
///   F̂ = (ρU, ρuU + k p, (e + p)U − k_t p) = k_t q + Σ_d k_d F_d(q),
/// so F̂ is homogeneous of degree one in q: F̂ = A q with A = ∂F̂/∂q.
/// Eigenvalues: U (entropy), U (Dim − 1 shear waves), U ± c|k|. Eigenvectors are built from a
/// Householder frame [n, t₁ … t_{Dim−1}] of the unit normal n = k/|k|, so they are defined for
/// every direction and every Dim without special cases. R and L do not depend on k_t.
/// Limits: calorically perfect gas; |k| > 0 for the eigenvectors.
template <int Dim>
struct euler : finite_difference_jacobian<euler<Dim>> {
  static_assert(Dim >= 1 && Dim <= 3, "flux::euler<Dim>: Dim must be 1, 2 or 3");
  static constexpr int dim = Dim;
  static constexpr int nvars = Dim + 2;
  using state_type = conserved<Dim>;
  using vector_type = Eigen::Matrix<double, Dim, 1>;
  using matrix_type = Eigen::Matrix<double, nvars, nvars>;
  using face_type = face<Dim>;

  ideal_gas gas{};

  euler() = default;
  explicit euler(ideal_gas g) : gas(g) { gas.validate(); }

  [[nodiscard]] double pressure(const state_type& q) const {
    return gas.pressure(q[Dim + 1], 0.5 * q.template segment<Dim>(1).squaredNorm() / q[0]);
  }
  [[nodiscard]] double sound_speed(const state_type& q) const { return gas.sound_speed(q[0], pressure(q)); }
  [[nodiscard]] double contravariant_velocity(const state_type& q, const face_type& f) const {
    return f.speed + f.normal.dot(q.template segment<Dim>(1)) / q[0];
  }

  [[nodiscard]] state_type flux(const state_type& q, const face_type& f) const {
    const double p = pressure(q);
    const double big_u = contravariant_velocity(q, f);
    state_type r;
    r[0] = q[0] * big_u;
    r.template segment<Dim>(1) = q.template segment<Dim>(1) * big_u + f.normal * p;
    r[Dim + 1] = (q[Dim + 1] + p) * big_u - f.speed * p;
    return r;
  }

  /// A = ∂F̂/∂q (Pulliam & Steger 1980 form, generalized to Dim):
  /// row ρ:    (k_t, kᵀ)
  /// row ρu_i: (k_i φ² − u_i θ, u_i kᵀ − (γ−1) k_i uᵀ + U δ_i·, (γ−1) k_i)
  /// row e:    (θ(2φ² − γe/ρ), (γe/ρ − φ²) kᵀ − (γ−1)θ uᵀ, γθ + k_t)
  /// with θ = k·u, φ² = (γ−1)|u|²/2.
  [[nodiscard]] matrix_type jacobian(const state_type& q, const face_type& f) const {
    const double g1 = gas.gamma - 1.0;
    const vector_type u = q.template segment<Dim>(1) / q[0];
    const double theta = f.normal.dot(u);
    const double big_u = f.speed + theta;
    const double phi2 = 0.5 * g1 * u.squaredNorm();
    const double e_rho = q[Dim + 1] / q[0];
    matrix_type a;
    a(0, 0) = f.speed;
    a.template block<1, Dim>(0, 1) = f.normal.transpose();
    a(0, Dim + 1) = 0.0;
    a.template block<Dim, 1>(1, 0) = f.normal * phi2 - u * theta;
    a.template block<Dim, Dim>(1, 1) = u * f.normal.transpose() - g1 * f.normal * u.transpose() +
                                       big_u * Eigen::Matrix<double, Dim, Dim>::Identity();
    a.template block<Dim, 1>(1, Dim + 1) = g1 * f.normal;
    a(Dim + 1, 0) = theta * (2.0 * phi2 - gas.gamma * e_rho);
    a.template block<1, Dim>(Dim + 1, 1) =
        (gas.gamma * e_rho - phi2) * f.normal.transpose() - g1 * theta * u.transpose();
    a(Dim + 1, Dim + 1) = gas.gamma * theta + f.speed;
    return a;
  }

  /// Eigenvalues in the order of the eigenvector columns: U, U (×(Dim−1)), U + c|k|, U − c|k|.
  [[nodiscard]] state_type eigenvalues(const state_type& q, const face_type& f) const {
    const double big_u = contravariant_velocity(q, f);
    const double ck = sound_speed(q) * f.normal.norm();
    state_type lambda = state_type::Constant(big_u);
    lambda[Dim] = big_u + ck;
    lambda[Dim + 1] = big_u - ck;
    return lambda;
  }

  /// Spectral radius |U| + c|k|: the largest wave speed through the face.
  [[nodiscard]] double spectral_radius(const state_type& q, const face_type& f) const {
    return std::abs(contravariant_velocity(q, f)) + sound_speed(q) * f.normal.norm();
  }

  /// Columns: entropy (1, u, |u|²/2); shear ρ(0, t_m, u·t_m); acoustic ρ/(2c)(1, u ± c n, H ± c u·n).
  [[nodiscard]] matrix_type right_eigenvectors(const state_type& q, const face_type& f) const {
    const double rho = q[0];
    const vector_type u = q.template segment<Dim>(1) / rho;
    const double c = sound_speed(q);
    const double enthalpy = (q[Dim + 1] + pressure(q)) / rho;
    const auto frame = orthonormal_frame(f.normal);
    const vector_type n = frame.col(0);
    matrix_type r;
    r(0, 0) = 1.0;
    r.template block<Dim, 1>(1, 0) = u;
    r(Dim + 1, 0) = 0.5 * u.squaredNorm();
    for (int m = 1; m < Dim; ++m) {
      r(0, m) = 0.0;
      r.template block<Dim, 1>(1, m) = rho * frame.col(m);
      r(Dim + 1, m) = rho * u.dot(frame.col(m));
    }
    const double a = 0.5 * rho / c;
    const double un = u.dot(n);
    for (int s = 0; s < 2; ++s) {
      const double sign = s == 0 ? 1.0 : -1.0;
      const int col = Dim + s;
      r(0, col) = a;
      r.template block<Dim, 1>(1, col) = a * (u + sign * c * n);
      r(Dim + 1, col) = a * (enthalpy + sign * c * un);
    }
    return r;
  }

  /// L = R⁻¹ in closed form (rows match the columns of right_eigenvectors).
  [[nodiscard]] matrix_type left_eigenvectors(const state_type& q, const face_type& f) const {
    const double g1 = gas.gamma - 1.0;
    const double rho = q[0];
    const vector_type u = q.template segment<Dim>(1) / rho;
    const double c = sound_speed(q);
    const double c2 = c * c;
    const double u2 = u.squaredNorm();
    const auto frame = orthonormal_frame(f.normal);
    const vector_type n = frame.col(0);
    matrix_type l;
    l(0, 0) = 1.0 - 0.5 * g1 * u2 / c2;
    l.template block<1, Dim>(0, 1) = (g1 / c2) * u.transpose();
    l(0, Dim + 1) = -g1 / c2;
    for (int m = 1; m < Dim; ++m) {
      l(m, 0) = -u.dot(frame.col(m)) / rho;
      l.template block<1, Dim>(m, 1) = frame.col(m).transpose() / rho;
      l(m, Dim + 1) = 0.0;
    }
    const double un = u.dot(n);
    const double rc = rho * c;
    for (int s = 0; s < 2; ++s) {
      const double sign = s == 0 ? 1.0 : -1.0;
      const int row = Dim + s;
      l(row, 0) = -sign * un / rho + 0.5 * g1 * u2 / rc;
      l.template block<1, Dim>(row, 1) = (sign / rho) * n.transpose() - (g1 / rc) * u.transpose();
      l(row, Dim + 1) = g1 / rc;
    }
    return l;
  }

  /// Orthonormal frame whose first column is k/|k|; the others span the tangent space.
  /// Dim = 2 uses the rotation (n, n⊥); Dim = 3 a Householder reflector (no singular direction).
  [[nodiscard]] static Eigen::Matrix<double, Dim, Dim> orthonormal_frame(const vector_type& k) {
    const vector_type n = k / k.norm();
    Eigen::Matrix<double, Dim, Dim> frame;
    if constexpr (Dim == 1) {
      frame(0, 0) = n[0];
    } else if constexpr (Dim == 2) {
      frame << n[0], -n[1], n[1], n[0];
    } else {
      int s = 0;
      n.cwiseAbs().maxCoeff(&s);
      vector_type v = n;
      v[s] += n[s] >= 0.0 ? 1.0 : -1.0;
      const Eigen::Matrix<double, Dim, Dim> h =
          Eigen::Matrix<double, Dim, Dim>::Identity() - (2.0 / v.squaredNorm()) * v * v.transpose();
      frame.col(0) = n;
      int c = 1;
      for (int m = 0; m < Dim; ++m)
        if (m != s) frame.col(c++) = h.col(m);
    }
    return frame;
  }
};

}  // namespace tdflutter::flux
