#pragma once
/// \file flutter_analysis.hpp  The paper's whole analysis of one cascade as one call: the steady
///                             flow, the frequency domain, the time domain, and what to compare.
///
///   auto result = tdflutter::study::flutter_analysis<cascade::bdf2_flow>(
///       tdflutter::study::paper_case("flat_plate"), observer);
///
/// Writers (io/study_files.hpp, render/study_pictures.hpp) turn the result into files.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/error_estimate.hpp"

#include "tdflutter/study/frequency_domain.hpp"

#include <optional>

#include "tdflutter/core/config.hpp"
#include "tdflutter/study/paper.hpp"
#include "tdflutter/study/steady.hpp"
#include "tdflutter/study/theory.hpp"
#include "tdflutter/study/time_domain.hpp"

namespace tdflutter::study {

/// Which stages to run (the steady flow always runs).
struct stages {
  bool frequency_domain = true;
  bool time_domain = true;
  bool theory = true;  ///< the linear theory beside the frequency domain (when it runs), where it applies (flat plates)
  std::vector<double> reduced_speeds;  ///< the time domain's V* (empty: flutter.reduced_speeds)
};

struct flutter_result {
  steady_result steady;
  std::optional<frequency_domain_result> frequency;
  std::optional<time_domain_result> time;
  std::optional<theory_result> theory;  ///< flat-plate cases (study::theory_not_applicable)
  std::optional<error_estimate_result> errors;  ///< frequency_domain.error_estimate
  std::optional<paper_reference> paper;
  double seconds = 0.0;
};

/// The linear theory solved ahead of stage 1 when stage 2 and the theory are to run (theory_ahead:
/// on the core time the Euler stages leave idle).
[[nodiscard]] TDFLUTTER_INLINE theory_ahead theory_ahead_of(const analysis_case& c, const stages& which)
#if TDFLUTTER_DEFINITIONS
{
  if (which.theory && which.frequency_domain && c.frequency_domain.enabled) return theory_ahead(c);
  return {};
}
#else
;
#endif

/// What goes beside stage 2's result: the linear theory (flat plates; the one solved `ahead` when
/// it was started) and the error bars; an estimate that cannot be made is reported, and the
/// answers stand without it.
template <class FrequencyModel, class Observer>
void add_theory_and_error_bars(const analysis_case& c, const stages& which, flutter_result& r, Observer& observer,
                               theory_ahead&& ahead = {}) {
  if (!r.frequency) return;
  if (which.theory && theory_not_applicable(c).empty()) r.theory = ahead.started() ? ahead.take(c, observer) : linear_theory(c, observer);
  if (c.frequency_domain.error_estimate && r.frequency->compared().bracketed) try {
      r.errors = error_estimate<FrequencyModel>(c, r.steady, *r.frequency, observer);
    } catch (const invalid_input& e) {
      report(observer, "      no error bars: %s", e.what());
    }
}

/// Where the time domain's flutter search starts: V* = 1/k_b,F of the frequency domain at the
/// case's σ (ω/ω_α ≈ 1: the paper's mass ratios barely shift the frequency); NaN without one.
[[nodiscard]] TDFLUTTER_INLINE double predicted_flutter_speed(const flutter_result& r)
#if TDFLUTTER_DEFINITIONS
{
  if (!r.frequency || !r.frequency->compared().bracketed) return NAN;
  return 1.0 / r.frequency->compared().refined;
}
#else
;
#endif

/// Stage 1 always; stage 2 with the flow model FrequencyModel when c.frequency_domain.enabled and
/// `which` asks for it (with the linear theory beside it on flat plates and its error bars when
/// c.frequency_domain.error_estimate); stage 3 with TimeModel (by default the same model: the
/// case's unsteady.time_scheme names it for case files, case_file/run.hpp).
template <class FrequencyModel, class TimeModel = FrequencyModel, class Observer = null_observer>
flutter_result flutter_analysis(const analysis_case& c, Observer&& observer = {}, const stages& which = {}) {
  const stopwatch clock;
  auto theory = theory_ahead_of(c, which);
  flutter_result r{steady_flow(c, observer), std::nullopt, std::nullopt, std::nullopt, std::nullopt, paper_reference_for(c.base), 0.0};
  if (which.frequency_domain && c.frequency_domain.enabled)
    r.frequency = frequency_domain<FrequencyModel>(c, r.steady, observer);
  add_theory_and_error_bars<FrequencyModel>(c, which, r, observer, std::move(theory));
  if (which.time_domain)
    r.time = time_domain<TimeModel>(c, r.steady, observer, which.reduced_speeds, predicted_flutter_speed(r));
  r.seconds = clock.seconds();
  return r;
}

}  // namespace tdflutter::study

// The precompiled stages (with TDFLUTTER_SEPARATE_COMPILATION), here at the top of the stage
// stack: at the end of each stage header the declarations would come before stages that include
// that header are declared.
#include "tdflutter/study/instances.hpp"
