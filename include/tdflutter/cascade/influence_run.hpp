#pragma once
/// \file influence_run.hpp  Every interblade phase angle from one forced run: a window of passages
///                          in which only the reference blade pitches, the Mach-wave geometry
///                          that sizes it, and the C_k it measures (influence.hpp).
///
/// In supersonic axial flow (M₁ cos β > 1) a blade's disturbances run only downstream, inside
/// the wedge of the two Mach lines at β ± μ (the paper, "Periodic boundary conditions", after its
/// ref. 12). All leading edges lie on x = 0, so over the chord the waves of blade 0 stay between
/// blades −1 and +1 (they reflect from them, and a solid blade passes nothing to its far side).
/// Behind the trailing-edge plane they spread over further passages, but from there nothing can
/// return upstream to a blade: whether the window's periodic closure meets the wedge there
/// changes no blade's load. So the window needs the blades the wedge reaches before the
/// trailing-edge plane, plus one more each side, whose C_k the run shows to vanish. (A window
/// closed before the exit, 6 passages instead of 5 for the flat plate, gives the same C_k to
/// 1e-13: README, "Influence coefficients".)

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/cascade/settings.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tdflutter/cascade/forced_motion.hpp"
#include "tdflutter/cascade/influence.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/core/observer.hpp"

namespace tdflutter::cascade {

/// The tangential reach of the reference blade's Mach wedge, in gaps, above (+) and below (−)
/// the blade's own line y = x tan θ: at the trailing-edge plane (at most one gap: the
/// neighbours stop the waves) and, for the record, at the exit plane if nothing stopped them.
/// From the inlet Mach number and angle: the steady turning of a loaded row moves the Mach lines
/// by a few degrees, which the extra passage of mach_wave_window covers.
struct mach_wedge {
  double above_at_trailing_edge = 0.0;
  double below_at_trailing_edge = 0.0;
  double above_at_exit = 0.0;
  double below_at_exit = 0.0;
};

[[nodiscard]] TDFLUTTER_INLINE mach_wedge mach_wedge_of(const cascade_case& c)
#if TDFLUTTER_DEFINITIONS
{
  const double beta = c.inlet_angle_deg * std::numbers::pi / 180.0, theta = c.grid.stagger_deg * std::numbers::pi / 180.0;
  const double axial_mach = c.inlet_mach * std::cos(beta);
  if (!(axial_mach > 1.0))
    throw invalid_input("influence window: the axial Mach number M1 cos(beta) = " + std::to_string(axial_mach) +
                        " is not supersonic, so disturbances also run upstream and no window closes by the Mach-wave "
                        "geometry; set frequency_domain.window by hand or use frequency_domain.method = \"groups\"");
  const double mu = std::asin(1.0 / c.inlet_mach), g = c.grid.gap;
  const double chord_x = std::cos(theta), tan_theta = std::tan(theta);
  // Slopes of the two Mach lines relative to the blade line (per unit x).
  const double up = std::tan(beta + mu) - tan_theta, down = std::tan(beta - mu) - tan_theta;
  const double above_te = std::clamp(up * chord_x, 0.0, g), below_te = std::clamp(down * chord_x, -g, 0.0);
  const double run = c.grid.exit_distance;
  return {above_te / g, below_te / g, (above_te + std::max(up, 0.0) * run) / g, (below_te + std::min(down, 0.0) * run) / g};
}
#else
;
#endif

/// The blades the wedge reaches before the trailing-edge plane (a neighbour whose chord line it
/// meets), and one more each side.
[[nodiscard]] TDFLUTTER_INLINE influence_window mach_wave_window(const cascade_case& c)
#if TDFLUTTER_DEFINITIONS
{
  const auto w = mach_wedge_of(c);
  const auto reached = [](double reach) { return reach > 1e-9 ? static_cast<int>(std::ceil(reach - 1e-9)) : 0; };
  return {reached(-w.below_at_trailing_edge) + 1, reached(w.above_at_trailing_edge) + 1};
}
#else
;
#endif

/// The flow of a window's passages at the end of an influence run: after whole cycles, so the
/// reference blade is back at its rest pose and its grid undeformed. A run at a nearby k_b can
/// start from it (continued_influence_run): its start-up transient is then that of the change of
/// frequency only, not of the impulsive start from the steady flow.
struct influence_state {
  influence_window window;
  std::vector<structured_field<conserved<2>>> passages;  ///< in the window's passage order

