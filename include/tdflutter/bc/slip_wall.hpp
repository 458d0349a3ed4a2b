#pragma once
/// \file slip_wall.hpp  Inviscid wall that may move: zero normal velocity relative to the wall.

#include <Eigen/Core>
#include <vector>

#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/bc/patch.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::bc {

/// Slip wall on a j = const or i = const grid line (model of `boundary_condition`).
/// At a wall node with velocity v_w (the grid velocity there) and unit normal n:
///   w = u₁ − v_w (relative velocity extrapolated from the first interior node),
///   u_b = v_w + w − (w·n) n      (no flow through the wall, tangential slip),
///   ρ_b = ρ₁, p_b = p₁           (zero normal gradient of p and ρ).
/// The pressure rule is the zeroth-order form of the normal-momentum equation; it neglects
/// wall curvature and acceleration terms (first-order in the wall-normal spacing), which is
/// the usual choice of Beam–Warming codes of the paper's era.
class slip_wall {
 public:
  explicit slip_wall(std::vector<patch> patches) : patches_(std::move(patches)) {}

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
        const double pressure = flux.pressure(qi);
        const auto f = along_i ? g.xi_face(n.i, n.j) : g.eta_face(n.i, n.j);
        const Eigen::Vector2d normal = f.normal / f.normal.norm();
        const Eigen::Vector2d wall_velocity(g.x_velocity()(n.i, n.j), g.y_velocity()(n.i, n.j));
        const Eigen::Vector2d relative = qi.template segment<2>(1) / rho - wall_velocity;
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
};

}  // namespace tdflutter::bc
