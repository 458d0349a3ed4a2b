#pragma once
/// \file influence_sweep.hpp  Stage 2 by influence coefficients: one forced run per k_b gives
///                            c_m at every σ (cascade/influence_run.hpp); Im{c_m}(σ) on a fine σ
///                            grid, the critical σ as its maximum, the stability boundary
///                            k_b,F(σ), and the worst σ of the row with its k_b,F.
///
/// Runs at the sweep's two k_b come first (in parallel). The row's boundary — the k_b where
/// max_σ Im{c_m}(σ) changes sign — is then found by runs: each new run is placed at the root of
/// the C_k interpolated in k_b through the runs so far (cascade::interpolate_in_frequency), until
/// a run itself has |max_σ Im{c_m}| below the tolerance or the interpolated root moves by less
/// than 0.1 % when the last run joins. The root runs leave out the check blades — the window's
/// outermost passage on each side — when the sweep's runs showed their C_k to vanish (below
/// `negligible_coefficient`): over the chord the wedge reaches only the blades inside, and from
/// behind the trailing-edge plane nothing returns upstream (cascade/influence_run.hpp); on the
/// flat plate the narrow window's C_k agree with the wide one's to 1e-9. Every other k_b,F (at
/// the critical σ, at the case's σ, the whole curve on the σ grid) is the root of the
/// interpolated C_k; its error is measured by leaving each interior run out and predicting it
/// from the others.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/cascade/influence_run.hpp"

#include "tdflutter/study/settings.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <deque>
#include <string>
#include <type_traits>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/study/events.hpp"
#include "tdflutter/study/parallel.hpp"
#include "tdflutter/study/report.hpp"
#include "tdflutter/study/steady.hpp"

namespace tdflutter::study {

/// The largest Im{c_m} over σ of one set of C_k: a 1° scan, then golden-section refinement.
struct sigma_maximum {
  double sigma_deg = 0.0;
  double im_cm = 0.0;
};

[[nodiscard]] TDFLUTTER_INLINE sigma_maximum largest_im_cm(const cascade::influence_coefficients& c)
#if TDFLUTTER_DEFINITIONS
{
  const auto im = [&](double s) { return c.moment(s).imag(); };
  double best = 0.0;
  for (int s = 1; s < 360; ++s)
    if (im(s) > im(best)) best = s;
  // Im{c_m}(σ) is a trigonometric polynomial: smooth, one maximum within ±1° of the scan's.
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = best - 1.0, b = best + 1.0;
  for (int n = 0; n < 60; ++n) {
    const double left = b - ratio * (b - a), right = a + ratio * (b - a);
    if (im(left) > im(right)) b = right;
    else a = left;
  }
  const double refined = 0.5 * (a + b);
  if (im(refined) > im(best)) best = refined;
  return {std::fmod(best + 360.0, 360.0), im(best)};
}
#else
;
#endif

/// The first + → − sign change of f on [lo, hi] (scan of 400 intervals, then bisection to
/// 1e-12); NaN if there is none.
[[nodiscard]] TDFLUTTER_INLINE double downward_root(const std::function<double(double)>& f, double lo, double hi)
#if TDFLUTTER_DEFINITIONS
{
  constexpr int intervals = 400;
  double a = lo, fa = f(a);
  for (int m = 1; m <= intervals; ++m) {
    double b = lo + (hi - lo) * m / intervals;
    const double fb = f(b);
    if (fa > 0.0 && fb <= 0.0) {
      for (int it = 0; it < 60 && b - a > 1e-12; ++it) {
        const double mid = 0.5 * (a + b);
        if (f(mid) > 0.0) a = mid;
        else b = mid;
      }
      return 0.5 * (a + b);
    }
    a = b, fa = fb;
  }
  return NAN;
}
#else
;
#endif

/// |C_k| (per radian, c_m and c_l) below which the window's outermost blades count as unreached:
/// a tenth of the window-invariance bar of issue 17 (1e-4).
inline constexpr double negligible_coefficient = 1e-5;

struct influence_sweep_result {
  cascade::influence_window window;
  cascade::influence_window root_window;              ///< of the root-finding runs (window, or narrowed)
  std::vector<cascade::influence_coefficients> runs;  ///< the sweep's k_b (k_b ascending after a widening), then the root-finding's
  double critical_sigma_deg = 0.0;                    ///< largest Im{c_m} at the first k_b
  double worst_sigma_deg = NAN;                       ///< the row's: where Im{c_m} = 0 at the highest k_b
  double worst_kb = NAN;                              ///< k_b,F there (by runs)
  double sigma_step_deg = 1.0;
  std::vector<double> boundary_kb;                    ///< k_b,F(σ) at σ = n·sigma_step_deg (NaN: no sign change in the runs' span)
  double interpolation_error_cm = NAN;                ///< max |ΔC_k| (c_m) leaving one interior run out
  double interpolation_error_kb = NAN;                ///< max |Δk_b,F| over σ leaving one interior run out
  double seconds = 0.0;

