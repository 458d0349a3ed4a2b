#pragma once
/// \file airfoil.hpp  Blade sections: the paper's flat plate with rounded edges and a
///                    parameterized thin supersonic section (cambered biconvex, round or sharp
///                    edges), or any section read from a coordinate file (section_file.hpp).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/grid/section_contour.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::grid {

/// A blade section of unit chord in its own frame: leading edge at (0, 0), trailing edge at
/// (1, 0), upper surface towards +y.
///
/// - `flat_plate`: constant thickness t with semicircular leading and trailing edges of radius
///   t/2 (the paper rounded its 0.5 % plate "to aid in the generation of the C-grid").
/// - `biconvex`: half-thickness 2t·x(1 − x) (peak t at mid-chord), leading and trailing edges
///   replaced by circles of the given radii tangent to it, on a parabolic camber line
///   y_c = 4·camber·x(1 − x); rescaled to unit chord. A radius of 0 keeps that edge sharp (the
///   biconvex's wedge of half-angle atan 2t). The SSTF sections of NASA TM-88908 are not
///   available here; this is a *representative* thin supersonic section with the paper's
///   "about 5 percent" thickness, and every parameter is a case parameter.
/// - `coordinates`: the contour of a coordinate file (section_file.hpp); thickness and radii are
///   then what was measured on it, for reports and the grid's trailing-edge spacing.
struct airfoil_section {
  enum class shape { flat_plate, biconvex, coordinates };
  shape kind = shape::flat_plate;
  double thickness = 0.005;            ///< t/c
  double camber = 0.0;                 ///< maximum camber / c (biconvex only)
  double leading_edge_radius = 0.002;  ///< / c (biconvex: 0 = sharp; the flat plate's is t/2)
  double trailing_edge_radius = 0.001; ///< / c (biconvex: 0 = sharp)
  std::shared_ptr<const section_contour> points;  ///< coordinates only

  static airfoil_section flat_plate(double t) {
    airfoil_section s;
    s.kind = shape::flat_plate;
    s.thickness = t;
    s.camber = 0.0;
    s.leading_edge_radius = s.trailing_edge_radius = 0.5 * t;
    return s;
  }
  static airfoil_section biconvex(double t, double camber, double r_le, double r_te) {
    airfoil_section s;
    s.kind = shape::biconvex;
    s.thickness = t;
    s.camber = camber;
    s.leading_edge_radius = r_le;
    s.trailing_edge_radius = r_te;
    return s;
  }
  static airfoil_section from_points(std::shared_ptr<const section_contour> c) {
    airfoil_section s;
    s.kind = shape::coordinates;
    s.thickness = c->thickness;
    s.camber = 0.0;
    s.leading_edge_radius = c->leading_edge_radius;
    s.trailing_edge_radius = c->trailing_edge_radius;
    s.points = std::move(c);
    return s;
  }

  void validate() const {
    if (kind == shape::coordinates) {
      if (!points || points->points.size() < 10)
        throw invalid_input("airfoil: a coordinates section needs its points (geometry.file)");
      return;
    }
    if (!(thickness > 0.0 && thickness <= 0.2))
      throw invalid_input("airfoil: thickness t/c = " + std::to_string(thickness) + " must be in (0, 0.2]");
    if (kind == shape::biconvex) {
      if (!(std::abs(camber) <= 0.1)) throw invalid_input("airfoil: |camber| = " + std::to_string(camber) + " must be <= 0.1");
      for (const double r : {leading_edge_radius, trailing_edge_radius})
        if (!(r >= 0.0 && r < thickness))
          throw invalid_input("airfoil: edge radius " + std::to_string(r) + " must be in [0, t) (0: a sharp edge)");
    }
  }
};

