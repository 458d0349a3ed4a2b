#pragma once
/// \file quality.hpp  Grid quality figures: cell volumes, wall orthogonality, stretching.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tdflutter/core/config.hpp"
#include "tdflutter/grid/c_grid_layout.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::grid {

struct grid_quality {
  double min_volume = 0.0, max_volume = 0.0;  ///< node 1/J (must be > 0: checked by the grid)
  double max_wall_skew_deg = 0.0;             ///< max |90° − angle(ξ-line, η-line)| on the wall nodes
  double max_stretching = 0.0;                ///< max ratio of neighbouring spacings along ξ or η
};

/// Quality of a grid whose wall is j = 0, nodes i_first … i_last.
[[nodiscard]] TDFLUTTER_INLINE grid_quality quality(const curvilinear_grid& g, int wall_first, int wall_last)
#if TDFLUTTER_DEFINITIONS
{
  grid_quality q;
  q.min_volume = g.volume().minCoeff();
  q.max_volume = g.volume().maxCoeff();
  const auto& x = g.x();
  const auto& y = g.y();
  for (int i = std::max(wall_first, 1); i <= std::min(wall_last, g.ni() - 2); ++i) {
    const double ax = x(i + 1, 0) - x(i - 1, 0), ay = y(i + 1, 0) - y(i - 1, 0);
    const double bx = x(i, 1) - x(i, 0), by = y(i, 1) - y(i, 0);
    const double cosine = (ax * bx + ay * by) / (std::hypot(ax, ay) * std::hypot(bx, by));
    q.max_wall_skew_deg = std::max(q.max_wall_skew_deg, std::abs(90.0 - std::acos(cosine) * 180.0 / std::numbers::pi));
  }
  const auto ratio = [](double a, double b) { return std::max(a, b) / std::max(std::min(a, b), 1e-300); };
  for (int j = 0; j < g.nj(); ++j)
    for (int i = 1; i < g.ni() - 1; ++i)
      q.max_stretching = std::max(q.max_stretching, ratio(std::hypot(x(i + 1, j) - x(i, j), y(i + 1, j) - y(i, j)),
                                                          std::hypot(x(i, j) - x(i - 1, j), y(i, j) - y(i - 1, j))));
  for (int j = 1; j < g.nj() - 1; ++j)
    for (int i = 0; i < g.ni(); ++i)
      q.max_stretching = std::max(q.max_stretching, ratio(std::hypot(x(i, j + 1) - x(i, j), y(i, j + 1) - y(i, j)),
                                                          std::hypot(x(i, j) - x(i, j - 1), y(i, j) - y(i, j - 1))));
  return q;
}
#else
;
#endif

/// Quality of a cascade C-grid, with the wall skew apart for the airfoil aft of the leading-edge
/// fan (trailing edge to fan) and for the fan itself.
struct cascade_grid_quality {
  grid_quality overall;
  double aft_wall_skew_deg = 0.0, fan_wall_skew_deg = 0.0;
};

[[nodiscard]] TDFLUTTER_INLINE cascade_grid_quality quality(const cascade_c_grid& c)
#if TDFLUTTER_DEFINITIONS
{
  const auto& l = c.layout;
  return {quality(c.grid, l.trailing_edge_lower, l.trailing_edge_upper),
          std::max(quality(c.grid, l.trailing_edge_lower, l.fan_first - 1).max_wall_skew_deg,
                   quality(c.grid, l.fan_last + 1, l.trailing_edge_upper).max_wall_skew_deg),
          quality(c.grid, l.fan_first, l.fan_last).max_wall_skew_deg};
}
#else
;
#endif

}  // namespace tdflutter::grid
