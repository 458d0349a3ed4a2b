#pragma once
/// \file algebraic.hpp  Algebraic grids for verification problems: rectangles, compression and
///                      expansion corners, smooth random distortion.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "tdflutter/core/config.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::grid {

/// Uniform rectangle [x0, x1] × [y0, y1] with ni × nj nodes.
[[nodiscard]] TDFLUTTER_INLINE curvilinear_grid rectangle(int ni, int nj, double x0, double x1, double y0, double y1)
#if TDFLUTTER_DEFINITIONS
{
  if (ni < 3 || nj < 3) throw invalid_input("grid::rectangle: need ni, nj >= 3");
  if (!(x1 > x0 && y1 > y0)) throw invalid_input("grid::rectangle: need x1 > x0 and y1 > y0");
  Eigen::ArrayXXd x(ni, nj), y(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      x(i, j) = x0 + (x1 - x0) * i / (ni - 1);
      y(i, j) = y0 + (y1 - y0) * j / (nj - 1);
    }
  return {std::move(x), std::move(y)};
}
#else
;
#endif

/// Geometry of a corner flow: a straight wall along y = 0 for −upstream ≤ x ≤ 0 that turns by
/// `turn_rad` at x = 0 (positive: compression ramp, negative: expansion corner) and runs to
/// x = downstream; the upper boundary is the straight line y = height. The corner is a node.
struct corner_geometry {
  double turn_rad = 10.0 * std::numbers::pi / 180.0;
  double upstream = 0.25;
  double downstream = 1.0;
  double height = 1.0;
};

/// Corner grid: vertical i-lines, nodes spread uniformly between the wall and y = height.
[[nodiscard]] TDFLUTTER_INLINE curvilinear_grid corner(int ni, int nj, const corner_geometry& g)
#if TDFLUTTER_DEFINITIONS
{
  if (ni < 3 || nj < 3) throw invalid_input("grid::corner: need ni, nj >= 3");
  if (!(g.upstream > 0.0 && g.downstream > 0.0 && g.height > 0.0))
    throw invalid_input("grid::corner: upstream, downstream and height must be positive");
  const double length = g.upstream + g.downstream;
  const double dx = length / (ni - 1);
  const int i_corner = static_cast<int>(std::lround(g.upstream / dx));
  Eigen::ArrayXXd x(ni, nj), y(ni, nj);
  for (int i = 0; i < ni; ++i) {
    // Nodes are uniform on each side of the corner, which is placed exactly on node i_corner.
    const double xi = i <= i_corner ? -g.upstream * (1.0 - static_cast<double>(i) / i_corner)
                                    : g.downstream * (i - i_corner) / static_cast<double>(ni - 1 - i_corner);
    const double wall = xi > 0.0 ? xi * std::tan(g.turn_rad) : 0.0;
    if (wall >= g.height) throw invalid_input("grid::corner: the ramp reaches the upper boundary; raise height");
    for (int j = 0; j < nj; ++j) {
      x(i, j) = xi;
      y(i, j) = wall + (g.height - wall) * j / (nj - 1);
    }
  }
  return {std::move(x), std::move(y)};
}
#else
;
#endif

/// Moves interior nodes by a smooth random field: a sum of three sine modes with random phases,
/// bounded by `amplitude` times the grid's extent in x and y. Edges stay where they are;
/// amplitudes up to about 0.05 keep the Jacobian positive (checked by the constructor).
[[nodiscard]] TDFLUTTER_INLINE curvilinear_grid smoothly_distorted(const curvilinear_grid& g, double amplitude,
                                                                   unsigned seed = 1)
#if TDFLUTTER_DEFINITIONS
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  Eigen::ArrayXXd x = g.x(), y = g.y();
  const int ni = g.ni(), nj = g.nj();
  const double lx = g.x().maxCoeff() - g.x().minCoeff();
  const double ly = g.y().maxCoeff() - g.y().minCoeff();
  constexpr int modes = 3;
  double px[modes][2], py[modes][2];
  for (int m = 0; m < modes; ++m)
    for (int c = 0; c < 2; ++c) {
      px[m][c] = phase(rng);
      py[m][c] = phase(rng);
    }
  for (int j = 1; j < nj - 1; ++j)
    for (int i = 1; i < ni - 1; ++i) {
      const double s = static_cast<double>(i) / (ni - 1), t = static_cast<double>(j) / (nj - 1);
      const double bubble = std::sin(std::numbers::pi * s) * std::sin(std::numbers::pi * t);
      double dx = 0.0, dy = 0.0;
      for (int m = 0; m < modes; ++m) {
        const double k = std::numbers::pi * (m + 1);
        dx += std::sin(k * s + px[m][0]) * std::sin(k * t + px[m][1]) / (m + 1);
        dy += std::sin(k * s + py[m][0]) * std::sin(k * t + py[m][1]) / (m + 1);
      }
      constexpr double norm = 1.0 + 1.0 / 2.0 + 1.0 / 3.0;
      x(i, j) += amplitude * lx * bubble * dx / norm;
      y(i, j) += amplitude * ly * bubble * dy / norm;
    }
  return {std::move(x), std::move(y)};
}
#else
;
#endif

}  // namespace tdflutter::grid
