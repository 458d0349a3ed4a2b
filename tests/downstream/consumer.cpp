// A downstream program: a uniform supersonic flow on a small rectangle must stay uniform.
#include <cstdio>
#include <tdflutter/tdflutter.hpp>

int main() {
  using namespace tdflutter;
  using state = conserved<2>;
  const ideal_gas gas{1.4};
  const state inflow = to_conserved(inlet_state(2.0, 0.0, gas), gas);
  bc::bc_set conditions{bc::supersonic_inflow<state>(inflow, {{bc::side::i_min}}),
                        bc::supersonic_outflow({{bc::side::i_max}, {bc::side::j_min}, {bc::side::j_max}})};
  euler_solver<flux::euler<2>, adi::beam_warming<>, decltype(conditions)> solver(grid::rectangle(11, 6, 0, 1, 0, 0.5),
                                                                               flux::euler<2>{gas}, conditions);
  solver.initialize(inflow);
  for (int n = 0; n < 5; ++n) solver.iterate();
  const double error = (solver.state()(5, 3) - inflow).cwiseAbs().maxCoeff();
  std::printf("tdflutter %d.%d.%d consumer: uniform-flow error %.3g\n", version_major, version_minor, version_patch, error);
  return error < 1e-12 ? 0 : 1;
}
