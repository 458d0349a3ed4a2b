#pragma once
/// \file section_file.hpp  Blade sections from coordinate files, and any section back to one.
///
/// Read: plain `x y` text in the formats design systems and airfoil databases write —
///  - Selig: an optional name line, then one loop of points round the section (either way);
///  - Lednicer: a name line, the point counts of the two surfaces ("61. 61."), a blank line,
///    the upper surface leading → trailing edge, a blank line, the lower surface likewise;
///  - CSV or whitespace columns with an optional header line ("x,y"); `#` starts a comment.
/// The points are made into the contour airfoil.hpp builds grids from:
///  1. the trailing edge is the first point if the loop is closed (last = first), else the
///     midpoint of the first and last points; the leading edge is the point farthest from it;
///  2. moved, turned and scaled so the leading edge is (0, 0) and the trailing edge (1, 0), and
///     ordered trailing edge → lower surface → leading edge → upper surface (negative area);
///  3. a blunt trailing edge (first ≠ last, gap ≤ 2 % of the chord) is closed by a thickness
///     ramp: each surface point moves by −x·(its surface's end − (1, 0)), so both surfaces end
///     at (1, 0), the leading edge stays and the thickness changes by at most half the gap;
///  4. a cubic spline through the points (parametric_spline.hpp), broken at the trailing edge
///     and at a sharp leading edge (the points turn there by more than 90°), sampled 16 times
///     per interval; a round leading edge is then refined to the spline's farthest point from
///     the trailing edge and the contour normalized again.
/// Bad files are refused with file:line and what is wrong: no or too few points, text or NaN
/// where a number belongs, not two columns, doubled points, a loop that is not closed (gap
/// > 2 %), no area, x going back along a surface (points out of order), a self-intersecting
/// contour, Lednicer counts that do not match.
///
/// Write: `write_section_file` puts any section (built-in or read) out as a Selig file of its
/// dense contour at full precision, which reads back to the same grid (tests/grid).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/grid/parametric_spline.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <numeric>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/grid/airfoil.hpp"
#include "tdflutter/grid/section_contour.hpp"

