// samples/steady_cascade — the steady flow through one of the paper's cascades (or any case
// file): builds the C-grid, converges a one-passage group (steady flow is blade-to-blade
// periodic, so NGG = 1), and writes surface Cp, convergence history, grid and flow files.
//
//   steady_cascade CASE.toml [--output DIR]
//
// Outputs in DIR (default: the case's steady.output_directory): surface_cp.csv, convergence.csv,
// flow.vts (ParaView: density, pressure, Mach, Cp on the C-grid), grid.x (Plot3D).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <tdflutter/tdflutter.hpp>

#include "../common/case_file.hpp"

namespace {

using namespace tdflutter;
using state = conserved<2>;
constexpr double degree = std::numbers::pi / 180.0;

int run(const samples::case_file& cf, const std::filesystem::path& out) {
  const auto& c = cf.cascade;
  const ideal_gas gas{cf.gamma};
  std::printf("%s: M1 = %.3f, beta = %.2f deg, stagger %.2f deg (alpha0 = %.2f deg), g/c = %.3f, grid %d x %d\n",
              c.name.c_str(), c.inlet_mach, c.inlet_angle_deg, c.grid.stagger_deg, c.incidence_deg(), c.grid.gap,
              c.grid.ni, c.grid.nj);

  // The grid: a C-grid about the blade at the origin, then the passage grid with ghost lines.
  const auto cgrid = grid::make_c_grid(c.section, c.grid);
  const auto cq = grid::quality(cgrid);
  std::printf("%s grid: 1/J in [%.3g, %.3g], wall skew <= %.2f deg aft of the leading-edge fan and <= %.2f deg in it, "
              "stretching <= %.2f\n",
              c.grid.elliptic ? "elliptic" : "algebraic", cq.overall.min_volume, cq.overall.max_volume,
              cq.aft_wall_skew_deg, cq.fan_wall_skew_deg, cq.overall.max_stretching);
  const auto passage = cascade::make_passage_grid(cgrid, c.grid.gap);

  // The flow: a one-passage group (periodic with itself), local time steps.
  const state inflow = to_conserved(inlet_state(c.inlet_mach, c.inlet_angle_deg * degree, gas), gas);
  adi::numerics numerics;
  numerics.cfl = cf.steady.cfl;
  cascade::passage_group<flux::euler<2>, adi::beam_warming<>> group(passage, 1, flux::euler<2>{gas}, inflow, numerics);
  group.initialize(inflow);

  std::filesystem::create_directories(out);
  io::atomic_ofstream history(out / "convergence.csv");
  history << "# iteration, L2 density residual (R_rho / V over the passage)\niteration,residual\n";
  const auto start = std::chrono::steady_clock::now();
  double first = 0.0, last = 0.0;
  long n = 0;
  for (; n < cf.steady.max_iterations; ++n) {
    last = group.iterate();
    if (n == 0) first = last;
    history << n << ',' << last << '\n';
    if (n % 250 == 0) std::printf("  iteration %6ld  residual %.3e  (%.2f orders)\n", n, last, std::log10(first / last));
    if (!std::isfinite(last)) {
      history.commit();  // the history up to the divergence is kept
      throw divergence_error("steady_cascade: residual is not finite at iteration " + std::to_string(n));
    }
    if (last <= first * std::pow(10.0, -cf.steady.orders)) break;
  }
  history.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("converged %.2f orders in %ld iterations, %.2f s (%.3f us per point per iteration)\n",
              std::log10(first / last), n + 1, seconds, 1e6 * seconds / (n + 1) / passage.grid.size());

  // Surface pressure: Cp = 2(p − p1)/(rho1 V1²), against the chordwise position.
  const auto& s = group.passage(0);
  const auto& l = group.layout();
  const double ct = std::cos(c.grid.stagger_deg * degree), st = std::sin(c.grid.stagger_deg * degree);
  const double p1 = 1.0 / gas.gamma, dynamic = 0.5 * c.inlet_mach * c.inlet_mach;
  const auto cp = [&](int i, int j) { return (s.pressure(i, j) - p1) / dynamic; };
  io::atomic_ofstream surface(out / "surface_cp.csv");
  surface << "# " << c.name << "; Cp = 2(p - p1)/(rho1 V1^2); s = chordwise position from the leading edge (x axial, "
             "y tangential, chord 1)\nsurface,s,x,y,cp\n";
  double cp_min = 1e300, cp_max = -1e300;
  for (int i = l.trailing_edge_lower; i <= l.trailing_edge_upper; ++i) {
    const double x = s.grid().x()(i, 0), y = s.grid().y()(i, 0);
    surface << (i <= l.leading_edge ? "lower" : "upper") << ',' << x * ct + y * st << ',' << x << ',' << y << ',' << cp(i, 0) << '\n';
    cp_min = std::min(cp_min, cp(i, 0));
    cp_max = std::max(cp_max, cp(i, 0));
  }
  surface.commit();
  std::printf("surface Cp in [%.4f, %.4f]\n", cp_min, cp_max);

  // Grid and flow for ParaView / Tecplot, on the C-grid lines (ghost lines left out).
  const auto mach = [&](int i, int j) {
    const auto& w = s.state()(i, j);
    return (w.segment<2>(1) / w[0]).norm() / s.flux().sound_speed(w);
  };
  io::write_vts(out / "flow.vts", cgrid.grid,
                {{"density", [&](int i, int j) { return s.state()(i, j)[0]; }},
                 {"pressure", [&](int i, int j) { return s.pressure(i, j); }},
                 {"mach", mach},
                 {"cp", cp}});
  io::write_plot3d(out / "grid.x", cgrid.grid);
  std::printf("wrote %s/{surface_cp.csv, convergence.csv, flow.vts, grid.x}\n", out.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && !(argc == 4 && std::string(argv[2]) == "--output")) {
    std::fprintf(stderr, "usage: steady_cascade CASE.toml [--output DIR]\n");
    return 2;
  }
  samples::case_file cf;
  try {
    cf = samples::read_case_file(argv[1]);
  } catch (const samples::case_file_error& e) {
    std::fprintf(stderr, "steady_cascade: %s\n", e.what());
    return 2;
  }
  try {
    return run(cf, argc == 4 ? std::filesystem::path(argv[3]) : std::filesystem::path(cf.steady.output_directory));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "steady_cascade: %s\n", e.what());
    return 1;
  }
}