  /// "4 runs of 5 passages", or "2 runs of 5 passages and 2 of 3" when the root runs were narrowed.
  [[nodiscard]] std::string runs_description() const {
    int wide = 0;
    for (const auto& r : runs) wide += r.passages == window.passages();
    const int narrow = static_cast<int>(runs.size()) - wide;
    std::string d = std::to_string(wide) + (wide == 1 ? " run" : " runs") + " of " + std::to_string(window.passages());
    d += " passages";
    if (narrow > 0) d += " and " + std::to_string(narrow) + " of " + std::to_string(root_window.passages());
    return d;
  }
  /// C_k at any k_b of the runs' span.
  [[nodiscard]] cascade::influence_coefficients at(double kb) const { return cascade::interpolate_in_frequency(runs, kb); }
  /// The run at exactly `kb`, nullptr if none.
  [[nodiscard]] const cascade::influence_coefficients* run_at(double kb) const {
    for (const auto& r : runs)
      if (r.reduced_frequency == kb) return &r;
    return nullptr;
  }
  [[nodiscard]] double lowest_kb() const {
    double k = runs.front().reduced_frequency;
    for (const auto& r : runs) k = std::min(k, r.reduced_frequency);
    return k;
  }
  [[nodiscard]] double highest_kb() const {
    double k = runs.front().reduced_frequency;
    for (const auto& r : runs) k = std::max(k, r.reduced_frequency);
    return k;
  }
  /// k_b,F at σ from the interpolated C_k over the runs' span (NaN: no sign change there).
  [[nodiscard]] double boundary_at(double sigma_deg, const std::vector<cascade::influence_coefficients>* from = nullptr) const {
    const auto& set = from ? *from : runs;
    // Im{c_m}(σ) is linear in the C_k: interpolate each run's value at σ, not the C_k.
    std::vector<double> im(set.size());
    for (std::size_t n = 0; n < set.size(); ++n) im[n] = set[n].moment(sigma_deg).imag();
    return downward_root([&](double kb) { return cascade::nearest_weights(set, kb).apply([&](std::size_t a) { return im[a]; }); },
                         lowest_kb(), highest_kb());
  }
};

/// The window of case c: frequency_domain.window when set, else from the Mach-wave geometry.
[[nodiscard]] TDFLUTTER_INLINE cascade::influence_window influence_window_of(const analysis_case& c)
#if TDFLUTTER_DEFINITIONS
{
  const auto& w = c.frequency_domain.window;
  if (w[0] > 0 || w[1] > 0) return {w[0], w[1]};
  return cascade::mach_wave_window(c.cascade);
}
#else
;
#endif

namespace detail {

/// The sweep's influence runs in the order they were started, where each started from and the
/// flow it ended with. A later run starts from the nearest one in k_b (continuation: only the
/// change of frequency is then a transient); the first two start from the steady flow (they run
/// at once). A run recalled from a run folder has no flow; when a later run needs it, it is run
/// again from its own start — the runs are deterministic — so a restarted sweep gives the
/// uninterrupted one's answers.
template <class Model, class Observer>
class influence_runs {
 public:
  influence_runs(const analysis_case& c, const steady_result& steady, Observer& observer)
      : steady_(steady), settings_(c.forced()), threads_(c.thread_count()), observer_(observer) {}

  /// The case's two k_b from the steady flow, side by side on half the threads each.
  std::vector<cascade::influence_coefficients> first(double kb0, double kb1, const cascade::influence_window& window) {
    history_.push_back({kb0, window, -1, {}});
    history_.push_back({kb1, window, -1, {}});
    std::vector<cascade::influence_coefficients> runs(2);
    parallel_for(2, threads_, [&](int k) {
      runs[static_cast<std::size_t>(k)] = run(static_cast<std::size_t>(k), std::max(1, threads_ / 2));
    });
    return runs;
  }