namespace tdflutter::grid {

/// What the reader accepts; the defaults are the documented ones.
struct section_file_options {
  double closable_gap = 0.02;      ///< a larger trailing-edge gap (/ chord) is "not closed"
  double sharp_turn_deg = 90.0;    ///< a larger turn of the points at an edge makes it sharp
  double reversal = 0.005;         ///< x may go back this much (/ chord) along a surface (round caps)
  int samples_per_interval = 16;   ///< spline samples per interval of the file's points
};

namespace detail {

/// A point of the file and the line it is on.
struct file_point {
  Eigen::Vector2d p;
  int line = 0;
};

[[noreturn]] inline void section_error(const std::string& file, int line, const std::string& what) {
  throw invalid_input(file + ":" + std::to_string(line) + ": " + what);
}

TDFLUTTER_INLINE std::string format_point(const Eigen::Vector2d& p)
#if TDFLUTTER_DEFINITIONS
{
  char b[64];
  std::snprintf(b, sizeof b, "(%.6g, %.6g)", p[0], p[1]);
  return b;
}
#else
;
#endif

/// The numbers of a line split at blanks, commas, semicolons and tabs; `numeric` false (and no
/// numbers) when its first field is not a number, so a name or a header line can be told apart.
struct parsed_line {
  std::vector<double> numbers;
  bool numeric = false;
  bool blank = false;
};

TDFLUTTER_INLINE parsed_line parse_section_line(const std::string& file, int line_no, std::string_view line)
#if TDFLUTTER_DEFINITIONS
{
  parsed_line out;
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  std::vector<std::string_view> fields;
  std::size_t k = 0;
  const auto separator = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; };
  while (k < line.size()) {
    while (k < line.size() && separator(line[k])) ++k;
    const std::size_t start = k;
    while (k < line.size() && !separator(line[k])) ++k;
    if (k > start) fields.push_back(line.substr(start, k - start));
  }
  out.blank = fields.empty();
  for (std::size_t f = 0; f < fields.size(); ++f) {
    std::string_view field = fields[f];
    if (!field.empty() && field.front() == '+') field.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    const bool whole = ec == std::errc() && end == field.data() + field.size();
    if (f == 0 && !whole) return out;  // a name or header line
    // (appended, not "'" + string: GCC 12 warns falsely about that concatenation, -Wrestrict)
    if (!whole) section_error(file, line_no, std::string("'").append(fields[f]).append("' is not a number"));
    if (!std::isfinite(v)) section_error(file, line_no, std::string("'").append(fields[f]).append("' is not a finite number"));
    out.numbers.push_back(v);
  }
  out.numeric = !out.blank;
  return out;
}
#else
;
#endif

/// The file's points in file order as one loop round the section (Lednicer's two surfaces
/// joined: upper reversed, then lower).
TDFLUTTER_INLINE std::vector<file_point> read_section_points(const std::string& file, std::istream& in)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<file_point> points;
  std::string text;
  int line_no = 0;
  bool lednicer = false;
  double counts[2] = {0.0, 0.0};
  int counts_line = 0;
  while (std::getline(in, text)) {
    ++line_no;
    const auto l = parse_section_line(file, line_no, text);
    if (l.blank) continue;
    if (!l.numeric) {
      if (!points.empty() || lednicer)
        section_error(file, line_no, "text where a point (x y) belongs: '" + text.substr(0, 40) + "'");
      continue;  // name or header
    }
    if (l.numbers.size() != 2)
      section_error(file, line_no, "expected two numbers (x y), found " + std::to_string(l.numbers.size()));
    const Eigen::Vector2d p(l.numbers[0], l.numbers[1]);
    // Lednicer's count line: two whole numbers >= 2 as the first numeric line.
    if (points.empty() && !lednicer && p[0] >= 2.0 && p[1] >= 2.0 && p[0] == std::floor(p[0]) && p[1] == std::floor(p[1])) {
      lednicer = true;
      counts[0] = p[0];
      counts[1] = p[1];
      counts_line = line_no;
      continue;
    }
    points.push_back({p, line_no});
  }
  if (points.empty()) section_error(file, std::max(line_no, 1), "no points (x y) in the file");
  if (!lednicer) return points;
  if (counts[0] + counts[1] != static_cast<double>(points.size())) {
    char b[160];
    std::snprintf(b, sizeof b, "Lednicer counts %.0f + %.0f but %zu points follow", counts[0], counts[1], points.size());
    section_error(file, counts_line, b);
  }
  const auto n_upper = static_cast<std::size_t>(counts[0]);
  std::vector<file_point> loop(points.rend() - static_cast<std::ptrdiff_t>(n_upper), points.rend());  // upper, TE → LE
  std::size_t first_lower = n_upper;
  if ((points[first_lower].p - points.front().p).norm() == 0.0) ++first_lower;  // both surfaces start at the LE
  loop.insert(loop.end(), points.begin() + static_cast<std::ptrdiff_t>(first_lower), points.end());
  return loop;
}
#else
;
#endif

