#pragma once
/// \file section_contour.hpp  A blade section given by points (read by section_file.hpp): the
///                            closed, unit-chord contour the grid is built from.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace tdflutter::grid {

/// A section as a dense closed polyline in its own frame — leading edge at (0, 0), trailing edge
/// at (1, 0) — running trailing edge → lower surface → leading edge → upper surface → trailing
/// edge (first = last point), as airfoil.hpp's built-in sections are. The points are a cubic
/// spline of the file's points sampled finely (section_file.hpp), so the grid's surface nodes
/// can be placed anywhere along it.
struct section_contour {
  std::vector<Eigen::Vector2d> points;
  int leading_edge = 0;                ///< index of the leading-edge point in `points`
  bool sharp_leading_edge = false;     ///< the file's points turn by more than a right angle there
  bool sharp_trailing_edge = false;    ///< likewise, or the trailing edge was closed (below)
  double leading_edge_radius = 0.0;    ///< of the spline's osculating circle there (0 if sharp)
  double trailing_edge_radius = 0.0;   ///< likewise
  double thickness = 0.0;              ///< largest upper − lower over the chord
  double trailing_edge_gap = 0.0;      ///< the blunt trailing edge's gap before closing (/ chord)
  std::string source;                  ///< the file it came from (for messages and case.toml)
  std::uint64_t fingerprint = 0;       ///< FNV-1a of the points, so cached runs tell sections apart
};

}  // namespace tdflutter::grid
