#pragma once
/// \file c_grid.hpp  C-grid about one blade of a cascade whose outer boundary is the two
///                   mid-passage periodic lines, the inlet and the exit (paper, "Grids"; fig. 2).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/grid/elliptic_smoothing.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/grid/airfoil.hpp"
#include "tdflutter/grid/c_grid_layout.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::grid {

/// Parameters of a cascade C-grid (x axial, y tangential, chord 1, leading edge at the origin).
struct c_grid_options {
  int ni = 199;                 ///< nodes along ξ: exit → lower wake → airfoil → upper wake → exit
  int nj = 22;                  ///< nodes along η: airfoil/wake (j = 0) → outer boundary
  double gap = 0.311;           ///< g/c, blade spacing along y
  double stagger_deg = 28.0;    ///< chord angle from the axial direction
  double inlet_distance = 1.0;  ///< axial distance of the inlet plane upstream of the leading edge
  double exit_distance = 1.0;   ///< axial distance of the exit plane downstream of the trailing edge
  int wake_points = 0;          ///< nodes on each wake cut, trailing edge excluded (0: ni/6)
  /// First η-spacing at the wall / the local wall-to-outer distance; 0: 0.84/(nj − 1), which is
  /// the paper-size grid's 0.04 at nj = 22 and keeps the same stretching at every nj (so grids
  /// refined in η are the same family, and a refined nj never needs this key changed).
  double wall_spacing = 0.0;
  double surface_clustering = 0.9;  ///< edge clustering of the surface nodes (airfoil.hpp)
  double curvature_clustering = 0.0;  ///< share of the surface nodes placed by the surface's turning, [0, 1) (airfoil.hpp)
  double fan_fraction = 0.1;    ///< front part of each surface whose η-lines fan out to the inlet
  bool elliptic = true;         ///< smooth the algebraic grid by the Poisson system (elliptic_smoothing.hpp)
  elliptic_options elliptic_settings;

  static constexpr double scaled_wall_spacing = 0.84;  ///< wall_spacing × (nj − 1) when it is not given

  [[nodiscard]] double wall_spacing_used() const { return wall_spacing > 0.0 ? wall_spacing : scaled_wall_spacing / (nj - 1); }

  /// Each message names the case file's key, its value and the allowed range.
  void validate() const {
    const auto bad = [](const std::string& what) { throw invalid_input("c_grid: " + what); };
    const auto num = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%.6g", v);
      return std::string(b);
    };
    if (ni < 31 || nj < 5) bad("grid.ni = " + std::to_string(ni) + ", grid.nj = " + std::to_string(nj) + ": need ni >= 31 and nj >= 5");
    if (!(gap > 0.0)) bad("gap g/c = " + num(gap) + " must be > 0 (geometry.gap)");
    if (!(std::abs(stagger_deg) < 80.0)) bad("stagger " + num(stagger_deg) + " deg must be within (-80, 80) (geometry.stagger_deg)");
    if (!(inlet_distance > 0.0)) bad("grid.inlet_distance = " + num(inlet_distance) + " must be > 0");
    if (!(exit_distance > 0.0)) bad("grid.exit_distance = " + num(exit_distance) + " must be > 0");
    if (!(wall_spacing >= 0.0 && wall_spacing < 1.0 / (nj - 1)))
      bad("grid.wall_spacing = " + num(wall_spacing) + " must be in (0, 1/(nj-1) = " + num(1.0 / (nj - 1)) + ") for grid.nj = " +
          std::to_string(nj) + "; leave it out (or 0) to scale it with nj (" + num(scaled_wall_spacing) + "/(nj-1))");
    if (!(fan_fraction > 0.0 && fan_fraction < 1.0)) bad("grid.fan_fraction = " + num(fan_fraction) + " must be in (0, 1)");
    if (!(curvature_clustering >= 0.0 && curvature_clustering < 1.0))
      bad("grid.curvature_clustering = " + num(curvature_clustering) + " must be in [0, 1)");
    elliptic_settings.validate();
  }
};

namespace detail {

/// Geometric stretching of n+1 nodes on [0, 1] with the first interval `first` (bisection on
/// the ratio); first ≥ 1/n gives uniform spacing.
TDFLUTTER_INLINE std::vector<double> stretched(int n, double first)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<double> s(static_cast<std::size_t>(n) + 1);
  double ratio = 1.0;
  if (first < 1.0 / n) {
    double lo = 1.0, hi = 2.0;
    while (first * (std::pow(hi, n) - 1.0) / (hi - 1.0) < 1.0) hi *= 2.0;
    for (int k = 0; k < 200; ++k) {
      const double r = 0.5 * (lo + hi);
      (first * (std::pow(r, n) - 1.0) / (r - 1.0) < 1.0 ? lo : hi) = r;
    }
    ratio = 0.5 * (lo + hi);
  }
  double h = ratio == 1.0 ? 1.0 / n : first, x = 0.0;
  for (int k = 0; k <= n; ++k) {
    s[static_cast<std::size_t>(k)] = std::min(x, 1.0);
    x += h;
    h *= ratio;
  }
  s.back() = 1.0;
  return s;
}
#else
;
#endif

}  // namespace detail

