#pragma once
/// \file error_estimate.hpp  Error bars of the frequency domain's answers: the crossing k_b and
///                           c_m at the case's σ, from the case grid and a coarser one of the
///                           same family (Richardson extrapolation and Roache's grid
///                           convergence index), plus the time step's part from one forced run
///                           at half the steps per cycle; and what they make of V*_F.
///
/// With two grids the order cannot be observed, so it is assumed: p = 1 in space (measured on
/// the flat plate's η refinement 22 / 43 / 85, where successive crossing differences fall by
/// 1.9×: README, "Convergence"), p = 2 in Δτ (BDF2). The grid convergence index uses the
/// two-grid safety factor F_s = 3 (Roache 1998): GCI = F_s |f_case − f_coarse| / (r^p − 1). The
/// Richardson value f_case + (f_case − f_coarse)/(r^p − 1) is the best estimate of the converged
/// answer; the GCI is the band a careful user quotes.
///
/// The coarse grid halves the η intervals (nj − 1) and scales the ξ intervals by the same
/// ratio, so that both directions refine together and the wall spacing (scaled with nj, or the
/// case's value scaled by that ratio) keeps its shape.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/frequency_domain.hpp"

#include <cmath>
#include <complex>
#include <optional>
#include <string>

#include "tdflutter/core/config.hpp"
#include "tdflutter/study/parallel.hpp"
#include "tdflutter/study/steady.hpp"

namespace tdflutter::study {

/// One quantity with its discretization error estimate.
struct error_bar {
  double value = NAN;       ///< on the case grid and time step
  double coarse = NAN;      ///< on the coarse grid
  double richardson = NAN;  ///< extrapolated to zero spacing (space; the Δτ part added)
  double grid_index = NAN;  ///< GCI of the space part (absolute, same units as value)
  double time_part = NAN;   ///< estimated Δτ error of `value` (absolute)
  /// The band to quote: GCI of the grid and the Δτ part, added in quadrature.
  [[nodiscard]] double band() const { return std::hypot(grid_index, std::isfinite(time_part) ? time_part : 0.0); }
};

struct error_estimate_result {
  int coarse_ni = 0, coarse_nj = 0;
  double grid_ratio = 0.0;      ///< r = (nj − 1)/(nj_coarse − 1)
  double assumed_order = 1.0;   ///< p of the space part
  double sigma_deg = 0.0;       ///< the σ of the quantities (the case's, unsteady.sigma_deg)
  error_bar crossing;           ///< k_b where Im{c_m}(σ) = 0
  error_bar re_cm, im_cm;       ///< c_m at (σ, the sweep's first k_b)
  double seconds = 0.0;

