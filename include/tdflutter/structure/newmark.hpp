#pragma once
/// \file newmark.hpp  Newmark-β time integration of M x'' + C x' + K x = f(τ), the structural
///                    integrator policy (paper: "constant average acceleration method", ref. 14).

#include <Eigen/Core>
#include <cmath>
#include <ratio>
#include <utility>

#include "tdflutter/core/error.hpp"

namespace tdflutter::structure {

/// Displacement, velocity and acceleration of an N-degree-of-freedom system.
template <int N>
struct motion_state {
  using vector = Eigen::Matrix<double, N, 1>;
  vector x = vector::Zero(), v = vector::Zero(), a = vector::Zero();
};

/// Newmark's family with γ = Gamma, β = Beta (std::ratio). The default γ = ½, β = ¼ is the
/// constant-average-acceleration (trapezoidal) rule: unconditionally stable, second order, no
/// numerical damping; its only error on a free oscillation is a period elongation,
/// ω̄Δτ = 2 atan(ωΔτ/2).
template <class Gamma = std::ratio<1, 2>, class Beta = std::ratio<1, 4>>
struct newmark {
  static constexpr double gamma = static_cast<double>(Gamma::num) / Gamma::den;
  static constexpr double beta = static_cast<double>(Beta::num) / Beta::den;
  static_assert(beta > 0.0, "newmark: beta = 0 (explicit central difference) is not supported by this implicit form");

  /// The stepper for one system and one Δτ: the effective stiffness is factored once.
  template <int N>
  class stepper {
   public:
    using matrix = Eigen::Matrix<double, N, N>;
    using vector = Eigen::Matrix<double, N, 1>;

    stepper(const matrix& m, const matrix& c, const matrix& k, double dtau) : m_(m), c_(c), k_(k), dt_(dtau) {
      if (!(dtau > 0.0)) throw invalid_input("newmark: the time step must be > 0");
      // Entry by entry (as in step): Eigen's packet arithmetic for N > 1 would round differently.
      for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c)
          effective_(r, c) = k_(r, c) + (gamma / (beta * dt_)) * c_(r, c) + (1.0 / (beta * dt_ * dt_)) * m_(r, c);
      if (singular(m_)) throw invalid_input("newmark: the mass matrix is singular");
      if (singular(effective_)) throw invalid_input("newmark: the effective stiffness is singular");
    }

    /// x, v given: the acceleration that satisfies the equation of motion with load f.
    [[nodiscard]] motion_state<N> start(const vector& x, const vector& v, const vector& f) const {
      motion_state<N> s;
      s.x = x;
      s.v = v;
      vector rhs;
      for (int r = 0; r < N; ++r) {
        rhs[r] = f[r];
        subtract_row(c_, r, v, rhs[r]);
        subtract_row(k_, r, x, rhs[r]);
      }
      s.a = solve(m_, rhs);
      return s;
    }

    /// Advances s by one Δτ with the load f at the new time level. Written component by
    /// component (with the small dense solve below) so that the arithmetic of a coordinate
    /// does not depend on N: a 2-DOF section whose second coordinate is uncoupled and unloaded
    /// integrates its first exactly like the 1-DOF section (tests: a held plunge).
    void step(motion_state<N>& s, const vector& f_next) const {
      const double dt = dt_, beta_dt2 = beta * dt * dt, predictor = (0.5 - beta) * dt * dt;
      vector x_pred, v_pred, rate, rhs;
      for (int d = 0; d < N; ++d) {
        x_pred[d] = s.x[d] + dt * s.v[d] + predictor * s.a[d];
        v_pred[d] = s.v[d] + (1.0 - gamma) * dt * s.a[d];
      }
      // M a + C v + K x = f with x = x̃ + βΔτ²a, v = ṽ + γΔτ a, written for x.
      vector scaled;
      for (int d = 0; d < N; ++d) scaled[d] = x_pred[d] / beta_dt2, rate[d] = gamma / (beta * dt) * x_pred[d] - v_pred[d];
      for (int r = 0; r < N; ++r) {
        rhs[r] = f_next[r];
        add_row(m_, r, scaled, rhs[r]);
        add_row(c_, r, rate, rhs[r]);
      }
      s.x = solve(effective_, rhs);
      for (int d = 0; d < N; ++d) {
        s.a[d] = (s.x[d] - x_pred[d]) / beta_dt2;
        s.v[d] = v_pred[d] + gamma * dt * s.a[d];
      }
    }

    [[nodiscard]] double dtau() const { return dt_; }
    /// Energy ½vᵀMv + ½xᵀKx (conserved by the default scheme when C = 0 and f = 0).
    [[nodiscard]] double energy(const motion_state<N>& s) const {
      return 0.5 * s.v.dot(m_ * s.v) + 0.5 * s.x.dot(k_ * s.x);
    }

   private:
    /// to ± Σ_c a(r, c) y(c), one product at a time in column order: for a row whose only
    /// nonzero is on the diagonal this is the 1-DOF arithmetic exactly (each a·y fused into
    /// the running value as g++ fuses the scalar expression).
    static void add_row(const matrix& a, int r, const vector& y, double& to) {
      for (int c = 0; c < N; ++c) to += a(r, c) * y[c];
    }
    static void subtract_row(const matrix& a, int r, const vector& y, double& to) {
      for (int c = 0; c < N; ++c) to -= a(r, c) * y[c];
    }
    /// A pivot of a's elimination (below) is zero or not finite.
    static bool singular(matrix a) {
      for (int col = 0; col < N; ++col) {
        int pivot = col;
        for (int r = col + 1; r < N; ++r)
          if (std::abs(a(r, col)) > std::abs(a(pivot, col))) pivot = r;
        if (!(std::abs(a(pivot, col)) > 0.0) || !std::isfinite(a(pivot, col))) return true;
        if (pivot != col) a.row(col).swap(a.row(pivot));
        for (int r = col + 1; r < N; ++r) {
          const double factor = a(r, col) / a(col, col);
          for (int c = col; c < N; ++c) a(r, c) -= factor * a(col, c);
        }
      }
      return false;
    }
    /// a x = b by Gaussian elimination with partial pivoting (N is 1 or 2: a typical section).
    static vector solve(matrix a, vector b) {
      for (int col = 0; col < N; ++col) {
        int pivot = col;
        for (int r = col + 1; r < N; ++r)
          if (std::abs(a(r, col)) > std::abs(a(pivot, col))) pivot = r;
        if (pivot != col) a.row(col).swap(a.row(pivot)), std::swap(b[col], b[pivot]);
        for (int r = col + 1; r < N; ++r) {
          const double factor = a(r, col) / a(col, col);
          if (factor == 0.0) continue;  // an uncoupled coordinate is left exactly as it is
          for (int c = col; c < N; ++c) a(r, c) -= factor * a(col, c);
          b[r] -= factor * b[col];
        }
      }
      vector x;
      for (int r = N - 1; r >= 0; --r) {
        double sum = b[r];
        for (int c = r + 1; c < N; ++c) sum -= a(r, c) * x[c];
        x[r] = sum / a(r, r);
      }
      return x;
    }

    matrix m_, c_, k_, effective_;
    double dt_;
  };
};

}  // namespace tdflutter::structure
