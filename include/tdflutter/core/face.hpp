#pragma once
/// \file face.hpp  A metric-weighted face direction with grid speed (the grid produces it, fluxes use it).

#include <Eigen/Core>

namespace tdflutter {

/// The direction of a computational coordinate ξ at a node, weighted by the cell volume:
/// normal = (ξ_x, ξ_y[, ξ_z]) / J and speed = ξ_t / J (paper eqs. 7–10). A flux through
/// this face is the paper's F̂ of eq. (8a).
template <int Dim>
struct face {
  Eigen::Matrix<double, Dim, 1> normal = Eigen::Matrix<double, Dim, 1>::Zero();
  double speed = 0.0;  ///< ξ_t / J = −(x_τ·∇ξ)/J for a moving grid, 0 for a fixed one
};

}  // namespace tdflutter