namespace detail {

/// Closed contour of a section as a dense polyline: trailing edge → lower surface → leading
/// edge → upper surface → trailing edge, with the index of the leading-edge point.
struct dense_contour {
  std::vector<Eigen::Vector2d> points;
  int leading_edge = 0;
};

/// Half-thickness of the biconvex law and its slope.
TDFLUTTER_INLINE double biconvex_half(double t, double x)
#if TDFLUTTER_DEFINITIONS
{ return 2.0 * t * x * (1.0 - x); }
#else
;
#endif
TDFLUTTER_INLINE double biconvex_slope(double t, double x)
#if TDFLUTTER_DEFINITIONS
{ return 2.0 * t * (1.0 - 2.0 * x); }
#else
;
#endif

/// A circle of radius r tangent to h(x) near the edge at x = 0: returns the tangent abscissa
/// and the centre (on y = 0). For h = 2tx(1 − x): ρ(x) = √(h² + (h h')²) grows from 0, solve ρ = r.
TDFLUTTER_INLINE std::pair<double, double> edge_circle(double t, double r)
#if TDFLUTTER_DEFINITIONS
{
  double lo = 0.0, hi = 0.5;
  for (int k = 0; k < 200; ++k) {
    const double x = 0.5 * (lo + hi);
    const double h = biconvex_half(t, x), hp = biconvex_slope(t, x);
    (std::hypot(h, h * hp) < r ? lo : hi) = x;
  }
  const double x = 0.5 * (lo + hi);
  return {x, x + biconvex_half(t, x) * biconvex_slope(t, x)};
}
#else
;
#endif

/// Upper half-thickness profile (x, h) from leading to trailing edge, densely sampled.
TDFLUTTER_INLINE std::vector<Eigen::Vector2d> half_profile_unscaled(const airfoil_section& s, int samples, double& length)
#if TDFLUTTER_DEFINITIONS
{
  length = 1.0;
  std::vector<Eigen::Vector2d> p;
  const auto arc = [&](double cx, double r, double from, double to) {  // angles measured from +x
    for (int k = 0; k < samples / 4; ++k) {
      const double a = from + (to - from) * k / (samples / 4.0);
      p.emplace_back(cx + r * std::cos(a), r * std::sin(a));
    }
  };
  if (s.kind == airfoil_section::shape::flat_plate) {
    const double r = 0.5 * s.thickness;
    arc(r, r, std::numbers::pi, 0.5 * std::numbers::pi);
    for (int k = 0; k < samples; ++k) p.emplace_back(r + (1.0 - 2.0 * r) * k / samples, r);
    arc(1.0 - r, r, 0.5 * std::numbers::pi, 0.0);
    p.emplace_back(1.0, 0.0);
    return p;
  }
  // A zero radius is a sharp edge: no cap, the biconvex law runs to x = 0 (or 1).
  const auto circle = [&](double r) { return r > 0.0 ? edge_circle(s.thickness, r) : std::pair<double, double>{0.0, 0.0}; };
  const auto [x_le, c_le] = circle(s.leading_edge_radius);
  const auto [x_te_mirror, c_te_mirror] = circle(s.trailing_edge_radius);
  const double x_te = 1.0 - x_te_mirror, c_te = 1.0 - c_te_mirror;
  const double r_le = s.leading_edge_radius, r_te = s.trailing_edge_radius;
  const double a_le = std::atan2(biconvex_half(s.thickness, x_le), x_le - c_le);
  const double a_te = std::atan2(biconvex_half(s.thickness, x_te), x_te - c_te);
  if (r_le > 0.0) arc(c_le, r_le, std::numbers::pi, a_le);
  for (int k = 0; k < samples; ++k) {
    const double x = x_le + (x_te - x_le) * k / samples;
    p.emplace_back(x, biconvex_half(s.thickness, x));
  }
  if (r_te > 0.0) arc(c_te, r_te, a_te, 0.0);
  p.emplace_back(c_te + r_te, 0.0);
  // Rescale so that the rounded section spans exactly 0 … 1.
  const double x0 = c_le - r_le;
  length = c_te + r_te - x0;
  for (auto& q : p) q = (q - Eigen::Vector2d(x0, 0.0)) / length;
  return p;
}
#else
;
#endif

/// The profile scaled to unit chord with the requested t and radii after scaling: rounding the
/// edges shortens the biconvex chord by a few per cent, so t and the radii are pre-scaled by
/// that length (two fixed-point passes make them exact to ~1e-6).
TDFLUTTER_INLINE std::vector<Eigen::Vector2d> half_profile(const airfoil_section& s, int samples)
#if TDFLUTTER_DEFINITIONS
{
  double length = 1.0;
  auto scaled = s;
  auto p = half_profile_unscaled(scaled, samples, length);
  for (int pass = 0; pass < 3 && s.kind == airfoil_section::shape::biconvex; ++pass) {
    scaled.thickness = s.thickness * length;
    scaled.leading_edge_radius = s.leading_edge_radius * length;
    scaled.trailing_edge_radius = s.trailing_edge_radius * length;
    double next = 1.0;
    p = half_profile_unscaled(scaled, samples, next);
    if (std::abs(next - length) < 1e-12) break;
    length = next;
  }
  return p;
}
#else
;
#endif

TDFLUTTER_INLINE dense_contour contour(const airfoil_section& s, int samples)
#if TDFLUTTER_DEFINITIONS
{
  if (s.kind == airfoil_section::shape::coordinates) return {s.points->points, s.points->leading_edge};
  const auto half = half_profile(s, samples);
  const auto camber_line = [&](double x) { return 4.0 * s.camber * x * (1.0 - x); };
  const auto camber_slope = [&](double x) { return 4.0 * s.camber * (1.0 - 2.0 * x); };
  const auto surface = [&](const Eigen::Vector2d& xh, double side) {
    const double x = xh[0], h = side * xh[1];
    const double theta = std::atan(camber_slope(x));
    return Eigen::Vector2d(x - h * std::sin(theta), camber_line(x) + h * std::cos(theta));
  };
  dense_contour c;
  for (auto it = half.rbegin(); it != half.rend(); ++it) c.points.push_back(surface(*it, -1.0));  // TE → LE, lower
  c.leading_edge = static_cast<int>(c.points.size()) - 1;
  for (std::size_t k = 1; k < half.size(); ++k) c.points.push_back(surface(half[k], 1.0));        // LE → TE, upper
  return c;
}
#else
;
#endif

/// Cumulative arc length of a polyline.
TDFLUTTER_INLINE std::vector<double> arc_length(const std::vector<Eigen::Vector2d>& p)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + (p[k] - p[k - 1]).norm();
  return s;
}
#else
;
#endif

