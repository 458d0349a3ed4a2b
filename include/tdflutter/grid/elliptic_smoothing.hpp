#pragma once
/// \file elliptic_smoothing.hpp  Elliptic (Poisson) smoothing of a cascade C-grid, GRAPE style
///                               (Sorenson, NASA TM-81198; the paper's ref. 17).
///
/// The interior solves
///     α (r_ξξ + P r_ξ) − 2β r_ξη + γ (r_ηη + Q r_η) = 0,
///     α = |r_η|², β = r_ξ·r_η, γ = |r_ξ|²,
/// by point-relaxed Gauss–Seidel in index space (Δξ = Δη = 1). The control functions are
///  - P: Thomas–Middlecoff, −(r_ξ·r_ξξ)/|r_ξ|² of the starting ξ-distributions on the wall line
///    (airfoil and wake) and on the outer line, interpolated linearly in j, so the ξ-clustering
///    of the boundaries is kept inside;
///  - Q: −(r_η·r_ηη)/|r_η|² of the starting grid at every node, which keeps its η-stretching;
///  - plus Sorenson's wall terms p(i) e^{−a j}, q(i) e^{−a j}, driven iteratively (by feedback
///    on the measured angle and spacing, as Hilgenstock, 1988) until the η-lines leave the
///    airfoil normally with the starting grid's first spacing.
/// Fixed: the airfoil, the whole outer line (exit columns, periodic lines, inlet), and — by
/// default — the outer part of the fan (the η-lines from the front `fan_fraction` of each
/// surface to the inlet): its layers j ≥ fan_free_fraction·(nj − 1) keep the starting grid.
/// The wake cut is not a boundary: its nodes are solved with the neighbours across the cut
/// (node (i, −1) is (ni−1−i, 1)) and the node on the other side set equal, so grid lines cross
/// the cut smoothly and the two sides still coincide.
///
/// Why the outer fan is held: the fan's lines run ~1 chord from a leading-edge cap of radius
/// 0.002–0.0025 to the inlet, while the aft lines run ~0.15 chord to the periodic lines; solved
/// everywhere, the Poisson system pulls the fan's j-lines into a bulb round the leading edge and
/// folds the cells where the fan meets the aft grid (all three default grids, with or without
/// the wall terms). Solving only the layers next to the wall lets the lines leave the cap
/// normally and turn into the held rays (README, "Cascade grids").

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/grid/c_grid_layout.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::grid {

/// Settings of the elliptic smoother (defaults work on the paper's three grids).
struct elliptic_options {
  int max_iterations = 8000;     ///< Gauss–Seidel sweeps
  double tolerance = 1e-6;       ///< stop when no node moves more than this × its wall spacing
  double relaxation = 0.8;       ///< point under-relaxation of the node update
  bool wall_orthogonality = true;  ///< the wall terms (off: Thomas–Middlecoff control only)
  bool hold_fan = true;          ///< hold the outer part of the fan's lines (see the file comment)
  double fan_free_fraction = 0.3;  ///< the fan's layers j < this × (nj − 1) next to the wall are solved
  double decay = 0.5;            ///< a in e^{−a j} of the wall terms
  double control_gain = 0.05;    ///< wall terms' change per sweep per radian / per unit spacing error
  double control_limit = 3.0;    ///< |p|, |q| ≤ this (index-space units)
  double fan_control_limit = 6.0;  ///< the same in the fan, whose lines turn within a few cells
  double thomas_middlecoff_limit = 1.0;  ///< |P| of the boundary distributions ≤ this

  void validate() const {
    const auto bad = [](const std::string& what) { throw invalid_input("elliptic smoothing: " + what); };
    if (max_iterations < 1) bad("max_iterations must be >= 1");
    if (!(tolerance > 0.0)) bad("tolerance must be > 0");
    if (!(relaxation > 0.0 && relaxation < 2.0)) bad("relaxation must be in (0, 2)");
    if (!(decay > 0.0)) bad("decay must be > 0");
    if (!(control_gain > 0.0 && control_gain <= 1.0)) bad("control_gain must be in (0, 1]");
    if (!(control_limit > 0.0 && fan_control_limit > 0.0)) bad("control_limit and fan_control_limit must be > 0");
    if (!(fan_free_fraction >= 0.0 && fan_free_fraction < 1.0)) bad("fan_free_fraction must be in [0, 1)");
    if (!(thomas_middlecoff_limit > 0.0 && thomas_middlecoff_limit < 2.0)) bad("thomas_middlecoff_limit must be in (0, 2)");
  }
};

/// What the smoother did.
struct elliptic_report {
  int iterations = 0;
  double last_change = 0.0;  ///< largest node move of the last sweep / local wall spacing
  bool converged = false;
  int fan_free_layers = 0;   ///< layers of the fan next to the wall that were solved (0: fan held)
};

namespace detail {

/// Node access of a cascade C-grid with the wake cut's other side as line j = −1.
struct c_grid_nodes {
  const Eigen::ArrayXXd& x;
  const Eigen::ArrayXXd& y;
  const c_grid_layout& l;
  [[nodiscard]] Eigen::Vector2d operator()(int i, int j) const {
    if (j < 0) return {x(l.mirror(i), 1), y(l.mirror(i), 1)};
    return {x(i, j), y(i, j)};
  }
};

}  // namespace detail

/// Smooths the nodes (x, y) of a C-grid with layout `l` in place by the Poisson system above.
/// The nodes need not form a valid grid on entry (a starting grid folded in a few cells, as the
/// algebraic one at a rounded trailing edge with fine ξ-spacing, is straightened out); the
/// caller checks the result.
TDFLUTTER_INLINE elliptic_report smooth_elliptic_nodes(Eigen::ArrayXXd& x, Eigen::ArrayXXd& y, const c_grid_layout& l,
                                             const elliptic_options& o = {})
#if TDFLUTTER_DEFINITIONS
{
  o.validate();
  const int ni = l.ni, nj = l.nj, top = nj - 1;
  const detail::c_grid_nodes r{x, y, l};

  // Free nodes: the interior (i = 1 … ni−2, j = 1 … nj−2) outside the held fan, and the lower
  // wake cut (i = 1 … wake_points−1, j = 0) whose mirror follows (row_view below).
  const int wake_last = l.wake_points - 1;
  const int fan_free_layers = static_cast<int>(std::lround(o.fan_free_fraction * top));

  // Control functions of the starting grid.
  Eigen::ArrayXXd p_base(ni, nj), q_base(ni, nj);
  const auto tm = [&](const Eigen::Vector2d& d, const Eigen::Vector2d& dd) { return -d.dot(dd) / d.squaredNorm(); };
  for (int i = 1; i < ni - 1; ++i) {
    const auto on_line = [&](int j) {
      const Eigen::Vector2d a = r(i - 1, j), b = r(i, j), e = r(i + 1, j);
      return tm(0.5 * (e - a), e - 2.0 * b + a);
    };
    // Corners and kinks of the boundary lines (trailing edge, fan) give |P| > 2, where the
    // central difference of P r_ξ stops being diagonally dominant; such values are not a
    // stretching anyway, so they are limited.
    const auto limited = [&](double v) { return std::clamp(v, -o.thomas_middlecoff_limit, o.thomas_middlecoff_limit); };
    const double p0 = limited(on_line(0)), p1 = limited(on_line(top));
    for (int j = 0; j < nj; ++j) {
      const double t = static_cast<double>(j) / top;
      p_base(i, j) = (1.0 - t) * p0 + t * p1;
      // Across the wake cut r(i, −1) exists; on the airfoil and the outer line the stretching
      // of the first line inside stands in.
      const bool wake = i <= wake_last || i >= l.mirror(wake_last);
      const int jq = j == 0 && !wake ? 1 : j == top ? top - 1 : j;
      const Eigen::Vector2d s = r(i, jq - 1), b = r(i, jq), n = r(i, jq + 1);
      q_base(i, j) = tm(0.5 * (n - s), n - 2.0 * b + s);
    }
  }

  // Sorenson wall terms at the airfoil nodes (trailing edge to trailing edge).
  const int w0 = l.trailing_edge_lower, w1 = l.trailing_edge_upper;
  Eigen::ArrayXd p_wall = Eigen::ArrayXd::Zero(ni), q_wall = Eigen::ArrayXd::Zero(ni), spacing(ni);
  for (int i = 0; i < ni; ++i) spacing(i) = (r(i, 1) - r(i, 0)).norm();
  Eigen::ArrayXd decay(nj);
  for (int j = 0; j < nj; ++j) decay(j) = std::exp(-o.decay * j);

  // Feedback on what the wall nodes have: the angle between the wall and the first η-line and
  // the first spacing. p > 0 pulls the η-lines towards larger ξ, q > 0 pushes the first line
  // away from the wall, so each is driven by its own error until both vanish (Hilgenstock's
  // form of Sorenson's control; Sorenson's update from the wall derivatives stalled at 13–22°
  // on these grids, its terms pinned at the limit).
  // The fan's lines must turn from the wall normal to the held rays within the free layers, so
  // its terms may grow further.
  const auto limit = [&](int i) { return i >= l.fan_first && i <= l.fan_last ? o.fan_control_limit : o.control_limit; };
  const auto update_wall_terms = [&] {
    for (int i = w0; i <= w1; ++i) {
      const Eigen::Vector2d along = r(i + 1, 0) - r(i - 1, 0), out = r(i, 1) - r(i, 0);
      const double angle = std::acos(std::clamp(along.dot(out) / (along.norm() * out.norm()), -1.0, 1.0));
      const auto limited = [&](double v) { return std::clamp(v, -limit(i), limit(i)); };
      p_wall(i) = limited(p_wall(i) + o.control_gain * (angle - 0.5 * std::numbers::pi));
      q_wall(i) = limited(q_wall(i) + o.control_gain * (spacing(i) / out.norm() - 1.0));
    }
  };

  // A row of nodes as the update reads it: pointers into the column-major arrays and its free
  // nodes (1 … to, less the held fan). Row 0's south neighbours (i, −1) are row 1's nodes
  // (ni − 1 − i, 1), read backwards from the row's end.
  struct row_view {
    double *x, *y;
    const double *x_north, *y_north, *x_south, *y_south, *p_base, *q_base;
    int to, held_from, held_to;
    double decay;
  };
  const auto view = [&](int j) {
    const Eigen::Index at = static_cast<Eigen::Index>(j) * ni;
    const bool cut = j == 0;
    const Eigen::Index south = cut ? ni + (ni - 1) : at - ni;
    const bool held = o.hold_fan && j >= fan_free_layers;
    return row_view{.x = x.data() + at,
                    .y = y.data() + at,
                    .x_north = x.data() + at + ni,
                    .y_north = y.data() + at + ni,
                    .x_south = x.data() + south,
                    .y_south = y.data() + south,
                    .p_base = p_base.data() + at,
                    .q_base = q_base.data() + at,
                    .to = cut ? std::min(wake_last, ni - 2) : ni - 2,
                    .held_from = held ? l.fan_first : ni,  // (ni … ni − 1: none held)
                    .held_to = held ? l.fan_last : ni - 1,
                    .decay = decay(j)};
  };
  const double* const p_wall_at = p_wall.data();
  const double* const q_wall_at = q_wall.data();
  const double* const spacing_at = spacing.data();
  // One node's Gauss–Seidel update (the equation above in index space, the terms in this order);
  // `change` takes its move over the local wall spacing. `on_cut` (std::true_type for row 0)
  // compiles the south row's reversed step and the copy across the cut in only where they are.
  const auto relax = [&](const row_view& v, int i, double& change, auto on_cut) {
    constexpr int step = decltype(on_cut)::value ? -1 : 1;
    const int s = step * i, s_east = s + step, s_west = s - step;
    const double ex = v.x[i + 1], ey = v.y[i + 1], wx = v.x[i - 1], wy = v.y[i - 1];
    const double nx = v.x_north[i], ny = v.y_north[i], sx = v.x_south[s], sy = v.y_south[s];
    const double dxi_x = 0.5 * (ex - wx), dxi_y = 0.5 * (ey - wy), deta_x = 0.5 * (nx - sx), deta_y = 0.5 * (ny - sy);
    const double cross_x = 0.25 * (v.x_north[i + 1] - v.x_south[s_east] - v.x_north[i - 1] + v.x_south[s_west]);
    const double cross_y = 0.25 * (v.y_north[i + 1] - v.y_south[s_east] - v.y_north[i - 1] + v.y_south[s_west]);
    const double alpha = deta_x * deta_x + deta_y * deta_y, beta = dxi_x * deta_x + dxi_y * deta_y;
    const double gamma = dxi_x * dxi_x + dxi_y * dxi_y;
    const double p = v.p_base[i] + p_wall_at[i] * v.decay, q = v.q_base[i] + q_wall_at[i] * v.decay;
    const double two_beta = 2.0 * beta, denominator = 2.0 * (alpha + gamma);
    const double tx = (alpha * (ex + wx + p * dxi_x) + gamma * (nx + sx + q * deta_x) - two_beta * cross_x) / denominator;
    const double ty = (alpha * (ey + wy + p * dxi_y) + gamma * (ny + sy + q * deta_y) - two_beta * cross_y) / denominator;
    const double old_x = v.x[i], old_y = v.y[i];
    const double now_x = old_x + o.relaxation * (tx - old_x), now_y = old_y + o.relaxation * (ty - old_y);
    v.x[i] = now_x;
    v.y[i] = now_y;
    if constexpr (decltype(on_cut)::value) {  // the node's copy on the upper side of the cut
      v.x[l.mirror(i)] = now_x;
      v.y[l.mirror(i)] = now_y;
    }
    const double move_x = now_x - old_x, move_y = now_y - old_y;
    change = std::max(change, std::sqrt(move_x * move_x + move_y * move_y) / spacing_at[i]);
  };
  const auto is_free = [](const row_view& v, int i) { return i >= 1 && i <= v.to && (i < v.held_from || i > v.held_to); };

  // A sweep is Gauss–Seidel in the order j = 0, 1, …, i = 1 … ni−2: each node sees the new values
  // of the nodes before it. Above row 0 it runs as a wavefront, `rows` rows at a time, row j + 1
  // two nodes behind row j. A node reads rows j − 1 … j + 1 at i − 1 … i + 1 only, so at its turn
  // the rows below have passed i + 1 and the rows above have not reached i − 1: it sees exactly
  // what the plain order gives it, and the grid is the same bit for bit. But the rows' updates
  // are independent chains the core overlaps, where the plain order is one chain through each
  // node's west neighbour and its division (node by node: 2.1× the time, 32 against 15 ns per
  // node and sweep on the 399 × 43 flat plate).
  constexpr int rows = 4;
  elliptic_report report;
  for (report.iterations = 1; report.iterations <= o.max_iterations; ++report.iterations) {
    if (o.wall_orthogonality) update_wall_terms();
    double change = 0.0;
    const row_view wake_cut = view(0);
    for (int i = 1; i <= ni - 2; ++i)
      if (is_free(wake_cut, i)) relax(wake_cut, i, change, std::true_type{});
    int first = 1;
    for (; first + rows <= top; first += rows) {
      row_view v[rows];
      for (int k = 0; k < rows; ++k) v[k] = view(first + k);
      for (int step = 1; step <= ni - 2 + 2 * (rows - 1); ++step)
#pragma GCC unroll 4
        for (int k = 0; k < rows; ++k)
          if (is_free(v[k], step - 2 * k)) relax(v[k], step - 2 * k, change, std::false_type{});
    }
    for (; first < top; ++first) {  // the rows left over, one by one
      const row_view v = view(first);
      for (int i = 1; i <= ni - 2; ++i)
        if (is_free(v, i)) relax(v, i, change, std::false_type{});
    }
    report.last_change = change;
    if (change < o.tolerance) {
      report.converged = true;
      break;
    }
  }
  report.iterations = std::min(report.iterations, o.max_iterations);
  report.fan_free_layers = o.hold_fan ? fan_free_layers : top;
  return report;
}
#else
;
#endif

/// The grid of smoothed nodes; throws invalid_input naming the folded node and what to change.
[[nodiscard]] TDFLUTTER_INLINE curvilinear_grid smoothed_grid(Eigen::ArrayXXd x, Eigen::ArrayXXd y)
#if TDFLUTTER_DEFINITIONS
{
  try {
    return curvilinear_grid(std::move(x), std::move(y));
  } catch (const invalid_input& e) {
    throw invalid_input(std::string("elliptic smoothing folded the grid (hold the fan: elliptic_options::hold_fan, "
                                    "or use the algebraic grid: grid.smoothing = \"algebraic\"): ") + e.what());
  }
}
#else
;
#endif

/// Smooths `c` in place; throws invalid_input when the result folds (naming the node), leaving
/// `c` as it was. Not converging within max_iterations is not an error (the report says so):
/// every sweep keeps the boundaries and the layout.
TDFLUTTER_INLINE elliptic_report smooth_elliptic(cascade_c_grid& c, const elliptic_options& o = {})
#if TDFLUTTER_DEFINITIONS
{
  Eigen::ArrayXXd x = c.grid.x(), y = c.grid.y();
  const auto report = smooth_elliptic_nodes(x, y, c.layout, o);
  c.grid = smoothed_grid(std::move(x), std::move(y));
  return report;
}
#else
;
#endif

}  // namespace tdflutter::grid
