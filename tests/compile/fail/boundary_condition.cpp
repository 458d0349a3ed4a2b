// expect: Conditions must model tdflutter::boundary_condition
// A boundary-condition set must validate and apply itself on a grid.
#include <tdflutter/adi/euler_solver.hpp>
#include <tdflutter/bc/bc_set.hpp>
#include <tdflutter/bc/supersonic_outflow.hpp>
#include <tdflutter/flux/euler.hpp>

struct no_conditions {};
using solver_without_conditions =
    tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::adi::beam_warming<>, no_conditions>;
static_assert(sizeof(solver_without_conditions) > 0);