/// Point at arc length t along a polyline with cumulative lengths s.
TDFLUTTER_INLINE Eigen::Vector2d at_arc_length(const std::vector<Eigen::Vector2d>& p, const std::vector<double>& s, double t)
#if TDFLUTTER_DEFINITIONS
{
  const auto it = std::upper_bound(s.begin(), s.end(), t);
  const auto k = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(it - s.begin(), 1, static_cast<std::ptrdiff_t>(s.size()) - 1));
  const double w = (t - s[k - 1]) / std::max(s[k] - s[k - 1], 1e-300);
  return p[k - 1] + std::clamp(w, 0.0, 1.0) * (p[k] - p[k - 1]);
}
#else
;
#endif

/// The angle (radians, 0 = straight on) a polyline turns through at b on its way a → b → c.
TDFLUTTER_INLINE double turning_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
#if TDFLUTTER_DEFINITIONS
{
  const Eigen::Vector2d u = b - a, v = c - b;
  return std::abs(std::atan2(u[0] * v[1] - u[1] * v[0], u.dot(v)));
}
#else
;
#endif

/// The arc-length positions, along a contour with cumulative lengths `len`, that a curvature
/// weight c ∈ [0, 1) gives the parameters u ∈ [0, 1] of the side from node `from` to node `to`
/// (either direction): u = (1 − c) d/D + c A(d)/A(D), d the arc length from `from` and A the
/// integral of the turning rate averaged over a window of 2 % of the contour's length, so that a
/// sharp corner's turn (at an end of the side too) spreads over the nodes near it. Returns d(u)
/// by inverting that monotone map on the contour's nodes.
TDFLUTTER_INLINE std::vector<double> curvature_weighted_lengths(const std::vector<Eigen::Vector2d>& p,
                                                                const std::vector<double>& len, int from, int to,
                                                                const std::vector<double>& u, double c)
#if TDFLUTTER_DEFINITIONS
{
  const int step = to > from ? 1 : -1, n = std::abs(to - from) + 1;
  const int size = static_cast<int>(p.size());  // closed: p[0] = p[size − 1]
  const auto wrap = [&](int k) { return static_cast<std::size_t>(k < 0 ? k + size - 1 : k >= size ? k - size + 1 : k); };
  std::vector<double> d(static_cast<std::size_t>(n)), prefix(static_cast<std::size_t>(n) + 1, 0.0);
  for (int m = 0; m < n; ++m) {
    const int k = from + step * m;
    d[static_cast<std::size_t>(m)] = std::abs(len[static_cast<std::size_t>(k)] - len[static_cast<std::size_t>(from)]);
    prefix[static_cast<std::size_t>(m) + 1] =
        prefix[static_cast<std::size_t>(m)] + turning_angle(p[wrap(k - step)], p[wrap(k)], p[wrap(k + step)]);
  }
  // The turning rate averaged over the window (two pointers over the monotone d), integrated.
  const double half_window = 0.01 * len.back();
  std::vector<double> rate(static_cast<std::size_t>(n)), map(static_cast<std::size_t>(n), 0.0);
  for (int m = 0, lo = 0, hi = 0; m < n; ++m) {
    while (d[static_cast<std::size_t>(lo)] < d[static_cast<std::size_t>(m)] - half_window) ++lo;
    while (hi + 1 < n && d[static_cast<std::size_t>(hi) + 1] <= d[static_cast<std::size_t>(m)] + half_window) ++hi;
    rate[static_cast<std::size_t>(m)] = (prefix[static_cast<std::size_t>(hi) + 1] - prefix[static_cast<std::size_t>(lo)]) / (2.0 * half_window);
  }
  for (int m = 1; m < n; ++m) {
    const auto i = static_cast<std::size_t>(m);
    map[i] = map[i - 1] + 0.5 * (rate[i] + rate[i - 1]) * (d[i] - d[i - 1]);
  }
  const double total = d.back(), turned = map.back();
  const double weight = turned > 1e-12 ? c : 0.0;
  for (int m = 0; m < n; ++m) {
    const auto i = static_cast<std::size_t>(m);
    map[i] = (1.0 - weight) * d[i] / total + (weight > 0.0 ? weight * map[i] / turned : 0.0);
  }
  std::vector<double> out;
  out.reserve(u.size());
  for (const double v : u) {
    const auto it = std::lower_bound(map.begin(), map.end(), v);
    const auto m = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(it - map.begin(), 1, n - 1));
    const double w = (v - map[m - 1]) / std::max(map[m] - map[m - 1], 1e-300);
    out.push_back(d[m - 1] + std::clamp(w, 0.0, 1.0) * (d[m] - d[m - 1]));
  }
  return out;
}
#else
;
#endif

}  // namespace detail

