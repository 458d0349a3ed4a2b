#pragma once
/// \file euler.hpp  Inviscid flux of the Euler equations in Dim dimensions, with its
///                  Jacobian and eigen-system, through a moving metric-weighted face.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/flux/finite_difference_jacobian.hpp"

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "tdflutter/core/ideal_gas.hpp"
#include "tdflutter/core/lanes.hpp"
#include "tdflutter/core/state.hpp"
#include "tdflutter/core/face.hpp"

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

  // The node kernels below index q component by component: q.segment<Dim>(1) is an unaligned
  // sub-vector that g++ moves through the stack (a store-forwarding stall per use), which made
  // flux() 3× slower than the same arithmetic on raw arrays (bench/RESULTS.md).
  [[nodiscard]] static double normal_momentum(const state_type& q, const face_type& f) {
    double km = 0.0;
    for (int d = 0; d < Dim; ++d) km += f.normal[d] * q[1 + d];
    return km;
  }
  [[nodiscard]] double pressure(const state_type& q) const { return pressure_of(q.data()); }
  /// The pressure for any arithmetic type T (double, or a pack of nodes).
  template <class T>
  [[nodiscard]] T pressure_of(const T* q) const {
    T m2 = q[1] * q[1];
    for (int d = 1; d < Dim; ++d) m2 += q[1 + d] * q[1 + d];
    return gas.pressure(q[Dim + 1], 0.5 * m2 / q[0]);
  }
  [[nodiscard]] double sound_speed(const state_type& q) const { return gas.sound_speed(q[0], pressure(q)); }
  [[nodiscard]] double contravariant_velocity(const state_type& q, const face_type& f) const {
    return f.speed + normal_momentum(q, f) / q[0];
  }

  [[nodiscard]] state_type flux(const state_type& q, const face_type& f) const {
    state_type r;
    flux_of<double>(q.data(), f.normal.data(), f.speed, r.data());
    return r;
  }

  /// F̂ through a face for any arithmetic type T (double, or a pack of nodes: core/lanes.hpp):
  /// q[0 … nvars−1], normal[0 … Dim−1] and speed as in flux(); F̂ into out, p returned.
  template <class T>
  T flux_of(const T* q, const T* normal, T speed, T* out) const {
    T m2 = q[1] * q[1], km = normal[0] * q[1];
    for (int d = 1; d < Dim; ++d) m2 += q[1 + d] * q[1 + d], km += normal[d] * q[1 + d];
    const T p = gas.pressure(q[Dim + 1], 0.5 * m2 / q[0]);
    const T big_u = speed + km / q[0];
    out[0] = q[0] * big_u;
    for (int d = 0; d < Dim; ++d) out[1 + d] = q[1 + d] * big_u + normal[d] * p;
    out[Dim + 1] = (q[Dim + 1] + p) * big_u - speed * p;
    return p;
  }

  /// A = ∂F̂/∂q (Pulliam & Steger 1980 form, generalized to Dim):
  /// row ρ:    (k_t, kᵀ)
  /// row ρu_i: (k_i φ² − u_i θ, u_i kᵀ − (γ−1) k_i uᵀ + U δ_i·, (γ−1) k_i)
  /// row e:    (θ(2φ² − γe/ρ), (γe/ρ − φ²) kᵀ − (γ−1)θ uᵀ, γθ + k_t)
  /// with θ = k·u, φ² = (γ−1)|u|²/2.
  [[nodiscard]] matrix_type jacobian(const state_type& q, const face_type& f) const {
    matrix_type a;
    jacobian_entries<double>(q.data(), f.normal.data(), f.speed, [&](int r, int c, double v) { a(r, c) = v; });
    return a;
  }

  /// The entries of A = ∂F̂/∂q as out(r, c, value), for any arithmetic type T: double, or a GCC
  /// vector of doubles whose lanes are independent nodes (block_tridiagonal evaluates eight lines
  /// at once). q[0 … nvars−1], normal[0 … Dim−1] and speed as in jacobian().
  template <class T, class Out>
  void jacobian_entries(const T* q, const T* normal, T speed, Out&& out) const {
    const double g1 = gas.gamma - 1.0;
    const T inv_rho = 1.0 / q[0];
    T u[Dim], theta{}, u2{};
    for (int d = 0; d < Dim; ++d) {
      u[d] = q[1 + d] * inv_rho;
      theta += normal[d] * u[d];
      u2 += u[d] * u[d];
    }
    const T big_u = speed + theta;
    const T phi2 = 0.5 * g1 * u2;
    const T e_rho = q[Dim + 1] * inv_rho;
    const T energy_normal = gas.gamma * e_rho - phi2;
    out(0, 0, speed);
    out(0, Dim + 1, T{});
    for (int r = 0; r < Dim; ++r) {
      const T k = normal[r];
      out(0, 1 + r, k);
      out(1 + r, 0, k * phi2 - u[r] * theta);
      for (int c = 0; c < Dim; ++c) out(1 + r, 1 + c, u[r] * normal[c] - g1 * k * u[c] + (r == c ? big_u : T{}));
      out(1 + r, Dim + 1, g1 * k);
      out(Dim + 1, 1 + r, energy_normal * k - g1 * theta * u[r]);
    }
    out(Dim + 1, 0, theta * (2.0 * phi2 - gas.gamma * e_rho));
    out(Dim + 1, Dim + 1, gas.gamma * theta + speed);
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
    return spectral_radius_of<double>(q.data(), f.normal.data(), f.speed);
  }
  /// The same for any arithmetic type T, with the arguments of flux_of.
  template <class T>
  [[nodiscard]] T spectral_radius_of(const T* q, const T* normal, T speed) const {
    const T inv_rho = 1.0 / q[0];
    T m2 = q[1] * q[1], km = normal[0] * q[1], k2 = normal[0] * normal[0];
    for (int d = 1; d < Dim; ++d) m2 += q[1 + d] * q[1 + d], km += normal[d] * q[1 + d], k2 += normal[d] * normal[d];
    const T p = gas.pressure(q[Dim + 1], 0.5 * m2 * inv_rho);
    return lanes::abs(speed + km * inv_rho) + lanes::sqrt(gas.gamma * p * inv_rho * k2);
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

  /// The eigen-decomposition of one face in closed form, for any arithmetic type T (double, or a
  /// pack of lanes = independent faces; core/lanes.hpp): w = L δq and δq = R w applied without
  /// forming L or R, with the same rows/columns and scaling as left_eigenvectors /
  /// right_eigenvectors. The dissipation policies use it when the flux has it. Plain arrays on
  /// purpose: Eigen's segment<Dim>(1) of a 4-vector is an unaligned sub-vector that g++ moves
  /// through the stack (a store-forwarding stall per use), which cost more than the arithmetic.
  template <class T>
  struct characteristic_frame_of {
    double g1;
    T rho, c, un, enthalpy, half_u2;
    T inv_rho, inv_c2, inv_rho_c;  ///< reciprocals, so that each application has no division
    T big_u, ck;  ///< U = k_t + k·u and c|k|: the eigenvalues are U, …, U, U + ck, U − ck
    T u[Dim];
    T frame[Dim][Dim];  ///< frame[m]: n (m = 0), then the tangents t₁ … t_{Dim−1}

    /// The same node's frame for another face (normal k, speed k_t): the state's part (ρ, u, c
    /// and the reciprocals: two divisions and a square root) is kept, the face's part formed
    /// anew, as characteristics_of would.
    [[nodiscard]] characteristic_frame_of facing(const T* normal, T speed) const {
      characteristic_frame_of r = *this;
      r.orient(normal, speed);
      return r;
    }
    /// The face's part: n = k/|k|, the tangents, u_n, U and c|k|.
    void orient(const T* normal, T speed) {
      T k2 = normal[0] * normal[0];
      for (int d = 1; d < Dim; ++d) k2 += normal[d] * normal[d];
      const T k = lanes::sqrt(k2), inv_k = k / k2;
      T n[Dim];
      for (int d = 0; d < Dim; ++d) n[d] = normal[d] * inv_k;
      if constexpr (Dim == 1) {
        frame[0][0] = n[0];
      } else if constexpr (Dim == 2) {
        frame[0][0] = n[0], frame[0][1] = n[1], frame[1][0] = -n[1], frame[1][1] = n[0];
      } else {
        static_assert(std::is_floating_point_v<T>, "euler<3>::characteristics_of: the Householder frame is scalar only");
        const auto m = unit_normal_frame(vector_type(n[0], n[1], n[2]));
        for (int c = 0; c < Dim; ++c)
          for (int d = 0; d < Dim; ++d) frame[c][d] = m(d, c);
      }
      un = u[0] * n[0];
      for (int d = 1; d < Dim; ++d) un += u[d] * n[d];
      big_u = speed + k * un;
      ck = c * k;
    }

    /// |λ| in the order of R's columns: |U|, …, |U|, |U + c|k||, |U − c|k||.
    void abs_eigenvalues(T (&lambda)[nvars]) const {
      const T convective = lanes::abs(big_u);
      for (int m = 0; m < Dim; ++m) lambda[m] = convective;
      lambda[Dim] = lanes::abs(big_u + ck);
      lambda[Dim + 1] = lanes::abs(big_u - ck);
    }
    /// w = L δq: entropy δρ − δp/c², shear δu·t_m, acoustic ±δu_n + δp/(ρc), with the
    /// linearized δp = (γ−1)(|u|²/2 δρ − u·δm + δe) and δu = (δm − u δρ)/ρ.
    [[gnu::always_inline]] void to_characteristic(const T* dq, T* w) const {
      T du[Dim], u_dm = u[0] * dq[1];
      for (int d = 1; d < Dim; ++d) u_dm += u[d] * dq[1 + d];
      for (int d = 0; d < Dim; ++d) du[d] = (dq[1 + d] - u[d] * dq[0]) * inv_rho;
      const T dp = g1 * (half_u2 * dq[0] - u_dm + dq[Dim + 1]);
      w[0] = dq[0] - dp * inv_c2;
      T dun = frame[0][0] * du[0];
      for (int d = 1; d < Dim; ++d) dun += frame[0][d] * du[d];
      for (int m = 1; m < Dim; ++m) {
        T dut = frame[m][0] * du[0];
        for (int d = 1; d < Dim; ++d) dut += frame[m][d] * du[d];
        w[m] = dut;
      }
      const T acoustic = dp * inv_rho_c;
      w[Dim] = dun + acoustic;
      w[Dim + 1] = -dun + acoustic;
    }
    /// δq = R w with R's columns (1, u, |u|²/2), ρ(0, t_m, u·t_m), ρ/(2c)(1, u ± c n, H ± c u_n).
    [[gnu::always_inline]] void from_characteristic(const T* w, T* dq) const {
      const T a = 0.5 * rho * c * inv_c2;
      const T sum = a * (w[Dim] + w[Dim + 1]), difference = a * c * (w[Dim] - w[Dim + 1]);
      const T mass = w[0] + sum;
      dq[0] = mass;
      T energy = w[0] * half_u2 + sum * enthalpy + difference * un;
      for (int d = 0; d < Dim; ++d) {
        T shear{};
        for (int m = 1; m < Dim; ++m) shear += rho * w[m] * frame[m][d];
        dq[1 + d] = mass * u[d] + shear + difference * frame[0][d];
        energy += u[d] * shear;
      }
      dq[Dim + 1] = energy;
    }
  };

  /// The frame of one face on doubles, with state-vector forms of the applications.
  struct characteristic_frame : characteristic_frame_of<double> {
    using base = characteristic_frame_of<double>;
    using base::abs_eigenvalues, base::from_characteristic, base::to_characteristic;
    /// In the order of R's columns: U, …, U, U + c|k|, U − c|k|.
    [[nodiscard]] state_type eigenvalues() const {
      state_type lambda = state_type::Constant(this->big_u);
      lambda[Dim] = this->big_u + this->ck;
      lambda[Dim + 1] = this->big_u - this->ck;
      return lambda;
    }
    [[nodiscard]] state_type abs_eigenvalues() const { return eigenvalues().cwiseAbs(); }
    [[nodiscard]] state_type to_characteristic(const state_type& dq) const {
      state_type w;
      to_characteristic(dq.data(), w.data());
      return w;
    }
    [[nodiscard]] state_type from_characteristic(const state_type& w) const {
      state_type dq;
      from_characteristic(w.data(), dq.data());
      return dq;
    }
  };

  [[nodiscard]] characteristic_frame characteristics(const state_type& q, const face_type& f) const {
    return {characteristics_of<double>(q.data(), f.normal.data(), f.speed)};
  }

  /// The frame of a face (or of a pack of faces) with state q, normal k and speed k_t. Two
  /// divisions and two square roots per face (ρ⁻¹, c, c⁻², |k|): with the limiter's, they set
  /// the cost of a face's dissipation, so every other quotient is a product with these.
  template <class T>
  [[nodiscard]] characteristic_frame_of<T> characteristics_of(const T* q, const T* normal, T speed) const {
    characteristic_frame_of<T> r;
    r.g1 = gas.gamma - 1.0;
    r.rho = q[0];
    r.inv_rho = 1.0 / r.rho;
    T u2{};
    for (int d = 0; d < Dim; ++d) {
      r.u[d] = q[1 + d] * r.inv_rho;
      u2 += r.u[d] * r.u[d];
    }
    r.half_u2 = 0.5 * u2;
    const T p = r.g1 * (q[Dim + 1] - r.rho * r.half_u2);
    const T c2 = gas.gamma * p * r.inv_rho;
    r.c = lanes::sqrt(c2);
    r.inv_c2 = 1.0 / c2;
    r.inv_rho_c = r.inv_rho * r.c * r.inv_c2;
    r.enthalpy = (q[Dim + 1] + p) * r.inv_rho;
    r.orient(normal, speed);
    return r;
  }

  /// Orthonormal frame whose first column is k/|k|; the others span the tangent space.
  /// Dim = 2 uses the rotation (n, n⊥); Dim = 3 a Householder reflector (no singular direction).
  [[nodiscard]] static Eigen::Matrix<double, Dim, Dim> orthonormal_frame(const vector_type& k) {
    return unit_normal_frame(k / k.norm());
  }
  /// The same frame from the unit normal n itself.
  [[nodiscard]] static Eigen::Matrix<double, Dim, Dim> unit_normal_frame(const vector_type& n) {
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
