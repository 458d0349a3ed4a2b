// samples/common/instances/ — what this project's programs share, compiled once, in four
// translation units that build in parallel. Built with TDFLUTTER_SEPARATE_COMPILATION and
// TDFLUTTER_COMPILE_DEFINITIONS (core/config.hpp). Every other program of the project sees only
// declarations (`extern template` in adi/, cascade/ and study/instances.hpp). Users of the
// installed headers need none of it: without the macros everything is inline.
//
// This unit: the definitions of the non-template functions above the kernels (grid generation,
// metrics, damping fits, the settings' checks, the study stages' helpers, the writers, the linear
// theory), the sweeps and the limited dissipation's lane kernel of the 2-D Euler flux. (The case
// file's functions, which need toml++, are defined in case_file.cpp.)
#include <tdflutter/tdflutter.hpp>
#include <tdflutter/study/wheel_files.hpp>

namespace tdflutter {
template class adi::block_tridiagonal::solver<flux::euler<2>>;
template class adi::diagonal_pentadiagonal::solver<flux::euler<2>>;
template flux::lane_face_dissipation<2, 8> flux::limited_dissipation::apply_lanes<flux::euler<2>, 8>(
    const flux::euler<2>&, const flux::dissipation_coefficients&, const flux::lane_face_stencil<2, 8>&);
}  // namespace tdflutter

// The corner-flow verification case's solvers (analysis/corner_case.hpp).
template class tdflutter::euler_solver<tdflutter::flux::euler<2>, tdflutter::adi::beam_warming<tdflutter::adi::block_tridiagonal>,
                                       tdflutter::analysis::corner_conditions>;
template class tdflutter::euler_solver<tdflutter::flux::euler<2>,
                                       tdflutter::adi::beam_warming<tdflutter::adi::diagonal_pentadiagonal>,
                                       tdflutter::analysis::corner_conditions>;
