// expect: Motion must model tdflutter::mesh_motion
// An int does not move grids.
#include <tdflutter/adi/euler_solver.hpp>
#include <tdflutter/bc/bc_set.hpp>
#include <tdflutter/bc/supersonic_outflow.hpp>
#include <tdflutter/flux/euler.hpp>

using conditions = tdflutter::bc::bc_set<tdflutter::bc::supersonic_outflow>;
using solver_moved_by_an_int =
    tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::adi::beam_warming<>, conditions, int>;
static_assert(sizeof(solver_moved_by_an_int) > 0);
