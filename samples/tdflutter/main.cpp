// tdflutter — the command line: one program, one subcommand per step of the analysis.
//
//   tdflutter grid    CASE.toml                     C-grid, its quality, .vts and Plot3D files
//   tdflutter steady  CASE.toml                     steady flow, surface Cp (CSV, PNG), .vts
//   tdflutter forced  CASE.toml --sigma D --kb K    one forced run: c_m per radian at (σ, k_b)
//   tdflutter sweep   CASE.toml                     frequency domain: Im/Re{c_m} against σ, crossing k_b
//   tdflutter respond CASE.toml --v-star V [V …]    time responses at the given V*
//   tdflutter flutter CASE.toml                     the whole analysis (sweep, responses, search)
//   tdflutter render  CASE.toml RUN_DIR             re-render a saved run's ParaView series
//
// Every subcommand takes --output DIR and any number of --set table.key=value, which override
// the case file's keys (validated like the file's own: a bad value exits with status 2).

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <tdflutter/grid/quality.hpp>

#include "../common/flutter_analysis.hpp"

namespace {

using namespace tdflutter;
namespace fs = std::filesystem;
namespace fa = samples::flutter_analysis;

int grid_command(const std::string& case_path, const std::vector<std::string>& overrides, std::string output) {
  const auto cf = samples::read_case_file(case_path, overrides);
  const auto& c = cf.cascade;
  const auto g = grid::make_c_grid(c.section, c.grid);
  const auto cq = grid::quality(g);
  const auto& q = cq.overall;
  const fs::path out = output.empty() ? fs::path(cf.steady.output_directory) / "grid" : fs::path(output);
  fs::create_directories(out);
  io::write_vts(out / "grid.vts", g.grid);
  io::write_plot3d(out / "grid.x", g.grid);
  std::printf("%s: %s C-grid %d x %d; cell volume 1/J in [%.3g, %.3g] (all > 0), wall skew <= %.2f deg aft of the "
              "leading-edge fan and <= %.2f deg in it, stretching <= %.2f\nwrote %s and %s\n",
              c.name.c_str(), c.grid.elliptic ? "elliptic" : "algebraic", c.grid.ni, c.grid.nj, q.min_volume,
              q.max_volume, cq.aft_wall_skew_deg, cq.fan_wall_skew_deg, q.max_stretching,
              (out / "grid.vts").string().c_str(), (out / "grid.x").string().c_str());
  return 0;
}

int forced_command(const std::string& case_path, const std::vector<std::string>& overrides, double sigma, double kb,
                   int threads_unused) {
  (void)threads_unused;
  const auto cf = samples::read_case_file(case_path, overrides);
  const auto& c = cf.cascade;
  const cascade::forced_pitching base(c, 0.0, kb, cf.unsteady.amplitude_deg, cf.structure.elastic_axis, ideal_gas{cf.gamma});
  steady_convergence conv;
  const auto steady = base.steady_flow(cf.steady.max_iterations, cf.steady.orders, &conv);
  const cascade::forced_settings s = fa::forced_settings_for(cf);
  const auto p = cascade::forced_coefficient(c, base.passage(), s, sigma, kb, steady, ideal_gas{cf.gamma});
  std::printf("%s: sigma = %.1f deg (NGG %d), k_b = %.4f, %d steps per cycle: %s after %d cycles\n"
              "c_m per radian about x'/c = %.2f: Re = %+.5f, Im = %+.5f%s\n",
              c.name.c_str(), sigma, p.grids, kb, s.steps_per_cycle, p.periodic ? "periodic" : "NOT periodic", p.cycles,
              cf.structure.elastic_axis, p.cm.real(), p.cm.imag(), p.cm.imag() > 0 ? "  (unstable)" : "  (stable)");
  return p.periodic ? 0 : 3;
}

#ifdef TDFLUTTER_HAS_RENDER
int render_command(const std::string& case_path, const std::vector<std::string>& overrides, const fs::path& run_dir,
                   const std::string& field, std::string output) {
  const auto cf = samples::read_case_file(case_path, overrides);
  const auto& c = cf.cascade;
  const auto mean = grid::make_c_grid(c.section, c.grid);
  const auto& layout = mean.layout;
  // α of a saved passage from its chord (leading edge → trailing edge) against the mean grid's;
  // nose-up turns the chord clockwise.
  const auto chord_angle = [&](const Eigen::ArrayXXd& x, const Eigen::ArrayXXd& y) {
    return std::atan2(y(layout.trailing_edge_lower, 0) - y(layout.leading_edge, 0),
                      x(layout.trailing_edge_lower, 0) - x(layout.leading_edge, 0));
  };
  const double mean_angle = chord_angle(mean.grid.x(), mean.grid.y());
  const fs::path vtk = run_dir / "vtk";
  std::ifstream pvd(vtk / "flow.pvd");
  if (!pvd) throw invalid_input("no ParaView series " + (vtk / "flow.pvd").string() + " (run `tdflutter flutter` or `respond` first)");
  // The .pvd lists (time, part, file); frames are the times, parts the passages.
  std::vector<render::cascade_frame> frames;
  std::string line;
  const std::string field_name = field == "cp" ? "Cp" : field == "mach" ? "Mach" : field;
  while (std::getline(pvd, line)) {
    const auto t = line.find("timestep=\""), f = line.find("file=\"");
    if (t == std::string::npos || f == std::string::npos) continue;
    const double tau = std::stod(line.substr(t + 10));
    const std::string file = line.substr(f + 6, line.find('"', f + 6) - f - 6);
    if (frames.empty() || frames.back().tau != tau) frames.push_back({tau, -1, {}});  // the cycle is not saved
    const auto d = io::read_vts(vtk / file);
    const auto* values = d.field(field_name);
    if (values == nullptr) throw invalid_input(file + " has no field '" + field_name + "'");
    render::passage_snapshot s;
    s.x = d.x;
    s.y = d.y;
    s.value = *values;
    s.trailing_edge_lower = layout.trailing_edge_lower;
    s.trailing_edge_upper = layout.trailing_edge_upper;
    s.alpha_deg = (mean_angle - chord_angle(s.x, s.y)) * 180.0 / std::numbers::pi;
    frames.back().passages.push_back(std::move(s));
  }
  if (frames.empty()) throw invalid_input((vtk / "flow.pvd").string() + " lists no data sets");
  const auto [lo, hi] = fa::robust_range(frames);
  auto ss = fa::scene_settings_for(cf, field, lo, hi);
  ss.title = c.name + " (re-rendered from " + run_dir.filename().string() + ")";
  render::cascade_renderer r(ss);
  const fs::path out = output.empty() ? run_dir / ("render_" + field) : fs::path(output);
  render::frame_sink sink(out, "flutter_" + field, 12.0);
  for (const auto& fr : frames) sink.write(r.render(fr));
  sink.close();
  std::printf("%d frames of %s into %s%s%s\n", sink.frames(), field_name.c_str(), out.string().c_str(),
              sink.video().empty() ? "" : ", video ", sink.video().string().c_str());
  return 0;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  CLI::App app{"tdflutter: time-domain flutter analysis of supersonic cascades (after NASA TM-105625)"};
  app.require_subcommand(1);
  std::string case_path, output, field = "cp", run_dir;
  std::vector<std::string> overrides;
  fa::options o;
  double sigma = 180.0, kb = 1.0;
  const auto common = [&](CLI::App* s) {
    s->add_option("case", case_path, "case file (TOML), e.g. cases/flat_plate.toml")->required()->check(CLI::ExistingFile);
    s->add_option("--output,-o", output, "output folder (default: from the case file)");
    s->add_option("--set", overrides, "override a case key: table.key=value (repeatable)");
  };
  const auto analysis_flags = [&](CLI::App* s) {
    s->add_option("--threads", o.threads, "worker threads for independent runs (default: all cores)")->check(CLI::PositiveNumber);
    s->add_flag("!--no-render", o.render, "no plots or animation");
    s->add_option("--checkpoint-every", o.checkpoint_every, "steps between response checkpoints (default: one per forced cycle)")
        ->check(CLI::NonNegativeNumber);
    s->add_flag("--restart", o.restart, "continue responses from their checkpoints in the output folder");
  };
  auto* grid_cmd = app.add_subcommand("grid", "build the C-grid, report its quality, write .vts and Plot3D");
  common(grid_cmd);
  auto* steady_cmd = app.add_subcommand("steady", "steady flow: surface Cp (CSV, PNG) and a .vts");
  common(steady_cmd);
  analysis_flags(steady_cmd);
  auto* forced_cmd = app.add_subcommand("forced", "one forced-pitching run: c_m per radian at (sigma, k_b)");
  common(forced_cmd);
  forced_cmd->add_option("--sigma", sigma, "interblade phase angle (deg)")->required();
  forced_cmd->add_option("--kb", kb, "reduced frequency k_b = omega b / V1")->required()->check(CLI::PositiveNumber);
  auto* sweep_cmd = app.add_subcommand("sweep", "frequency domain: Im/Re{c_m} against sigma at two k_b, and the crossing k_b");
  common(sweep_cmd);
  analysis_flags(sweep_cmd);
  auto* respond_cmd = app.add_subcommand("respond", "aeroelastic time responses at the given V*");
  common(respond_cmd);
  analysis_flags(respond_cmd);
  respond_cmd->add_option("--v-star", o.reduced_speeds, "reduced speeds V* = V1/(b omega_alpha)")->required()->check(CLI::PositiveNumber);
  auto* flutter_cmd = app.add_subcommand("flutter", "the whole analysis: sweep, responses at two V*, flutter search");
  common(flutter_cmd);
  analysis_flags(flutter_cmd);
  flutter_cmd->add_flag("!--no-search", o.search, "only the paper's two V* and their interpolation");
  flutter_cmd->add_flag("!--no-frequency-domain", o.frequency_domain, "skip the sweep");
  auto* render_cmd = app.add_subcommand("render", "re-render a saved run's ParaView series (vtk/flow.pvd) as frames and video");
  common(render_cmd);
  render_cmd->add_option("run", run_dir, "the run's output folder")->required()->check(CLI::ExistingDirectory);
  render_cmd->add_option("--field", field, "cp, mach, density or entropy")
      ->check(CLI::IsMember({"cp", "mach", "density", "entropy"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  o.case_file = case_path;
  o.output = output;
  o.overrides = overrides;
  const int status = samples::exit_status_of("tdflutter", case_path, [&]() -> int {
    if (grid_cmd->parsed()) return grid_command(case_path, overrides, output);
    if (forced_cmd->parsed()) return forced_command(case_path, overrides, sigma, kb, o.threads);
    if (render_cmd->parsed()) {
#ifdef TDFLUTTER_HAS_RENDER
      return render_command(case_path, overrides, run_dir, field, output);
#else
      std::fprintf(stderr, "tdflutter render: built without the render target (libopencv-dev, libosmesa6-dev)\n");
      return 2;
#endif
    }
    return -1;  // an analysis subcommand: below
  });
  if (status >= 0) return status;
  if (steady_cmd->parsed()) o.frequency_domain = false, o.time_domain = false;
  if (sweep_cmd->parsed()) o.time_domain = false;
  if (respond_cmd->parsed()) o.frequency_domain = false, o.search = false;
  return fa::main_with(o, "tdflutter");
}
