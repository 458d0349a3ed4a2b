#pragma once
/// \file time_response.hpp  One aeroelastic response at a reduced speed V*: forced cycles,
///                          release, free cycles; histories of every blade and their damping;
///                          periodic checkpoints, restart, and a clean stop on request.

#include <atomic>
#include <cstring>
#include <filesystem>
#include <span>
#include <vector>

#include "tdflutter/analysis/flutter.hpp"
#include "tdflutter/analysis/response.hpp"
#include "tdflutter/cascade/aeroelastic_cascade.hpp"
#include "tdflutter/io/checkpoint.hpp"
#include "tdflutter/io/grid_files.hpp"

namespace tdflutter::cascade {

struct time_response {
  double reduced_speed = 0.0;
  double dtau = 0.0;
  double release_tau = 0.0;
  double pitch_frequency = 0.0;  ///< ω_α in τ units
  int steps_per_cycle = 0;
  std::vector<double> tau;                 ///< every step, forced and free
  std::vector<std::vector<double>> alpha;  ///< per blade, radians from α₀
  std::vector<std::vector<double>> moment; ///< per blade, c_m about the elastic axis
  std::vector<analysis::damped_oscillation> log_decrement, fit;  ///< per blade, free window
  long first_free_step = 0;                ///< index of the first step after release
  long window_start = 0;                   ///< first step of the analysed window
  long restarted_at = -1;                  ///< the step a restart continued from (−1: none)
  bool diverged = false;                   ///< the flow failed (NaN, ρ ≤ 0 or p ≤ 0) before the end
  std::string divergence;                  ///< where and when, and where the last good state went