  /// The fields of window `w`'s passages, matched by neighbour offset (w inside this window).
  [[nodiscard]] std::vector<structured_field<conserved<2>>> for_window(const influence_window& w) const {
    if (w.below > window.below || w.above > window.above)
      throw invalid_input("influence_state: window [" + std::to_string(w.below) + ", " + std::to_string(w.above) +
                          "] is wider than the run's [" + std::to_string(window.below) + ", " + std::to_string(window.above) + "]");
    std::vector<structured_field<conserved<2>>> q;
    for (int j = 0; j < w.passages(); ++j) {
      const int d = w.offset(j);
      q.push_back(passages[static_cast<std::size_t>(d >= 0 ? d : window.passages() + d)]);
    }
    return q;
  }
};

namespace detail {

template <class Model, class Start, class Observer>
influence_coefficients influence_run(const cascade_flow& flow, const forced_settings& s, double reduced_frequency,
                                     Start&& start, const influence_window& window, int threads, influence_state* end,
                                     Observer&& observer) {
  if (window.below < 1 || window.above < 1)
    throw invalid_input("influence window: need at least one passage below and above the reference blade, got " +
                        std::to_string(window.below) + " and " + std::to_string(window.above));
  forced_motion f(flow, {0.0, reduced_frequency, s.amplitude_deg, s.plunge_amplitude, s.plunge_phase_deg, s.elastic_axis});
  f.set_numerics(s.numerics);
  std::vector<harmonic_pose> laws(static_cast<std::size_t>(window.passages()), harmonic_pose{0.0, 0.0, f.omega(), 0.0, 0.0});
  laws.front() = f.pose(0);
  auto g = flow.moving_group<Model>(std::make_shared<pose_schedule>(std::move(laws)), f.blade(), f.numerics());
  g.set_threads(threads);
  start(g);
  const auto r = run_to_periodic(f, g, s.steps_per_cycle, s.max_cycles, s.tolerance, periodicity_scale::largest,
                                 std::forward<Observer>(observer));
  auto c = from_window_loads(reduced_frequency, window, r.moment, r.lift);
  c.cycles = r.cycles;
  c.periodic = r.periodic;
  if (end) {
    end->window = window;
    end->passages.clear();
    for (int k = 0; k < g.size(); ++k) end->passages.push_back(g.passage(k).state());
  }
  return c;
}

}  // namespace detail

/// One influence run: the window's passages start from the steady flow `steady`, the reference
/// blade (passage 0) pitches by α₁ sin(ωτ) about the elastic axis (or plunges, or both: as
/// forced_coefficient), every other blade and its
/// grid stay put (only the ghost lines next to the moving blade follow it), until the first
/// harmonics of every blade repeat within s.tolerance of the largest (periodicity_scale::largest)
/// or s.max_cycles. `threads` advance the window's passages in parallel (bit-identical).
/// `end`, if given, keeps the passages' final flow.
template <class Model = flow_model<>, class Observer = null_observer>
influence_coefficients influence_run(const cascade_flow& flow, const forced_settings& s, double reduced_frequency,
                                     const structured_field<conserved<2>>& steady, const influence_window& window,
                                     int threads = 1, Observer&& observer = {}, influence_state* end = nullptr) {
  return detail::influence_run<Model>(flow, s, reduced_frequency, [&](auto& g) { g.initialize(steady); }, window, threads, end,
                                      std::forward<Observer>(observer));
}

/// The same run started from an earlier run's final flow `from` (continuation in k_b): the
/// passages of `window` (inside from.window) take their fields by neighbour offset.
template <class Model = flow_model<>, class Observer = null_observer>
influence_coefficients continued_influence_run(const cascade_flow& flow, const forced_settings& s, double reduced_frequency,
                                               const influence_state& from, const influence_window& window, int threads = 1,
                                               Observer&& observer = {}, influence_state* end = nullptr) {
  const auto fields = from.for_window(window);
  return detail::influence_run<Model>(flow, s, reduced_frequency, [&](auto& g) { g.initialize(std::span(fields)); }, window,
                                      threads, end, std::forward<Observer>(observer));
}

}  // namespace tdflutter::cascade