/// Turning angle of a polyline at b (degrees, 0 = straight on).
TDFLUTTER_INLINE double turn_deg(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
#if TDFLUTTER_DEFINITIONS
{
  return turning_angle(a, b, c) * 180.0 / std::numbers::pi;
}
#else
;
#endif

/// Radius of the circle through three points (∞ when they are in line).
TDFLUTTER_INLINE double three_point_radius(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
#if TDFLUTTER_DEFINITIONS
{
  const double area2 = std::abs((b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0]);
  return area2 > 0.0 ? (a - b).norm() * (b - c).norm() * (c - a).norm() / (2.0 * area2) : INFINITY;
}
#else
;
#endif

/// Points mapped so that `le` goes to (0, 0) and `te` to (1, 0).
TDFLUTTER_INLINE void normalize_chord(std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& le, const Eigen::Vector2d& te)
#if TDFLUTTER_DEFINITIONS
{
  const Eigen::Vector2d d = te - le;
  const double c = d.norm(), cs = d[0] / c, sn = d[1] / c;
  for (auto& q : p) {
    const Eigen::Vector2d r = q - le;
    q = Eigen::Vector2d(cs * r[0] + sn * r[1], -sn * r[0] + cs * r[1]) / c;
  }
}
#else
;
#endif

/// Two closed-polygon edges (a, b), (c, d) cross (touching ends of neighbours excluded by the caller).
TDFLUTTER_INLINE bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                     const Eigen::Vector2d& d)
#if TDFLUTTER_DEFINITIONS
{
  const auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0;
}
#else
;
#endif

/// The first pair of crossing edges of the closed polygon, by a sweep over x (each edge is
/// compared only with the edges whose x-range overlaps it); {-1, -1} if none.
TDFLUTTER_INLINE std::pair<int, int> first_crossing(const std::vector<Eigen::Vector2d>& p)
#if TDFLUTTER_DEFINITIONS
{
  const int n = static_cast<int>(p.size());  // edges k → k+1 (mod n)
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  const auto lo = [&](int k) { return std::min(p[static_cast<std::size_t>(k)][0], p[static_cast<std::size_t>((k + 1) % n)][0]); };
  const auto hi = [&](int k) { return std::max(p[static_cast<std::size_t>(k)][0], p[static_cast<std::size_t>((k + 1) % n)][0]); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lo(a) < lo(b); });
  std::vector<int> active;
  for (const int e : order) {
    std::erase_if(active, [&](int a) { return hi(a) < lo(e); });
    for (const int a : active) {
      if (std::abs(a - e) <= 1 || std::abs(a - e) == n - 1) continue;  // neighbours share a point
      if (segments_cross(p[static_cast<std::size_t>(a)], p[static_cast<std::size_t>((a + 1) % n)], p[static_cast<std::size_t>(e)],
                         p[static_cast<std::size_t>((e + 1) % n)]))
        return {std::min(a, e), std::max(a, e)};
    }
    active.push_back(e);
  }
  return {-1, -1};
}
#else
;
#endif

TDFLUTTER_INLINE std::uint64_t fnv1a(const std::vector<Eigen::Vector2d>& p)
#if TDFLUTTER_DEFINITIONS
{
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& q : p)
    for (int c = 0; c < 2; ++c) {
      const auto* b = reinterpret_cast<const unsigned char*>(&q[c]);
      for (std::size_t k = 0; k < sizeof(double); ++k) h = (h ^ b[k]) * 1099511628211ull;
    }
  return h;
}
#else
;
#endif

/// Largest upper − lower over the chord, on 400 stations (each surface interpolated linearly).
TDFLUTTER_INLINE double contour_thickness(const std::vector<Eigen::Vector2d>& p, int le)
#if TDFLUTTER_DEFINITIONS
{
  const auto y_at = [&](int first, int last, double x) {  // first → last walks one surface
    const int step = last > first ? 1 : -1;
    for (int k = first; k != last; k += step) {
      const auto& a = p[static_cast<std::size_t>(k)];
      const auto& b = p[static_cast<std::size_t>(k + step)];
      if ((a[0] - x) * (b[0] - x) <= 0.0 && a[0] != b[0]) return a[1] + (x - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
    }
    return 0.0;
  };
  const int last = static_cast<int>(p.size()) - 1;
  double t = 0.0;
  for (int s = 1; s < 400; ++s) {
    const double x = s / 400.0;
    t = std::max(t, y_at(le, last, x) - y_at(le, 0, x));
  }
  return t;
}
#else
;
#endif

}  // namespace detail

/// The section of a coordinate file's points, or invalid_input with "file:line: what is wrong".
/// `file` names the source in messages.
[[nodiscard]] TDFLUTTER_INLINE section_contour section_from_points(const std::string& file, std::vector<detail::file_point> raw,
                                                                   const section_file_options& o = {})
