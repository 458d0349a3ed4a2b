#pragma once
/// \file corner_case.hpp  The compression/expansion corner of the verification runs (wedge
///                        sample, ctest exact/compression_corner, bench): the wall y = 0 turning at
///                        x = 0 (grid::corner), supersonic inflow on the left, the freestream
///                        held on top, supersonic outflow on the right, a slip wall below.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/bc/slip_wall.hpp"

#include "tdflutter/adi/euler_solver.hpp"
#include "tdflutter/bc/bc_set.hpp"
#include "tdflutter/bc/prescribed_state.hpp"
#include "tdflutter/bc/supersonic_inflow.hpp"
#include "tdflutter/bc/supersonic_outflow.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/core/state.hpp"
#include "tdflutter/flux/euler.hpp"

namespace tdflutter::analysis {

using corner_conditions = bc::bc_set<bc::supersonic_inflow<conserved<2>>, bc::prescribed_state<conserved<2>>,
                                     bc::supersonic_outflow, bc::slip_wall>;

[[nodiscard]] TDFLUTTER_INLINE corner_conditions make_corner_conditions(const conserved<2>& inflow)
#if TDFLUTTER_DEFINITIONS
{
  return corner_conditions{bc::supersonic_inflow<conserved<2>>(inflow, {{bc::side::i_min}}),
                           bc::prescribed_state<conserved<2>>(inflow, {{bc::side::j_max}}),
                           bc::supersonic_outflow({{bc::side::i_max}}), bc::slip_wall({{bc::side::j_min}})};
}
#else
;
#endif

/// The corner's solver with the sweep `Sweep`, local time steps for the steady state.
template <class Sweep>
using corner_solver = euler_solver<flux::euler<2>, adi::beam_warming<Sweep>, corner_conditions>;

}  // namespace tdflutter::analysis

#if defined(TDFLUTTER_SEPARATE_COMPILATION)
extern template class tdflutter::euler_solver<tdflutter::flux::euler<2>,
                                              tdflutter::adi::beam_warming<tdflutter::adi::block_tridiagonal>,
                                              tdflutter::analysis::corner_conditions>;
extern template class tdflutter::euler_solver<tdflutter::flux::euler<2>,
                                              tdflutter::adi::beam_warming<tdflutter::adi::diagonal_pentadiagonal>,
                                              tdflutter::analysis::corner_conditions>;
#endif
