#pragma once
/// \file run.hpp  The stages as a case file names them: where the names of time schemes turn
///                into flow-model types (the configuration edge; the stages themselves take the
///                type). Each stage is compiled for study::observer_base once.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/instances.hpp"

#include <cmath>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/study/flutter_analysis.hpp"

namespace tdflutter::case_file {

/// frequency_domain.time_scheme: bdf2 → cascade::bdf2_flow, euler_implicit → cascade::paper_flow.
TDFLUTTER_INLINE study::frequency_domain_result run_frequency_domain(const study::analysis_case& c, const study::steady_result& s,
                                                                     study::observer_base& o)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  if (c.frequency_domain.time_scheme == adi::time_scheme_kind::bdf2) return study::frequency_domain<cascade::bdf2_flow>(c, s, o);
  return study::frequency_domain<cascade::paper_flow>(c, s, o);
}
#else
;
#endif

/// One forced pitching run at (σ, k_b) with the case's frequency-domain settings.
TDFLUTTER_INLINE cascade::aero_coefficient run_forced_coefficient(const study::analysis_case& c, const study::steady_result& s,
                                                                  double sigma_deg, double reduced_frequency)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const auto settings = c.forced();
  if (c.frequency_domain.time_scheme == adi::time_scheme_kind::bdf2)
    return cascade::forced_coefficient<cascade::bdf2_flow>(s.flow, settings, sigma_deg, reduced_frequency, s.steady.state);
  return cascade::forced_coefficient<cascade::paper_flow>(s.flow, settings, sigma_deg, reduced_frequency, s.steady.state);
}
#else
;
#endif

/// unsteady.time_scheme: euler_implicit (the paper's) → cascade::paper_flow, bdf2 → cascade::bdf2_flow.
TDFLUTTER_INLINE study::time_domain_result run_time_domain(const study::analysis_case& c, const study::steady_result& s,
                                                           study::observer_base& o, const std::vector<double>& speeds = {},
                                                           double predicted_v_star = NAN)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  if (c.unsteady.time_scheme == adi::time_scheme_kind::bdf2)
    return study::time_domain<cascade::bdf2_flow>(c, s, o, speeds, predicted_v_star);
  return study::time_domain<cascade::paper_flow>(c, s, o, speeds, predicted_v_star);
}
#else
;
#endif

/// Stage 1, then stages 2 (with the linear theory beside it on flat plates) and 3 as `which` and
/// the case ask.
TDFLUTTER_INLINE study::flutter_result run_flutter_analysis(const study::analysis_case& c, study::observer_base& o,
                                                            const study::stages& which = {})
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const study::stopwatch clock;
  auto theory = study::theory_ahead_of(c, which);
  study::flutter_result r{study::steady_flow(c, o), std::nullopt, std::nullopt, std::nullopt, std::nullopt,
                          study::paper_reference_for(c.base), 0.0};
  if (which.frequency_domain && c.frequency_domain.enabled) r.frequency = run_frequency_domain(c, r.steady, o);
  if (c.frequency_domain.time_scheme == adi::time_scheme_kind::bdf2)  // the error bars with the sweep's scheme
    study::add_theory_and_error_bars<cascade::bdf2_flow>(c, which, r, o, std::move(theory));
  else
    study::add_theory_and_error_bars<cascade::paper_flow>(c, which, r, o, std::move(theory));
  // The frequency domain's prediction is the pitch section's (m_α alone): it seeds a pitch search
  // only. Bending–torsion has its p-k prediction in study/bending_torsion.hpp (samples/bending_torsion).
  const bool pitch = c.structure.model == study::structure_model::pitch;
  if (which.time_domain && !pitch)
    study::report(o, "      structure.model = pitch_plunge: the frequency domain above is of pitch alone; the bending-torsion "
                  "prediction (p-k on the aerodynamic matrices) is samples/bending_torsion");
  if (which.time_domain)
    r.time = run_time_domain(c, r.steady, o, which.reduced_speeds, pitch ? study::predicted_flutter_speed(r) : NAN);
  r.seconds = clock.seconds();
  return r;
}
#else
;
#endif

}  // namespace tdflutter::case_file
