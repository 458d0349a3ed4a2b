// samples/common/instances.cpp — the study stages the command line, the samples and the tests
// share, instantiated once for study::observer_base (study/instances.hpp declares them extern
// in every program built with TDFLUTTER_PRECOMPILED_STAGES), so the heavy solver templates are
// compiled in one translation unit instead of in each program. Users of the installed headers
// do not need it: without the macro every stage instantiates where it is used.
#include <tdflutter/study/instances.hpp>

namespace tdflutter::study {
template steady_result steady_flow<observer_base&>(const analysis_case&, observer_base&);
template frequency_domain_result frequency_domain<cascade::bdf2_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                      observer_base&);
template frequency_domain_result frequency_domain<cascade::paper_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                                       observer_base&);
template time_domain_result time_domain<cascade::paper_flow, observer_base&>(const analysis_case&, const steady_result&,
                                                                             observer_base&, std::vector<double>);
}  // namespace tdflutter::study

template class tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::cascade::precompiled::euler_implicit_scheme,
                                       tdflutter::cascade::precompiled::conditions, tdflutter::motion::stationary>;
template class tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::cascade::precompiled::euler_implicit_scheme,
                                       tdflutter::cascade::precompiled::conditions, tdflutter::cascade::passage_motion>;
template class tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::cascade::precompiled::bdf2_scheme,
                                       tdflutter::cascade::precompiled::conditions, tdflutter::motion::stationary>;
template class tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::cascade::precompiled::bdf2_scheme,
                                       tdflutter::cascade::precompiled::conditions, tdflutter::cascade::passage_motion>;
