#pragma once
/// \file newmark.hpp  Newmark-β time integration of M x'' + C x' + K x = f(τ), the structural
///                    integrator policy (paper: "constant average acceleration method", ref. 14).

#include <Eigen/Core>
#include <Eigen/LU>
#include <ratio>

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
      effective_.compute(k_ + (gamma / (beta * dt_)) * c_ + (1.0 / (beta * dt_ * dt_)) * m_);
      mass_.compute(m_);
      if (!(std::abs(mass_.determinant()) > 0.0)) throw invalid_input("newmark: the mass matrix is singular");
    }

    /// x, v given: the acceleration that satisfies the equation of motion with load f.
    [[nodiscard]] motion_state<N> start(const vector& x, const vector& v, const vector& f) const {
      motion_state<N> s;
      s.x = x;
      s.v = v;
      s.a = mass_.solve(f - c_ * v - k_ * x);
      return s;
    }

    /// Advances s by one Δτ with the load f at the new time level.
    void step(motion_state<N>& s, const vector& f_next) const {
      const double dt = dt_;
      const vector x_pred = s.x + dt * s.v + (0.5 - beta) * dt * dt * s.a;
      const vector v_pred = s.v + (1.0 - gamma) * dt * s.a;
      // M a + C v + K x = f with x = x̃ + βΔτ²a, v = ṽ + γΔτ a, written for x.
      const vector rhs = f_next + m_ * (x_pred / (beta * dt * dt)) + c_ * (gamma / (beta * dt) * x_pred - v_pred);
      s.x = effective_.solve(rhs);
      s.a = (s.x - x_pred) / (beta * dt * dt);
      s.v = v_pred + gamma * dt * s.a;
    }

    [[nodiscard]] double dtau() const { return dt_; }
    /// Energy ½vᵀMv + ½xᵀKx (conserved by the default scheme when C = 0 and f = 0).
    [[nodiscard]] double energy(const motion_state<N>& s) const {
      return 0.5 * s.v.dot(m_ * s.v) + 0.5 * s.x.dot(k_ * s.x);
    }

   private:
    matrix m_, c_, k_;
    double dt_;
    Eigen::PartialPivLU<matrix> effective_, mass_;
  };
};

}  // namespace tdflutter::structure