  /// A run at `kb`, continued from the nearest run so far, on every thread.
  cascade::influence_coefficients continued(double kb, const cascade::influence_window& window) {
    int from = 0;
    for (std::size_t j = 1; j < history_.size(); ++j)
      if (std::abs(history_[j].kb - kb) < std::abs(history_[static_cast<std::size_t>(from)].kb - kb)) from = static_cast<int>(j);
    history_.push_back({kb, window, from, {}});
    return run(history_.size() - 1, threads_);
  }

 private:
  struct started {
    double kb;
    cascade::influence_window window;
    int from;  ///< index of the run it continued (−1: the steady flow)
    cascade::influence_state flow;
  };

  /// Runs entry h on `group_threads` and keeps its final flow.
  cascade::influence_coefficients execute(started& h, int group_threads) {
    if (h.from < 0)
      return cascade::influence_run<Model>(steady_.flow, settings_, h.kb, steady_.steady.state, h.window, group_threads, {},
                                           &h.flow);
    return cascade::continued_influence_run<Model>(steady_.flow, settings_, h.kb, flow_of(h.from), h.window, group_threads, {},
                                                   &h.flow);
  }
  const cascade::influence_state& flow_of(int j) {
    auto& h = history_[static_cast<std::size_t>(j)];
    if (h.flow.passages.empty()) {
      (void)execute(h, threads_);
      report(observer_, "      influence run at k_b = %.5f run again for its final flow (it was taken from the run folder)", h.kb);
    }
    return h.flow;
  }
  cascade::influence_coefficients run(std::size_t slot, int group_threads) {
    auto& h = history_[slot];
    if (auto known = recall_influence(observer_, h.kb)) return *known;
    if (observer_.stop_requested()) throw run_interrupted("stopped during the influence runs; finished runs kept");
    auto ic = execute(h, group_threads);
    notify(observer_, influence_run_done{ic});
    char start[64] = "";
    if (h.from >= 0)
      std::snprintf(start, sizeof start, " from the flow at k_b = %.5f", history_[static_cast<std::size_t>(h.from)].kb);
    report(observer_, "      influence run at k_b = %.5f%s: %d passages, %d cycles%s; max|C_k| (c_m) = %.4f, |C_k| of the "
                      "outermost blades %.1e, %.1e", h.kb, start, ic.passages, ic.cycles, ic.periodic ? "" : " (not periodic)",
           ic.largest_moment(), std::abs(ic.terms.front().cm), std::abs(ic.terms.back().cm));
    return ic;
  }

