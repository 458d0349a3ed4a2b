#pragma once
/// \file prescribed_state.hpp  Boundary nodes held at given states (all variables specified).

#include <utility>
#include <vector>

#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/bc/patch.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::bc {

/// Every variable specified at every patch node (model of `boundary_condition`). Used for
/// far-field freestream and for manufactured solutions; supersonic_inflow is the special case
/// that also checks the flow enters supersonically. States may vary from node to node.
template <class State>
class prescribed_state {
 public:
  prescribed_state(State uniform, std::vector<patch> patches) : uniform_(std::move(uniform)), patches_(std::move(patches)) {}

  /// Per-node states from a callable (x, y) → State, evaluated once when the grid is known.
  template <class F>
  prescribed_state(F&& state_at, std::vector<patch> patches, const grid::curvilinear_grid& g)
      : patches_(std::move(patches)) {
    for (const auto& p : patches_) {
      p.validate(g.ni(), g.nj(), "prescribed_state");
      for_each_node(p, g.ni(), g.nj(), [&](const patch_node& n) { values_.push_back(state_at(g.x()(n.i, n.j), g.y()(n.i, n.j))); });
    }
  }

  template <class Flux>
  void validate(const grid::curvilinear_grid& g, const Flux&) const {
    for (const auto& p : patches_) p.validate(g.ni(), g.nj(), "prescribed_state");
  }

  template <class Flux>
  void apply(structured_field<State>& q, const grid::curvilinear_grid& g, const Flux&) const {
    std::size_t k = 0;
    for (const auto& p : patches_)
      for_each_node(p, g.ni(), g.nj(), [&](const patch_node& n) { q(n.i, n.j) = values_.empty() ? uniform_ : values_[k++]; });
  }

  [[nodiscard]] const std::vector<patch>& patches() const { return patches_; }

 private:
  State uniform_ = State::Zero();
  std::vector<State> values_;
  std::vector<patch> patches_;
};

}  // namespace tdflutter::bc
