#pragma once
/// \file frequency_domain.hpp  Stage 2: forced pitching at every σ of the sweep and both k_b
///                             (paper figs. 6, 9b, 11), the critical σ, and the k_b where
///                             Im{c_m} = 0 there and at the time domain's σ.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/influence_sweep.hpp"

#include <atomic>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tdflutter/cascade/frequency_domain.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/study/paper.hpp"
#include "tdflutter/study/parallel.hpp"
#include "tdflutter/study/report.hpp"
#include "tdflutter/study/settings.hpp"
#include "tdflutter/study/steady.hpp"

namespace tdflutter::study {

namespace detail {
/// The run at (σ, k_b) among `runs`, nullptr if there is none.
[[nodiscard]] TDFLUTTER_INLINE const cascade::aero_coefficient* run_at(const std::vector<cascade::aero_coefficient>& runs,
                                                                       double sigma, double kb)
#if TDFLUTTER_DEFINITIONS
{
  for (const auto& p : runs)
    if (std::abs(p.sigma_deg - sigma) < 1e-9 && p.reduced_frequency == kb) return &p;
  return nullptr;
}
#else
;
#endif

/// Im{c_m} of the run at (σ, k_b) among `runs`, NaN if there is none.
[[nodiscard]] TDFLUTTER_INLINE double im_of(const std::vector<cascade::aero_coefficient>& runs, double sigma, double kb)
#if TDFLUTTER_DEFINITIONS
{
  const auto* p = run_at(runs, sigma, kb);
  return p ? p->cm.imag() : NAN;
}
#else
;
#endif
}  // namespace detail

struct frequency_domain_result {
  frequency_domain_method method = frequency_domain_method::influence;
  /// The group runs (methods groups and both): the sweep (k_b₁ then k_b₂, σ ascending), then the crossing runs.
  std::vector<cascade::aero_coefficient> coefficients;
  std::optional<influence_sweep_result> influence;      ///< methods influence and both
  double critical_sigma_deg = 0.0;                      ///< largest Im{c_m} at k_b₁
  cascade::reduced_frequency_crossing crossing;         ///< at the critical σ
  /// At unsteady.sigma_deg when it is not the critical σ (the time domain's like-for-like comparison).
  std::optional<cascade::reduced_frequency_crossing> crossing_at_case_sigma;
  /// Method both: the group runs' crossing at unsteady.sigma_deg, beside the influence answer.
  std::optional<cascade::reduced_frequency_crossing> group_crossing_at_case_sigma;
  int steps_per_cycle = 0;
  double seconds = 0.0;

  /// The crossing at the time domain's σ.
  [[nodiscard]] const cascade::reduced_frequency_crossing& compared() const {
    return crossing_at_case_sigma ? *crossing_at_case_sigma : crossing;
  }
  /// Blade 0's c_m at (σ, k_b): from the influence run at k_b, else the group run there.
  [[nodiscard]] std::optional<std::complex<double>> moment_at(double sigma_deg, double kb) const {
    if (influence)
      if (const auto* run = influence->run_at(kb)) return run->moment(sigma_deg);
    if (const auto* p = detail::run_at(coefficients, sigma_deg, kb)) return p->cm;
    return std::nullopt;
  }
};

namespace detail {

/// The forced runs of one stage: from the observer's memory (a restart) or computed, each
/// reported; a stop request is honoured before a run starts.
template <class Model, class Observer>
struct forced_runs {
  const analysis_case& c;
  const steady_result& steady;
  Observer& observer;
  cascade::forced_settings settings = c.forced();

  [[nodiscard]] cascade::aero_coefficient operator()(double sigma, double kb) const {
    if (const auto known = recall(observer, sigma, kb)) return *known;
    if (observer.stop_requested()) throw run_interrupted("stopped during the frequency-domain sweep; finished forced runs kept");
    const auto p = cascade::forced_coefficient<Model>(steady.flow, settings, sigma, kb, steady.steady.state);
    notify(observer, forced_run_done{p});
    return p;
  }

