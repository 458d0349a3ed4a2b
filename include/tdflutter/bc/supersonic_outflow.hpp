#pragma once
/// \file supersonic_outflow.hpp  Supersonic exit: first-order extrapolation (paper, "Boundary conditions").

#include <vector>

#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/bc/patch.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::bc {

/// q_boundary = q_first_interior (model of `boundary_condition`). All characteristics leave a
/// supersonic exit, so nothing is specified; zeroth-order extrapolation is the paper's
/// "simple first order model" (its error is first order in the spacing).
class supersonic_outflow {
 public:
  explicit supersonic_outflow(std::vector<patch> patches) : patches_(std::move(patches)) {}

  template <class Flux>
  void validate(const grid::curvilinear_grid& g, const Flux&) const {
    for (const auto& p : patches_) p.validate(g.ni(), g.nj(), "supersonic_outflow");
  }

  template <class State, class Flux>
  void apply(structured_field<State>& q, const grid::curvilinear_grid& g, const Flux&) const {
    for (const auto& p : patches_)
      for_each_node(p, g.ni(), g.nj(), [&](const patch_node& n) { q(n.i, n.j) = q(n.i1, n.j1); });
  }

 private:
  std::vector<patch> patches_;
};

}  // namespace tdflutter::bc
