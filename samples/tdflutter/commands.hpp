#pragma once
// samples/tdflutter/commands.hpp — the command line's flags and its analysis subcommands
// (steady, sweep, respond, flutter): one case file, the stages it asks for, their files,
// plots and animation in one folder, with checkpoints and a clean stop on SIGINT/SIGTERM.

#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/case_file/run.hpp>
#include <tdflutter/case_file/write.hpp>
#include <tdflutter/study/console.hpp>
#include <tdflutter/study/run_folder.hpp>

#ifdef TDFLUTTER_HAS_RENDER
#include <tdflutter/render/plugin.hpp>
#endif

namespace cli {

using namespace tdflutter;
namespace fs = std::filesystem;

struct options {
  std::string case_path, output, run_dir, field = "cp";
  std::vector<std::string> overrides;
  std::vector<double> reduced_speeds;
  double sigma = 180.0, kb = 1.0;
  int threads = 0;
  long checkpoint_every = -1;
  bool render = true, restart = false, search = true, frequency_domain = true, error_estimate = true;
  // For the reliability tests (hidden from --help): raise `signal` (KILL or TERM) at response
  // step N or after N finished forced runs, so an interruption lands at a known point.
  long signal_at_step = -1, signal_after_forced_runs = -1;
  std::string signal = "TERM";
};

struct command_set {
  CLI::App *grid, *steady, *forced, *sweep, *theory, *respond, *flutter, *wheel, *render;
};

/// Set by SIGINT/SIGTERM: running stages write their checkpoint and stop.
inline std::atomic<bool>& stop_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}
extern "C" inline void request_stop(int) { stop_flag() = true; }

inline command_set add_commands(CLI::App& app, options& o) {
  app.require_subcommand(1);
  const auto common = [&](CLI::App* s) {
    s->add_option("case", o.case_path, "case file (TOML), e.g. cases/flat_plate.toml")->required()->check(CLI::ExistingFile);
    s->add_option("--output,-o", o.output, "output folder (default: from the case file)");
    s->add_option("--set", o.overrides, "override a case key: table.key=value (repeatable)");
    return s;
  };
  const auto analysis = [&](CLI::App* s) {
    common(s);
    s->add_option("--threads", o.threads, "worker threads for independent runs (default: all cores)")->check(CLI::PositiveNumber);
    s->add_flag("!--no-render", o.render, "no plots or animation");
    s->add_option("--checkpoint-every", o.checkpoint_every, "steps between response checkpoints (default: one per forced cycle)")
        ->check(CLI::NonNegativeNumber);
    s->add_flag("--restart", o.restart, "continue from the checkpoints in the output folder");
    s->add_option("--test-signal-at-step", o.signal_at_step)->group("");
    s->add_option("--test-signal-after-forced-runs", o.signal_after_forced_runs)->group("");
    s->add_option("--test-signal", o.signal)->check(CLI::IsMember({"KILL", "TERM"}))->group("");
    return s;
  };
  command_set c{};
  c.grid = common(app.add_subcommand("grid", "build the C-grid, report its quality, write .vts and Plot3D"));
  c.steady = analysis(app.add_subcommand("steady", "steady flow: surface Cp (CSV, PNG) and a .vts"));
  c.forced = common(app.add_subcommand("forced", "one forced-pitching run: c_m per radian at (sigma, k_b)"));
  c.forced->add_option("--sigma", o.sigma, "interblade phase angle (deg)")->required();
  c.forced->add_option("--kb", o.kb, "reduced frequency k_b = omega b / V1")->required()->check(CLI::PositiveNumber);
  c.sweep = analysis(app.add_subcommand("sweep", "frequency domain: Im/Re{c_m} against sigma at two k_b, and the crossing k_b"));
  c.theory = common(app.add_subcommand("theory", "linear theory of a flat-plate case: influence coefficients, c_m(sigma), k_b,F"));
  c.respond = analysis(app.add_subcommand("respond", "aeroelastic time responses at the given V*"));
  c.respond->add_option("--v-star", o.reduced_speeds, "reduced speeds V* = V1/(b omega_alpha)")->required()->check(CLI::PositiveNumber);
  c.flutter = analysis(app.add_subcommand("flutter", "the whole analysis: sweep, responses at two V*, flutter search"));
  c.flutter->add_flag("!--no-search", o.search, "only the paper's two V* and their interpolation");
  c.flutter->add_flag("!--no-frequency-domain", o.frequency_domain, "skip the sweep");
  for (auto* s : {c.sweep, c.flutter})
    s->add_flag("!--no-error-estimate", o.error_estimate, "no error bars (they cost a coarse-grid crossing and one forced run)");
  c.wheel = analysis(app.add_subcommand("wheel", "the whole row: every blade free from one start, its traveling waves and "
                                                  "coupled modes (mpirun -np P: the passages over P processes)"));
  c.wheel->add_option("--v-star", o.reduced_speeds, "reduced speeds V* (default: wheel.reduced_speeds)")->check(CLI::PositiveNumber);
  c.render = common(app.add_subcommand("render", "re-render a saved run's ParaView series (vtk/flow.pvd) as frames and video"));
  c.render->add_option("run", o.run_dir, "the run's output folder")->required()->check(CLI::ExistingDirectory);
  c.render->add_option("--field", o.field, "cp, mach, density or entropy")->check(CLI::IsMember({"cp", "mach", "density", "entropy"}));
  return c;
}

