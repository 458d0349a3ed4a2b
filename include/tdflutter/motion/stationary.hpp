#pragma once
/// \file stationary.hpp  Mesh-motion policy for a grid that does not move.

#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::motion {

/// The grid stays where it is (model of `mesh_motion`): the solver skips metric updates.
struct stationary {
  static constexpr bool moves = false;
  void attach(const grid::curvilinear_grid&) {}
  void displace(grid::curvilinear_grid&, double /*tau*/) const {}
};

}  // namespace tdflutter::motion
