#pragma once
/// \file time_response.hpp  One aeroelastic response at a reduced speed V*: forced cycles,
///                          release, free cycles; histories of every blade and their damping;
///                          periodic checkpoints, restart, and a clean stop on request.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/cascade/aeroelastic_cascade.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "tdflutter/analysis/flutter.hpp"
#include "tdflutter/analysis/matrix_pencil.hpp"
#include "tdflutter/analysis/response.hpp"
#include "tdflutter/cascade/results.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/core/observer.hpp"
#include "tdflutter/io/checkpoint.hpp"

namespace tdflutter::cascade {

/// After every step of a response: the coupled cascade, the step (1 … total) and the total.
template <class Cascade>
struct response_step {
  const Cascade& cascade;
  long step;
  long total;
};

namespace detail {
/// The tuned wave's coordinate (time_response::wave_fit) from step `from` on: q = (1/N)
/// Σ_k cos(kσ) x_k of the group's N per-blade histories x_k, with blade_phase's kσ.
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> tuned_wave(const std::vector<std::vector<double>>& per_blade, std::size_t from,
                                                              double sigma_deg)
#if TDFLUTTER_DEFINITIONS
{
  const std::size_t n = per_blade.front().size() - from;
  std::vector<double> q(n, 0.0);
  for (std::size_t k = 0; k < per_blade.size(); ++k) {
    const double weight =
        std::cos(blade_phase(static_cast<int>(k), sigma_deg * std::numbers::pi / 180.0)) / static_cast<double>(per_blade.size());
    for (std::size_t m = 0; m < n; ++m) q[m] += weight * per_blade[k][from + m];
  }
  return q;
}
#else
;
#endif

/// What identifies a response run in its checkpoint (a checkpoint of another run is refused).
TDFLUTTER_INLINE std::vector<double> response_identity(const cascade_case& c, const aeroelastic_settings& s, int free_cycles,
                                                       int grids, const structure::pitch_plunge_section* bending = nullptr)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<double> id{static_cast<double>(c.grid.ni), static_cast<double>(c.grid.nj), static_cast<double>(grids),
          s.section.reduced_speed,         s.section.mass_ratio,           s.section.radius_of_gyration,
          s.section.damping_ratio,         s.sigma_deg,                    s.amplitude_deg,
          s.elastic_axis,                  static_cast<double>(s.steps_per_cycle),
          static_cast<double>(s.forced_cycles), static_cast<double>(free_cycles), s.forced_reduced_frequency,
          static_cast<double>(s.coupling == load_coupling::extrapolated), c.inlet_mach, c.inlet_angle_deg,
          s.plunge_amplitude, static_cast<double>(s.numerics.subiterations)};
  if (s.plunge_amplitude != 0.0) id.push_back(s.plunge_phase_deg);
  if (c.wall != bc::wall_closure::zeroth_order) id.push_back(10.0 + static_cast<double>(c.wall));
  if (bending) id.insert(id.end(), {bending->static_unbalance, bending->frequency_ratio, bending->plunge_damping});
  return id;
}
#else
;
#endif
TDFLUTTER_INLINE const structure::pitch_plunge_section* bending_of(const structure::pitch_plunge_section& s)
#if TDFLUTTER_DEFINITIONS
{ return &s; }
#else
;
#endif
template <class Structure>
const structure::pitch_plunge_section* bending_of(const Structure&) {
  return nullptr;
}

/// The histories of a response: one sample per completed level.
template <class Cascade>
void record(time_response& r, const Cascade& a) {
  r.tau.push_back(a.tau());
  for (int k = 0; k < a.size(); ++k) {
    const auto b = static_cast<std::size_t>(k);
    const auto pose = a.pose(k);
    const auto& loads = a.loads(k);
    r.alpha[b].push_back(pose.pitch);
    r.moment[b].push_back(loads.moment);
    if (r.dofs > 1) r.plunge[b].push_back(pose.plunge), r.lift[b].push_back(loads.lift);
  }
}

template <class Cascade>
std::vector<passage_snapshot> last_good_level(const Cascade& a) {
  std::vector<passage_snapshot> s;  // this process's passages (all of them unless distributed)
  for (int k = 0; k < a.group().size(); ++k) {
    const auto& p = a.group().passage(k);
    s.push_back({p.previous_x(), p.previous_y(), p.previous_state(), p.flux().gas.gamma});
  }
  return s;
}
}  // namespace detail

