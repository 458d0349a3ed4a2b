#pragma once
/// \file corner_flow.hpp  Measurements on a corner-flow solution (grid::corner): oblique-shock
///                        angle, post-shock plateau, shock width and overshoot; expansion state.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "tdflutter/core/error.hpp"
#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::analysis {

struct shock_measurement {
  double angle_rad = 0.0;         ///< β from a least-squares line through the mid-jump points
  double intercept = 0.0;         ///< y of that line at the corner (x = 0); ≈ 0 if it starts there
  double post_shock_pressure = 0.0;  ///< mean p between the ramp and the shock, ≥ 4 cells from it
  double max_width_cells = 0.0;   ///< largest 95 %→5 % distance of the jump along an i-line, in cells
  double mean_width_cells = 0.0;
  double normal_width_cells = 0.0;  ///< max_width_cells·cos β: the width across the shock
  double overshoot = 0.0;         ///< max over i-lines of max(p − p₂, p₁ − p) / (p₂ − p₁), away from the corner
  int stations = 0;
};

/// Measures the oblique shock of a compression corner on the i-lines (x = const, ramp to top)
/// with x_begin ≤ x ≤ x_end. `pressure(i, j)` gives the nodal pressure, p1 the freestream one.
/// Widths are measured along those i-lines between the interpolated 95 % and 5 % levels of the
/// jump, in local cells; the lines cross the shock at β from its normal, so this is a
/// conservative figure (the width normal to the shock is cos β times smaller).
template <class Pressure>
[[nodiscard]] shock_measurement measure_oblique_shock(const grid::curvilinear_grid& g, Pressure&& pressure, double p1,
                                                      double x_begin, double x_end) {
  const int ni = g.ni(), nj = g.nj();
  std::vector<int> lines;
  for (int i = 0; i < ni; ++i)
    if (g.x()(i, 0) >= x_begin && g.x()(i, 0) <= x_end) lines.push_back(i);
  if (lines.size() < 3) throw invalid_input("measure_oblique_shock: fewer than 3 grid lines in [x_begin, x_end]");
  shock_measurement m;
  std::vector<double> xs, ys;
  std::vector<int> shock_j(lines.size());
  // Shock position: where p falls through the mid value between the ramp plateau and p1.
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const int i = lines[n];
    const double p_mid = 0.5 * (pressure(i, 1) + p1);
    int j = 1;
    while (j < nj - 1 && pressure(i, j + 1) >= p_mid) ++j;
    if (j >= nj - 1) throw invalid_input("measure_oblique_shock: no shock found on i-line " + std::to_string(i));
    const double t = (pressure(i, j) - p_mid) / (pressure(i, j) - pressure(i, j + 1));
    xs.push_back(g.x()(i, j) + t * (g.x()(i, j + 1) - g.x()(i, j)));
    ys.push_back(g.y()(i, j) + t * (g.y()(i, j + 1) - g.y()(i, j)));
    shock_j[n] = j;
  }
  const auto count = static_cast<double>(xs.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t n = 0; n < xs.size(); ++n) {
    sx += xs[n]; sy += ys[n]; sxx += xs[n] * xs[n]; sxy += xs[n] * ys[n];
  }
  const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  m.angle_rad = std::atan(slope);
  m.intercept = (sy - slope * sx) / count;
  // Plateau between ramp and shock, at least 4 nodes below the mid-jump node.
  double sum = 0.0;
  int samples = 0;
  for (std::size_t n = 0; n < lines.size(); ++n)
    for (int j = 1; j <= shock_j[n] - 4; ++j) {
      sum += pressure(lines[n], j);
      ++samples;
    }
  if (samples == 0) throw invalid_input("measure_oblique_shock: no nodes between ramp and shock; refine the grid");
  m.post_shock_pressure = sum / samples;
  const double jump = m.post_shock_pressure - p1;
  // Fractional j where p first falls below p1 + level·jump going up an i-line.
  const auto crossing = [&](int i, double level) {
    const double target = p1 + level * jump;
    int j = 1;
    while (j < nj - 1 && pressure(i, j + 1) >= target) ++j;
    return j + (pressure(i, j) - target) / (pressure(i, j) - pressure(i, j + 1));
  };
  double width_sum = 0.0;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const int i = lines[n];
    const double width = crossing(i, 0.05) - crossing(i, 0.95);  // index space: cells of this i-line
    m.max_width_cells = std::max(m.max_width_cells, width);
    width_sum += width;
    double over = 0.0;
    for (int j = 1; j < nj; ++j) {
      const double p = pressure(i, j);
      over = std::max({over, (p - m.post_shock_pressure) / jump, (p1 - p) / jump});
    }
    m.overshoot = std::max(m.overshoot, over);
  }
  m.mean_width_cells = width_sum / count;
  m.normal_width_cells = m.max_width_cells * std::cos(m.angle_rad);
  m.stations = static_cast<int>(lines.size());
  return m;
}

struct expansion_measurement {
  double mach = 0.0;      ///< mean Mach number downstream of the fan
  double pressure = 0.0;  ///< mean pressure downstream of the fan
  int samples = 0;
};

/// Mean state of an expansion corner (wall turning by −turn) downstream of the fan: nodes with
/// x_begin ≤ x ≤ x_end, at least two nodes off the wall and below the trailing Mach line
/// (angle μ₂ − turn from the x axis through the corner) by `margin` in y.
template <class Mach, class Pressure>
[[nodiscard]] expansion_measurement measure_expansion(const grid::curvilinear_grid& g, Mach&& mach, Pressure&& pressure,
                                                      double trailing_line_angle, double x_begin, double x_end,
                                                      double margin) {
  expansion_measurement m;
  for (int j = 2; j < g.nj(); ++j)
    for (int i = 0; i < g.ni(); ++i) {
      const double x = g.x()(i, j), y = g.y()(i, j);
      if (x < x_begin || x > x_end || y > x * std::tan(trailing_line_angle) - margin) continue;
      m.mach += mach(i, j);
      m.pressure += pressure(i, j);
      ++m.samples;
    }
  if (m.samples == 0) throw invalid_input("measure_expansion: no nodes downstream of the fan in the window");
  m.mach /= m.samples;
  m.pressure /= m.samples;
  return m;
}

}  // namespace tdflutter::analysis
