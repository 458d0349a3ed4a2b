#pragma once
/// \file instances.hpp  The stage instantiations that programs built with the internal
///                      tdflutter_instances library share (compiled once in
///                      samples/common/instances/ instead of in every translation unit);
///                      with TDFLUTTER_SEPARATE_COMPILATION undefined, as for every user of the
///                      installed headers, they are instantiated where used.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/time_domain.hpp"

#include "tdflutter/study/bending_torsion.hpp"
#include "tdflutter/study/error_estimate.hpp"
#include "tdflutter/study/events.hpp"
#include "tdflutter/study/frequency_domain.hpp"
#include "tdflutter/study/steady.hpp"
#include "tdflutter/study/theory.hpp"
#include "tdflutter/study/wheel.hpp"

#if defined(TDFLUTTER_SEPARATE_COMPILATION)
namespace tdflutter::study {
extern template steady_result steady_flow<observer_base&>(const analysis_case&, observer_base&);
extern template theory_result linear_theory<observer_base&>(const analysis_case&, observer_base&);
extern template frequency_domain_result frequency_domain<cascade::bdf2_flow, observer_base&>(const analysis_case&,
                                                                                             const steady_result&, observer_base&);
extern template frequency_domain_result frequency_domain<cascade::paper_flow, observer_base&>(const analysis_case&,
                                                                                              const steady_result&, observer_base&);
extern template error_estimate_result error_estimate<cascade::bdf2_flow, observer_base&>(const analysis_case&,
                                                                                          const steady_result&,
                                                                                          const frequency_domain_result&,
                                                                                          observer_base&);
extern template error_estimate_result error_estimate<cascade::paper_flow, observer_base&>(const analysis_case&,
                                                                                           const steady_result&,
                                                                                           const frequency_domain_result&,
                                                                                           observer_base&);
extern template time_domain_result time_domain<cascade::bdf2_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                   observer_base&, std::vector<double>, double);
extern template time_domain_result time_domain<cascade::paper_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                    observer_base&, std::vector<double>, double);
extern template aerodynamic_matrices_result aerodynamic_matrices<cascade::bdf2_flow, observer_base&>(
    const analysis_case&, const steady_result&, double, std::vector<double>, matrix_source, observer_base&);
extern template aerodynamic_matrices_result aerodynamic_matrices<cascade::paper_flow, observer_base&>(
    const analysis_case&, const steady_result&, double, std::vector<double>, matrix_source, observer_base&);
extern template cascade::time_response response<cascade::bdf2_flow, observer_base&>(const analysis_case&, const steady_result&, double,
                                                                                   int, observer_base&);
extern template cascade::time_response response<cascade::paper_flow, observer_base&>(const analysis_case&, const steady_result&, double,
                                                                                    int, observer_base&);
extern template wheel_response_result wheel_response<cascade::bdf2_flow, observer_base>(const analysis_case&, const wheel_settings&,
                                                                                       const steady_result&, double, observer_base&,
                                                                                       cascade::bdf2_flow::exchange_type);
extern template wheel_response_result wheel_response<cascade::paper_flow, observer_base>(const analysis_case&, const wheel_settings&,
                                                                                        const steady_result&, double, observer_base&,
                                                                                        cascade::paper_flow::exchange_type);
extern template std::vector<cascade::influence_coefficients> influence_runs<cascade::bdf2_flow, observer_base&>(
    const analysis_case&, const steady_result&, std::vector<double>, observer_base&);
extern template std::vector<cascade::influence_coefficients> influence_runs<cascade::paper_flow, observer_base&>(
    const analysis_case&, const steady_result&, std::vector<double>, observer_base&);
}  // namespace tdflutter::study
#endif
