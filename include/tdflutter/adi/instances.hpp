#pragma once
/// \file instances.hpp  The line sweeps and the limited dissipation's lane kernel of the 2-D Euler
///                      flux, which every solver type shares: with TDFLUTTER_SEPARATE_COMPILATION
///                      (core/config.hpp) they are declared `extern template` here and compiled
///                      once in samples/common/instances/.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/adi/diagonal_pentadiagonal.hpp"

#include "tdflutter/adi/block_tridiagonal.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/flux/dissipation.hpp"
#include "tdflutter/flux/euler.hpp"

#if defined(TDFLUTTER_SEPARATE_COMPILATION)
extern template class tdflutter::adi::block_tridiagonal::solver<tdflutter::flux::euler<2>>;
extern template class tdflutter::adi::diagonal_pentadiagonal::solver<tdflutter::flux::euler<2>>;
extern template tdflutter::flux::lane_face_dissipation<2, 8>
tdflutter::flux::limited_dissipation::apply_lanes<tdflutter::flux::euler<2>, 8>(const tdflutter::flux::euler<2>&,
                                                                                 const tdflutter::flux::dissipation_coefficients&,
                                                                                 const tdflutter::flux::lane_face_stencil<2, 8>&);
#endif