#if TDFLUTTER_DEFINITIONS
{
  using detail::section_error;
  const int last_line = raw.empty() ? 1 : raw.back().line;
  if (raw.size() < 10)
    section_error(file, last_line, "too few points: " + std::to_string(raw.size()) + " (a section needs at least 10)");
  // Doubled points (a closing point equal to the first is the closed loop's trailing edge).
  double extent = 0.0;
  for (const auto& q : raw) extent = std::max(extent, (q.p - raw.front().p).norm());
  if (!(std::isfinite(extent) && extent > 1e-200 && extent < 1e200))
    section_error(file, raw.front().line, "the points span no usable size (" + std::to_string(extent) + ")");
  const double same = 1e-12 * extent;
  bool closed = false;
  if ((raw.back().p - raw.front().p).norm() <= same) {
    closed = true;
    raw.pop_back();
  }
  for (std::size_t k = 1; k < raw.size(); ++k)
    if ((raw[k].p - raw[k - 1].p).norm() <= same)
      section_error(file, raw[k].line, "doubled point " + detail::format_point(raw[k].p) + " (the same as line " +
                                           std::to_string(raw[k - 1].line) + ")");
  // Trailing edge, leading edge, the gap.
  const Eigen::Vector2d te = closed ? raw.front().p : Eigen::Vector2d(0.5 * (raw.front().p + raw.back().p));
  std::size_t le = 0;
  for (std::size_t k = 0; k < raw.size(); ++k)
    if ((raw[k].p - te).norm() > (raw[le].p - te).norm()) le = k;
  const double chord = (raw[le].p - te).norm();
  const double gap = closed ? 0.0 : (raw.back().p - raw.front().p).norm() / chord;
  if (gap > o.closable_gap) {
    char b[160];
    std::snprintf(b, sizeof b, "not closed: the first point (line %d) and the last are %.4g chords apart; a blunt trailing edge of up to %.3g is closed (section_file.hpp)",
                  raw.front().line, gap, o.closable_gap);
    section_error(file, raw.back().line, b);
  }
  if (le == 0 || le + 1 == raw.size())
    section_error(file, raw[le].line, "the point farthest from the trailing edge is an end of the loop: not a section");
  // Normalize; order TE → lower → LE → upper → TE; close.
  std::vector<Eigen::Vector2d> p(raw.size());
  std::vector<int> line(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) {
    p[k] = raw[k].p;
    line[k] = raw[k].line;
  }
  detail::normalize_chord(p, raw[le].p, te);
  double area2 = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& a = p[k];
    const auto& b = p[(k + 1) % p.size()];
    area2 += a[0] * b[1] - b[0] * a[1];
  }
  if (!(std::abs(area2) > 1e-10)) section_error(file, raw[le].line, "the points enclose no area (a section needs a thickness)");
  if (area2 > 0.0) {  // upper surface first: reverse (a closed loop keeps its trailing edge first)
    const std::ptrdiff_t from = closed ? 1 : 0;
    std::reverse(p.begin() + from, p.end());
    std::reverse(line.begin() + from, line.end());
    le = closed ? p.size() - le : p.size() - 1 - le;
  }
  if (!closed) {  // the thickness ramp: both ends move onto (1, 0), the leading edge stays
    const Eigen::Vector2d te_point(1.0, 0.0);
    const Eigen::Vector2d lower_end = p.front() - te_point, upper_end = p.back() - te_point;
    const double lower_x = p.front()[0], upper_x = p.back()[0];
    for (std::size_t k = 0; k < p.size(); ++k)
      p[k] -= k <= le ? Eigen::Vector2d(p[k][0] / lower_x * lower_end) : Eigen::Vector2d(p[k][0] / upper_x * upper_end);
    p.front() = p.back() = te_point;
  } else {
    p.push_back(p.front());
    line.push_back(line.front());
  }
  // Order along each surface, then no crossing.
  for (int side = 0; side < 2; ++side) {
    double furthest = 0.0;
    const std::size_t first = le, last = side == 0 ? 0 : p.size() - 1;
    for (std::size_t k = first;; k = side == 0 ? k - 1 : k + 1) {
      if (p[k][0] < furthest - o.reversal) {
        char b[200];
        std::snprintf(b, sizeof b, "x goes back along the %s surface, from %.6g to %.6g of the chord: points out of order",
                      side == 0 ? "lower" : "upper", furthest, p[k][0]);
        section_error(file, line[k], b);
      }
      furthest = std::max(furthest, p[k][0]);
      if (k == last) break;
    }
  }
  {
    std::vector<Eigen::Vector2d> polygon(p.begin(), p.end() - 1);
    const auto [a, b] = detail::first_crossing(polygon);
    if (a >= 0)
      section_error(file, line[static_cast<std::size_t>(b)],
                    "the contour crosses itself: the segment from line " + std::to_string(line[static_cast<std::size_t>(a)]) +
                        " crosses the one from line " + std::to_string(line[static_cast<std::size_t>(b)]));
  }
  // The spline, broken at the trailing edge (the ends) and at a sharp leading edge.
  section_contour c;
  c.source = file;
  c.trailing_edge_gap = gap;
  c.sharp_leading_edge = detail::turn_deg(p[le - 1], p[le], p[le + 1]) > o.sharp_turn_deg;
  c.sharp_trailing_edge = !closed || detail::turn_deg(p[p.size() - 2], p[0], p[1]) > o.sharp_turn_deg;
  const int sub = o.samples_per_interval;
  if (c.sharp_leading_edge) {
    c.points = parametric_spline({p.begin(), p.begin() + static_cast<std::ptrdiff_t>(le) + 1}).sample(sub);
    c.leading_edge = static_cast<int>(c.points.size()) - 1;
    const auto upper = parametric_spline({p.begin() + static_cast<std::ptrdiff_t>(le), p.end()}).sample(sub);
    c.points.insert(c.points.end(), upper.begin() + 1, upper.end());
  } else {
    c.points = parametric_spline(p).sample(sub);
    std::size_t best = le * static_cast<std::size_t>(sub);
    for (std::size_t k = 0; k < c.points.size(); ++k)
      if ((c.points[k] - c.points.front()).norm() > (c.points[best] - c.points.front()).norm()) best = k;
    c.leading_edge = static_cast<int>(best);
    detail::normalize_chord(c.points, c.points[best], Eigen::Vector2d(c.points.front()));
  }
  c.points.front() = c.points.back() = Eigen::Vector2d(1.0, 0.0);
  c.points[static_cast<std::size_t>(c.leading_edge)] = Eigen::Vector2d(0.0, 0.0);
  const auto& q = c.points;
  const std::size_t l = static_cast<std::size_t>(c.leading_edge), n = q.size();
  // (A straight run through an edge — a flat base drawn with its midpoint as the trailing edge —
  // has no finite radius: it counts as 0, so the grid's trailing-edge spacing floor stays off.)
  const auto finite_or_zero = [](double r) { return std::isfinite(r) ? r : 0.0; };
  c.leading_edge_radius = c.sharp_leading_edge ? 0.0 : finite_or_zero(detail::three_point_radius(q[l - sub], q[l], q[l + sub]));
  c.trailing_edge_radius = c.sharp_trailing_edge ? 0.0 : finite_or_zero(detail::three_point_radius(q[n - 1 - sub], q[0], q[sub]));
  c.thickness = detail::contour_thickness(c.points, c.leading_edge);
  c.fingerprint = detail::fnv1a(c.points);
  return c;
}
#else
;
#endif

