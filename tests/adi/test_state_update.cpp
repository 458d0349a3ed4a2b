// adi::state_update, the end of a sub-iteration (q ← q + Δq, the largest |Δq|, the first node left
// unphysical), by packs of nodes as the sweeps call it against node by node as its own pass does.
#include <gtest/gtest.h>

#include <random>

#include <tdflutter/adi/state_update.hpp>
#include <tdflutter/core/state.hpp>
#include <tdflutter/flux/euler.hpp>

namespace {

using namespace tdflutter;
using state = conserved<2>;
using update = adi::state_update<flux::euler<2>>;
using pack = update::pack;
constexpr int W = 8;

/// A flow with ρ and p well above zero at every node, and a Δq of a few per cent of it.
struct fields {
  int ni, nj;
  structured_field<state> q, dq;
  fields(int ni_, int nj_, unsigned seed) : ni(ni_), nj(nj_) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    q.resize(ni, nj, state::Zero());
    dq.resize(ni, nj, state::Zero());
    for (int k = 0; k < ni * nj; ++k) {
      q[k] = state(1.0 + 0.1 * u(rng), 0.5 * u(rng), 0.5 * u(rng), 3.0 + 0.2 * u(rng));
      dq[k] = 0.02 * state(u(rng), u(rng), u(rng), u(rng));
    }
  }
  /// Lane w of the packs: dq at node first + s·w (lanes from count on: the last real node's).
  void gather(int first, int s, int count, pack (&out)[4]) const {
    for (int a = 0; a < 4; ++a)
      for (int w = 0; w < W; ++w) out[a][w] = dq[first + s * std::min(w, count - 1)][a];
  }
};

/// The interior in packs as the η sweep visits it (W adjacent columns, row by row, pack after
/// pack) or the ξ sweep (W rows ni apart, node by node along them), the last pack partial.
void add_by_packs(const fields& f, update& u, bool along_eta) {
  const int columns = f.ni - 2, rows = f.nj - 2;
  if (along_eta) {
    for (int i0 = 1; i0 <= columns; i0 += W)
      for (int j = 1; j <= rows; ++j) {
        pack d[4];
        const int count = std::min(W, columns + 1 - i0);
        f.gather(j * f.ni + i0, 1, count, d);
        u.add_lanes(j * f.ni + i0, 1, count, d);
      }
  } else {
    for (int j0 = 1; j0 <= rows; j0 += W)
      for (int i = 1; i <= columns; ++i) {
        pack d[4];
        const int count = std::min(W, rows + 1 - j0);
        f.gather(j0 * f.ni + i, f.ni, count, d);
        u.add_lanes(j0 * f.ni + i, f.ni, count, d);
      }
  }
}

TEST(state_update, by_packs_and_node_by_node_give_the_same_state_and_change) {
  const flux::euler<2> flux{ideal_gas{1.4}};
  for (const auto& [ni, nj] : {std::pair{21, 13}, std::pair{10, 3}, std::pair{3, 12}}) {
    // No node held, and one (as a passage holds its ghost line and fan nodes).
    structured_field<unsigned char> one_held;
    one_held.resize(ni, nj, 0);
    one_held(ni / 2, nj / 2) = 1;
    for (const auto& [along_eta, held] : {std::pair{true, false}, std::pair{false, false}, std::pair{true, true}}) {
      const unsigned char* mask = held ? one_held.data() : nullptr;
      fields by_node(ni, nj, 5), by_pack(ni, nj, 5);
      update node_pass(flux, by_node.q, mask), packs(flux, by_pack.q, mask);
      node_pass.add(by_node.dq);
      add_by_packs(by_pack, packs, along_eta);
      for (int k = 0; k < ni * nj; ++k)
        for (int a = 0; a < 4; ++a) ASSERT_EQ(by_pack.q[k][a], by_node.q[k][a]) << ni << " x " << nj << ", node " << k;
      EXPECT_EQ(packs.change(), node_pass.change());
      EXPECT_GT(packs.change(), 0.0);
      EXPECT_EQ(packs.first_unphysical(), update::no_node);
      EXPECT_EQ(node_pass.first_unphysical(), update::no_node);
    }
  }
}

TEST(state_update, reports_the_first_node_left_unphysical_row_by_row_whatever_the_order) {
  const flux::euler<2> flux{ideal_gas{1.4}};
  const int ni = 21, nj = 13;
  const int later = 6 * ni + 2, first = 3 * ni + 17;  // visited by the η packs in this order
  for (const bool along_eta : {true, false}) {
    fields f(ni, nj, 7);
    f.dq[later][0] = -2.0;       // ρ < 0
    f.dq[first][3] = -10.0;      // p < 0
    update packs(flux, f.q, nullptr);
    add_by_packs(f, packs, along_eta);
    EXPECT_EQ(packs.first_unphysical(), first);
    EXPECT_LT(f.q[later][0], 0.0);  // every node was updated before the report
  }
  // Node by node, and a held node neither updated nor reported.
  fields f(ni, nj, 7);
  f.dq[later][0] = -2.0;
  f.dq[first][3] = -10.0;
  structured_field<unsigned char> held;
  held.resize(ni, nj, 0);
  held[first] = 1;
  const state before = f.q[first];
  update node_pass(flux, f.q, held.data());
  node_pass.add(f.dq);
  EXPECT_EQ(node_pass.first_unphysical(), later);
  EXPECT_EQ(f.q[first], before);
  // The same by packs: the pack with the held node goes node by node, the others on lanes.
  fields g(ni, nj, 7);
  g.dq[later][0] = -2.0;
  g.dq[first][3] = -10.0;
  update packs(flux, g.q, held.data());
  add_by_packs(g, packs, true);
  EXPECT_EQ(packs.first_unphysical(), later);
  EXPECT_EQ(g.q[first], before);
}

}  // namespace
