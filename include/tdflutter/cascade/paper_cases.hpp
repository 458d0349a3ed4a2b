#pragma once
/// \file paper_cases.hpp  The three cascades of NASA TM-105625 ("Results and Discussion").

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/grid/airfoil.hpp"

#include <numbers>
#include <string>

#include "tdflutter/bc/wall_closure.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/grid/c_grid.hpp"

namespace tdflutter::cascade {

/// Geometry and inflow of one of the paper's cascades (x axial, y tangential, chord 1).
struct cascade_case {
  std::string name;
  grid::airfoil_section section;
  grid::c_grid_options grid;   ///< gap, stagger and grid size live here
  double inlet_mach = 2.61;    ///< M₁
  double inlet_angle_deg = 28.0;  ///< β, from the axial direction
  int blades = 44;             ///< N of the blade row
  double chord_inches = 0.0;   ///< the paper's dimensional chord (metadata only)
  bc::wall_closure wall = bc::wall_closure::normal_momentum;  ///< the blades' slip-wall closure (flow.wall)
  [[nodiscard]] double incidence_deg() const { return inlet_angle_deg - grid.stagger_deg; }  ///< α₀ = β − θ
};

/// Flat plate: t/c = 0.005 with rounded edges, θ = 28°, g/c = 0.311, M₁ = 2.61, β = 28° (α₀ = 0),
/// derived from the SSTF rotor (44 blades); 199 × 22 grid.
[[nodiscard]] TDFLUTTER_INLINE cascade_case flat_plate_case()
#if TDFLUTTER_DEFINITIONS
{
  cascade_case c;
  c.name = "flat plate";
  c.section = grid::airfoil_section::flat_plate(0.005);
  return c;
}
#else
;
#endif

/// SSTF rotor mid-span section, *representative*: 5 % biconvex with round edges (the real
/// coordinates, NASA TM-88908, are not available here), θ = 28°, g/c = 0.311, β = 36° (α₀ = 8°),
/// 44 blades, chord 4.065 in. The paper does not state the rotor's M₁; 2.61, the flat plate's
/// (which was derived from the rotor), is the default.
[[nodiscard]] TDFLUTTER_INLINE cascade_case sstf_rotor_case()
#if TDFLUTTER_DEFINITIONS
{
  cascade_case c;
  c.name = "SSTF rotor (representative section)";
  c.section = grid::airfoil_section::biconvex(0.05, 0.0, 0.002, 0.001);
  c.inlet_angle_deg = 36.0;
  c.chord_inches = 4.065;
  return c;
}
#else
;
#endif

/// SSTF stator mid-span section, *representative* like the rotor's: θ = 11.7°, g/c = 0.295,
/// M₁ = 2.72, β = 23.3° (α₀ = 11.6°), 52 blades, chord 3.49 in; 225 × 22 grid.
[[nodiscard]] TDFLUTTER_INLINE cascade_case sstf_stator_case()
#if TDFLUTTER_DEFINITIONS
{
  cascade_case c;
  c.name = "SSTF stator (representative section)";
  c.section = grid::airfoil_section::biconvex(0.05, 0.0, 0.002, 0.001);
  c.grid.ni = 225;
  c.grid.gap = 0.295;
  c.grid.stagger_deg = 11.7;
  c.inlet_mach = 2.72;
  c.inlet_angle_deg = 23.3;
  c.blades = 52;
  c.chord_inches = 3.49;
  return c;
}
#else
;
#endif

}  // namespace tdflutter::cascade
