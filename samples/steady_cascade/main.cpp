// samples/steady_cascade — the steady flow through one of the paper's cascades (or any case
// file): builds the C-grid, converges a one-passage group (steady flow is blade-to-blade
// periodic, so NGG = 1), and writes surface Cp, convergence history, grid and flow files.
//
//   steady_cascade CASE.toml [--output DIR]
//
// Outputs in DIR (default: the case's steady.output_directory): surface_cp.csv, convergence.csv,
// flow.vts (ParaView: Cp, Mach, density, entropy on the C-grid), grid.x (Plot3D).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/grid/quality.hpp>
#include <tdflutter/study/files.hpp>

#include "../common/exit_status.hpp"

namespace {

using namespace tdflutter;

/// Iterates the group to steady.orders decades, one history line per iteration.
steady_convergence converge(cascade::passage_group<>& group, const study::steady_settings& s, const std::filesystem::path& file) {
  io::atomic_ofstream history(file);
  history << "# iteration, L2 density residual (R_rho / V over the passage)\niteration,residual\n";
  steady_convergence c;
  for (long n = 0; n < s.max_iterations; ++n) {
    c.final_residual = group.iterate();
    c.iterations = n + 1;
    if (n == 0) c.initial_residual = c.final_residual;
    history << n << ',' << c.final_residual << '\n';
    if (n % 250 == 0) std::printf("  iteration %6ld  residual %.3e  (%.2f orders)\n", n, c.final_residual, c.orders_dropped());
    if (!std::isfinite(c.final_residual)) {
      history.commit();  // the history up to the divergence is kept
      throw divergence_error("steady_cascade: residual is not finite at iteration " + std::to_string(n));
    }
    if (c.orders_dropped() >= s.orders) break;
  }
  history.commit();
  return c;
}

int run(const case_file::case_file& cf, const std::filesystem::path& out) {
  const auto& a = cf.analysis;
  const auto& c = a.cascade;
  std::printf("%s: M1 = %.3f, beta = %.2f deg, stagger %.2f deg (alpha0 = %.2f deg), g/c = %.3f, grid %d x %d\n",
              c.name.c_str(), c.inlet_mach, c.inlet_angle_deg, c.grid.stagger_deg, c.incidence_deg(), c.grid.gap, c.grid.ni,
              c.grid.nj);
  // The grid: a C-grid about the blade at the origin, then the passage grid with ghost lines.
  const auto cgrid = grid::make_c_grid(c.section, c.grid);
  const auto q = grid::quality(cgrid);
  std::printf("%s grid: 1/J in [%.3g, %.3g], wall skew <= %.2f deg aft of the leading-edge fan and <= %.2f deg in it, "
              "stretching <= %.2f\n", c.grid.elliptic ? "elliptic" : "algebraic", q.overall.min_volume, q.overall.max_volume,
              q.aft_wall_skew_deg, q.fan_wall_skew_deg, q.overall.max_stretching);
  const cascade::cascade_flow flow(c, cascade::make_passage_grid(cgrid, c.grid.gap), a.gas());
  // The flow: a one-passage group (periodic with itself), local time steps.
  adi::numerics numerics;
  numerics.cfl = a.steady.cfl;
  auto group = flow.steady_group(numerics);
  group.initialize(flow.inflow());
  std::filesystem::create_directories(out);
  const auto start = std::chrono::steady_clock::now();
  const auto conv = converge(group, a.steady, out / "convergence.csv");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("converged %.2f orders in %ld iterations, %.2f s (%.3f us per point per iteration)\n", conv.orders_dropped(),
              conv.iterations, seconds, 1e6 * seconds / conv.iterations / flow.passage().grid.size());
  // Surface pressure Cp = 2(p − p1)/(rho1 V1²) against the chordwise position, and the flow for ParaView.
  const study::steady_result steady{flow, {group.passage(0).state(), conv}, seconds};
  const auto cp = study::steady_surface_pressure(steady);
  study::write_steady_cp_csv(out / "surface_cp.csv", cp);
  std::printf("surface Cp in [%.4f, %.4f]\n", *std::min_element(cp.cp.begin(), cp.cp.end()),
              *std::max_element(cp.cp.begin(), cp.cp.end()));
  study::write_steady_vts(out / "flow.vts", steady);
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
  return samples::exit_status_of("steady_cascade", argv[1], [&] {
    const auto cf = case_file::read(argv[1]);
    return run(cf, argc == 4 ? std::filesystem::path(argv[3]) : std::filesystem::path(cf.output_directory));
  });
}