/// Nodes of a cascade C-grid before they are checked as a grid.
struct c_grid_nodes {
  Eigen::ArrayXXd x, y;
  c_grid_layout layout;
};

/// The nodes of the C-grid about the blade at (0, 0) of a cascade with the given section.
///
/// j = 0: lower wake cut (exit → trailing edge), the airfoil (trailing edge → lower surface →
/// leading edge → upper surface → trailing edge), upper wake cut (trailing edge → exit); the two
/// wake cuts coincide node for node (i ↔ ni−1−i). j = nj−1: the lower periodic line (exit →
/// inlet), the inlet segment, the upper periodic line (inlet → exit). The periodic lines are the
/// chord line extended, shifted by ∓g/2 in y, and the upper one is the lower one translated by
/// g node for node (i ↔ ni−1−i), so stacked grids meet exactly. Over the wakes and the aft
/// airfoil, η-lines run (nearly) vertically to the periodic lines; the front `fan_fraction` of
/// each surface fans out to the inlet. The interior is algebraic: η-lines from the wall to the outer boundary with geometric
/// clustering at the wall, straight, or with `fan_normal_legs` starting in the fan with a leg along
/// the wall normal (a start for the elliptic smoother, which make_c_grid applies: not always a
/// valid grid by itself).
[[nodiscard]] TDFLUTTER_INLINE c_grid_nodes algebraic_c_grid_nodes(const airfoil_section& section, const c_grid_options& o,
                                                          bool fan_normal_legs = false)