  /// σ = 0, step, … < 360° at both k_b, on c.thread_count() workers (results in task order).
  [[nodiscard]] std::vector<cascade::aero_coefficient> sweep() const {
    const auto& fd = c.frequency_domain;
    std::vector<std::pair<double, double>> tasks;
    for (const double kb : fd.reduced_frequencies)
      for (double sigma = 0.0; sigma < 360.0 - 1e-9; sigma += fd.sigma_step_deg) tasks.emplace_back(sigma, kb);
    std::vector<cascade::aero_coefficient> out(tasks.size());
    std::atomic<long> done{0};
    const long total = static_cast<long>(tasks.size());
    parallel_for(static_cast<int>(tasks.size()), c.thread_count(), [&](int k) {
      const auto [sigma, kb] = tasks[static_cast<std::size_t>(k)];
      out[static_cast<std::size_t>(k)] = (*this)(sigma, kb);
      notify(observer, progress{"frequency-domain sweep", ++done, total});
    });
    return out;
  }

  /// The zero of Im{c_m}(k_b) at σ from the bracket [lo_kb, hi_kb] (Im at both given); a
  /// bracket that does not change sign is widened by 1.5× at most four times. Every further
  /// run is appended to `runs`.
  cascade::reduced_frequency_crossing crossing(double sigma, double lo_kb, double im_low, double hi_kb, double im_high,
                                              std::vector<cascade::aero_coefficient>& runs) const {
    const auto im_at = [&](double kb) {
      runs.push_back((*this)(sigma, kb));
      return runs.back().cm.imag();
    };
    for (int widen = 0; widen < 4 && !(im_low > 0.0 && im_high < 0.0); ++widen) {
      if (im_high > 0.0) {
        lo_kb = hi_kb, im_low = im_high;
        hi_kb *= 1.5;
        im_high = im_at(hi_kb);
      } else {
        hi_kb = lo_kb, im_high = im_low;
        lo_kb /= 1.5;
        im_low = im_at(lo_kb);
      }
      report(observer, "      sigma = %.1f deg: k_b widened to [%.4f, %.4f] (Im{c_m} %+.4f, %+.4f)", sigma, lo_kb, hi_kb,
             im_low, im_high);
    }
    return cascade::find_crossing(im_at, lo_kb, im_low, hi_kb, im_high);
  }

