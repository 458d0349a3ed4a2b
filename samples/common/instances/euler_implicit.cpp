// samples/common/instances/ (see kernels.cpp): the paper's flow model, Euler implicit — its
// passage solvers and groups (stationary and moving grids), its forced runs' stage and the
// time domain; and the steady stage and the linear theory beside the frequency domain.
#include <tdflutter/tdflutter.hpp>

namespace tdflutter {
template class euler_solver<flux::euler<2>, cascade::precompiled::euler_implicit_scheme, cascade::precompiled::conditions,
                            motion::stationary>;
template class euler_solver<flux::euler<2>, cascade::precompiled::euler_implicit_scheme, cascade::precompiled::conditions,
                            cascade::passage_motion>;
template class cascade::passage_group<cascade::paper_flow>;
template class cascade::passage_group<cascade::paper_flow, cascade::passage_motion>;
}  // namespace tdflutter

namespace tdflutter::study {
template steady_result steady_flow<observer_base&>(const analysis_case&, observer_base&);
template theory_result linear_theory<observer_base&>(const analysis_case&, observer_base&);
template frequency_domain_result frequency_domain<cascade::paper_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                       observer_base&);
template error_estimate_result error_estimate<cascade::paper_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                   const frequency_domain_result&, observer_base&);
template time_domain_result time_domain<cascade::paper_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                             observer_base&, std::vector<double>, double);
template aerodynamic_matrices_result aerodynamic_matrices<cascade::paper_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                         double, std::vector<double>, matrix_source,
                                                                                         observer_base&);
template cascade::time_response response<cascade::paper_flow, observer_base&>(const analysis_case&, const steady_result&, double, int,
                                                                       observer_base&);
template wheel_response_result wheel_response<cascade::paper_flow, observer_base>(const analysis_case&, const wheel_settings&,
                                                                           const steady_result&, double, observer_base&,
                                                                           cascade::paper_flow::exchange_type);
template std::vector<cascade::influence_coefficients> influence_runs<cascade::paper_flow, observer_base&>(const analysis_case&,
                                                                                                   const steady_result&,
                                                                                                   std::vector<double>,
                                                                                                   observer_base&);
}  // namespace tdflutter::study
