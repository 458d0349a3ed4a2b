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
/// dissipation, both sweeps, boundary conditions). Node (x₀, y₀) moves by (−0.003, 0.01)·b·sin τ
/// with the bump b = sin(πx₀) sin(πy₀/0.311). Like the cascade's weighted deformation (a weight
/// per node times the blade's pose), b is a weight computed once and the pose sin τ once per
/// step; evaluating the three sines at every node and step instead (motion::prescribed with the
/// same positions) was 17 % of the step, a cost no real motion pays.
class deforming_channel {
 public:
  static constexpr bool moves = true;

  void attach(const grid::curvilinear_grid& reference) {
    x0_ = reference.x();
    y0_ = reference.y();
    bump_ = (std::numbers::pi * x0_).sin() * (std::numbers::pi * y0_ / 0.311).sin();
  }
  void displace(grid::curvilinear_grid& g, double tau) const {
    const double pose = std::sin(tau);
    g.x() = x0_ - 0.003 * pose * bump_;
    g.y() = y0_ + 0.01 * pose * bump_;
  }

 private:
  Eigen::ArrayXXd x0_, y0_, bump_;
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
  using moving = deforming_channel;
  using conditions = decltype(channel_conditions(inflow));
  euler_solver<flux::euler<2>, adi::beam_warming<Sweep>, conditions, moving> solver(
      grid::rectangle(ni, nj, 0.0, 1.0, 0.0, 0.311), flux::euler<2>{gas}, channel_conditions(inflow), {},
      moving{});
  solver.initialize(inflow);
  return solver;
}

}  // namespace bench