  /// The relative band of the crossing: what it means for V*_F ≈ 1/(k_b,F ω/ω_α) (the structure
  /// barely shifts ω for the paper's mass ratios).
  [[nodiscard]] double relative_crossing_band() const { return crossing.band() / crossing.value; }
};

/// The band of a time-domain V*_F: the relative band of the crossing (the aerodynamics' grid and
/// Δτ error, which moves V*_F ≈ 1/(k_b,F ω/ω_α) by the same fraction) and the time domain's own
/// Δτ error, measured as the relative difference of its k_b,F and the frequency domain's
/// Δτ-converged crossing at the same σ, added in quadrature.
[[nodiscard]] TDFLUTTER_INLINE double flutter_speed_band(const error_estimate_result& e, double v_flutter, double kb_time)
#if TDFLUTTER_DEFINITIONS
{
  const double time_domain = std::abs(kb_time - e.crossing.value) / e.crossing.value;
  return v_flutter * std::hypot(e.relative_crossing_band(), time_domain);
}
#else
;
#endif

namespace detail {

/// An observer for the extra forced runs: they are not the sweep's (no recall, no checkpoint,
/// no events), but a stop request still ends them.
template <class Outer>
struct quiet_observer {
  const Outer& outer;
  [[nodiscard]] bool stop_requested() const { return outer.stop_requested(); }
};

TDFLUTTER_INLINE error_bar two_grid_bar(double fine, double coarse, double ratio, double order)
#if TDFLUTTER_DEFINITIONS
{
  error_bar b;
  b.value = fine;
  b.coarse = coarse;
  const double denominator = std::pow(ratio, order) - 1.0;
  b.richardson = fine + (fine - coarse) / denominator;
  b.grid_index = 3.0 * std::abs(fine - coarse) / denominator;
  return b;
}
#else
;
#endif

}  // namespace detail

/// The coarse member of the case grid's family (see the file comment): η intervals divided by
/// about `factor`.
[[nodiscard]] TDFLUTTER_INLINE analysis_case coarse_grid_case(const analysis_case& c, double factor = 2.0)
#if TDFLUTTER_DEFINITIONS
{
  analysis_case coarse = c;
  auto& g = coarse.cascade.grid;
  const int nj_coarse = std::max(5, static_cast<int>((c.cascade.grid.nj - 1) / factor) + 1);
  const double ratio = static_cast<double>(c.cascade.grid.nj - 1) / (nj_coarse - 1);
  g.nj = nj_coarse;
  g.ni = std::max(31, static_cast<int>(std::lround((c.cascade.grid.ni - 1) / ratio)) + 1);
  if (g.ni % 2 == 0) g.ni += 1;  // the C-grid's ξ count is odd in every case file
  if (c.cascade.grid.wall_spacing > 0.0) g.wall_spacing = c.cascade.grid.wall_spacing * ratio;
  if (c.cascade.grid.wake_points > 0) g.wake_points = static_cast<int>(std::lround(c.cascade.grid.wake_points / ratio));
  return coarse;
}
#else
;
#endif

namespace detail {
/// c_m at (σ, k_b) on the case grid with half the steps per cycle (`half`), by the method that
/// made `fine`.
template <class Model, class Quiet>
std::complex<double> moment_at_half_steps(const analysis_case& half, const steady_result& steady, const frequency_domain_result& fine,
                                          double sigma_deg, double kb, int threads, const Quiet& quiet) {
  if (fine.influence)
    return cascade::influence_run<Model>(steady.flow, half.forced(), kb, steady.steady.state, fine.influence->window, threads)
        .moment(sigma_deg);
  const forced_runs<Model, const Quiet> runs{half, steady, quiet};
  return runs(sigma_deg, kb).cm;
}

/// The coarse grid's c_m at (σ, k_b₀) and its crossing; `refused`: the coarse grids tried first
/// and why they failed.
struct coarse_grid_result {
  std::complex<double> cm;
  double crossing = NAN;
  int ni = 0, nj = 0;
  bool done = false;
  std::string refused;
};

/// The same crossing on the coarse grid, by the method that made `fine`. A coarse grid the
/// passage cannot take (its leading-edge fan then ends behind the Mach waves, say) is replaced
/// by a less coarse one, and the reason kept.
template <class Model, class Quiet>
coarse_grid_result coarse_grid_crossing(const analysis_case& c, const frequency_domain_result& fine, double sigma_deg, double kb0,
                                        double kb1, int threads, const Quiet& quiet) {
  coarse_grid_result r;
  for (const double factor : {2.0, 1.5}) {
    analysis_case coarse = coarse_grid_case(c, factor);
    r.ni = coarse.cascade.grid.ni, r.nj = coarse.cascade.grid.nj;
    try {
      const auto coarse_steady = steady_flow(coarse);
      if (fine.influence) {
        coarse.frequency_domain.window = {fine.influence->window.below, fine.influence->window.above};
        coarse.threads = threads;
        const auto s = influence_sweep<Model>(coarse, coarse_steady, quiet);
        r.cm = s.run_at(kb0)->moment(sigma_deg);
        r.crossing = s.boundary_at(sigma_deg);
      } else {
        const forced_runs<Model, const Quiet> coarse_runs{coarse, coarse_steady, quiet};
        std::vector<cascade::aero_coefficient> runs{coarse_runs(sigma_deg, kb0), coarse_runs(sigma_deg, kb1)};
        r.cm = runs[0].cm;
        const auto cx = coarse_runs.crossing(sigma_deg, kb0, runs[0].cm.imag(), kb1, runs[1].cm.imag(), runs);
        r.crossing = cx.bracketed ? cx.refined : NAN;
      }
      r.done = true;
      return r;
    } catch (const invalid_input& e) {
      r.refused += std::string(r.refused.empty() ? "" : "; ") + std::to_string(r.ni) + " x " + std::to_string(r.nj) + ": " + e.what();
    }
  }
  return r;
}
}  // namespace detail

/// Error bars of the crossing and c_m at unsteady.sigma_deg, from the case grid's frequency
/// domain `fine` (which must hold runs at σ at both k_b and the crossing there), a coarse-grid
/// crossing at the same σ, and one case-grid run at half the steps per cycle.
template <class Model, class Observer = null_observer>
error_estimate_result error_estimate(const analysis_case& c, const steady_result& steady, const frequency_domain_result& fine,
                                     Observer&& observer = {}) {
  const stopwatch clock;
  notify(observer, stage_started{"error_estimate"});
  error_estimate_result r;
  r.sigma_deg = c.unsteady.sigma_deg;
  const auto& x = fine.compared();
  const auto [kb0, kb1] = c.frequency_domain.reduced_frequencies;
  const auto cm0 = fine.moment_at(r.sigma_deg, kb0), cm1 = fine.moment_at(r.sigma_deg, kb1);
  if (!x.bracketed || !cm0 || !cm1)
    throw invalid_input("error estimate: the frequency domain has no crossing at unsteady.sigma_deg = " +
                        std::to_string(r.sigma_deg) + " to put an error bar on");
  const double im0 = cm0->imag(), im1 = cm1->imag();
  const detail::quiet_observer<std::remove_reference_t<Observer>> quiet{observer};

  // Space: the same crossing on the coarse grid; time: c_m at (σ, k_b₀) with half the steps per
  // cycle on the case grid — both by the method that made `fine`. The two are independent: one
  // worker each.
  analysis_case half = c;
  half.frequency_domain.steps_per_cycle = std::max(16, c.forced().steps_per_cycle / 2);
  const int worker_threads = std::max(1, c.thread_count() / 2);
  std::complex<double> half_cm;
  detail::coarse_grid_result coarse;
  parallel_for(2, c.thread_count(), [&](int task) {
    if (task == 1)
      half_cm = detail::moment_at_half_steps<Model>(half, steady, fine, r.sigma_deg, kb0, worker_threads, quiet);
    else
      coarse = detail::coarse_grid_crossing<Model>(c, fine, r.sigma_deg, kb0, kb1, worker_threads, quiet);
  });
  r.coarse_ni = coarse.ni, r.coarse_nj = coarse.nj;
  if (!coarse.done) throw invalid_input("error estimate: no coarse grid of the family is usable (" + coarse.refused + ")");
  if (!coarse.refused.empty()) report(observer, "      error estimate: coarse grids refused: %s", coarse.refused.c_str());
  r.grid_ratio = static_cast<double>(c.cascade.grid.nj - 1) / (r.coarse_nj - 1);
  const auto fine_cm = *cm0;
  r.crossing = detail::two_grid_bar(x.refined, coarse.crossing, r.grid_ratio, r.assumed_order);
  r.re_cm = detail::two_grid_bar(fine_cm.real(), coarse.cm.real(), r.grid_ratio, r.assumed_order);
  r.im_cm = detail::two_grid_bar(fine_cm.imag(), coarse.cm.imag(), r.grid_ratio, r.assumed_order);

  // BDF2's error at the full steps is (f_full − f_half)/(2² − 1) (Euler implicit's: /(2 − 1)).
  // The crossing's Δτ part follows through the slope of Im{c_m} in k_b.
  const double order_time = half.frequency_domain.time_scheme == adi::time_scheme_kind::bdf2 ? 2.0 : 1.0;
  const double time_denominator = std::pow(2.0, order_time) - 1.0;
  r.re_cm.time_part = (fine_cm.real() - half_cm.real()) / time_denominator;
  r.im_cm.time_part = (fine_cm.imag() - half_cm.imag()) / time_denominator;
  const double slope = (im1 - im0) / (kb1 - kb0);
  r.crossing.time_part = -r.im_cm.time_part / slope;
  for (auto* b : {&r.crossing, &r.re_cm, &r.im_cm}) {
    b->richardson += b->time_part;
    b->time_part = std::abs(b->time_part);
  }
  r.seconds = clock.seconds();
  report(observer, "      error estimate (grid %d x %d and %d x %d, r = %.2f, p = 1 assumed; Delta tau from %d steps per cycle):",
         c.cascade.grid.ni, c.cascade.grid.nj, r.coarse_ni, r.coarse_nj, r.grid_ratio, half.frequency_domain.steps_per_cycle);
  report(observer, "      sigma = %.0f deg: k_b,F = %.4f +- %.4f (GCI %.4f, Delta tau %.5f; Richardson %.4f); Im{c_m}(k_b = %g) = "
         "%+.4f +- %.4f (Richardson %+.4f); %.1f s",
         r.sigma_deg, r.crossing.value, r.crossing.band(), r.crossing.grid_index, r.crossing.time_part, r.crossing.richardson,
         kb0, r.im_cm.value, r.im_cm.band(), r.im_cm.richardson, r.seconds);
  notify(observer, stage_finished{"error_estimate", r.seconds});
  return r;
}

}  // namespace tdflutter::study
