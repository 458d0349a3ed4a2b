#pragma once
/// \file prescribed.hpp  Mesh-motion policy: node positions given as a function of time.

#include <Eigen/Core>
#include <utility>

#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::motion {

/// Every node moves to position(x₀, y₀, τ) (model of `mesh_motion`), x₀, y₀ being its position
/// in the grid the solver was built with. Grid velocities are formed by the solver from the
/// positions with its time scheme's difference formula, so they are consistent with the
/// discrete geometric conservation law (see euler_solver).
template <class Position>
class prescribed {
 public:
  static constexpr bool moves = true;
  explicit prescribed(Position position) : position_(std::move(position)) {}

  void attach(const grid::curvilinear_grid& reference) {
    x0_ = reference.x();
    y0_ = reference.y();
  }
  void displace(grid::curvilinear_grid& g, double tau) const {
    for (int j = 0; j < g.nj(); ++j)
      for (int i = 0; i < g.ni(); ++i) {
        const Eigen::Vector2d p = position_(x0_(i, j), y0_(i, j), tau);
        g.x()(i, j) = p[0];
        g.y()(i, j) = p[1];
      }
  }

 private:
  Position position_;
  Eigen::ArrayXXd x0_, y0_;
};

}  // namespace tdflutter::motion
