// expect: Conditions must model tdflutter::boundary_condition
// A boundary-condition set must validate and apply itself on a grid.
#include <tdflutter/tdflutter.hpp>

struct no_conditions {};
using solver = tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::adi::beam_warming<>, no_conditions>;
static_assert(sizeof(solver) > 0);