  void print(const cascade::reduced_frequency_crossing& x, double sigma) const {
    const auto paper = paper_reference_for(c.base);
    if (x.bracketed)
      report(observer, "      sigma = %.1f deg: Im{c_m} = 0 at k_b = %.4f (linear, the paper's method), %.4f (regula falsi, %d "
             "runs); paper %.3f", sigma, x.linear, x.refined, x.runs, paper ? paper->kb_frequency : 0.0);
    else
      report(observer, "      sigma = %.1f deg: no sign change of Im{c_m} found: no crossing", sigma);
  }
};

}  // namespace detail

namespace detail {

/// The paper's way: one group run per (σ, k_b) of the sweep, the critical σ among them, and
/// regula falsi on further group runs there and at the case's σ.
template <class Model, class Runs, class Observer>
void group_sweep(const analysis_case& c, const Runs& runs, frequency_domain_result& r, Observer& observer) {
  auto& sweep = r.coefficients;
  sweep = runs.sweep();
  const auto [kb0, kb1] = c.frequency_domain.reduced_frequencies;
  const cascade::aero_coefficient* critical = nullptr;  // largest Im{c_m} at the lower k_b
  for (const auto& p : sweep)
    if (p.reduced_frequency == kb0 && (critical == nullptr || p.cm.imag() > critical->cm.imag())) critical = &p;
  r.critical_sigma_deg = critical->sigma_deg;
  const double im_lo = critical->cm.imag();  // (sweep grows below: no pointers into it after this)
  const double im_hi = im_of(sweep, r.critical_sigma_deg, kb1);
  r.crossing = runs.crossing(r.critical_sigma_deg, kb0, im_lo, kb1, im_hi, sweep);
  report(observer, "[2/4] frequency domain by groups (%d steps per cycle): critical sigma = %.1f deg, Im{c_m} = %+.4f at "
         "k_b = %.3f, %+.4f at k_b = %.3f", r.steps_per_cycle, r.critical_sigma_deg, im_lo, kb0, im_hi, kb1);
  runs.print(r.crossing, r.critical_sigma_deg);
  // The like-for-like comparison with the time domain: the crossing at its σ too.
  const double case_sigma = c.unsteady.sigma_deg;
  if (std::abs(r.critical_sigma_deg - case_sigma) > 1e-9) {
    double lo_at = im_of(sweep, case_sigma, kb0), hi_at = im_of(sweep, case_sigma, kb1);
    if (std::isnan(lo_at)) sweep.push_back(runs(case_sigma, kb0)), lo_at = sweep.back().cm.imag();
    if (std::isnan(hi_at)) sweep.push_back(runs(case_sigma, kb1)), hi_at = sweep.back().cm.imag();
    r.crossing_at_case_sigma = runs.crossing(case_sigma, kb0, lo_at, kb1, hi_at, sweep);
    runs.print(*r.crossing_at_case_sigma, case_sigma);
  }
}

/// The crossing at σ from influence runs: the paper's linear interpolation between the sweep's
/// two k_b, and the root of the C_k interpolated through every run.
[[nodiscard]] TDFLUTTER_INLINE cascade::reduced_frequency_crossing influence_crossing(const analysis_case& c,
                                                                                      const influence_sweep_result& s,
                                                                                      double sigma)
#if TDFLUTTER_DEFINITIONS
{
  const auto [kb0, kb1] = c.frequency_domain.reduced_frequencies;
  const double im0 = s.run_at(kb0)->moment(sigma).imag(), im1 = s.run_at(kb1)->moment(sigma).imag();
  cascade::reduced_frequency_crossing x;
  x.refined = s.boundary_at(sigma);
  x.bracketed = std::isfinite(x.refined);
  x.linear = im0 > 0.0 && im1 < 0.0 ? kb0 + (kb1 - kb0) * im0 / (im0 - im1) : NAN;
  x.runs = static_cast<int>(s.runs.size());
  return x;
}
#else
;
#endif

template <class Model, class Observer>
void influence_answers(const analysis_case& c, const steady_result& steady, frequency_domain_result& r, Observer& observer) {
  r.influence = influence_sweep<Model>(c, steady, observer);
  const auto& s = *r.influence;
  const auto [kb0, kb1] = c.frequency_domain.reduced_frequencies;
  r.critical_sigma_deg = s.critical_sigma_deg;
  r.crossing = influence_crossing(c, s, r.critical_sigma_deg);
  const double case_sigma = c.unsteady.sigma_deg;
  if (std::abs(r.critical_sigma_deg - case_sigma) > 1e-9) r.crossing_at_case_sigma = influence_crossing(c, s, case_sigma);
  report(observer, "[2/4] frequency domain by influence coefficients (%d steps per cycle, %s): critical "
         "sigma = %.2f deg, Im{c_m} = %+.4f at k_b = %.3f, %+.4f at k_b = %.3f", r.steps_per_cycle,
         s.runs_description().c_str(), r.critical_sigma_deg, s.run_at(kb0)->moment(r.critical_sigma_deg).imag(), kb0,
         s.run_at(kb1)->moment(r.critical_sigma_deg).imag(), kb1);
  const auto paper = paper_reference_for(c.base);
  for (const double sigma : {r.critical_sigma_deg, case_sigma}) {
    const auto x = influence_crossing(c, s, sigma);
    if (x.bracketed && std::isfinite(x.linear))
      report(observer, "      sigma = %.2f deg: Im{c_m} = 0 at k_b = %.4f (C_k interpolated through %d runs), %.4f (linear, the "
             "paper's method); paper %.3f", sigma, x.refined, x.runs, x.linear, paper ? paper->kb_frequency : 0.0);
    else if (x.bracketed)
      report(observer, "      sigma = %.2f deg: Im{c_m} = 0 at k_b = %.4f (C_k interpolated through %d runs; no sign change "
             "between the case's k_b for the paper's linear method); paper %.3f", sigma, x.refined, x.runs,
             paper ? paper->kb_frequency : 0.0);
    else
      report(observer, "      sigma = %.2f deg: no sign change of Im{c_m} within the runs' k_b: no crossing", sigma);
    if (std::abs(r.critical_sigma_deg - case_sigma) <= 1e-9) break;
  }
  report(observer, "      the row's boundary: k_b,F = %.4f at sigma = %.2f deg (by runs); interpolation error of C_k %.1e, of "
         "k_b,F(sigma) %.1e (leaving one run out)", s.worst_kb, s.worst_sigma_deg, s.interpolation_error_cm,
         s.interpolation_error_kb);
}

/// Method both: the largest difference of the influence c_m from the group runs over the sweep,
/// relative to max|c_m| over σ at that k_b (what superposition costs), and the group crossing.
template <class Observer>
void compare_methods(const analysis_case& c, const frequency_domain_result& r, Observer& observer) {
  for (const double kb : c.frequency_domain.reduced_frequencies) {
    const auto* run = r.influence->run_at(kb);
    double largest = 0.0, worst = 0.0, worst_sigma = 0.0;
    for (int s = 0; s < 360; ++s) largest = std::max(largest, std::abs(run->moment(s)));
    for (const auto& p : r.coefficients)
      if (p.reduced_frequency == kb && std::abs(run->moment(p.sigma_deg) - p.cm) > worst)
        worst = std::abs(run->moment(p.sigma_deg) - p.cm), worst_sigma = p.sigma_deg;
    report(observer, "      influence vs groups at k_b = %g: largest |c_m difference| %.4f = %.2f %% of max|c_m| %.4f (sigma = "
           "%.0f deg)", kb, worst, 100.0 * worst / largest, largest, worst_sigma);
  }
}

}  // namespace detail

/// Stage 2 with the flow model `Model` (bdf2_flow or paper_flow; case_file/run.hpp picks it
/// from frequency_domain.time_scheme), by frequency_domain.method: influence coefficients
/// (study/influence_sweep.hpp), group runs (the paper's), or both (influence answers, group runs
/// beside them for comparison). Independent runs go to c.thread_count() workers; the result
/// does not depend on their number. A stop request is honoured between forced runs (observers
/// that remember finished group runs, recall(), make a restart cheap). A group crossing beyond
/// the two k_b is bracketed by raising (or lowering) k_b by 1.5× at most four times, reported as
/// such; the influence runs widen alike.
template <class Model, class Observer = null_observer>
frequency_domain_result frequency_domain(const analysis_case& c, const steady_result& steady, Observer&& observer = {}) {
  static_assert(run_observer<std::remove_cvref_t<Observer>>, "frequency_domain: Observer must model tdflutter::run_observer");
  const stopwatch clock;
  notify(observer, stage_started{"frequency_domain"});
  const detail::forced_runs<Model, std::remove_reference_t<Observer>> runs{c, steady, observer};
  frequency_domain_result r;
  r.method = c.frequency_domain.method;
  r.steps_per_cycle = runs.settings.steps_per_cycle;
  if (r.method != frequency_domain_method::groups) detail::influence_answers<Model>(c, steady, r, observer);
  if (r.method == frequency_domain_method::groups) detail::group_sweep<Model>(c, runs, r, observer);
  if (r.method == frequency_domain_method::both) {
    frequency_domain_result groups;
    groups.steps_per_cycle = r.steps_per_cycle;
    detail::group_sweep<Model>(c, runs, groups, observer);
    r.coefficients = std::move(groups.coefficients);
    r.group_crossing_at_case_sigma = groups.compared();
    detail::compare_methods(c, r, observer);
  }
  r.seconds = clock.seconds();
  report(observer, "      %zu forced runs, %.1f s", r.coefficients.size() + (r.influence ? r.influence->runs.size() : 0), r.seconds);
  notify(observer, stage_finished{"frequency_domain", r.seconds});
  return r;
}

}  // namespace tdflutter::study
