#pragma once
/// \file settings.hpp  Everything an analysis of one cascade needs, as plain values: the cascade,
///                     the gas, the structure, and the settings of each stage. The case file
///                     (tdflutter/case_file) maps onto this struct key for key.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/cascade/paper_cases.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "tdflutter/adi/numerics.hpp"
#include "tdflutter/adi/time_scheme.hpp"
#include "tdflutter/cascade/settings.hpp"
#include "tdflutter/cascade/interblade_phase.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/core/ideal_gas.hpp"

namespace tdflutter::study {

/// The steady flow: local time steps at `cfl` until the residual fell by `orders` decades.
struct steady_settings {
  double cfl = 5.0;
  long max_iterations = 20000;
  double orders = 10.0;
};

/// The typical section's degrees of freedom: the paper's pitch (eq. 4) or bending–torsion
/// (structure::pitch_plunge_section).
enum class structure_model { pitch, pitch_plunge };

/// The models' names in case files, in the enum's order.
inline constexpr std::array<std::string_view, 2> structure_model_names = {"pitch", "pitch_plunge"};
[[nodiscard]] TDFLUTTER_INLINE std::string_view name_of(structure_model m)
#if TDFLUTTER_DEFINITIONS
{ return structure_model_names[static_cast<std::size_t>(m)]; }
#else
;
#endif
[[nodiscard]] TDFLUTTER_INLINE std::optional<structure_model> structure_model_named(std::string_view name)
#if TDFLUTTER_DEFINITIONS
{
  for (std::size_t n = 0; n < structure_model_names.size(); ++n)
    if (structure_model_names[n] == name) return static_cast<structure_model>(n);
  return std::nullopt;
}
#else
;
#endif

/// The typical section of every blade (paper eq. 4, or with plunge) and where it pitches.
struct structure_settings {
  structure_model model = structure_model::pitch;
  double mass_ratio = 456.0;           ///< μ
  double radius_of_gyration = 0.4311;  ///< r_α
  double damping_ratio = 0.0;          ///< ζ_α
  double elastic_axis = 0.3;           ///< x'/c (flat plate 0.3; rotor and stator "near mid-chord": 0.5)
  // pitch_plunge only:
  double frequency_ratio = 0.5;        ///< ω_h/ω_α
  double static_unbalance = 0.0;       ///< x_α, elastic axis to centre of gravity per semichord (aft +)
  double plunge_damping = 0.0;         ///< ζ_h
};

/// Forced start and time stepping of the time-domain responses.
struct unsteady_settings {
  double sigma_deg = 180.0;              ///< σ of the forced start
  double amplitude_deg = 1.0;            ///< α₁ of the forced start (0 with a plunge start)
  double plunge_amplitude = 0.0;         ///< h₁/b of the forced start (structure.model = pitch_plunge)
  double plunge_phase_deg = 0.0;         ///< ψ, its lead over the pitch (a mode's phase for a modal start)
  double forced_reduced_frequency = 0.0; ///< k_b of the forced cycles; 0: ω = ω_α (k_b = 1/V*)
  int steps_per_cycle = 200;             ///< of the forced motion; Δτ stays after release
  int forced_cycles = 3;
  int free_cycles = 10;
  int skip_cycles = 1;                   ///< free cycles left out of the damping measurement
  /// extrapolated (a linear predictor of the loads: second order) or sequential (the paper's: the
  /// structure sees the loads of the step before, a first-order lag in Δτ).
  cascade::load_coupling coupling = cascade::load_coupling::extrapolated;
  /// bdf2 with `subiterations` Newton sub-iterations (second order) or euler_implicit (the
  /// paper's: first order; with sequential coupling at 400 steps per cycle its k_b,F is 1.2 / 2.6
  /// / 2.2 % below the frequency domain's on the flat plate / rotor / stator; BDF2 with the
  /// extrapolated coupling at 200 steps: +0.01 / +0.49 / +0.64 %).
  adi::time_scheme_kind time_scheme = adi::time_scheme_kind::bdf2;
  int subiterations = 3;
};

/// How the frequency domain gets c_m(σ): from influence coefficients (one run per k_b in which
/// only the reference blade pitches: every σ at once; cascade/influence_run.hpp), from one group
/// run per (σ, k_b) (the paper's), or both (the influence answers, the group runs beside them).
enum class frequency_domain_method { influence, groups, both };

/// The methods' names in case files and on command lines, in the enum's order.
inline constexpr std::array<std::string_view, 3> frequency_domain_method_names = {"influence", "groups", "both"};
[[nodiscard]] TDFLUTTER_INLINE std::string_view name_of(frequency_domain_method m)
#if TDFLUTTER_DEFINITIONS
{
  return frequency_domain_method_names[static_cast<std::size_t>(m)];
}
#else
;
#endif
/// The method called `name`, nothing if none is.
[[nodiscard]] TDFLUTTER_INLINE std::optional<frequency_domain_method> frequency_domain_method_named(std::string_view name)
#if TDFLUTTER_DEFINITIONS
{
  for (std::size_t n = 0; n < frequency_domain_method_names.size(); ++n)
    if (frequency_domain_method_names[n] == name) return static_cast<frequency_domain_method>(n);
  return std::nullopt;
}
#else
;
#endif

/// The forced-motion sweep of the frequency-domain analysis.
struct frequency_domain_settings {
  frequency_domain_method method = frequency_domain_method::influence;
  /// Passages [below, above] the moving blade of an influence window; [0, 0]: from the Mach-wave
  /// geometry (cascade::mach_wave_window).
  std::array<int, 2> window = {0, 0};
  std::array<double, 2> reduced_frequencies = {1.0, 1.5};
  double sigma_step_deg = 30.0;
  int steps_per_cycle = 200;  ///< 0: unsteady.steps_per_cycle (the same Δτ per cycle in both domains)
  int max_cycles = 8;
  double tolerance = 0.005;   ///< first-harmonic change between cycles that counts as periodic
  bool enabled = true;
  /// bdf2 (second order; with subiterations ≥ 2 within 0.15 % of the Δτ → 0 limit at 200 steps
  /// per cycle) or euler_implicit (the paper's first-order scheme: 2 % off at 400). A name for
  /// the case file; the stages take the scheme as a flow model type (case_file/run.hpp maps it).
  adi::time_scheme_kind time_scheme = adi::time_scheme_kind::bdf2;
  int subiterations = 3;      ///< Newton sub-iterations per step (interfaces exchanged after each)
  /// Error bars of the crossing and c_m at unsteady.sigma_deg (study/error_estimate.hpp): a
  /// coarse-grid crossing and one run at half the steps per cycle.
  bool error_estimate = true;
};

/// The time-domain flutter analysis: two V* (the paper's), then an automatic search.
struct flutter_settings {
  std::array<double, 2> reduced_speeds = {0.6, 1.0};
  bool search = true;
  double damping_tolerance = 5e-6;  ///< |ζ| that counts as neutral
  double speed_tolerance = 0.002;   ///< relative bracket width that ends the search
  int max_responses = 6;            ///< responses the search may add (bracketing included)
};

/// One cascade's whole analysis input.
struct analysis_case {
  std::string base = "flat_plate";  ///< which of the paper's cases the defaults came from
  cascade::cascade_case cascade = cascade::flat_plate_case();
  double gamma = 1.4;
  steady_settings steady;
  structure_settings structure;
  unsteady_settings unsteady;
  frequency_domain_settings frequency_domain;
  flutter_settings flutter;
  int threads = 0;  ///< worker threads for independent runs (0: every core); results do not depend on it

