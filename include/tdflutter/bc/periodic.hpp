#pragma once
/// \file periodic.hpp  Periodicity in i or j through one line of ghost nodes on each side.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/bc/patch.hpp"

#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::bc {

/// Periodic in one index direction (model of `boundary_condition`). The first and last lines
/// are ghost copies of the lines one inside the opposite side: q(0) = q(n−2), q(n−1) = q(1),
/// so the unique lines are 1 … n−2 and the period is n − 2 lines. The grid must repeat the
/// same way (node 0 is node n−2 translated by one period); the cascade issue's interface
/// condition between passages is the same ghost exchange between two grids.
class periodic {
 public:
  enum class direction { i, j };
  explicit periodic(direction d) : dir_(d) {}

  template <class Flux>
  void validate(const grid::curvilinear_grid& g, const Flux&) const {
    if ((dir_ == direction::i ? g.ni() : g.nj()) < 4)
      throw invalid_input("periodic: need at least 4 lines in the periodic direction (2 ghosts + 2 unique)");
  }

  template <class State, class Flux>
  void apply(structured_field<State>& q, const grid::curvilinear_grid& g, const Flux&) const {
    const int ni = g.ni(), nj = g.nj();
    if (dir_ == direction::i) {
      for (int j = 0; j < nj; ++j) {
        q(0, j) = q(ni - 2, j);
        q(ni - 1, j) = q(1, j);
      }
    } else {
      for (int i = 0; i < ni; ++i) {
        q(i, 0) = q(i, nj - 2);
        q(i, nj - 1) = q(i, 1);
      }
    }
  }

 private:
  direction dir_;
};

}  // namespace tdflutter::bc