  const steady_result& steady_;
  cascade::forced_settings settings_;
  int threads_;
  Observer& observer_;
  std::deque<started> history_;  // a deque: references to entries stay valid as runs are added
};

/// The root runs' window: a window set by hand as set; the Mach-wave window without its check
/// blades if they carried nothing (|C_k| < negligible_coefficient) in every run so far.
[[nodiscard]] TDFLUTTER_INLINE cascade::influence_window root_window_of(const analysis_case& c, const influence_sweep_result& r)
#if TDFLUTTER_DEFINITIONS
{
  const auto outer_vanish = [](const cascade::influence_coefficients& ic) {
    for (const auto& t : {ic.terms.front(), ic.terms.back()})
      if (!(std::abs(t.cm) < negligible_coefficient && std::abs(t.cl) < negligible_coefficient)) return false;
    return true;
  };
  const bool automatic = !(c.frequency_domain.window[0] > 0 || c.frequency_domain.window[1] > 0);
  if (automatic && r.window.below > 1 && r.window.above > 1 && std::all_of(r.runs.begin(), r.runs.end(), outer_vanish))
    return r.window.narrowed();
  return r.window;
}
#else
;
#endif

/// The interpolation errors of r (C_k of c_m, k_b,F over σ): each interior run left out and
/// predicted from the others.
TDFLUTTER_INLINE void measure_interpolation_error(influence_sweep_result& r)
#if TDFLUTTER_DEFINITIONS
{
  const int count = static_cast<int>(r.boundary_kb.size());
  double error_cm = 0.0, error_kb = 0.0;
  bool measured = false;
  for (std::size_t m = 0; m < r.runs.size(); ++m) {
    const double kb = r.runs[m].reduced_frequency;
    if (kb <= r.lowest_kb() || kb >= r.highest_kb() || r.runs.size() < 3) continue;
    auto others = r.runs;
    others.erase(others.begin() + static_cast<long>(m));
    const auto predicted = cascade::interpolate_in_frequency(others, kb);
    for (const auto& t : predicted.terms) error_cm = std::max(error_cm, std::abs(t.cm - r.runs[m].of(t.k).cm));
    for (int n = 0; n < count; n += 5) {
      const double a = r.boundary_kb[static_cast<std::size_t>(n)], b = r.boundary_at(n * r.sigma_step_deg, &others);
      if (std::isfinite(a) && std::isfinite(b)) error_kb = std::max(error_kb, std::abs(a - b));
    }
    measured = true;
  }
  if (measured) r.interpolation_error_cm = error_cm, r.interpolation_error_kb = error_kb;
}
#else
;
#endif

}  // namespace detail

/// Stage 2 by influence runs of the flow model `Model`, from the steady flow `steady` of case c.
template <class Model, class Observer = null_observer>
influence_sweep_result influence_sweep(const analysis_case& c, const steady_result& steady, Observer&& observer = {}) {
  const stopwatch clock;
  influence_sweep_result r;
  r.window = influence_window_of(c);
  const auto [kb0, kb1] = c.frequency_domain.reduced_frequencies;
  detail::influence_runs<Model, std::remove_reference_t<Observer>> runs(c, steady, observer);
  report(observer, "      influence window: %d passages (%d below, %d above the moving blade)%s", r.window.passages(),
         r.window.below, r.window.above, c.frequency_domain.window[0] > 0 ? " as set" : " from the Mach-wave geometry");
  r.runs = runs.first(kb0, kb1, r.window);
  r.critical_sigma_deg = largest_im_cm(r.runs[0]).sigma_deg;

  // The row's boundary by runs: a bracket that does not change sign is widened like the group
  // sweep's (1.5×, at most four times); then each run at the interpolated root.
  const auto worst = [](const cascade::influence_coefficients& ic) { return largest_im_cm(ic).im_cm; };
  for (int widen = 0; widen < 4 && !(worst(r.runs[0]) > 0.0 && worst(r.runs[1]) < 0.0); ++widen) {
    const bool up = worst(r.runs[1]) > 0.0;
    r.runs.push_back(runs.continued((up ? r.highest_kb() : r.lowest_kb()) * (up ? 1.5 : 1.0 / 1.5), r.window));
    std::sort(r.runs.begin(), r.runs.end(), [](auto& a, auto& b) { return a.reduced_frequency < b.reduced_frequency; });
    report(observer, "      k_b widened to [%.4f, %.4f]", r.lowest_kb(), r.highest_kb());
  }
  r.root_window = detail::root_window_of(c, r);
  if (r.root_window.passages() < r.window.passages())
    report(observer, "      the outermost blades' |C_k| < %.0e in every run: the root runs use %d passages (%d below, %d above)",
           negligible_coefficient, r.root_window.passages(), r.root_window.below, r.root_window.above);
  // Runs at the interpolated root until a run has |Im{c_m}| < 1e-4 (the group sweep's regula
  // falsi tolerance) or the root moves by less than 0.1 % when the last run joins the
  // interpolation (it converges superlinearly: on the flat plate 1.8 %, then 0.06 %).
  const double tolerance = 1e-4, settled = 1e-3;
  const auto row = [&](double kb) { return worst(r.at(kb)); };
  double previous = NAN;
  for (int n = 0; n <= 6; ++n) {
    const auto done = std::find_if(r.runs.begin(), r.runs.end(), [&](auto& x) { return std::abs(worst(x)) < tolerance; });
    if (done != r.runs.end()) {
      r.worst_kb = done->reduced_frequency;
      break;
    }
    r.worst_kb = downward_root(row, r.lowest_kb(), r.highest_kb());  // the interpolated root if the runs end here
    if (!std::isfinite(r.worst_kb) || n == 6 || std::abs(r.worst_kb - previous) < settled * r.worst_kb) break;
    r.runs.push_back(runs.continued(r.worst_kb, r.root_window));
    previous = r.worst_kb;
  }
  if (std::isfinite(r.worst_kb)) r.worst_sigma_deg = largest_im_cm(r.at(r.worst_kb)).sigma_deg;

  // The whole boundary from the interpolated C_k, and its error leaving each interior run out.
  const int count = static_cast<int>(std::lround(360.0 / r.sigma_step_deg));
  for (int n = 0; n < count; ++n) r.boundary_kb.push_back(r.boundary_at(n * r.sigma_step_deg));
  detail::measure_interpolation_error(r);
  r.seconds = clock.seconds();
  return r;
}

}  // namespace tdflutter::study
