#pragma once
/// \file exchange.hpp  Passage-to-passage interface exchanges, a policy of the passage group.

#include <span>

#include "tdflutter/grid/c_grid_layout.hpp"

namespace tdflutter::cascade {

/// The paper's multipassage exchange (model of `interface_exchange`): passage k's ghost lines
/// nj, nj+1 are passage k∓1's interior lines nj−2, nj−3 at the same time level (the lower
/// neighbour over the lower periodic line, the upper over the upper), node for node through the
/// mirror map of the stacked C-grids; passage 0's lower neighbour is the last passage and vice
/// versa, which is periodicity across the group. All passages are read before any is written
/// only in the sense that matters: ghost lines are never read by the lines copied, so the
/// passage order cannot change the result. Over the fan the inlet condition holds the ghosts.
/// No state of its own: save/load write nothing.
struct matched_ring {
  template <class Solver>
  void exchange(std::span<Solver> passages, const grid::c_grid_layout& l) const {
    const int n = static_cast<int>(passages.size()), ni = l.ni, nj = l.nj;
    for (int k = 0; k < n; ++k) {
      auto& q = passages[static_cast<std::size_t>(k)].state();
      const auto& below = passages[static_cast<std::size_t>((k + n - 1) % n)].state();
      const auto& above = passages[static_cast<std::size_t>((k + 1) % n)].state();
      for (int i = 0; i < ni; ++i) {
        if (i >= l.fan_first && i <= l.fan_last) continue;
        const auto& neighbour = i < l.fan_first ? below : above;
        const int m = l.mirror(i);
        q(i, nj) = neighbour(m, nj - 2);
        q(i, nj + 1) = neighbour(m, nj - 3);
      }
    }
  }
  template <class Writer>
  void save(Writer&) const {}
  template <class Reader>
  void load(Reader&) {}
};

}  // namespace tdflutter::cascade
