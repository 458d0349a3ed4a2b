#pragma once
/// \file concepts.hpp  The boundary-condition role (table in core/concepts.hpp).

#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter {

/// Sets boundary nodes of a state field from the interior (a ghost state in PyFR's sense),
/// after checking once that it fits the grid.
template <class B, class Flux>
concept boundary_condition =
    requires(const B& b, structured_field<typename Flux::state_type>& q, const grid::curvilinear_grid& g, const Flux& f) {
      b.validate(g, f);
      b.apply(q, g, f);
    };

}  // namespace tdflutter