#ifdef TDFLUTTER_HAS_RENDER
/// The pictures' module (loaded on first use; render/plugin.hpp), or nullptr after saying on
/// `say` why there is none: the computed files are written either way.
template <class Say>
const render::plugin* pictures_module(Say&& say) {
  const auto& m = render::load_plugin(TDFLUTTER_RENDER_PLUGIN_RELATIVE_DIR);
  if (m.table == nullptr) say("      (plots and animation skipped: " + m.error + ")");
  return m.table;
}
#endif

/// The run folder of study::run_folder with the report on the console and, with the render
/// target, the frames of the animated response.
class console_run : public study::run_folder {
 public:
  console_run(const fs::path& folder, const case_file::case_file& cf, study::run_folder_options o, double animated_v_star,
              const options& flags)
      : run_folder(folder, cf.analysis, o), flags_(flags) {
#ifdef TDFLUTTER_HAS_RENDER
    if (cf.render.enabled && std::isfinite(animated_v_star))
      frames.emplace(cf.render, animated_v_star, cf.analysis.gamma, cf.analysis.cascade.inlet_mach);
#endif
  }
  void on(const study::log_line& e) override { study::print_line(bar_, e.text); }
  void on(const study::progress& e) override { bar_.update(std::string(e.label), e.done, e.total); }
  void on(const study::stage_finished& e) override {
    if (e.name == "frequency_domain" && sweep().reused() > 0)
      print("      (" + std::to_string(sweep().reused()) + " forced runs taken from the interrupted run's checkpoints/sweep.csv)");
    if (e.name == "frequency_domain" && influence().reused() > 0)
      print("      (" + std::to_string(influence().reused()) +
            " influence runs taken from the interrupted run's checkpoints/influence.csv)");
  }
  void on(const study::forced_run_done& e) override {
    run_folder::on(e);
    if (++forced_runs_ == flags_.signal_after_forced_runs) raise_test_signal();
  }
  void on(const study::influence_run_done& e) override {
    run_folder::on(e);
    if (++forced_runs_ == flags_.signal_after_forced_runs) raise_test_signal();
  }
  void on(const study::response_frame& e) override {
    if (e.step == flags_.signal_at_step) raise_test_signal();
    run_folder::on(e);
#ifdef TDFLUTTER_HAS_RENDER
    if (frames) frames->on(e);
#endif
  }
  void on(const study::response_done& e) override {
    run_folder::on(e);
    char line[128];
    if (e.response.restarted_at >= 0) {
      std::snprintf(line, sizeof line, "      (V* = %.4f continued from its checkpoint at step %ld)", e.response.reduced_speed,
                    e.response.restarted_at);
      print(line);
    }
  }
  void print(const std::string& text) { study::print_line(bar_, text); }
#ifdef TDFLUTTER_HAS_RENDER
  std::optional<render::frame_recorder> frames;
#endif

