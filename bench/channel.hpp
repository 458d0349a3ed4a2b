#pragma once
// bench/channel.hpp — the benchmarks' deforming channel: one solver whose every step is the full
// unsteady step of a pitching blade's grid (bench_step times it, count_step counts it).
#include <numbers>

#include <tdflutter/tdflutter.hpp>

namespace bench {

using namespace tdflutter;
using state = conserved<2>;

/// A cascade-passage-like channel, 1 chord long and 0.311 high, whose interior deforms as a
/// pitching blade's grid would: the full unsteady step (grid motion, metrics, GCL, residual with
/// dissipation, both sweeps, boundary conditions).
struct deforming_channel {
  Eigen::Vector2d operator()(double x0, double y0, double tau) const {
    const double b = std::sin(std::numbers::pi * x0) * std::sin(std::numbers::pi * y0 / 0.311);
    return {x0 - 0.003 * b * std::sin(tau), y0 + 0.01 * b * std::sin(tau)};
  }
};

inline auto channel_conditions(const state& inflow) {
  return bc::bc_set{bc::supersonic_inflow<state>(inflow, {{bc::side::i_min}}), bc::supersonic_outflow({{bc::side::i_max}}),
                    bc::slip_wall({{bc::side::j_min}, {bc::side::j_max}})};
}

/// The channel of ni × nj nodes at M = 2.61, initialized to its inflow, advanced by Sweep.
template <class Sweep>
auto make_channel_solver(int ni, int nj) {
  const ideal_gas gas{1.4};
  const state inflow = to_conserved(inlet_state(2.61, 0.0, gas), gas);
  using moving = motion::prescribed<deforming_channel>;
  using conditions = decltype(channel_conditions(inflow));
  euler_solver<flux::euler<2>, adi::beam_warming<Sweep>, conditions, moving> solver(
      grid::rectangle(ni, nj, 0.0, 1.0, 0.0, 0.311), flux::euler<2>{gas}, channel_conditions(inflow), {},
      moving{deforming_channel{}});
  solver.initialize(inflow);
  return solver;
}

}  // namespace bench