  /// Blade 0's damping ratio (fit) and ω/ω_α: what the flutter interpolation uses.
  [[nodiscard]] analysis::response_point point() const {
    return {reduced_speed, fit[0].damping_ratio, fit[0].frequency / pitch_frequency};
  }
};

/// Checkpoints of a response run. With `file` set: written every `every_steps` steps (0: only
/// when stopped), atomically (io/checkpoint); with `restart`, a run continues from `file` when it
/// exists (after checking it belongs to this run). When `*stop` becomes true (a signal handler
/// sets it) the run writes its checkpoint and throws run_interrupted.
struct response_checkpointing {
  std::filesystem::path file;
  long every_steps = 0;
  bool restart = false;
  const std::atomic<bool>* stop = nullptr;
  std::filesystem::path diverged_directory;  ///< where a diverged run writes its last good state
};

namespace detail {
/// What identifies a response run in its checkpoint (a checkpoint of another run is refused).
inline std::vector<double> response_identity(const cascade_case& c, const aeroelastic_settings& s, int free_cycles, int grids) {
  return {static_cast<double>(c.grid.ni), static_cast<double>(c.grid.nj), static_cast<double>(grids),
          s.section.reduced_speed,         s.section.mass_ratio,           s.section.radius_of_gyration,
          s.section.damping_ratio,         s.sigma_deg,                    s.amplitude_deg,
          s.elastic_axis,                  static_cast<double>(s.steps_per_cycle),
          static_cast<double>(s.forced_cycles), static_cast<double>(free_cycles), s.forced_reduced_frequency,
          static_cast<double>(s.coupling == load_coupling::extrapolated), c.inlet_mach, c.inlet_angle_deg};
}
}  // namespace detail

/// Runs `settings` (its V* in settings.section.reduced_speed) from `steady` for the forced cycles
/// and `free_cycles` after release; the damping is measured on the free response with the first
/// `skip_cycles` cycles after release left out (the flow's transient). `observe(cascade)` is
/// called after every step (progress, frames). A restarted run reproduces the uninterrupted one
/// bit for bit (histories included).
template <class Observer>
time_response run_time_response(const cascade_case& c, const aeroelastic_settings& settings, int free_cycles,
                                const structured_field<conserved<2>>& steady, Observer&& observe, int skip_cycles = 1,
                                ideal_gas gas = ideal_gas{1.4}, const response_checkpointing& checkpoints = {}) {
  if (free_cycles < skip_cycles + 2)
    throw invalid_input("run_time_response: need at least " + std::to_string(skip_cycles + 2) +
                        " free cycles to measure damping");
  aeroelastic_cascade<> a(c, settings, gas);
  a.initialize(steady);
  time_response r;
  r.reduced_speed = settings.section.reduced_speed;
  r.dtau = a.dtau();
  r.pitch_frequency = a.pitch_frequency();
  r.steps_per_cycle = settings.steps_per_cycle;
  const auto blades = static_cast<std::size_t>(a.size());
  r.alpha.resize(blades);
  r.moment.resize(blades);
  const auto record = [&] {
    r.tau.push_back(a.tau());
    for (int k = 0; k < a.size(); ++k) {
      r.alpha[static_cast<std::size_t>(k)].push_back(a.alpha(k));
      r.moment[static_cast<std::size_t>(k)].push_back(a.moment(k));
    }
  };
  const long forced_steps = static_cast<long>(settings.forced_cycles) * settings.steps_per_cycle;
  const long total = forced_steps + static_cast<long>(free_cycles) * settings.steps_per_cycle;
  const auto identity = detail::response_identity(c, settings, free_cycles, a.size());
  const auto save = [&](long done) {
    io::checkpoint_writer w;
    w.doubles(identity);
    w.value(done);
    w.doubles(r.tau);
    for (std::size_t k = 0; k < blades; ++k) w.doubles(r.alpha[k]), w.doubles(r.moment[k]);
    a.save(w);
    w.commit(checkpoints.file);
  };
  long done = 0;
  if (checkpoints.restart && !checkpoints.file.empty() && std::filesystem::exists(checkpoints.file)) {
    io::checkpoint_reader in(checkpoints.file);
    std::vector<double> stored;
    in.doubles(stored);
    if (stored.size() != identity.size() || std::memcmp(stored.data(), identity.data(), stored.size() * sizeof(double)) != 0)
      in.fail("it belongs to a different run (case, grid, V*, sigma or time step differ)");
    done = in.value<long>();
    in.doubles(r.tau);
    for (std::size_t k = 0; k < blades; ++k) in.doubles(r.alpha[k]), in.doubles(r.moment[k]);
    a.load(in);
    if (!in.finished() || done < 0 || done > total || r.tau.size() != static_cast<std::size_t>(done) + 1)
      in.fail("inconsistent contents");
    r.restarted_at = done;
  } else {
    record();
  }
  for (long n = done; n < total; ++n) {
    if (n == forced_steps) a.release();  // the forced law's α, α′ and the last c_m start the structure
    try {
      a.step();
    } catch (const divergence_error& e) {
      // The last completed level n is intact (euler_solver keeps qⁿ and its grid): write it.
      r.diverged = true;
      r.divergence = std::string(e.what()) + " (response V* = " + std::to_string(r.reduced_speed) + ", step " +
                     std::to_string(n + 1) + " of " + std::to_string(total) + ")";
      if (!checkpoints.diverged_directory.empty()) {
        std::filesystem::create_directories(checkpoints.diverged_directory);
        for (int k = 0; k < a.size(); ++k) {
          const auto& p = a.group().passage(k);
          const grid::curvilinear_grid g(p.previous_x(), p.previous_y());
          const auto& q = p.previous_state();
          const auto file = checkpoints.diverged_directory / ("last_good_passage" + std::to_string(k) + ".vts");
          io::write_vts(file, g,
                        {{"density", [&](int i, int j) { return q(i, j)[0]; }},
                         {"pressure", [&](int i, int j) { return p.flux().pressure(q(i, j)); }},
                         {"u", [&](int i, int j) { return q(i, j)[1] / q(i, j)[0]; }},
                         {"v", [&](int i, int j) { return q(i, j)[2] / q(i, j)[0]; }}});
        }
        r.divergence += "; last good state (step " + std::to_string(n) + ", tau = " + std::to_string(r.tau.back()) +
                        ") in " + checkpoints.diverged_directory.string();
      }
      break;
    }
    record();
    observe(a);
    const long completed = n + 1;
    const bool stop = checkpoints.stop != nullptr && checkpoints.stop->load();
    if (!checkpoints.file.empty() &&
        (stop || (checkpoints.every_steps > 0 && completed % checkpoints.every_steps == 0 && completed < total)))
      save(completed);
    if (stop)
      throw run_interrupted("stopped at step " + std::to_string(completed) + " of " + std::to_string(total) +
                            (checkpoints.file.empty() ? std::string(" (no checkpoint file set)")
                                                      : "; checkpoint " + checkpoints.file.string()));
  }
  if (total == forced_steps) a.release();
  r.release_tau = a.release_tau();
  r.first_free_step = forced_steps + 1;  // tau[0] is the start, tau[n] the end of step n
  r.window_start = r.first_free_step + static_cast<long>(skip_cycles) * settings.steps_per_cycle;
  // A diverged run is analysed over what it has, if that is at least two free cycles.
  if (static_cast<long>(r.tau.size()) < r.window_start + 2L * settings.steps_per_cycle) return r;
  for (int k = 0; k < a.size(); ++k) {
    const auto& x = r.alpha[static_cast<std::size_t>(k)];
    const std::span<const double> window(x.data() + r.window_start, x.size() - static_cast<std::size_t>(r.window_start));
    r.log_decrement.push_back(analysis::log_decrement(window, r.dtau));
    r.fit.push_back(analysis::fit_damped_sinusoid(window, r.dtau));
  }
  return r;
}

}  // namespace tdflutter::cascade