#if TDFLUTTER_DEFINITIONS
{
  o.validate();
  const double theta = o.stagger_deg * std::numbers::pi / 180.0;
  const Eigen::Vector2d chord(std::cos(theta), std::sin(theta));
  const double tan_theta = std::tan(theta);
  const int nw = o.wake_points > 0 ? o.wake_points : o.ni / 6;
  const int ns = o.ni - 2 * nw;  // surface nodes, TE counted at both ends
  if (ns < 9 || ns % 2 == 0)
    throw invalid_input("c_grid: ni - 2 * wake_points = " + std::to_string(ns) + " surface nodes must be odd and >= 9");
  // Blade surface in the cascade frame: rotate the section by the stagger.
  auto surface = surface_points(section, ns, o.surface_clustering, o.curvature_clustering);
  for (auto& p : surface) p = Eigen::Vector2d(p[0] * chord[0] - p[1] * chord[1], p[0] * chord[1] + p[1] * chord[0]);
  const Eigen::Vector2d te = surface.front();
  const double x_in = -o.inlet_distance, x_out = te[0] + o.exit_distance;

  c_grid_layout layout;
  layout.ni = o.ni;
  layout.nj = o.nj;
  layout.wake_points = nw;
  layout.trailing_edge_lower = nw;
  layout.leading_edge = nw + ns / 2;
  layout.trailing_edge_upper = nw + ns - 1;

  std::vector<Eigen::Vector2d> inner(static_cast<std::size_t>(o.ni)), outer(static_cast<std::size_t>(o.ni));
  const auto lower_line = [&](double x) { return Eigen::Vector2d(x, x * tan_theta - 0.5 * o.gap); };
  // Wake cut along the chord direction, spacing growing from the trailing-edge surface spacing.
  const double te_spacing = (surface[1] - surface[0]).norm();
  const double wake_length = (x_out - te[0]) / chord[0];
  const auto ws = detail::stretched(nw, te_spacing / wake_length);
  for (int k = 0; k < nw; ++k) {
    const Eigen::Vector2d p = te + chord * (wake_length * ws[static_cast<std::size_t>(nw - k)]);
    inner[static_cast<std::size_t>(k)] = inner[static_cast<std::size_t>(o.ni - 1 - k)] = p;
    outer[static_cast<std::size_t>(k)] = lower_line(p[0]);
    outer[static_cast<std::size_t>(o.ni - 1 - k)] = lower_line(p[0]) + Eigen::Vector2d(0.0, o.gap);
  }
  for (int k = 0; k < ns; ++k) inner[static_cast<std::size_t>(nw + k)] = surface[static_cast<std::size_t>(k)];
  // Outer nodes of the surface: vertical over the aft part; the front part of each side fans
  // over the arc (periodic line → inlet → periodic line) in proportion to its surface arc length.
  const int half = ns / 2;
  std::vector<double> side_arc(static_cast<std::size_t>(half) + 1, 0.0);  // lower side, from the LE
  for (int k = 1; k <= half; ++k)
    side_arc[static_cast<std::size_t>(k)] =
        side_arc[static_cast<std::size_t>(k - 1)] +
        (surface[static_cast<std::size_t>(half - k)] - surface[static_cast<std::size_t>(half - k + 1)]).norm();
  const double fan_arc = o.fan_fraction * side_arc.back();
  int fan = 1;
  while (fan < half && side_arc[static_cast<std::size_t>(fan)] < fan_arc) ++fan;  // nodes LE±fan start the fan
  layout.inlet_first = layout.leading_edge;
  layout.inlet_last = layout.leading_edge;
  layout.fan_first = layout.leading_edge - fan;
  layout.fan_last = layout.leading_edge + fan;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? -1.0 : 1.0;  // lower, upper
    const int i_edge = layout.leading_edge + (side == 0 ? -fan : fan);
    const double x_edge = inner[static_cast<std::size_t>(i_edge)][0];
    layout.fan_end_x = std::max(layout.fan_end_x, x_edge);
    const Eigen::Vector2d start = lower_line(x_edge) + Eigen::Vector2d(0.0, side == 0 ? 0.0 : o.gap);
    const Eigen::Vector2d corner = lower_line(x_in) + Eigen::Vector2d(0.0, side == 0 ? 0.0 : o.gap);
    const Eigen::Vector2d middle = lower_line(x_in) + Eigen::Vector2d(0.0, 0.5 * o.gap);
    const double along = (start - corner).norm(), up = (corner - middle).norm();
    for (int k = 0; k <= fan; ++k) {
      const int i = layout.leading_edge + static_cast<int>(sign) * k;
      const double f = 1.0 - side_arc[static_cast<std::size_t>(k)] / side_arc[static_cast<std::size_t>(fan)];
      const double t = f * (along + up);  // distance from `start` along start → corner → middle
      outer[static_cast<std::size_t>(i)] = t <= along ? Eigen::Vector2d(start + (corner - start) * (t / along))
                                                      : Eigen::Vector2d(corner + (middle - corner) * ((t - along) / up));
      if (t > along) {
        layout.inlet_first = std::min(layout.inlet_first, i);
        layout.inlet_last = std::max(layout.inlet_last, i);
      }
    }
    // Aft of the fan the outer nodes follow the surface in proportion to its arc length from
    // the fan's edge, which is the vertical projection on the straight parts but stays monotone
    // round the trailing-edge cap (whose lower side reaches beyond the tip in x for θ > 0, so
    // a vertical projection there would fold the outer line once ξ puts nodes on it).
    const double aft_arc = side_arc.back() - side_arc[static_cast<std::size_t>(fan)];
    for (int k = fan + 1; k < half; ++k) {
      const int i = layout.leading_edge + static_cast<int>(sign) * k;
      const double f = (side_arc[static_cast<std::size_t>(k)] - side_arc[static_cast<std::size_t>(fan)]) / aft_arc;
      outer[static_cast<std::size_t>(i)] =
          lower_line(x_edge + f * (te[0] - x_edge)) + Eigen::Vector2d(0.0, side == 0 ? 0.0 : o.gap);
    }
  }
  for (const int i : {layout.trailing_edge_lower, layout.trailing_edge_upper})
    outer[static_cast<std::size_t>(i)] = lower_line(te[0]) + Eigen::Vector2d(0.0, i == layout.trailing_edge_upper ? o.gap : 0.0);
  // Periodic pairs must match exactly: the upper line is the lower one moved by g.
  for (int i = 0; i < o.ni / 2; ++i)
    if (i < layout.inlet_first || i > layout.inlet_last)
      outer[static_cast<std::size_t>(o.ni - 1 - i)] = outer[static_cast<std::size_t>(i)] + Eigen::Vector2d(0.0, o.gap);

  // Algebraic interior: lines inner → outer with wall clustering, straight aft of the fan. The
  // first spacing is wall_spacing × the line's length, except in the fan, whose lines run up to
  // ~1 chord to the inlet: there it stays the spacing at the fan's edge, so the cells at the
  // leading-edge cap are not an order of magnitude taller than the cap's radius. (Hermite
  // curves leaving the wall along its normal were tried: with the tight leading-edge clustering
  // they crossed next to the cap.)
  const double wall_spacing = o.wall_spacing_used();
  const auto eta_aft = detail::stretched(o.nj - 1, wall_spacing);
  const auto length = [&](int i) { return (outer[static_cast<std::size_t>(i)] - inner[static_cast<std::size_t>(i)]).norm(); };
  const double fan_first_spacing = wall_spacing * std::max(length(layout.fan_first), length(layout.fan_last));
  const int leg_layers = std::max(1, static_cast<int>(std::lround(0.25 * (o.nj - 1))));
  Eigen::ArrayXXd x(o.ni, o.nj), y(o.ni, o.nj);
  for (int i = 0; i < o.ni; ++i) {
    const auto& a = inner[static_cast<std::size_t>(i)];
    const auto& b = outer[static_cast<std::size_t>(i)];
    const bool in_fan = i > layout.fan_first && i < layout.fan_last;
    const auto eta = in_fan ? detail::stretched(o.nj - 1, std::min(wall_spacing, fan_first_spacing / length(i))) : eta_aft;
    // With legs, fan lines leave the wall along its normal (half way to layer nj/4, shrinking to
    // nothing at the fan's edge), then run straight to the outer node. The leg lies inside the
    // layers the elliptic smoother solves, which straighten its corner; the legs can fold a cell
    // near the fan's edge, so the algebraic grid keeps straight lines.
    Eigen::Vector2d corner = a;
    if (in_fan && fan_normal_legs) {
      const Eigen::Vector2d along = inner[static_cast<std::size_t>(i + 1)] - inner[static_cast<std::size_t>(i - 1)];
      const Eigen::Vector2d normal = Eigen::Vector2d(-along[1], along[0]).normalized();
      const int k = std::abs(i - layout.leading_edge);
      const double w = 1.0 - std::pow(side_arc[static_cast<std::size_t>(k)] / side_arc[static_cast<std::size_t>(fan)], 2);
      corner = a + normal * (w * 0.5 * eta[static_cast<std::size_t>(leg_layers)] * length(i));
    }
    const double leg = (corner - a).norm(), total = leg + (b - corner).norm();
    for (int j = 0; j < o.nj; ++j) {
      const double t = eta[static_cast<std::size_t>(j)] * total;
      const Eigen::Vector2d p = j == 0             ? a
                                : j == o.nj - 1    ? b
                                : t <= leg         ? Eigen::Vector2d(a + (corner - a) * (t / leg))
                                                   : Eigen::Vector2d(corner + (b - corner) * ((t - leg) / (total - leg)));
      x(i, j) = p[0];
      y(i, j) = p[1];
    }
  }
  return {std::move(x), std::move(y), layout};
}
#else
;
#endif

