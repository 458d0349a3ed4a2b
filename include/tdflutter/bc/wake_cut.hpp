#pragma once
/// \file wake_cut.hpp  The slit behind a C-grid's trailing edge: both sides share the average.

#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::bc {

/// Wake cut of a C-grid (model of `boundary_condition`): nodes i and ni−1−i of the line j = 0
/// are the same point for i < wake_points. "The flow variables are averaged across the slit"
/// (paper, "Boundary conditions"): both get ½(q(i, 1) + q(ni−1−i, 1)), the mean of the nodes
/// just above and just below the cut, which is the cut value of a straight line through them.
class wake_cut {
 public:
  explicit wake_cut(int wake_points) : wake_points_(wake_points) {}

  template <class Flux>
  void validate(const grid::curvilinear_grid& g, const Flux&) const {
    if (wake_points_ < 0 || 2 * wake_points_ >= g.ni())
      throw invalid_input("wake_cut: wake_points = " + std::to_string(wake_points_) + " does not fit ni = " +
                          std::to_string(g.ni()));
  }

  template <class State, class Flux>
  void apply(structured_field<State>& q, const grid::curvilinear_grid& g, const Flux&) const {
    const int ni = g.ni();
    for (int i = 0; i < wake_points_; ++i) {
      const State mean = 0.5 * (q(i, 1) + q(ni - 1 - i, 1));
      q(i, 0) = mean;
      q(ni - 1 - i, 0) = mean;
    }
  }

 private:
  int wake_points_;
};

}  // namespace tdflutter::bc
