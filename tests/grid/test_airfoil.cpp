// Blade sections: chord, thickness, edge radii, camber; bad parameters.
#include <gtest/gtest.h>

#include <tdflutter/grid/airfoil.hpp>

namespace {

using namespace tdflutter;
using grid::airfoil_section;

/// Radius of the circle through three points.
double circle_radius(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double ab = (a - b).norm(), bc = (b - c).norm(), ca = (c - a).norm();
  const double area2 = std::abs((b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0]);
  return ab * bc * ca / (2.0 * area2);
}

TEST(airfoil, flat_plate_has_unit_chord_constant_thickness_and_round_edges) {
  const auto p = grid::surface_points(airfoil_section::flat_plate(0.005), 801, 0.95);
  ASSERT_EQ(p.size(), 801u);
  EXPECT_EQ(p.front(), p.back());
  EXPECT_NEAR(p.front()[0], 1.0, 1e-12);
  EXPECT_NEAR(p[400][0], 0.0, 1e-12);
  EXPECT_NEAR(p[400][1], 0.0, 1e-12);
  double max_y = 0.0;
  for (const auto& q : p) max_y = std::max(max_y, std::abs(q[1]));
  EXPECT_NEAR(max_y, 0.0025, 1e-9);
  EXPECT_NEAR(p[200][1], -0.0025, 1e-12);  // mid-chord of the lower surface is flat
  EXPECT_NEAR(circle_radius(p[399], p[400], p[401]), 0.0025, 0.0025 * 0.05);
}

TEST(airfoil, rounded_biconvex_has_the_requested_thickness_radii_and_camber) {
  // Uncambered: the chord is exactly 0 … 1 (with camber the nose reaches a few 1e-6 upstream).
  for (const auto& q : grid::surface_points(airfoil_section::biconvex(0.05, 0.0, 0.002, 0.001), 801)) {
    EXPECT_GE(q[0], -1e-12);
    EXPECT_LE(q[0], 1.0 + 1e-12);
  }
  const auto s = airfoil_section::biconvex(0.05, 0.02, 0.002, 0.001);
  const auto p = grid::surface_points(s, 1601, 0.95);
  double x_min = 1.0, x_max = 0.0;
  for (const auto& q : p) {
    x_min = std::min(x_min, q[0]);
    x_max = std::max(x_max, q[0]);
  }
  EXPECT_NEAR(x_min, 0.0, 1e-4);
  EXPECT_NEAR(x_max, 1.0, 1e-4);
  // Upper minus lower and their mean at mid-chord: thickness and camber (the rescaling to unit
  // chord after rounding the edges changes t by a few parts in a thousand).
  const auto at_x = [&](int first, int last, double x) {
    for (int k = first; k < last; ++k)
      if ((p[k][0] - x) * (p[k + 1][0] - x) <= 0.0) {
        const double w = (x - p[k][0]) / (p[k + 1][0] - p[k][0]);
        return p[k][1] + w * (p[k + 1][1] - p[k][1]);
      }
    return 0.0;
  };
  const double lower = at_x(0, 800, 0.5), upper = at_x(800, 1600, 0.5);
  EXPECT_NEAR(upper - lower, 0.05, 0.05 * 0.01);
  EXPECT_NEAR(0.5 * (upper + lower), 0.02, 1e-4);
  EXPECT_NEAR(circle_radius(p[799], p[800], p[801]), 0.002, 0.002 * 0.1);
}

TEST(airfoil, rejects_bad_parameters) {
  EXPECT_THROW((void)grid::surface_points(airfoil_section::flat_plate(-0.01), 101), invalid_input);
  EXPECT_THROW((void)grid::surface_points(airfoil_section::flat_plate(0.005), 100), invalid_input);  // even
  EXPECT_THROW((void)grid::surface_points(airfoil_section::biconvex(0.05, 0.0, 0.06, 0.001), 101), invalid_input);
  EXPECT_THROW((void)grid::surface_points(airfoil_section::biconvex(0.05, 0.3, 0.002, 0.001), 101), invalid_input);
}

}  // namespace
