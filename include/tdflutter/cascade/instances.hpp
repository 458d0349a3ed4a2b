#pragma once
/// \file instances.hpp  The passage solvers and groups of the paper's flow models (Euler implicit and BDF2,
///                      stationary and moving grids), which programs built with the internal
///                      tdflutter_instances library take precompiled from
///                      samples/common/instances/ (TDFLUTTER_SEPARATE_COMPILATION); users of the
///                      installed headers instantiate them where used.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/cascade/passage_motion.hpp"

#include "tdflutter/adi/euler_solver.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/cascade/flow_model.hpp"
#include "tdflutter/cascade/passage_group.hpp"
#include "tdflutter/motion/stationary.hpp"

#if defined(TDFLUTTER_SEPARATE_COMPILATION)
namespace tdflutter::cascade::precompiled {
using conditions = supersonic_passage::set_type<conserved<2>>;
using euler_implicit_scheme = paper_flow::scheme_type;
using bdf2_scheme = bdf2_flow::scheme_type;
}  // namespace tdflutter::cascade::precompiled

extern template class tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::cascade::precompiled::euler_implicit_scheme,
                                              tdflutter::cascade::precompiled::conditions, tdflutter::motion::stationary>;
extern template class tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::cascade::precompiled::euler_implicit_scheme,
                                              tdflutter::cascade::precompiled::conditions, tdflutter::cascade::passage_motion>;
extern template class tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::cascade::precompiled::bdf2_scheme,
                                              tdflutter::cascade::precompiled::conditions, tdflutter::motion::stationary>;
extern template class tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::cascade::precompiled::bdf2_scheme,
                                              tdflutter::cascade::precompiled::conditions, tdflutter::cascade::passage_motion>;
extern template class tdflutter::cascade::passage_group<tdflutter::cascade::paper_flow>;
extern template class tdflutter::cascade::passage_group<tdflutter::cascade::paper_flow, tdflutter::cascade::passage_motion>;
extern template class tdflutter::cascade::passage_group<tdflutter::cascade::bdf2_flow>;
extern template class tdflutter::cascade::passage_group<tdflutter::cascade::bdf2_flow, tdflutter::cascade::passage_motion>;
#endif
