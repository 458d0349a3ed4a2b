// tdflutter — the command line: arguments → case file → stages → writers.
//
//   tdflutter grid    CASE.toml                     C-grid, its quality, .vts and Plot3D files
//   tdflutter steady  CASE.toml                     steady flow, surface Cp (CSV, PNG), .vts
//   tdflutter forced  CASE.toml --sigma D --kb K    one forced run: c_m per radian at (σ, k_b)
//   tdflutter sweep   CASE.toml                     frequency domain: Im/Re{c_m} against σ, crossing k_b
//   tdflutter theory  CASE.toml                     linear theory of a flat-plate case: C_k, c_m(σ), k_b,F
//   tdflutter respond CASE.toml --v-star V [V …]    time responses at the given V*
//   tdflutter flutter CASE.toml                     the whole analysis (sweep, responses, search)
//   tdflutter wheel   CASE.toml [--v-star V …]      the whole row free at once: traveling waves, coupled modes;
//                                                   mpirun -np P tdflutter wheel …: its passages over P processes
//   tdflutter render  CASE.toml RUN_DIR             re-render a saved run's ParaView series
//
// Every subcommand takes --output DIR and any number of --set table.key=value, which override
// the case file's keys (validated like the file's own: a bad value exits with status 2).
// Exit status: 0 done, 1 a failed run, 2 bad input, 3 a forced run that did not become periodic,
// 130 interrupted (a checkpoint was written: rerun with --restart).

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/case_file/run.hpp>
#include <tdflutter/case_file/write.hpp>
#include <tdflutter/grid/quality.hpp>
#include <tdflutter/grid/section_file.hpp>
#include <tdflutter/study/console.hpp>
#include <tdflutter/study/run_folder.hpp>

#include "../common/exit_status.hpp"
#include "commands.hpp"
#include "wheel_command.hpp"