/// The section in a coordinate file (formats above); invalid_input names file:line and the fault.
[[nodiscard]] TDFLUTTER_INLINE section_contour read_section_file(const std::filesystem::path& path,
                                                                 const section_file_options& o = {})
#if TDFLUTTER_DEFINITIONS
{
  std::ifstream in(path);
  if (!in) throw invalid_input(path.string() + ": cannot open the section file");
  return section_from_points(path.string(), detail::read_section_points(path.string(), in), o);
}
#else
;
#endif

/// The section of a coordinate file as an airfoil_section (geometry.section = "coordinates").
[[nodiscard]] TDFLUTTER_INLINE airfoil_section section_of_file(const std::filesystem::path& path,
                                                               const section_file_options& o = {})
#if TDFLUTTER_DEFINITIONS
{
  return airfoil_section::from_points(std::make_shared<const section_contour>(read_section_file(path, o)));
}
#else
;
#endif

/// Any section as a Selig file: a name line, then the dense contour the grid is built from,
/// trailing edge → upper surface → leading edge → lower surface → trailing edge, 17 digits.
TDFLUTTER_INLINE void write_section_file(const std::filesystem::path& path, const airfoil_section& s, const std::string& name)
#if TDFLUTTER_DEFINITIONS
{
  s.validate();
  const auto c = detail::contour(s, 4000);
  std::ofstream out(path);
  if (!out) throw invalid_input(path.string() + ": cannot write the section file");
  out << name << '\n';
  char b[64];
  for (auto it = c.points.rbegin(); it != c.points.rend(); ++it) {
    std::snprintf(b, sizeof b, "%.17g %.17g\n", (*it)[0], (*it)[1]);
    out << b;
  }
  if (!out) throw invalid_input(path.string() + ": writing the section file failed");
}
#else
;
#endif

}  // namespace tdflutter::grid
