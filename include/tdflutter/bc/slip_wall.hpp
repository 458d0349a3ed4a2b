#pragma once
/// \file slip_wall.hpp  Inviscid wall that may move: zero normal velocity relative to the wall.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/bc/wall_closure.hpp"

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/bc/patch.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::bc {

/// Slip wall on a j = const or i = const grid line (model of `boundary_condition`).
/// At a wall node with velocity v_w (the grid velocity there) and unit normal n, from the
/// interior values ρ, p, u carried to the wall:
///   w = u − v_w,  u_b = v_w + w − (w·n) n   (no flow through the wall, tangential slip),
///   ρ_b = ρ, p_b = p,
/// where the normal part of v_w is the face's speed −ξ̂_t/|∇ξ̂| (the mean velocity of the wall
/// nodes either side, curvilinear_grid::update_time_metrics; the node's own to O(Δs² κ)).
/// How the interior values are carried to the wall: bc::wall_closure (bc/wall_closure.hpp).

/// The normal component, towards the fluid, of the acceleration of a fluid particle that slides
/// along a moving wall with relative velocity w (tangential): with s the node index along the wall
/// (the wall's nodes move with it) and ṡ = w·x_s/|x_s|²,
///   n·a = n·a_w + 2ṡ n·∂_s v_w + ṡ² n·x_ss,
/// the wall's own acceleration, the Coriolis term of its rotation and the centripetal term of its
/// curvature; then ∂p/∂n = −ρ n·a at the wall. Exact for any smooth wall motion; the derivatives
/// along the wall are central differences over the neighbours (x_m, v_m) and (x_p, v_p).
[[nodiscard]] inline double normal_acceleration(const Eigen::Vector2d& normal, const Eigen::Vector2d& wall_acceleration,
                                                const Eigen::Vector2d& relative, const Eigen::Vector2d& x_m,
                                                const Eigen::Vector2d& x_b, const Eigen::Vector2d& x_p,
                                                const Eigen::Vector2d& v_m, const Eigen::Vector2d& v_p) {
  const Eigen::Vector2d x_s = 0.5 * (x_p - x_m), x_ss = x_p - 2.0 * x_b + x_m, v_s = 0.5 * (v_p - v_m);
  const double s_dot = relative.dot(x_s) / x_s.squaredNorm();
  return normal.dot(wall_acceleration) + 2.0 * s_dot * normal.dot(v_s) + s_dot * s_dot * normal.dot(x_ss);
}

class slip_wall {
 public:
  explicit slip_wall(std::vector<patch> patches, wall_closure closure = wall_closure::zeroth_order)
      : patches_(std::move(patches)), closure_(closure) {}

  template <class Flux>
  void validate(const grid::curvilinear_grid& g, const Flux&) const {
    for (const auto& p : patches_) p.validate(g.ni(), g.nj(), "slip_wall");
  }

  [[nodiscard]] wall_closure closure() const { return closure_; }

  template <class State, class Flux>
  void apply(structured_field<State>& q, const grid::curvilinear_grid& g, const Flux& flux) const {
    for (const auto& p : patches_) {
      const bool along_i = p.where == side::i_min || p.where == side::i_max;
      const int last = p.last_node(g.ni(), g.nj());
      for_each_node(p, g.ni(), g.nj(), [&](const patch_node& n) {
        const State& qi = q(n.i1, n.j1);
        double rho = qi[0];
        double pressure = flux.pressure(qi);
        const auto f = along_i ? g.xi_face(n.i, n.j) : g.eta_face(n.i, n.j);
        const Eigen::Vector2d normal = f.normal / f.normal.norm();
        const Eigen::Vector2d wall_velocity(g.x_velocity()(n.i, n.j), g.y_velocity()(n.i, n.j));
        const Eigen::Vector2d relative = qi.template segment<2>(1) / rho - wall_velocity;
        if (closure_ == wall_closure::linear) {
          const State& q2 = q(n.i2, n.j2);
          const double ratio = (position(g, n.i1, n.j1) - position(g, n.i, n.j)).norm() /
                               (position(g, n.i2, n.j2) - position(g, n.i1, n.j1)).norm();
          const double p_b = pressure + ratio * (pressure - flux.pressure(q2));
          if (p_b > 0.0) pressure = p_b;
        } else if (closure_ == wall_closure::normal_momentum) {
          const double p_1 = pressure;
          pressure = normal_momentum_pressure(q, g, flux, p, n, along_i ? n.j : n.i, last, rho, p_1, normal, relative);
          rho *= std::pow(pressure / p_1, 1.0 / flux.gas.gamma);
        }
        // normal velocity: the face's speed (see the class comment), so no mass crosses the face
        const double face_speed_excess = -f.speed / f.normal.norm() - wall_velocity.dot(normal);
        const Eigen::Vector2d u = wall_velocity + relative - relative.dot(normal) * normal + face_speed_excess * normal;
        State& qb = q(n.i, n.j);
        qb[0] = rho;
        qb.template segment<2>(1) = rho * u;
        qb[3] = flux.gas.total_energy(pressure, 0.5 * rho * u.squaredNorm());
      });
    }
  }

 private:
  /// p_b of the normal_momentum closure at wall node n, the k-th of its patch (along the side),
  /// from node 1's ρ, p₁ and relative velocity and the wall's unit normal (either sense).
  template <class State, class Flux>
  static double normal_momentum_pressure(const structured_field<State>& q, const grid::curvilinear_grid& g,
                                         const Flux& flux, const patch& p, const patch_node& n, int k, int last,
                                         double rho, double p_1, Eigen::Vector2d normal, const Eigen::Vector2d& relative) {
    constexpr double r_max = 0.5;
    const Eigen::Vector2d x_b = position(g, n.i, n.j), d = position(g, n.i1, n.j1) - x_b;
    if (normal.dot(d) < 0.0) normal = -normal;  // towards the fluid
    Eigen::Vector2d wall_acceleration = Eigen::Vector2d::Zero();
    if (g.x_acceleration().size() != 0)
      wall_acceleration = Eigen::Vector2d(g.x_acceleration()(n.i, n.j), g.y_acceleration()(n.i, n.j));
    double acceleration = normal.dot(wall_acceleration), tangential_gradient = 0.0;
    const bool along_i = p.where == side::i_min || p.where == side::i_max;
    const int span = along_i ? g.nj() : g.ni();
    if (k > p.first && k < last && k > 0 && k < span - 1) {
      // neighbours along the wall (m: k − 1, p: k + 1), and along line 1 for ∂p/∂t
      const int di = along_i ? 0 : 1, dj = along_i ? 1 : 0;
      const Eigen::Vector2d x_m = position(g, n.i - di, n.j - dj), x_p = position(g, n.i + di, n.j + dj);
      // A corner (a sharp edge: the wall turns by more than 45° at the node) has no curvature.
      const bool corner =
          (x_b - x_m).dot(x_p - x_b) < std::cos(std::numbers::pi / 4.0) * (x_b - x_m).norm() * (x_p - x_b).norm();
      if (!corner) {
        const auto velocity = [&](int i, int j) { return Eigen::Vector2d(g.x_velocity()(i, j), g.y_velocity()(i, j)); };
        acceleration = normal_acceleration(normal, wall_acceleration, relative - relative.dot(normal) * normal, x_m, x_b,
                                           x_p, velocity(n.i - di, n.j - dj), velocity(n.i + di, n.j + dj));
        const Eigen::Vector2d tangent = (x_p - x_m).normalized();
        const double run = (position(g, n.i1 + di, n.j1 + dj) - position(g, n.i1 - di, n.j1 - dj)).dot(tangent);
        if (run > 0.0)
          tangential_gradient =
              (flux.pressure(q(n.i1 + di, n.j1 + dj)) - flux.pressure(q(n.i1 - di, n.j1 - dj))) / run * d.dot(tangent);
      }
    }
    // p₁ = p_b + d·∇p, ∂p/∂n = −ρ n·a
    const double r = (rho * acceleration * d.dot(normal) - tangential_gradient) / p_1;
    return p_1 * (1.0 + r_max * std::tanh(r / r_max));
  }

  static Eigen::Vector2d position(const grid::curvilinear_grid& g, int i, int j) { return {g.x()(i, j), g.y()(i, j)}; }

  std::vector<patch> patches_;
  wall_closure closure_;
};

}  // namespace tdflutter::bc
