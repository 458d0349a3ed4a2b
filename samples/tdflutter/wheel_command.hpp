#pragma once
// samples/tdflutter/wheel_command.hpp — `tdflutter wheel CASE.toml`: the whole row's free
// response at each V* of the case's [wheel] table (or --v-star), its traveling waves and coupled
// modes, with checkpoints and a clean stop like `respond`; CSVs, plots (damping against σ, α of
// every blade) and, on one process, the animation of the row unrolled. Built with MPI (the tdflutter::mpi
// target), `mpirun -np P tdflutter wheel …` spreads the row's passages over P processes; the
// histories are bit for bit those of one process. The comparisons with tuned groups, the
// reduced-order model and the mistuning studies are samples/wheel.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <tdflutter/cascade/row_partition.hpp>
#include <tdflutter/study/wheel.hpp>
#include <tdflutter/study/wheel_files.hpp>
#ifdef TDFLUTTER_HAS_MPI
#include <tdflutter/mpi/wheel.hpp>
#endif
#ifdef TDFLUTTER_HAS_RENDER
#include <tdflutter/render/plugin.hpp>
#endif

#include "commands.hpp"

namespace cli {

#ifdef TDFLUTTER_HAS_MPI
using world = mpi::communicator;
#else
/// Without MPI: one process.
struct world {
  [[nodiscard]] int rank() const { return 0; }
  [[nodiscard]] int size() const { return 1; }
  [[nodiscard]] bool root() const { return true; }
};
#endif

/// One wheel response's cost: steps, seconds, and µs per point per step over the whole row.
template <class Say>
void print_wheel_cost(const Say& say, const study::wheel_response_result& r, const study::analysis_case& a, int blades) {
  const double steps = std::max(1.0, static_cast<double>(r.response.tau.size() - 1));
  char line[256];
  std::snprintf(line, sizeof line, "V* = %.4f: %ld steps in %.1f s (%.3g us per point per step over the row)", r.reduced_speed,
                static_cast<long>(r.response.tau.size()) - 1, r.seconds,
                1e6 * r.seconds / steps / (static_cast<double>(blades) * a.cascade.grid.ni * a.cascade.grid.nj));
  say(line);
}

/// One wheel response's modes: every traveling wave's ζ and ω, the warnings, the least stable
/// coupled mode.
template <class Say>
void print_wheel_modes(const Say& say, const study::wheel_response_result& r, int blades) {
  if (r.modes.empty()) {
    say("  too short a free response to analyse");
    return;
  }
  char line[512];
  say("   n   sigma (deg)   zeta            omega/omega_alpha");
  for (const auto& x : r.waves) {
    std::snprintf(line, sizeof line, "  %2d   %9.1f   %+.5e   %.5f%s", x.index, x.sigma_deg, x.mode.damping_ratio,
                  x.mode.frequency / r.response.pitch_frequency, x.mode.damping_ratio < 0.0 ? "  (unstable)" : "");
    say(line);
  }
  for (const auto& warning : study::wheel_mode_warnings(r, blades)) say("  " + warning);
  const auto& least = r.least_stable();
  std::snprintf(line, sizeof line, "  least stable coupled mode: zeta = %+.5e, omega/omega_alpha = %.5f, dominant wave n = %d (%.0f %%)",
                least.mode.damping_ratio, least.mode.frequency / r.response.pitch_frequency, least.dominant_wave,
                100.0 * least.wave_content[static_cast<std::size_t>(least.dominant_wave)]);
  say(line);
}

template <class Model>
int wheel_run(const options& o, const case_file::case_file& cf, [[maybe_unused]] const world& comm) {
  const bool root = comm.root();
  const auto& a = cf.analysis;
  const auto& w = cf.wheel;
  w.validate(a.cascade.blades);
  (void)cascade::row_partition::split(w.blades, comm.size(), comm.rank());  // enough passages for every process
  const fs::path folder = o.output.empty() ? fs::path(cf.output_directory) / "wheel" : fs::path(o.output);
  if (root) {
    fs::create_directories(folder);
    case_file::write(cf, folder / "case.toml");  // the effective configuration: reruns exactly
  }
  study::run_folder_options ro{o.restart, o.checkpoint_every, NAN, cf.render.frames_per_cycle, cf.render.cycles, &stop_flag()};
  console_run run(folder, cf, ro, NAN, o);
  const auto say = [&](const std::string& s) {
    if (root) run.print(s);
  };
  say(study::case_summary_line(a));
  char line[512];
  std::snprintf(line, sizeof line, "wheel: N = %d passages around the row (sigma_n = 360 n/%d deg), mistuning %s, start %s, %d free "
                "cycles, %d process%s", w.blades, w.blades,
                std::string(study::mistuning_pattern_names[static_cast<std::size_t>(w.mistuning)]).c_str(),
                std::string(study::wheel_start_names[static_cast<std::size_t>(w.start)]).c_str(), w.free_cycles, comm.size(),
                comm.size() == 1 ? "" : "es");
  say(line);
#ifdef TDFLUTTER_HAS_MPI
  const auto steady = mpi::steady_flow(comm, a, static_cast<study::observer_base&>(run));
  auto traffic = std::make_shared<mpi::ring_traffic>();
  const auto respond = [&](double v) {
    *traffic = {};
    return mpi::wheel_response<Model>(comm, a, w, steady, v, run, traffic);
  };
#else
  const auto steady = study::steady_flow(a, static_cast<study::observer_base&>(run));
  const auto respond = [&](double v) { return study::wheel_response<Model>(a, w, steady, v, run); };
#endif
  if (cf.render.enabled && comm.size() > 1)
    say("(the animation needs every passage's flow in one process: run on one process for it; the plots are written)");
  int status = 0;
  for (const double v : w.reduced_speeds) {
#ifdef TDFLUTTER_HAS_RENDER
    auto pictures = cf.render;  // the row unrolled: every blade of the wheel
    pictures.blades_shown = w.blades;
    pictures.cycles = std::min(pictures.cycles, w.free_cycles);
    const bool animated = cf.render.enabled && comm.size() == 1 && v == w.reduced_speeds.back();
    if (animated) run.frames.emplace(pictures, v, a.gamma, a.cascade.inlet_mach);
#endif
    const auto r = respond(v);
    if (!root) continue;
    const auto tag = study::speed_tag(v);
    study::write_wheel_histories(folder / ("alpha_" + tag + ".csv"), r);
    study::write_wheel_waves(folder / ("waves_" + tag + ".csv"), r);
    study::write_wheel_mode_map(folder / ("mode_map_" + tag + ".csv"), r);
#ifdef TDFLUTTER_HAS_RENDER
    if (const auto* module = cf.render.enabled ? pictures_module(say) : nullptr) {
      module->wheel_plots(folder, a.cascade.name, r);
      if (animated)
        say(module->animation(folder, a, pictures, run.frames->frames(), v,
                              a.cascade.name + ", wheel of " + std::to_string(w.blades) + " blades, V* = " +
                                  std::to_string(v).substr(0, 5) + " (free response)"));
    }
    run.frames.reset();
#endif
    print_wheel_cost(say, r, a, w.blades);
#ifdef TDFLUTTER_HAS_MPI
    if (comm.size() > 1 && traffic->exchanges > 0) {
      const double steps = static_cast<double>(r.response.tau.size() - 1);
      std::snprintf(line, sizeof line, "  process 0: %.2f exchanges per step (one per sub-iteration), %.1f kB to each neighbour "
                    "per exchange, %.2f collective reductions per step", traffic->exchanges / steps,
                    0.5e-3 * traffic->bytes_sent / traffic->exchanges, traffic->reductions / steps);
      say(line);
    }
#endif
    if (r.response.diverged) {
      say("  the wheel diverged: " + r.response.divergence);
      status = 1;
    }
    print_wheel_modes(say, r, w.blades);
  }
  say("wrote " + folder.string());
  return status;
}

inline int wheel_command_body(const options& o) {
  const world comm;
  auto cf = configured_case(o);
  if (!o.reduced_speeds.empty()) cf.wheel.reduced_speeds = o.reduced_speeds;
  if (cf.analysis.unsteady.time_scheme == adi::time_scheme_kind::bdf2) return wheel_run<cascade::bdf2_flow>(o, cf, comm);
  return wheel_run<cascade::paper_flow>(o, cf, comm);
}

inline int wheel_command(const options& o, [[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef TDFLUTTER_HAS_MPI
  mpi::session session(&argc, &argv);
  try {
    return wheel_command_body(o);
  } catch (const case_file::case_file_error&) {
    session.finalize();  // bad input: every process found it
    throw;
  } catch (const invalid_input&) {
    session.finalize();
    throw;
  }
#else
  if (const char* n = std::getenv("OMPI_COMM_WORLD_SIZE"); n && std::atoi(n) > 1)
    throw invalid_input(std::string("tdflutter wheel: started as one of ") + n +
                        " MPI processes, but this tdflutter was built without MPI (Debian: libopenmpi-dev; reconfigure)");
  return wheel_command_body(o);
#endif
}

}  // namespace cli
