#pragma once
/// \file slip_wall.hpp  Inviscid wall that may move: zero normal velocity relative to the wall.

#include <Eigen/Core>
#include <vector>

#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/bc/patch.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::bc {

/// Slip wall on a j = const or i = const grid line (model of `boundary_condition`).
/// At a wall node with velocity v_w (the grid velocity there) and unit normal n, from the
/// interior values ρ, p, u carried to the wall:
///   w = u − v_w,  u_b = v_w + w − (w·n) n   (no flow through the wall, tangential slip),
///   ρ_b = ρ, p_b = p.
/// How the interior values are carried to the wall (`wall_closure`):
/// - zeroth_order (the paper era's): the first interior node's. For p this is the zeroth-order
///   form of the normal-momentum equation: it neglects wall curvature and acceleration, an
///   error of first order in the wall-normal spacing.
/// - linear: p extrapolated linearly from nodes 1 and 2 along the grid line (ρ and u as above),
///   second order in p on smooth flow (∂p/∂n = −ρ a_w·n + ρκ|w|² is then carried without being
///   formed); where it would leave p non-positive (a strong expansion at a sharp corner) the node
///   keeps p₁. Extrapolating ρ and u as well was tried and rejected: on the flat plate at
///   199 × 43 it moved Im{c_m}(180°, k_b = 1) to +0.161 against +0.118 / +0.107 at 22 / 85 points.
enum class wall_closure { zeroth_order, linear };

class slip_wall {
 public:
  explicit slip_wall(std::vector<patch> patches, wall_closure closure = wall_closure::zeroth_order)
      : patches_(std::move(patches)), closure_(closure) {}

  template <class Flux>
  void validate(const grid::curvilinear_grid& g, const Flux&) const {
    for (const auto& p : patches_) p.validate(g.ni(), g.nj(), "slip_wall");
  }

  template <class State, class Flux>
  void apply(structured_field<State>& q, const grid::curvilinear_grid& g, const Flux& flux) const {
    for (const auto& p : patches_) {
      const bool along_i = p.where == side::i_min || p.where == side::i_max;
      for_each_node(p, g.ni(), g.nj(), [&](const patch_node& n) {
        const State& qi = q(n.i1, n.j1);
        const double rho = qi[0];
        double pressure = flux.pressure(qi);
        const auto f = along_i ? g.xi_face(n.i, n.j) : g.eta_face(n.i, n.j);
        const Eigen::Vector2d normal = f.normal / f.normal.norm();
        const Eigen::Vector2d wall_velocity(g.x_velocity()(n.i, n.j), g.y_velocity()(n.i, n.j));
        const Eigen::Vector2d relative = qi.template segment<2>(1) / rho - wall_velocity;
        if (closure_ == wall_closure::linear) {
          const State& q2 = q(n.i2, n.j2);
          const auto at = [&](int i, int j) { return Eigen::Vector2d(g.x()(i, j), g.y()(i, j)); };
          const double ratio = (at(n.i1, n.j1) - at(n.i, n.j)).norm() / (at(n.i2, n.j2) - at(n.i1, n.j1)).norm();
          const double p_b = pressure + ratio * (pressure - flux.pressure(q2));
          if (p_b > 0.0) pressure = p_b;
        }
        const Eigen::Vector2d u = wall_velocity + relative - relative.dot(normal) * normal;
        State& qb = q(n.i, n.j);
        qb[0] = rho;
        qb.template segment<2>(1) = rho * u;
        qb[3] = flux.gas.total_energy(pressure, 0.5 * rho * u.squaredNorm());
      });
    }
  }

 private:
  std::vector<patch> patches_;
  wall_closure closure_;
};

}  // namespace tdflutter::bc
