#pragma once
// Shared set-up of the compression/expansion corner verification runs.
#include <numbers>

#include <tdflutter/analysis/corner_case.hpp>
#include <tdflutter/analysis/corner_flow.hpp>
#include <tdflutter/tdflutter.hpp>

namespace verification {

using namespace tdflutter;
using state = conserved<2>;
inline constexpr double degree = std::numbers::pi / 180.0;

using analysis::corner_solver;

/// Converged corner flow at Mach `mach`, wall turning by `turn_deg` (> 0 compression).
template <class Sweep>
struct corner_run {
  corner_solver<Sweep> solver;
  steady_convergence convergence;
};

template <class Sweep>
corner_run<Sweep> run_corner(double mach, double turn_deg, int ni, int nj) {
  const ideal_gas gas{1.4};
  grid::corner_geometry geometry;
  geometry.turn_rad = turn_deg * degree;
  const state inflow = to_conserved(inlet_state(mach, 0.0, gas), gas);
  corner_solver<Sweep> solver(grid::corner(ni, nj, geometry), flux::euler<2>{gas}, analysis::make_corner_conditions(inflow));
  solver.initialize(inflow);
  const auto convergence = solver.converge(20000, 10.5);
  return {std::move(solver), convergence};
}

}  // namespace verification
