// expect: Flux must model tdflutter::flux_policy
// A flux without Jacobian and eigen-system is not a flux_policy: the solver says so.
#include <tdflutter/adi/euler_solver.hpp>
#include <tdflutter/bc/bc_set.hpp>
#include <tdflutter/bc/supersonic_outflow.hpp>
#include <tdflutter/flux/euler.hpp>

struct not_a_flux {
  static constexpr int dim = 2, nvars = 4;
  using state_type = tdflutter::conserved<2>;
  using face_type = tdflutter::face<2>;
  using matrix_type = Eigen::Matrix4d;
  tdflutter::ideal_gas gas{};
};
using conditions = tdflutter::bc::bc_set<tdflutter::bc::supersonic_outflow>;
template class tdflutter::euler_solver<not_a_flux, tdflutter::adi::beam_warming<>, conditions>;
