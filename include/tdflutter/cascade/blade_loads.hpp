#pragma once
/// \file blade_loads.hpp  Lift and moment of a blade from its wall pressure (paper eq. 3).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/grid/c_grid.hpp"

#include <Eigen/Core>

#include "tdflutter/core/rigid_pose.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::cascade {

/// Aerodynamic coefficients of one blade: forces per ½ρ₁V₁²c, moment per ½ρ₁V₁²c².
struct blade_loads {
  double cx = 0.0, cy = 0.0;  ///< force along x (axial) and y (tangential)
  double cl = 0.0;            ///< lift: force normal to the inlet flow direction, towards +90° from it
  double cm = 0.0;            ///< moment about the elastic axis, positive nose-up (clockwise in x–y)
  double cn = 0.0;            ///< force along the mean chord's normal n (core/rigid_pose.hpp): the
                              ///< lift that does work on a plunging section
  [[nodiscard]] section_load section() const { return {cn, cm}; }
};

/// Where and how a blade's loads are measured: p₁ and M₁ of the inlet (ρ₁ = a₁ = 1), the inlet
/// flow angle, the elastic axis, and the unit normal n of the mean chord.
struct load_reference {
  double p1 = 1.0 / 1.4;
  double mach = 2.61;
  double flow_angle_rad = 0.0;
  Eigen::Vector2d elastic_axis = Eigen::Vector2d::Zero();
  Eigen::Vector2d chord_normal = Eigen::Vector2d(0.0, 1.0);
};

/// Integrates p − p₁ over the airfoil nodes j = 0, trailing edge (lower) … trailing edge (upper),
/// by the trapezoidal rule on the polygon of wall nodes. The contour runs clockwise (lower surface
/// forward, upper aft), so the outward normal times length of a segment d = (dx, dy) is
/// (−dy, dx) and the force on the blade is −∮(p − p₁) n ds. Dimensionless as in the paper:
/// ρ₁ = 1, a₁ = 1, so ½ρ₁V₁² = M₁²/2 and the chord is 1.
template <class Pressure>
[[nodiscard]] blade_loads integrate_loads(const grid::curvilinear_grid& g, const grid::c_grid_layout& l, Pressure&& pressure,
                                          const load_reference& ref) {
  const double p1 = ref.p1, mach = ref.mach, flow_angle_rad = ref.flow_angle_rad;
  const Eigen::Vector2d& elastic_axis = ref.elastic_axis;
  blade_loads r;
  double fx = 0.0, fy = 0.0, mz = 0.0;  // force and counter-clockwise moment on the blade
  for (int i = l.trailing_edge_lower; i < l.trailing_edge_upper; ++i) {
    const Eigen::Vector2d a(g.x()(i, 0), g.y()(i, 0)), b(g.x()(i + 1, 0), g.y()(i + 1, 0));
    const double dp = 0.5 * (pressure(i, 0) + pressure(i + 1, 0)) - p1;
    const Eigen::Vector2d d = b - a;
    const Eigen::Vector2d force = -dp * Eigen::Vector2d(-d[1], d[0]);
    const Eigen::Vector2d arm = 0.5 * (a + b) - elastic_axis;
    fx += force[0];
    fy += force[1];
    mz += arm[0] * force[1] - arm[1] * force[0];
  }
  const double q = 0.5 * mach * mach;
  r.cx = fx / q;
  r.cy = fy / q;
  r.cl = (-std::sin(flow_angle_rad) * fx + std::cos(flow_angle_rad) * fy) / q;
  r.cm = -mz / q;
  r.cn = (ref.chord_normal[0] * fx + ref.chord_normal[1] * fy) / q;
  return r;
}

}  // namespace tdflutter::cascade
