#pragma once
/// \file bc_set.hpp  A compile-time list of boundary conditions, applied in order.

#include <tuple>
#include <utility>

#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::bc {

/// Holds one object of each boundary-condition type and applies them in the order given
/// (a later one wins at shared corner nodes, which no interior stencil reads).
template <class... Conditions>
class bc_set {
 public:
  explicit bc_set(Conditions... c) : conditions_(std::move(c)...) {}

  template <class Flux>
  void validate(const grid::curvilinear_grid& g, const Flux& flux) const {
    std::apply([&](const auto&... c) { (c.validate(g, flux), ...); }, conditions_);
  }

  template <class State, class Flux>
  void apply(structured_field<State>& q, const grid::curvilinear_grid& g, const Flux& flux) const {
    std::apply([&](const auto&... c) { (c.apply(q, g, flux), ...); }, conditions_);
  }

 private:
  std::tuple<Conditions...> conditions_;
};

template <class... Conditions>
bc_set(Conditions...) -> bc_set<Conditions...>;

}  // namespace tdflutter::bc
