#pragma once
/// \file concepts.hpp  The mesh-motion role (table in core/concepts.hpp).

#include <concepts>

#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter {

/// Positions of a grid as a function of τ; grid velocities are formed by the solver's time
/// scheme from consecutive positions, so the GCL holds discretely. displace(g, τ) writes every
/// node's position at τ: the solver hands it the buffer of an older time level, not a copy of
/// the current positions (euler_solver::move_grid).
template <class M>
concept mesh_motion = requires(M m, const M& cm, grid::curvilinear_grid& g) {
  { M::moves } -> std::convertible_to<bool>;
  m.attach(g);
  cm.displace(g, 0.0);
};

}  // namespace tdflutter
