// samples/common/instances/ (see kernels.cpp): the second-order flow model, BDF2 — its passage
// solvers and groups (stationary and moving grids) and its forced runs' stage.
#include <tdflutter/tdflutter.hpp>

namespace tdflutter {
template class euler_solver<flux::euler<2>, cascade::precompiled::bdf2_scheme, cascade::precompiled::conditions,
                            motion::stationary>;
template class euler_solver<flux::euler<2>, cascade::precompiled::bdf2_scheme, cascade::precompiled::conditions,
                            cascade::passage_motion>;
template class cascade::passage_group<cascade::bdf2_flow>;
template class cascade::passage_group<cascade::bdf2_flow, cascade::passage_motion>;
}  // namespace tdflutter

namespace tdflutter::study {
template frequency_domain_result frequency_domain<cascade::bdf2_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                      observer_base&);
template time_domain_result time_domain<cascade::bdf2_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                            observer_base&, std::vector<double>, double);
template error_estimate_result error_estimate<cascade::bdf2_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                  const frequency_domain_result&, observer_base&);
template aerodynamic_matrices_result aerodynamic_matrices<cascade::bdf2_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                         double, std::vector<double>, matrix_source,
                                                                                         observer_base&);
template cascade::time_response response<cascade::bdf2_flow, observer_base&>(const analysis_case&, const steady_result&, double, int,
                                                                       observer_base&);
template wheel_response_result wheel_response<cascade::bdf2_flow, observer_base>(const analysis_case&, const wheel_settings&,
                                                                           const steady_result&, double, observer_base&,
                                                                           cascade::bdf2_flow::exchange_type);
template std::vector<cascade::influence_coefficients> influence_runs<cascade::bdf2_flow, observer_base&>(const analysis_case&,
                                                                                                   const steady_result&,
                                                                                                   std::vector<double>,
                                                                                                   observer_base&);
}  // namespace tdflutter::study
