#pragma once
/// \file wheel.hpp  A whole blade row in the time domain: N free typical sections around the
///                  wheel (tuned or mistuned), one free response from a random or modal start,
///                  its modes (traveling waves by the spatial DFT, coupled modes by the matrix
///                  pencil), and the reduced-order model from influence coefficients beside it.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/analysis/traveling_waves.hpp"

#include "tdflutter/cascade/influence_run.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "tdflutter/cascade/reduced_order_wheel.hpp"
#include "tdflutter/cascade/time_response.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/study/influence_sweep.hpp"
#include "tdflutter/study/parallel.hpp"
#include "tdflutter/study/report.hpp"
#include "tdflutter/study/settings.hpp"
#include "tdflutter/study/steady.hpp"
#include "tdflutter/study/time_domain.hpp"
#include "tdflutter/study/wheel_settings.hpp"

namespace tdflutter::study {

struct wheel_response_result {
  double reduced_speed = 0.0;
  std::vector<double> deviation;              ///< Δω_α/ω_α per blade
  cascade::time_response response;            ///< every blade's α(τ), c_m(τ)
  std::vector<analysis::wave_mode> waves;     ///< per σ_n, from the spatial DFT (exact modes of a tuned row)
  std::vector<analysis::row_mode> modes;      ///< the coupled modes from all blades at once, heaviest first
  mode_identification identified_by = mode_identification::waves;  ///< how `modes` were found: waves or blades
  std::size_t wave_candidates = 0;            ///< how many modes the waves' fit found (more than N: it did not resolve them)
  double seconds = 0.0;

