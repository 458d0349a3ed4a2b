#pragma once
/// \file passage_grid.hpp  A cascade C-grid extended by two ghost lines beyond its outer
///                         boundary, so the interface with the neighbouring passage is interior.

#include <Eigen/Core>

#include "tdflutter/bc/wall_closure.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/grid/c_grid.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::cascade {

/// The computational grid of one passage. Lines j = 0 … nj−1 are the C-grid; lines nj and nj+1
/// are ghosts: over the periodic parts of the outer boundary they are the neighbouring passage's
/// lines nj−2 and nj−3 (paper: "ghost points are assigned at the first interior grid line
/// (j = jmax − 1) and are used by the adjacent grid"), over the fan (the inlet and the periodic
/// lines upstream of the front of the blades) a linear extrapolation: there the η-lines of two
/// neighbouring C-grids meet the interface from opposite sides and would not continue each
/// other, and the flow is the undisturbed inflow (see passage_group). The shared interface line nj−1 is then updated like any interior line, with
/// metrics that are continuous across the interface by construction. Each passage keeps its
/// own frame (blade at the origin); the neighbour below is this grid moved by −g, the one
/// above by +g, so all passages of a group are bit-identical copies of one grid.
struct passage_grid {
  grid::curvilinear_grid grid;   ///< ni × (nj + 2) nodes
  grid::c_grid_layout layout;    ///< of the C-grid itself (nj without ghosts)
  double gap = 0.0;
  bc::wall_closure wall = bc::wall_closure::normal_momentum;  ///< of the blade surface (cascade_case::wall)
  [[nodiscard]] int interface_line() const { return layout.nj - 1; }
  [[nodiscard]] bool periodic_node(int i) const { return i < layout.fan_first || i > layout.fan_last; }
  [[nodiscard]] bool lower_periodic_node(int i) const { return i < layout.fan_first; }
};

[[nodiscard]] TDFLUTTER_INLINE passage_grid make_passage_grid(const grid::cascade_c_grid& c, double gap)
#if TDFLUTTER_DEFINITIONS
{
  const auto& l = c.layout;
  const int ni = l.ni, nj = l.nj;
  Eigen::ArrayXXd x(ni, nj + 2), y(ni, nj + 2);
  x.leftCols(nj) = c.grid.x();
  y.leftCols(nj) = c.grid.y();
  passage_grid p{grid::curvilinear_grid{}, l, gap};
  for (int i = 0; i < ni; ++i)
    for (int ghost = 0; ghost < 2; ++ghost) {
      const int j = nj + ghost;
      if (p.periodic_node(i)) {
        const int source = nj - 2 - ghost, m = l.mirror(i);
        x(i, j) = c.grid.x()(m, source);
        y(i, j) = c.grid.y()(m, source) + (p.lower_periodic_node(i) ? -gap : gap);
      } else {
        x(i, j) = 2.0 * x(i, j - 1) - x(i, j - 2);
        y(i, j) = 2.0 * y(i, j - 1) - y(i, j - 2);
      }
    }
  p.grid = grid::curvilinear_grid(std::move(x), std::move(y));
  return p;
}
#else
;
#endif

}  // namespace tdflutter::cascade