namespace {

using namespace tdflutter;
namespace fs = std::filesystem;

int grid_command(const cli::options& o) {
  const auto cf = case_file::read(o.case_path, o.overrides);
  const auto& c = cf.analysis.cascade;
  const auto g = grid::make_c_grid(c.section, c.grid);
  const auto cq = grid::quality(g);
  const auto edge = [](double r) {
    char b[48];
    std::snprintf(b, sizeof b, r > 0.0 ? "round (r/c = %.4g)" : "sharp", r);
    return std::string(b);
  };
  const fs::path out = o.output.empty() ? fs::path(cf.output_directory) / "grid" : fs::path(o.output);
  fs::create_directories(out);
  io::write_vts(out / "grid.vts", g.grid);
  io::write_plot3d(out / "grid.x", g.grid);
  grid::write_section_file(out / "section.dat", c.section, c.name + " (tdflutter grid: the section this grid was built from)");
  std::printf("%s: %s C-grid %d x %d; cell volume 1/J in [%.3g, %.3g] (all > 0), wall skew <= %.2f deg aft of the "
              "leading-edge fan and <= %.2f deg in it, stretching <= %.2f\n"
              "section: t/c = %.4f, leading edge %s, trailing edge %s\nwrote %s, %s and %s (the section, Selig format)\n",
              c.name.c_str(), c.grid.elliptic ? "elliptic" : "algebraic", c.grid.ni, c.grid.nj, cq.overall.min_volume,
              cq.overall.max_volume, cq.aft_wall_skew_deg, cq.fan_wall_skew_deg, cq.overall.max_stretching, c.section.thickness,
              edge(c.section.leading_edge_radius).c_str(), edge(c.section.trailing_edge_radius).c_str(),
              (out / "grid.vts").string().c_str(), (out / "grid.x").string().c_str(), (out / "section.dat").string().c_str());
  return 0;
}

int forced_command(const cli::options& o) {
  const auto cf = case_file::read(o.case_path, o.overrides);
  const auto& a = cf.analysis;
  const auto steady = study::steady_flow(a);
  const auto p = case_file::run_forced_coefficient(a, steady, o.sigma, o.kb);
  std::printf("%s: sigma = %.1f deg (NGG %d), k_b = %.4f, %d steps per cycle: %s after %d cycles\n"
              "c_m per radian about x'/c = %.2f: Re = %+.5f, Im = %+.5f%s\n",
              a.cascade.name.c_str(), o.sigma, p.grids, o.kb, a.forced().steps_per_cycle,
              p.periodic ? "periodic" : "NOT periodic", p.cycles, a.structure.elastic_axis, p.cm.real(), p.cm.imag(),
              p.cm.imag() > 0 ? "  (unstable)" : "  (stable)");
  return p.periodic ? 0 : 3;
}

/// The linear theory of a flat-plate case: influence coefficients, c_m at the sweep's σ, the
/// least stable σ and the crossings; theory.csv (and its plot with the render target).
int theory_command(const cli::options& o) {
  const auto cf = case_file::read(o.case_path, o.overrides);
  const auto& a = cf.analysis;
  const auto t = study::linear_theory(a);
  const auto& kbs = a.frequency_domain.reduced_frequencies;
  std::printf("%s: linear theory of flat plates, M = %.3f, stagger %.2f deg, g/c = %.4f, pitch about x'/c = %.2f (%.2f s)\n",
              a.cascade.name.c_str(), t.cascade.mach, t.cascade.stagger_deg, t.cascade.gap, t.pivot, t.seconds);
  for (std::size_t n = 0; n < kbs.size(); ++n) {
    std::printf("k_b = %g: influence coefficients of c_m (blade k's pitch on blade 0; c_m(sigma) = sum C_k e^{ik sigma})\n", kbs[n]);
    for (int k = -1; k <= 1; ++k)
      std::printf("  C_%+d = %+.6f %+.6fi   (c_l: %+.6f %+.6fi)\n", k, t.influence[n].of(k).moment.real(),
                  t.influence[n].of(k).moment.imag(), t.influence[n].of(k).lift.real(), t.influence[n].of(k).lift.imag());
    std::printf("  sigma (deg)   Re{c_m}     Im{c_m}\n");
    for (double s = 0.0; s < 360.0 - 1e-9; s += a.frequency_domain.sigma_step_deg) {
      const auto cm = t.moment(n, s);
      std::printf("  %9.1f   %+.6f   %+.6f%s\n", s, cm.real(), cm.imag(), cm.imag() > 0.0 ? "  (unstable)" : "");
    }
  }
  std::printf("least stable sigma at k_b = %g: %.2f deg; Im{c_m} = 0 there at k_b = %.5f\n"
              "Im{c_m} = 0 at sigma = %.1f deg (unsteady.sigma_deg) at k_b = %.5f\n"
              "the row (worst over all sigma): k_b,F = %.5f at sigma = %.2f deg\n",
              kbs[0], t.least_stable_sigma_deg, t.kb_at_least_stable, a.unsteady.sigma_deg, t.kb_at_case_sigma,
              t.row.reduced_frequency, t.row.sigma_rad * 180.0 / std::numbers::pi);
  const fs::path out = o.output.empty() ? fs::path(cf.output_directory) / "theory" : fs::path(o.output);
  fs::create_directories(out);
  study::write_theory_csv(out / "theory.csv", t, {kbs.begin(), kbs.end()});
  std::printf("wrote %s\n", (out / "theory.csv").string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  CLI::App app{"tdflutter: time-domain flutter analysis of supersonic cascades (after NASA TM-105625)"};
  cli::options o;
  const auto commands = cli::add_commands(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::signal(SIGINT, cli::request_stop);
  std::signal(SIGTERM, cli::request_stop);
  return samples::exit_status_of("tdflutter", o.case_path, [&]() -> int {
    if (commands.grid->parsed()) return grid_command(o);
    if (commands.forced->parsed()) return forced_command(o);
    if (commands.theory->parsed()) return theory_command(o);
    if (commands.render->parsed()) return cli::render_command(o);
    if (commands.wheel->parsed()) return cli::wheel_command(o, argc, argv);
    return cli::analysis_command(o, commands);
  });
}
