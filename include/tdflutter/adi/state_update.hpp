#pragma once
/// \file state_update.hpp  The end of a sub-iteration, q ← q + Δq, where a sweep can do it: in
///                         its last store, while q and Δq are still in cache.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "tdflutter/core/lanes.hpp"
#include "tdflutter/core/structured_field.hpp"

namespace tdflutter::adi {

/// q ← q + Δq at the interior nodes that are not held, node by node or W nodes at a time, keeping
/// what the solver reports: the largest |Δq| and the first node (in flat, row by row order,
/// whichever order the nodes came in) left with ρ ≤ 0 or p ≤ 0. The packs' two reports stay in
/// registers lane by lane until they are asked for; a pack with such a node only marks its lanes,
/// and the rare report of one searches the interior then.
template <class Flux, int W = 8>
class state_update {
 public:
  using state_type = typename Flux::state_type;
  using pack = lanes_t<W>;
  static constexpr int n = Flux::nvars;
  static constexpr int no_node = std::numeric_limits<int>::max();

  state_update(const Flux& flux, structured_field<state_type>& q, const unsigned char* held)
      : flux_(flux), q_(q), held_(held) {}

  /// Whether add_lanes serves this flux (it needs the pressure of a pack of nodes).
  static constexpr bool on_lanes = requires(const Flux& f, const pack* v) { f.pressure_of(v); };

  /// Node k (flat index) by dq.
  void add_at(int k, const state_type& dq) {
    if (held_ && held_[k]) return;
    state_type& node = q_[k];
    node += dq;
    change_ = std::max(change_, dq.cwiseAbs().maxCoeff());
    if (!(node[0] > 0.0 && flux_.pressure(node) > 0.0)) first_unphysical_ = std::min(first_unphysical_, k);
  }
  /// Every interior node by the whole field dq (the pass of its own, for a sweep that does not
  /// update as it stores).
  void add(const structured_field<state_type>& dq) {
    const int ni = q_.ni(), nj = q_.nj();
    for (int j = 1; j < nj - 1; ++j)
      for (int k = j * ni + 1; k < (j + 1) * ni - 1; ++k) add_at(k, dq[k]);
  }
  /// The `count` nodes flat + s·w (w = 0 … count − 1) by lane w of dq; lanes from count on are
  /// ignored.
  void add_lanes(int flat, std::ptrdiff_t s, int count, const pack (&dq)[n])
    requires on_lanes
  {
    if (count < W || holds_any(flat, s)) {  // a partial pack, or one with a held node: node by node
      for (int w = 0; w < count; ++w) {
        state_type d;
        for (int a = 0; a < n; ++a) d[a] = dq[a][w];
        add_at(flat + static_cast<int>(s) * w, d);
      }
      return;
    }
    pack q[n];
    double* records = q_.data()->data() + std::ptrdiff_t{n} * flat;
    lanes::load_records_strided<W, n>(records, s, W, q);
    for (int a = 0; a < n; ++a) q[a] += dq[a], largest_ = lanes::max(largest_, lanes::abs(dq[a]));
    const auto physical = (q[0] > 0.0) & (flux_.pressure_of(q) > 0.0);
    suspect_ = physical ? suspect_ : pack{} + 1.0;
    lanes::store_records_strided<W, n>(records, s, q, W);
  }

  /// Whether any of the W nodes flat + s·w is held (a cascade passage holds its ghost line and
  /// fan nodes, so the other packs of its rows must not lose the lane path).
  [[nodiscard]] bool holds_any(int flat, std::ptrdiff_t s) const {
    if (!held_) return false;
    unsigned char any = 0;
    for (int w = 0; w < W; ++w) any |= held_[flat + s * w];
    return any != 0;
  }

  [[nodiscard]] double change() const {
    double c = change_;
    for (int w = 0; w < W; ++w) c = std::max(c, largest_[w]);
    return c;
  }
  /// The first unphysical node's flat index, or no_node.
  [[nodiscard]] int first_unphysical() const {
    bool marked = false;
    for (int w = 0; w < W; ++w) marked = marked || suspect_[w] != 0.0;
    if (!marked) return first_unphysical_;
    const int ni = q_.ni(), nj = q_.nj();
    for (int j = 1; j < nj - 1; ++j)
      for (int k = j * ni + 1; k < std::min((j + 1) * ni - 1, first_unphysical_); ++k)
        if (!(held_ && held_[k]) && !(q_[k][0] > 0.0 && flux_.pressure(q_[k]) > 0.0)) return k;
    return first_unphysical_;
  }

 private:
  const Flux& flux_;
  structured_field<state_type>& q_;
  const unsigned char* held_;  ///< nullptr: no node is held
  double change_ = 0.0;
  int first_unphysical_ = no_node;
  pack largest_{}, suspect_{};  ///< add_lanes's largest |Δq| and its unphysical nodes, lane by lane
};

}  // namespace tdflutter::adi
