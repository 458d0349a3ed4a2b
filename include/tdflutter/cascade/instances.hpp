#pragma once
/// \file instances.hpp  The passage solvers of the paper's flow models (Euler implicit and BDF2,
///                      stationary and moving grids), which programs built with the internal
///                      tdflutter_instances library take precompiled from
///                      samples/common/instances.cpp (TDFLUTTER_PRECOMPILED_STAGES); users of the
///                      installed headers instantiate them where used.

#include "tdflutter/adi/euler_solver.hpp"
#include "tdflutter/cascade/flow_model.hpp"
#include "tdflutter/cascade/passage_motion.hpp"
#include "tdflutter/motion/stationary.hpp"

#ifdef TDFLUTTER_PRECOMPILED_STAGES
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
#endif
