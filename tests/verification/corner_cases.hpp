#pragma once
// Shared set-up of the compression/expansion corner verification runs.
#include <numbers>

#include <tdflutter/analysis/corner_flow.hpp>
#include <tdflutter/tdflutter.hpp>

namespace verification {

using namespace tdflutter;
using state = conserved<2>;
inline constexpr double degree = std::numbers::pi / 180.0;

inline auto corner_conditions(const state& inflow) {
  return bc::bc_set{bc::supersonic_inflow<state>(inflow, {{bc::side::i_min}}),
                    bc::prescribed_state<state>(inflow, {{bc::side::j_max}}),
                    bc::supersonic_outflow({{bc::side::i_max}}), bc::slip_wall({{bc::side::j_min}})};
}
using corner_conditions_type = decltype(corner_conditions(state{}));

template <class Sweep>
using corner_solver = euler_solver<flux::euler<2>, adi::beam_warming<Sweep>, corner_conditions_type>;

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
  corner_solver<Sweep> solver(grid::corner(ni, nj, geometry), flux::euler<2>{gas}, corner_conditions(inflow));
  solver.initialize(inflow);
  const auto convergence = solver.converge(20000, 10.5);
  return {std::move(solver), convergence};
}

}  // namespace verification
