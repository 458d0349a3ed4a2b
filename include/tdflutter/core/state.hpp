#pragma once
/// \file state.hpp  Conserved and primitive states of the Euler equations in Dim dimensions.

#include <Eigen/Core>

#include "tdflutter/core/ideal_gas.hpp"

namespace tdflutter {

/// Conserved state q = (ρ, ρu₁ … ρu_Dim, e), nvars = Dim + 2 (paper eq. 6a for Dim = 2).
template <int Dim>
using conserved = Eigen::Matrix<double, Dim + 2, 1>;

/// Primitive state (ρ, u, p).
template <int Dim>
struct primitive {
  double density = 1.0;
  Eigen::Matrix<double, Dim, 1> velocity = Eigen::Matrix<double, Dim, 1>::Zero();
  double pressure = 1.0;
};

template <int Dim>
[[nodiscard]] conserved<Dim> to_conserved(const primitive<Dim>& w, const ideal_gas& gas) {
  conserved<Dim> q;
  q[0] = w.density;
  q.template segment<Dim>(1) = w.density * w.velocity;
  q[Dim + 1] = gas.total_energy(w.pressure, 0.5 * w.density * w.velocity.squaredNorm());
  return q;
}

template <int Dim>
[[nodiscard]] primitive<Dim> to_primitive(const conserved<Dim>& q, const ideal_gas& gas) {
  primitive<Dim> w;
  w.density = q[0];
  w.velocity = q.template segment<Dim>(1) / q[0];
  w.pressure = gas.pressure(q[Dim + 1], 0.5 * q.template segment<Dim>(1).dot(w.velocity));
  return w;
}

/// The paper's inlet state for Dim = 2: ρ = 1, p = 1/γ, (u, v) = M₁(cos β, sin β), x axial.
[[nodiscard]] inline primitive<2> inlet_state(double mach, double flow_angle_rad, const ideal_gas& gas) {
  primitive<2> w;
  w.density = 1.0;
  w.velocity = Eigen::Vector2d(mach * std::cos(flow_angle_rad), mach * std::sin(flow_angle_rad));
  w.pressure = 1.0 / gas.gamma;
  return w;
}

}  // namespace tdflutter