  [[nodiscard]] int thread_count() const {
    return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  [[nodiscard]] ideal_gas gas() const { return ideal_gas{gamma}; }

  /// Every range the stages need, named by the case file's table.key; throws invalid_input.
  void validate() const;

  /// The forced runs of the frequency domain as these settings make them.
  [[nodiscard]] cascade::forced_settings forced() const {
    cascade::forced_settings s;
    s.amplitude_deg = unsteady.amplitude_deg;
    s.elastic_axis = structure.elastic_axis;
    s.steps_per_cycle = frequency_domain.steps_per_cycle > 0 ? frequency_domain.steps_per_cycle : unsteady.steps_per_cycle;
    s.max_cycles = frequency_domain.max_cycles;
    s.tolerance = frequency_domain.tolerance;
    s.numerics.subiterations = frequency_domain.subiterations;
    return s;
  }

  /// One response at V* as these settings make it.
  [[nodiscard]] cascade::aeroelastic_settings response(double v_star) const {
    cascade::aeroelastic_settings s;
    s.section.mass_ratio = structure.mass_ratio;
    s.section.radius_of_gyration = structure.radius_of_gyration;
    s.section.damping_ratio = structure.damping_ratio;
    s.section.reduced_speed = v_star;
    s.sigma_deg = unsteady.sigma_deg;
    s.forced_reduced_frequency = unsteady.forced_reduced_frequency;
    s.amplitude_deg = unsteady.amplitude_deg;
    s.plunge_amplitude = unsteady.plunge_amplitude;
    s.plunge_phase_deg = unsteady.plunge_phase_deg;
    s.elastic_axis = structure.elastic_axis;
    s.steps_per_cycle = unsteady.steps_per_cycle;
    s.forced_cycles = unsteady.forced_cycles;
    s.coupling = unsteady.coupling;
    if (unsteady.time_scheme == adi::time_scheme_kind::bdf2) s.numerics.subiterations = unsteady.subiterations;
    return s;
  }
  /// The bending–torsion section of a response at V* (structure.model = pitch_plunge).
  [[nodiscard]] structure::pitch_plunge_section pitch_plunge(double v_star) const {
    auto p = response(v_star).section;
    p.mach = cascade.inlet_mach;
    return {p, structure.static_unbalance, structure.frequency_ratio, structure.plunge_damping};
  }
};

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE void analysis_case::validate() const {
  const auto need = [](bool ok, const std::string& what) {
    if (!ok) throw invalid_input(what);
  };
  const auto& k = cascade;
  need(k.inlet_mach > 1.0, "flow.mach = " + std::to_string(k.inlet_mach) + " must be > 1");
  gas().validate();
  k.section.validate();
  k.grid.validate();
  need(k.blades >= 1, "geometry.blades must be >= 1");
  need(steady.cfl > 0.0 && steady.max_iterations > 0 && steady.orders > 0.0,
       "steady.cfl, steady.max_iterations and steady.orders must be > 0");
  const auto& s = structure;
  need(s.mass_ratio > 0.0, "structure.mass_ratio = " + std::to_string(s.mass_ratio) + " must be > 0");
  need(s.radius_of_gyration > 0.0, "structure.radius_of_gyration = " + std::to_string(s.radius_of_gyration) + " must be > 0");
  need(s.damping_ratio >= 0.0 && s.damping_ratio < 1.0, "structure.damping_ratio must lie in [0, 1)");
  need(s.elastic_axis > 0.0 && s.elastic_axis < 1.0,
       "structure.elastic_axis = " + std::to_string(s.elastic_axis) + " must lie in (0, 1) (fraction of chord)");
  const bool plunges = s.model == structure_model::pitch_plunge;
  if (plunges) {
    need(s.frequency_ratio > 0.0, "structure.frequency_ratio = " + std::to_string(s.frequency_ratio) + " must be > 0 (omega_h/omega_alpha)");
    need(s.static_unbalance * s.static_unbalance < s.radius_of_gyration * s.radius_of_gyration,
         "structure.static_unbalance = " + std::to_string(s.static_unbalance) + ": r_alpha^2 = " +
             std::to_string(s.radius_of_gyration * s.radius_of_gyration) + " must exceed x_alpha^2 = " +
             std::to_string(s.static_unbalance * s.static_unbalance) +
             " (the section's mass matrix is not positive definite: not a physical section)");
    need(s.plunge_damping >= 0.0 && s.plunge_damping < 1.0, "structure.plunge_damping must lie in [0, 1)");
  } else {
    need(s.static_unbalance == 0.0 && s.plunge_damping == 0.0 && unsteady.plunge_amplitude == 0.0,
         "structure.static_unbalance, structure.plunge_damping and unsteady.plunge_amplitude need structure.model = "
         "\"pitch_plunge\"");
  }
  const auto& u = unsteady;
  need(u.plunge_amplitude >= 0.0 && u.plunge_amplitude <= 0.2,
       "unsteady.plunge_amplitude = " + std::to_string(u.plunge_amplitude) + " must lie in [0, 0.2] (h1/b)");
  need((u.amplitude_deg > 0.0 || (plunges && u.plunge_amplitude > 0.0)) && u.amplitude_deg >= 0.0 && u.amplitude_deg <= 4.0,
       "unsteady.amplitude_deg = " + std::to_string(u.amplitude_deg) +
           " must lie in (0, 4] (cells stay positive to ~4.3 deg), or be 0 with a plunge start");
  need(u.steps_per_cycle >= 20, "unsteady.steps_per_cycle = " + std::to_string(u.steps_per_cycle) + " must be >= 20");
  need(u.forced_cycles >= 1, "unsteady.forced_cycles must be >= 1");
  need(u.skip_cycles >= 0 && u.free_cycles >= u.skip_cycles + 2,
       "unsteady.free_cycles = " + std::to_string(u.free_cycles) + " must be >= skip_cycles + 2 = " +
           std::to_string(u.skip_cycles + 2));
  need(u.forced_reduced_frequency >= 0.0, "unsteady.forced_reduced_frequency must be >= 0 (0: at the pitch frequency)");
  try {
    (void)cascade::grids_per_group(u.sigma_deg, k.blades);  // σ must close within N
  } catch (const invalid_input& e) {
    throw invalid_input(std::string("unsteady.sigma_deg: ") + e.what());
  }
  need(u.subiterations >= 1 && u.subiterations <= 20,
       "unsteady.subiterations = " + std::to_string(u.subiterations) + " must lie in 1 … 20");
  const auto& f = frequency_domain;
  need(f.reduced_frequencies[0] > 0.0 && f.reduced_frequencies[1] > f.reduced_frequencies[0],
       "frequency_domain.reduced_frequencies must be [k1, k2] with 0 < k1 < k2");
  need(f.sigma_step_deg > 0.0 && f.sigma_step_deg <= 180.0, "frequency_domain.sigma_step_deg must lie in (0, 180]");
  need((f.steps_per_cycle == 0 || f.steps_per_cycle >= 20) && f.max_cycles >= 2,
       "frequency_domain.steps_per_cycle must be 0 (as unsteady) or >= 20, and max_cycles >= 2");
  need(f.subiterations >= 1 && f.subiterations <= 20,
       "frequency_domain.subiterations = " + std::to_string(f.subiterations) + " must lie in 1 … 20");
  need((f.window[0] == 0 && f.window[1] == 0) || (f.window[0] >= 1 && f.window[1] >= 1 && f.window[0] + f.window[1] < k.blades),
       "frequency_domain.window = [" + std::to_string(f.window[0]) + ", " + std::to_string(f.window[1]) +
           "] must be [0, 0] (from the Mach-wave geometry) or [below, above] with both >= 1 and below + above < "
           "geometry.blades = " + std::to_string(k.blades));
  const auto& fl = flutter;
  need(fl.reduced_speeds[0] > 0.0 && fl.reduced_speeds[1] > fl.reduced_speeds[0],
       "flutter.reduced_speeds must be [V1, V2] with 0 < V1 < V2");
  need(fl.damping_tolerance > 0.0 && fl.speed_tolerance > 0.0 && fl.max_responses >= 0,
       "flutter.damping_tolerance, speed_tolerance must be > 0 and max_responses >= 0");
  need(threads >= 0, "threads = " + std::to_string(threads) + " must be >= 0 (0: every core)");
}
#endif

}  // namespace tdflutter::study