/// Runs `cascade` (built and initialized from a steady flow, its V* in settings().section) for
/// its forced cycles and `free_cycles` after release; the damping is measured on the free
/// response of α with the first `skip_cycles` cycles after release left out (the flow's
/// transient). The observer (core/observer.hpp) receives response_step after every step; its
/// stop_requested() ends the run with a checkpoint. A restarted run reproduces the
/// uninterrupted one bit for bit (histories included). A diverging flow ends the run with the
/// message and every passage's last completed level in the result.
template <class Cascade, class Observer = null_observer>
time_response run_time_response(Cascade& a, int free_cycles, Observer&& observer = {}, int skip_cycles = 1,
                                const response_checkpointing& checkpoints = {}) {
  static_assert(run_observer<std::remove_cvref_t<Observer>>, "run_time_response: Observer must model tdflutter::run_observer");
  const auto& settings = a.settings();
  if (free_cycles < skip_cycles + 2)
    throw invalid_input("run_time_response: need at least " + std::to_string(skip_cycles + 2) +
                        " free cycles to measure damping");
  time_response r;
  r.reduced_speed = settings.section.reduced_speed;
  r.dtau = a.dtau();
  r.pitch_frequency = a.pitch_frequency();
  r.steps_per_cycle = settings.steps_per_cycle;
  r.dofs = Cascade::structure_type::dofs;
  const auto blades = static_cast<std::size_t>(a.size());
  r.alpha.resize(blades);
  r.moment.resize(blades);
  if (r.dofs > 1) r.plunge.resize(blades), r.lift.resize(blades);
  const long forced_steps = static_cast<long>(settings.forced_cycles) * settings.steps_per_cycle;
  const long total = forced_steps + static_cast<long>(free_cycles) * settings.steps_per_cycle;
  auto identity = detail::response_identity(a.forcing().flow().cascade(), settings, free_cycles, a.size(),
                                            detail::bending_of(a.structure()));
  for (int k = 1; k < a.size(); ++k)  // a mistuned group: every blade's stiffness and damping
    if (a.structure(k).stiffness() != a.structure(0).stiffness() || a.structure(k).damping() != a.structure(0).damping()) {
      for (int b = 0; b < a.size(); ++b)
        for (int d = 0; d < Cascade::structure_type::dofs; ++d)
          identity.insert(identity.end(), {a.structure(b).stiffness()(d, d), a.structure(b).damping()(d, d)});
      break;
    }
  const auto histories = [&](auto& io) {
    for (std::size_t k = 0; k < blades; ++k) {
      io.doubles(r.alpha[k]), io.doubles(r.moment[k]);
      if (r.dofs > 1) io.doubles(r.plunge[k]), io.doubles(r.lift[k]);
    }
  };
  const auto save = [&](long done) {
    io::checkpoint_writer w;
    w.doubles(identity);
    w.value(done);
    w.doubles(r.tau);
    histories(w);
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
    histories(in);
    a.load(in);
    if (!in.finished() || done < 0 || done > total || r.tau.size() != static_cast<std::size_t>(done) + 1)
      in.fail("inconsistent contents");
    r.restarted_at = done;
  } else {
    detail::record(r, a);
  }
  for (long n = done; n < total; ++n) {
    if (n == forced_steps) a.release();  // the forced law's pose, its rate and the last loads start the structure
    try {
      a.step();
    } catch (const divergence_error& e) {
      // The last completed level n is intact (euler_solver keeps qⁿ and its grid): keep it.
      r.diverged = true;
      r.divergence = std::string(e.what()) + " (response V* = " + std::to_string(r.reduced_speed) + ", step " +
                     std::to_string(n + 1) + " of " + std::to_string(total) + ")";
      r.last_good_step = n;
      r.last_good = detail::last_good_level(a);
      break;
    }
    detail::record(r, a);
    notify(observer, response_step<Cascade>{a, n + 1, total});
    const long completed = n + 1;
    const bool stop = observer.stop_requested();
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
  for (std::size_t k = 0; k < blades; ++k) {
    const auto& x = r.alpha[k];
    const std::span<const double> window(x.data() + r.window_start, x.size() - static_cast<std::size_t>(r.window_start));
    r.log_decrement.push_back(analysis::log_decrement(window, r.dtau));
    r.fit.push_back(analysis::fit_damped_sinusoid(window, r.dtau));
  }
  const auto from = static_cast<std::size_t>(r.window_start);
  const auto wave = [&](const std::vector<std::vector<double>>& per_blade) {
    return detail::tuned_wave(per_blade, from, settings.sigma_deg);
  };
  const auto alpha_wave = wave(r.alpha);
  r.wave_log_decrement = analysis::log_decrement(alpha_wave, r.dtau);
  r.wave_fit = analysis::fit_damped_sinusoid(alpha_wave, r.dtau);
  if (r.dofs > 1) {  // two coupled modes and the means of α and h: order 5
    const auto plunge_wave = wave(r.plunge);
    const std::vector<std::span<const double>> channels{alpha_wave, plunge_wave};
    auto modes = analysis::matrix_pencil(channels, r.dtau, 5);
    for (const auto& m : modes)
      if (m.weight >= 0.01 * modes.front().weight) r.modes.push_back(m);
  }
  return r;
}

/// The paper's response: a pitch section (eq. 4) with Newmark's average acceleration on every
/// blade of the group, in the flow `Model`, from `steady`.
template <class Model = flow_model<>, class Observer = null_observer>
time_response run_time_response(const cascade_flow& flow, const aeroelastic_settings& settings, int free_cycles,
                                const structured_field<conserved<2>>& steady, Observer&& observer = {}, int skip_cycles = 1,
                                const response_checkpointing& checkpoints = {}) {
  aeroelastic_cascade<structure::pitch_section, structure::newmark<>, Model> a(flow, settings);
  a.initialize(steady);
  return run_time_response(a, free_cycles, std::forward<Observer>(observer), skip_cycles, checkpoints);
}

}  // namespace tdflutter::cascade
