// samples/wedge — supersonic flow over a compression corner and an expansion corner, compared
// with the exact oblique-shock (θ–β–M) and Prandtl–Meyer relations.
//
//   wedge [--mach M] [--deflection DEG] [--ni N] [--nj N] [--sweep block|diagonal] [--cfl C]
//         [--orders D] [--max-iterations N]
//
// It iterates until the density residual has dropped by D decades (default 10) or N iterations
// (default 20000); bench/peers/openfoam_wedge.sh uses both to time the approach to steady state.
//
// A positive deflection is a compression ramp, a negative one an expansion corner.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include <tdflutter/analysis/corner_case.hpp>
#include <tdflutter/analysis/corner_flow.hpp>
#include <tdflutter/tdflutter.hpp>

#include "../common/arguments.hpp"

namespace {

using namespace tdflutter;
using state = conserved<2>;

struct options {
  double mach = 2.61;
  double deflection_deg = 10.0;
  int ni = 161, nj = 81;
  std::string sweep = "block";
  double cfl = 5.0;
  double orders = 10.0;
  long max_iterations = 20000;
};

[[noreturn]] void usage_error(const std::string& message) {
  std::fprintf(stderr, "wedge: %s\nusage: wedge [--mach M>1] [--deflection DEG in (-30, 30)] [--ni N>=11] [--nj N>=11] "
               "[--sweep block|diagonal] [--cfl C>0] [--orders D>0] [--max-iterations N>=1]\n", message.c_str());
  std::exit(2);
}


options parse(int argc, char** argv) {
  options o;
  samples::arguments args(argc, argv, 1, usage_error);
  while (args.next()) {
    const std::string& key = args.key();
    if (key == "--mach") o.mach = args.number();
    else if (key == "--deflection") o.deflection_deg = args.number();
    else if (key == "--ni") o.ni = static_cast<int>(args.number());
    else if (key == "--nj") o.nj = static_cast<int>(args.number());
    else if (key == "--sweep") o.sweep = args.value();
    else if (key == "--cfl") o.cfl = args.number();
    else if (key == "--orders") o.orders = args.number();
    else if (key == "--max-iterations") o.max_iterations = static_cast<long>(args.number());
    else args.unknown();
  }
  if (!(o.mach > 1.0)) usage_error("--mach must be > 1 (supersonic inflow), got " + std::to_string(o.mach));
  if (!(std::abs(o.deflection_deg) < 30.0 && o.deflection_deg != 0.0))
    usage_error("--deflection must be non-zero and within (-30, 30) degrees");
  if (o.ni < 11 || o.nj < 11) usage_error("--ni and --nj must be >= 11");
  if (o.sweep != "block" && o.sweep != "diagonal") usage_error("--sweep must be 'block' or 'diagonal'");
  if (!(o.cfl > 0.0)) usage_error("--cfl must be > 0");
  if (!(o.orders > 0.0)) usage_error("--orders must be > 0");
  if (o.max_iterations < 1) usage_error("--max-iterations must be >= 1");
  return o;
}

template <class Sweep>
int run(const options& o) {
  const ideal_gas gas{1.4};
  const double turn = o.deflection_deg * std::numbers::pi / 180.0;

  // The grid: a wall along y = 0 that turns at x = 0, vertical grid lines, top at y = 1.
  grid::corner_geometry geometry;
  geometry.turn_rad = turn;
  auto g = grid::corner(o.ni, o.nj, geometry);

  // Boundary conditions: supersonic inflow on the left and freestream on top (all variables
  // specified), extrapolation at the supersonic exit, slip wall below.
  const state inflow = to_conserved(inlet_state(o.mach, 0.0, gas), gas);
  const auto conditions = analysis::make_corner_conditions(inflow);

  // The solver: Euler flux, Beam–Warming factorization with the chosen sweep, local time steps.
  adi::numerics numerics;
  numerics.cfl = o.cfl;
  analysis::corner_solver<Sweep> solver(g, flux::euler<2>{gas}, conditions, numerics);
  solver.initialize(inflow);

  const auto start = std::chrono::steady_clock::now();
  const auto convergence = solver.converge(o.max_iterations, o.orders);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("grid %d x %d, %s sweep: residual dropped %.2f orders in %ld iterations (%.2f s, %.3f us per point per iteration)\n",
              o.ni, o.nj, o.sweep.c_str(), convergence.orders_dropped(), convergence.iterations, seconds,
              1e6 * seconds / convergence.iterations / (o.ni * o.nj));

  const double p1 = 1.0 / gas.gamma;
  const auto pressure = [&](int i, int j) { return solver.pressure(i, j); };
  if (turn > 0.0) {
    // Compression: shock angle and plateau pressure against the θ–β–M relation.
    const double beta = analysis::oblique_shock_angle(o.mach, turn, gas.gamma);
    const double p2 = p1 * analysis::shock_pressure_ratio(o.mach, beta, gas.gamma);
    const auto m = analysis::measure_oblique_shock(solver.grid(), pressure, p1, 0.3, 0.9);
    std::printf("shock angle   exact %8.4f deg   computed %8.4f deg   error %+.2f %%\n", beta * 180 / std::numbers::pi,
                m.angle_rad * 180 / std::numbers::pi, 100.0 * (m.angle_rad / beta - 1.0));
    std::printf("p2 / p1       exact %8.5f       computed %8.5f       error %+.2f %%\n", p2 / p1,
                m.post_shock_pressure / p1, 100.0 * (m.post_shock_pressure / p2 - 1.0));
    std::printf("shock width   %.2f cells along the grid lines, %.2f across the shock (5-95 %% of the jump, worst of "
                "%d lines); overshoot %.2f %% of the jump\n",
                m.max_width_cells, m.normal_width_cells, m.stations, 100.0 * m.overshoot);
  } else {
    // Expansion: Mach number and pressure downstream of the fan against Prandtl–Meyer.
    const double nu2 = analysis::prandtl_meyer(o.mach, gas.gamma) - turn;
    const double m2 = analysis::prandtl_meyer_mach(nu2, gas.gamma);
    const double p2 = p1 * analysis::isentropic_pressure_ratio(m2, gas.gamma) / analysis::isentropic_pressure_ratio(o.mach, gas.gamma);
    const double trailing = std::asin(1.0 / m2) + turn;
    const auto mach = [&](int i, int j) {
      const auto& q = solver.state()(i, j);
      return (q.template segment<2>(1) / q[0]).norm() / solver.flux().sound_speed(q);
    };
    const double margin = 3.0 / (o.nj - 1);
    const auto m = analysis::measure_expansion(solver.grid(), mach, pressure, trailing, 0.5, 1.0, margin);
    std::printf("Mach after fan  exact %8.5f   computed %8.5f   error %+.2f %%\n", m2, m.mach, 100.0 * (m.mach / m2 - 1.0));
    std::printf("p2 / p1         exact %8.5f   computed %8.5f   error %+.2f %%  (%d nodes)\n", p2 / p1, m.pressure / p1,
                100.0 * (m.pressure / p2 - 1.0), m.samples);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const options o = parse(argc, argv);
  try {
    return o.sweep == "block" ? run<adi::block_tridiagonal>(o) : run<adi::diagonal_pentadiagonal>(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wedge: %s\n", e.what());
    return 1;
  }
}
