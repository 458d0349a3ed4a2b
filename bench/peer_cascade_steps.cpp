// The flat-plate cascade passage in forced pitching (k_b = 1, σ = 180°, 2 passages of 199 × 22):
// how many time steps one cycle takes for tdflutter (implicit, Δτ from the cycle) and for an
// explicit scheme such as rhoCentralFoam at Courant 0.5 on the same cells, and tdflutter's
// measured wall time per cycle converged in the time step (one thread). Used by bench/peers/openfoam_wedge.sh.
//
// An explicit finite-volume step on a quadrilateral cell has Courant number
//   Co = Δt Σ_faces (|U·S_f| + c|S_f|) / (2V) = Δt (λ_ξ + λ_η) / V
// in this code's node metrics (λ = |U| + c|k| through the metric-weighted ξ and η faces), so the
// largest stable Δt at Co = 0.5 is 0.5 min V/(λ_ξ + λ_η), taken over the passage at the inlet
// state (behind the bow shocks |u| falls and c rises, so the wave speed stays close to it).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <numbers>

#include <tdflutter/tdflutter.hpp>
#include <tdflutter/cascade/forced_motion.hpp>

int main() {
  using namespace tdflutter;
  using state = conserved<2>;
  const auto c = cascade::flat_plate_case();
  const auto passage = cascade::make_passage_grid(grid::make_c_grid(c.section, c.grid), c.grid.gap);
  const ideal_gas gas{1.4};
  const flux::euler<2> flux{gas};
  const state inflow = to_conserved(inlet_state(c.inlet_mach, c.inlet_angle_deg * std::numbers::pi / 180.0, gas), gas);

  const auto& g = passage.grid;
  double smallest = std::numeric_limits<double>::infinity();
  for (int j = 1; j < g.nj() - 1; ++j)
    for (int i = 1; i < g.ni() - 1; ++i) {
      const double lambda = flux.spectral_radius(inflow, g.xi_face(i, j)) + flux.spectral_radius(inflow, g.eta_face(i, j));
      smallest = std::min(smallest, g.volume()(i, j) / lambda);
    }
  const double k_b = 1.0;
  const double omega = 2.0 * k_b * c.inlet_mach;  // τ units (issue 4's convention)
  const double period = 2.0 * std::numbers::pi / omega;
  const double explicit_dt = 0.5 * smallest;
  const long explicit_steps = static_cast<long>(std::ceil(period / explicit_dt));
  // tdflutter's cycle converged in Δτ: BDF2 with 3 sub-iterations at 200 steps per cycle (Im{c_m}
  // within 0.2 % of the Δτ → 0 limit, README "Convergence"); and the paper's Euler implicit at
  // the time domain's 400 steps (2 % off).
  const auto time_cycle = [&]<class Model>(Model, int steps, int subiterations) {
    adi::numerics numerics;
    numerics.subiterations = subiterations;
    auto forced = cascade::forced_motion(cascade::cascade_flow(c, passage), {180.0, k_b, 1.0, 0.0, 0.0, 0.3});
    forced.set_numerics(numerics);
    auto group = forced.template make_group<Model>();
    group.initialize(inflow);
    group.advance(period / steps);  // first step outside the clock (page faults, caches)
    const auto start = std::chrono::steady_clock::now();
    for (int n = 0; n < steps; ++n) group.advance(period / steps);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const double euler_seconds = time_cycle(cascade::paper_flow{}, 400, 1);
  const double bdf2_seconds = time_cycle(cascade::bdf2_flow{}, 200, 3);

  const long unknowns = 2L * 199 * 22;
  std::printf("cycle period %.5f (tau), smallest V/(lambda_xi + lambda_eta) %.3e\n", period, smallest);
  std::printf("steps per cycle: tdflutter 200 x 3 sub-iterations (BDF2, converged) or 400 (Euler implicit); explicit at "
              "Courant 0.5: %ld\n", explicit_steps);
  std::printf("tdflutter, one thread: %.3f s per converged cycle (BDF2), %.3f s per Euler-implicit cycle (%.3f us per point "
              "per step)\n", bdf2_seconds, euler_seconds, 1e6 * euler_seconds / 400 / (2.0 * g.size()));
  std::printf("tdflutter_cycle %.6f %ld %ld\n", bdf2_seconds, unknowns, explicit_steps);
  return 0;
}