/// The cascade C-grid: the algebraic grid above, checked, or its elliptic smoothing, checked.
///
/// The smoothing solves the fan's layers next to the wall (fan_free_fraction). Whether the lines
/// can turn from the wall normal to the held rays within those layers depends on the grid
/// (measured: the default 0.3 works from 61 × 10 to 397 × 22 on all three sections, but folds
/// the flat plate at 199 × 43 with the wall spacing halved, where 0.4 works), so a fold is
/// retried with one layer fraction more and one less, and last with the whole fan held on
/// straight lines (always valid so far, but skewed 80–85° at the leading edge). `report`, when
/// given, says what was used (fan_free_layers; 0 = held).
[[nodiscard]] TDFLUTTER_INLINE cascade_c_grid make_c_grid(const airfoil_section& section, const c_grid_options& o,
                                                elliptic_report* report = nullptr)
#if TDFLUTTER_DEFINITIONS
{
  auto settings = o.elliptic_settings;
  const double f = settings.fan_free_fraction;
  const bool solved_band = o.elliptic && settings.hold_fan && f > 0.0;
  const auto start = algebraic_c_grid_nodes(section, o, solved_band);
  if (!o.elliptic) return {curvilinear_grid(start.x, start.y), start.layout};
  std::string folds;
  if (solved_band) {
    for (const double fraction : {f, f + 0.1, f - 0.1}) {
      if (!(fraction > 0.0 && fraction < 1.0)) continue;
      settings.fan_free_fraction = fraction;
      Eigen::ArrayXXd x = start.x, y = start.y;
      const auto r = smooth_elliptic_nodes(x, y, start.layout, settings);
      try {
        cascade_c_grid c{smoothed_grid(std::move(x), std::move(y)), start.layout};
        if (report) *report = r;
        return c;
      } catch (const invalid_input& e) {
        folds += std::string(folds.empty() ? "" : "; ") + e.what();
      }
    }
    settings.fan_free_fraction = 0.0;  // last resort: the whole fan held, on straight lines
  }
  auto [x, y, layout] = algebraic_c_grid_nodes(section, o);
  const auto r = smooth_elliptic_nodes(x, y, layout, settings);
  try {
    cascade_c_grid c{smoothed_grid(std::move(x), std::move(y)), layout};
    if (report) *report = r;
    return c;
  } catch (const invalid_input& e) {
    throw invalid_input(std::string(e.what()) + (folds.empty() ? "" : " (before, with the fan's wall layers solved: " + folds + ")"));
  }
}
#else
;
#endif

}  // namespace tdflutter::grid