/// Two-sided clustering on [0, 1]: u ↦ (1 − w)u + w(1 − cos πu)/2, fine at both ends for w → 1.
[[nodiscard]] TDFLUTTER_INLINE double cluster_both_ends(double u, double w)
#if TDFLUTTER_DEFINITIONS
{
  return (1.0 - w) * u + w * 0.5 * (1.0 - std::cos(std::numbers::pi * u));
}
#else
;
#endif

/// The section's surface as `points` nodes from the trailing edge along the lower surface to the
/// leading edge and back along the upper surface to the trailing edge (first = last = TE),
/// clustered towards both edges of each side by `clustering` ∈ [0, 1] and, with `curvature` c ∈
/// [0, 1), towards where the surface turns (detail::curvature_weighted_lengths; c = 0 is plain
/// arc length, the default). `points` must be odd so the leading edge is a node (index points/2).
[[nodiscard]] TDFLUTTER_INLINE std::vector<Eigen::Vector2d> surface_points(const airfoil_section& s, int points,
                                                                           double clustering = 0.9, double curvature = 0.0)
#if TDFLUTTER_DEFINITIONS
{
  s.validate();
  if (points < 9 || points % 2 == 0)
    throw invalid_input("surface_points: need an odd number of points >= 9, got " + std::to_string(points));
  const auto c = detail::contour(s, 4000);
  const auto len = detail::arc_length(c.points);
  const double s_le = len[static_cast<std::size_t>(c.leading_edge)], s_total = len.back();
  const int half = points / 2;
  // Nodes closer to the trailing-edge tip than a fifth of its radius would sit on the part of the
  // cap that faces downstream, where the C-grid's η-lines (vertical there) run along the wall and
  // fold its first cells (the flat plate at 797 × 22): the spacing at the tip is kept at least
  // that, a limit coarser grids never reach (199 × 22 starts at 0.8 r, 597 × 22 at 0.22 r).
  const double tip_spacing = 0.2 * s.trailing_edge_radius;
  if (!(curvature >= 0.0 && curvature < 1.0))
    throw invalid_input("surface_points: grid.curvature_clustering = " + std::to_string(curvature) + " must be in [0, 1)");
  std::vector<Eigen::Vector2d> out(static_cast<std::size_t>(points));
  std::vector<double> lower_at, upper_at;  // curvature-weighted arc lengths of each side's nodes
  if (curvature > 0.0) {
    std::vector<double> us;
    for (int k = 0; k <= half; ++k) us.push_back(cluster_both_ends(static_cast<double>(k) / half, clustering));
    lower_at = detail::curvature_weighted_lengths(c.points, len, 0, c.leading_edge, us, curvature);
    upper_at = detail::curvature_weighted_lengths(c.points, len, static_cast<int>(c.points.size()) - 1, c.leading_edge, us, curvature);
  }
  for (int k = 0; k <= half; ++k) {
    const double u = cluster_both_ends(static_cast<double>(k) / half, clustering);
    // (The tests compare u, not u × length, so that an unclamped node's arc length is the same
    // single product as before and rounds, FMA-contracted, exactly as before.)
    const double floor = k * tip_spacing;
    double lower = u < floor / s_le ? std::min(floor, s_le) : u * s_le;
    double upper = u < floor / (s_total - s_le) ? s_total - std::min(floor, s_total - s_le) : s_total - u * (s_total - s_le);
    if (curvature > 0.0) {  // the same floor on the weighted arc lengths
      lower = std::max(lower_at[static_cast<std::size_t>(k)], std::min(floor, s_le));
      upper = s_total - std::max(upper_at[static_cast<std::size_t>(k)], std::min(floor, s_total - s_le));
    }
    out[static_cast<std::size_t>(k)] = detail::at_arc_length(c.points, len, lower);
    out[static_cast<std::size_t>(points - 1 - k)] = detail::at_arc_length(c.points, len, upper);
  }
  out.front() = out.back() = c.points.front();
  out[static_cast<std::size_t>(half)] = c.points[static_cast<std::size_t>(c.leading_edge)];
  return out;
}
#else
;
#endif

}  // namespace tdflutter::grid
