#pragma once
/// \file c_grid_layout.hpp  Where the wake cut, airfoil, inlet and fan of a cascade C-grid are
///                          along ξ (c_grid.hpp builds the grid).

#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::grid {

/// Index ranges of a cascade C-grid along ξ, for boundary conditions.
struct c_grid_layout {
  int ni = 0, nj = 0;
  int wake_points = 0;     ///< i = 0 … wake_points−1 lower wake, mirrored at the top of the range
  int trailing_edge_lower = 0, leading_edge = 0, trailing_edge_upper = 0;
  int inlet_first = 0, inlet_last = 0;  ///< outer-boundary nodes j = nj−1 on the inlet plane
  int fan_first = 0, fan_last = 0;      ///< outer nodes whose η-lines fan out from the front of the
                                        ///< airfoil: the inlet plane and the periodic lines upstream
                                        ///< of x_fan (see passage_group)
  double fan_end_x = 0.0;               ///< largest x of the fan's periodic outer nodes
  [[nodiscard]] int mirror(int i) const { return ni - 1 - i; }  ///< the node across the wake cut / periodic pair
};

/// A cascade C-grid and its layout.
struct cascade_c_grid {
  curvilinear_grid grid;
  c_grid_layout layout;
};

}  // namespace tdflutter::grid