 private:
  void raise_test_signal() const { std::raise(flags_.signal == "KILL" ? SIGKILL : SIGTERM); }
  const options& flags_;
  std::atomic<long> forced_runs_{0};
  study::progress_line bar_;
};

/// The case file, with the flags that change it applied and checked.
inline case_file::case_file configured_case(const options& o) {
  auto cf = case_file::read(o.case_path, o.overrides);
  if (o.threads > 0) cf.analysis.threads = o.threads;
  if (!o.render) cf.render.enabled = false;
  if (!o.search) cf.analysis.flutter.search = false;
  if (!o.frequency_domain) cf.analysis.frequency_domain.enabled = false;
  if (!o.error_estimate) cf.analysis.frequency_domain.error_estimate = false;
  cf.render.cycles = std::min(cf.render.cycles, cf.analysis.unsteady.free_cycles);
  return cf;
}

/// Plots, animation and the last lines of the report.
inline void finish_run(console_run& run, const case_file::case_file& cf, const study::flutter_result& r, std::size_t given) {
  const auto& a = cf.analysis;
  study::write_analysis_files(run.folder(), a, r);
  if (r.frequency || r.time) run.print("[4/4] flutter summary:\n" + study::summary_table(a, r));
#ifdef TDFLUTTER_HAS_RENDER
  if (cf.render.enabled)
    if (const auto* pictures = pictures_module([&](const std::string& s) { run.print(s); })) {
      pictures->analysis_plots(run.folder(), a, r, given);
      if (run.frames) run.print(pictures->animation(run.folder(), a, cf.render, run.frames->frames(), run.frames->v_star(), {}));
    }
#else
  (void)given;
  if (cf.render.enabled) run.print("      (plots and animation need the render target: libopencv-dev, libosmesa6-dev)");
#endif
  char line[512];
  std::snprintf(line, sizeof line, "time domain %.1f s; total wall time %.1f s; wrote %s", r.time ? r.time->total_seconds : 0.0,
                r.seconds, run.folder().string().c_str());
  run.print(line);
}

/// steady, sweep, respond, flutter: the stages each asks for, into one folder.
inline int analysis_command(const options& o, const command_set& c) {
  const auto cf = configured_case(o);
  const auto& a = cf.analysis;
#ifdef TDFLUTTER_HAS_RENDER
  // The pictures' module loads while the analysis runs: its ~250 libraries take ~0.25 s of one
  // core, and the one-thread steady flow leaves the other idle. finish_run waits for it.
  const auto module_loading = cf.render.enabled ? std::async(std::launch::async, [] {
    (void)render::load_plugin(TDFLUTTER_RENDER_PLUGIN_RELATIVE_DIR);
  }) : std::future<void>{};
#endif
  study::stages which;
  which.frequency_domain = (c.flutter->parsed() || c.sweep->parsed()) && a.frequency_domain.enabled;
  which.time_domain = c.flutter->parsed() || c.respond->parsed();
  which.reduced_speeds = o.reduced_speeds;
  std::vector<double> speeds = o.reduced_speeds;
  if (speeds.empty()) speeds = {a.flutter.reduced_speeds[0], a.flutter.reduced_speeds[1]};
  const double animated = which.time_domain ? *std::max_element(speeds.begin(), speeds.end()) : NAN;
  const fs::path folder = o.output.empty() ? fs::path(cf.output_directory) / "flutter" : fs::path(o.output);
  fs::create_directories(folder);
  case_file::write(cf, folder / "case.toml");  // the effective configuration: reruns exactly
  study::run_folder_options ro{o.restart, o.checkpoint_every, animated, cf.render.frames_per_cycle, cf.render.cycles, &stop_flag()};
  console_run run(folder, cf, ro, animated, o);
  run.print(study::case_summary_line(a));
  auto analysis = a;
  if (c.respond->parsed()) analysis.flutter.search = false;
  const auto r = case_file::run_flutter_analysis(analysis, run, which);
  finish_run(run, cf, r, speeds.size());
  return 0;
}

int render_command(const options& o);

}  // namespace cli

#include "render_command.hpp"
