#pragma once
/// \file patch.hpp  Where a boundary condition applies: a range of nodes on one side of a grid.

#include <string>

#include "tdflutter/core/error.hpp"

namespace tdflutter::bc {

enum class side { i_min, i_max, j_min, j_max };

[[nodiscard]] inline const char* to_string(side s) {
  switch (s) {
    case side::i_min: return "i_min";
    case side::i_max: return "i_max";
    case side::j_min: return "j_min";
    case side::j_max: return "j_max";
  }
  return "?";
}

/// Nodes `first` … `last` (inclusive, counted along the side; last = −1 means to the end) of
/// one side. A boundary node (i, j) has its first interior neighbour (i1, j1) one step inward.
struct patch {
  side where = side::i_min;
  int first = 0;
  int last = -1;

  [[nodiscard]] int length(int ni, int nj) const {
    return (where == side::i_min || where == side::i_max) ? nj : ni;
  }
  [[nodiscard]] int last_node(int ni, int nj) const { return last < 0 ? length(ni, nj) - 1 : last; }

  void validate(int ni, int nj, const char* bc_name) const {
    const int n = length(ni, nj);
    const int l = last_node(ni, nj);
    if (first < 0 || l >= n || first > l)
      throw invalid_input(std::string(bc_name) + ": patch on side " + to_string(where) + " spans nodes " +
                          std::to_string(first) + ".." + std::to_string(l) + " but the side has nodes 0.." +
                          std::to_string(n - 1));
  }
};

/// One node of a patch: the boundary node and its first two interior neighbours along the
/// inward grid line.
struct patch_node {
  int i, j;    ///< boundary node
  int i1, j1;  ///< first interior neighbour
  int i2, j2;  ///< second interior neighbour
};

/// Calls f(patch_node) for every node of the patch.
template <class F>
void for_each_node(const patch& p, int ni, int nj, F&& f) {
  const int last = p.last_node(ni, nj);
  for (int k = p.first; k <= last; ++k) {
    switch (p.where) {
      case side::i_min: f(patch_node{0, k, 1, k, 2, k}); break;
      case side::i_max: f(patch_node{ni - 1, k, ni - 2, k, ni - 3, k}); break;
      case side::j_min: f(patch_node{k, 0, k, 1, k, 2}); break;
      case side::j_max: f(patch_node{k, nj - 1, k, nj - 2, k, nj - 3}); break;
    }
  }
}

}  // namespace tdflutter::bc