  /// The least damped of `modes` (NaN-free: the response must have been analysed).
  [[nodiscard]] const analysis::row_mode& least_stable() const {
    return *std::min_element(modes.begin(), modes.end(),
                             [](const auto& a, const auto& b) { return a.mode.damping_ratio < b.mode.damping_ratio; });
  }
};

/// The row at V* as the case and the wheel settings make it.
[[nodiscard]] TDFLUTTER_INLINE structure::mistuned_row wheel_row(const analysis_case& c, const wheel_settings& w, double v_star)
#if TDFLUTTER_DEFINITIONS
{
  auto p = c.response(v_star).section;
  p.mach = c.cascade.inlet_mach;
  return {p, w.deviation()};
}
#else
;
#endif

/// The initial (α, α') of every blade of a random start: a random-phase sum of every traveling
/// wave with the same content in each (x_k = Σ_n c_n e^{2πink/N}, |c_n| = 1, c_{N−n} = c̄_n so
/// that x is real, the phases from the Mersenne twister seeded with start_seed), scaled so that
/// the largest blade has |α| = amplitude (pitch) or |α'| = ω_α·amplitude (rate). A start of
/// independent random numbers per blade can leave a wave nearly unexcited (its DFT is then
/// small by chance), and that wave's damping unmeasurable.
[[nodiscard]] TDFLUTTER_INLINE std::vector<std::array<double, 2>> wheel_initial_states(const wheel_settings& w,
                                                                                       double pitch_frequency)
#if TDFLUTTER_DEFINITIONS
{
  const int n = w.blades;
  std::mt19937 engine(w.start_seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  std::vector<std::complex<double>> c(static_cast<std::size_t>(n));
  for (int m = 0; 2 * m <= n; ++m) {
    const double p = phase(engine);
    const bool real = m == 0 || 2 * m == n;  // their own conjugates: ±1
    c[static_cast<std::size_t>(m)] = real ? std::complex<double>(std::cos(p) >= 0.0 ? 1.0 : -1.0) : std::polar(1.0, p);
    if (!real) c[static_cast<std::size_t>(n - m)] = std::conj(c[static_cast<std::size_t>(m)]);
  }
  std::vector<double> x(static_cast<std::size_t>(n), 0.0);
  double largest = 0.0;
  for (int k = 0; k < n; ++k) {
    for (int m = 0; m < n; ++m)
      x[static_cast<std::size_t>(k)] += std::real(c[static_cast<std::size_t>(m)] * std::polar(1.0, 2.0 * std::numbers::pi * k * m / n));
    largest = std::max(largest, std::abs(x[static_cast<std::size_t>(k)]));
  }
  const double a = w.start_amplitude_deg * std::numbers::pi / 180.0 / largest;
  std::vector<std::array<double, 2>> s(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double v = a * x[static_cast<std::size_t>(k)];
    s[static_cast<std::size_t>(k)] = w.start == wheel_start::random_pitch ? std::array<double, 2>{v, 0.0}
                                                                          : std::array<double, 2>{0.0, pitch_frequency * v};
  }
  return s;
}
#else
;
#endif

/// One free response of the whole wheel at V* with the flow model `Model`: N = w.blades passages
/// periodic around the row, every blade its own section (mistuning), on c.thread_count() threads
/// across the passages (bit-identical for any count); then its modes. The observer sees
/// progress ("wheel") and may stop and checkpoint it like any response. `exchange`: the
/// model's exchange policy (mpi::ring spreads the passages over processes: mpi/wheel.hpp).
template <class Model, class Observer = null_observer>
wheel_response_result wheel_response(const analysis_case& c, const wheel_settings& w, const steady_result& steady, double v_star,
                                     Observer& observer, typename Model::exchange_type exchange = {}) {
  w.validate(c.cascade.blades);
  if (c.structure.model != structure_model::pitch)
    throw invalid_input("wheel: structure.model = \"pitch_plunge\" is not supported by the wheel yet (pitch sections only)");
  const stopwatch clock;
  wheel_response_result r;
  r.reduced_speed = v_star;
  const auto row = wheel_row(c, w, v_star);
  r.deviation = row.deviation;
  auto s = c.response(v_star);
  s.section.mach = c.cascade.inlet_mach;
  s.grids = w.blades;
  s.threads = c.thread_count();
  const bool modal = w.start == wheel_start::mode && w.start_states.empty();  // forced in a traveling wave, then released
  s.sigma_deg = modal ? 360.0 * w.start_mode / w.blades : 0.0;
  if (!modal) s.forced_cycles = 0;
  using cascade_type = cascade::aeroelastic_cascade<structure::pitch_section, structure::newmark<>, Model>;
  cascade_type a(steady.flow, s, row.sections(), std::move(exchange));
  a.initialize(steady.steady.state);
  if (!modal) {
    using vector = typename decltype(a)::vector;
    std::vector<vector> x, v;
    for (const auto& z : w.start_states.empty() ? wheel_initial_states(w, s.section.pitch_frequency()) : w.start_states) {
      x.push_back(vector::Constant(z[0]));
      v.push_back(vector::Constant(z[1]));
    }
    a.release(x, v);
  }
  notify(observer, response_started{v_star, static_cast<long>(s.forced_cycles + w.free_cycles) * s.steps_per_cycle});
  r.response = cascade::run_time_response(a, w.free_cycles, detail::response_events<cascade_type, Observer>(observer, a, v_star, "wheel"),
                                          w.skip_cycles, response_checkpoint(observer, v_star));
  const auto& h = r.response;
  if (static_cast<long>(h.tau.size()) >= h.window_start + 3L * s.steps_per_cycle) {
    const auto from = static_cast<std::size_t>(h.window_start);
    r.waves = analysis::traveling_wave_modes(h.alpha, from, h.dtau);
    r.modes = analysis::row_modes(h.alpha, from, h.dtau);
    r.wave_candidates = r.modes.size();
    if (w.identification == mode_identification::blades) {
      try {  // a record too short for the blades' pencil keeps the waves' modes (and their warning)
        r.modes = analysis::coupled_modes(h.alpha, from, h.dtau);
        r.identified_by = mode_identification::blades;
      } catch (const invalid_input&) {
      }
    }
  }
  r.seconds = clock.seconds();
  return r;
}

/// The k_b the reduced-order model needs over `speeds`: modes run at ω/ω_α ≈ 1 ± a few per cent,
/// k_b = (ω/ω_α)/V*; five k_b from 0.8/V_max to 1.25/V_min.
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> wheel_influence_frequencies(const wheel_settings& w)
#if TDFLUTTER_DEFINITIONS
{
  if (!w.influence_frequencies.empty()) return w.influence_frequencies;
  const auto [lo, hi] = std::minmax_element(w.reduced_speeds.begin(), w.reduced_speeds.end());
  const double k0 = 0.8 / *hi, k1 = 1.25 / *lo;
  std::vector<double> k;
  for (int n = 0; n < 5; ++n) k.push_back(k0 + (k1 - k0) * n / 4.0);
  return k;
}
#else
;
#endif

/// Influence runs (pitch) at every k_b, in parallel: the reduced-order model's aerodynamics.
template <class Model, class Observer = null_observer>
std::vector<cascade::influence_coefficients> influence_runs(const analysis_case& c, const steady_result& steady,
                                                            std::vector<double> reduced_frequencies, Observer&& observer = {}) {
  std::sort(reduced_frequencies.begin(), reduced_frequencies.end());
  std::vector<cascade::influence_coefficients> runs(reduced_frequencies.size());
  const auto window = influence_window_of(c);
  const auto settings = c.forced();
  parallel_for(static_cast<int>(runs.size()), c.thread_count(), [&](int n) {
    const auto b = static_cast<std::size_t>(n);
    runs[b] = cascade::influence_run<Model>(steady.flow, settings, reduced_frequencies[b], steady.steady.state, window, 1);
    notify(observer, progress{"influence", n + 1, static_cast<long>(runs.size())});
  });
  return runs;
}

/// A release in one mode of the reduced-order model (wheel_settings::start_states): the free
/// response x(τ) = Re{a φ e^{pτ}} at τ = 0, α_k = a Re φ_k and dα_k/dτ = a Re(p φ_k), with a the
/// amplitude (the shape's largest entry is 1). The flow does not start in that mode's unsteady
/// state, so the other modes are excited a little; the chosen one dominates the record.
[[nodiscard]] TDFLUTTER_INLINE std::vector<std::array<double, 2>> modal_start(const cascade::wheel_mode& m, double amplitude_deg)
#if TDFLUTTER_DEFINITIONS
{
  const double a = amplitude_deg * std::numbers::pi / 180.0;
  std::vector<std::array<double, 2>> s;
  for (Eigen::Index k = 0; k < m.shape.size(); ++k) s.push_back({a * m.shape[k].real(), a * (m.p * m.shape[k]).real()});
  return s;
}
#else
;
#endif

/// The warnings a program shows beside a wheel's modes: how they were identified, and whether
/// the record resolved them.
[[nodiscard]] TDFLUTTER_INLINE std::vector<std::string> wheel_mode_warnings(const wheel_response_result& r, int blades)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<std::string> w;
  const auto n = static_cast<std::size_t>(blades);
  if (r.identified_by == mode_identification::blades)
    w.push_back("note: the coupled modes are from one pencil over all blades (wheel.identification = \"blades\"), which "
                "needs a record long against 1/(the closest modes' frequency difference); the traveling waves' fit found " +
                std::to_string(r.wave_candidates) + " candidate modes for " + std::to_string(blades) + " blades");
  if (r.identified_by == mode_identification::waves && r.modes.size() > n)
    w.push_back("warning: " + std::to_string(r.modes.size()) + " candidate coupled modes for " + std::to_string(blades) +
                " blades: the mistuning mixes the traveling waves. On alternately mistuned rows the least stable one has still "
                "been right (within 5.5 % of the reduced-order model with up to 17 candidates for 12); on randomly mistuned rows "
                "it is not to be trusted: release the row in a mode of the reduced-order model (study::modal_start; samples/wheel "
                "--random-scatter does)");
  return w;
}
#else
;
#endif

/// The reduced-order model of the wheel at V* from influence runs (interpolated in k_b).
[[nodiscard]] TDFLUTTER_INLINE std::vector<cascade::wheel_mode> wheel_reduced_order(
    const analysis_case& c, const wheel_settings& w, const std::vector<cascade::influence_coefficients>& runs, double v_star,
    bool per_mode_frequency = true)
#if TDFLUTTER_DEFINITIONS
{
  return cascade::reduced_order_wheel(
      wheel_row(c, w, v_star), [&](double kb) { return cascade::interpolate_in_frequency(runs, kb); }, per_mode_frequency);
}
#else
;
#endif

}  // namespace tdflutter::study
