#pragma once
/// \file block_thomas_lanes.hpp  W independent block tridiagonal systems eliminated side by side,
///                               one per SIMD lane.
///
/// Why: the block Thomas recursion along one line is a serial chain of N × N factorizations
/// (N dependent reciprocals per block), so one line at a time leaves the core waiting on
/// latency (bench/RESULTS.md: ≈ 1.4 flops per cycle). The ADI sweeps solve many lines of the
/// same length, which are independent: stored lane-innermost, W of them go through the same
/// chain in the same instructions, the innermost loop over the lanes vectorizing.

#include "tdflutter/core/lanes.hpp"

namespace tdflutter::adi {

using tdflutter::lane_pack;
using tdflutter::lanes_t;

/// W blocks of N × N, element (r, c) of lane w at v[r][c][w].
template <int N, int W>
struct lane_matrix {
  lanes_t<W> v[N][N];
};

/// W vectors of N, element r of lane w at v[r][w].
template <int N, int W>
struct lane_vector {
  lanes_t<W> v[N];
};

namespace detail {

/// Row k's stored L_k, U_k and r_k into the elimination's local blocks.
template <int N, int W>
void copy_row(const lane_matrix<N, W>& lower, const lane_matrix<N, W>& upper, const lane_vector<N, W>& r, lanes_t<W> (&l)[N][N],
              lanes_t<W> (&u)[N][N], lanes_t<W> (&x)[N]) {
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) l[i][j] = lower.v[i][j], u[i][j] = upper.v[i][j];
    x[i] = r.v[i];
  }
}

/// The elimination of solve_block_tridiagonal_lanes, the rows supplied by row(k, L, D, U, r):
/// called once per row, k = 0 … n−1 in order, it writes row k's blocks and right-hand side
/// (L_0 and U_{n−1} unused). Only what the back-substitution reads is kept, the reduced U'_k and
/// r'_k in upper and r: a caller that assembles its rows here stores no L or D at all.
template <int N, int W, class Row>
[[nodiscard]] bool eliminate_rows(int n, Row&& row, lane_matrix<N, W>* upper, lane_vector<N, W>* r) {
  using pack = lanes_t<W>;
  const auto absolute = [](pack a) { return a < 0.0 ? -a : a; };
  // Tiny pivots are collected lane-wise and tested once per line: a per-pivot test reads the
  // W lanes of a mask one by one (N × W scalar tests per row), which cost as much as the row's
  // LU. A line with a tiny pivot may run on into Inf/NaN; the caller discards it and re-solves.
  auto tiny = pack{} != pack{};
  for (int k = 0; k < n; ++k) {
    // Local copies: the compiler keeps them in registers (no aliasing with the arrays).
    pack l[N][N], d[N][N], u[N][N], x[N];
    row(k, l, d, u, x);
    if (k > 0) {  // D_k −= L_k U'_{k−1}, r_k −= L_k r'_{k−1}
      const auto& previous = upper[k - 1].v;
      const auto& p = r[k - 1].v;
      for (int i = 0; i < N; ++i)
        for (int m = 0; m < N; ++m) {
          for (int j = 0; j < N; ++j) d[i][j] -= l[i][m] * previous[m][j];
          x[i] -= l[i][m] * p[m];
        }
    }
    // In-place LU of D_k (Doolittle) with reciprocal pivots; tiny pivots are recorded.
    pack inverse_pivot[N];
    for (int c = 0; c < N; ++c) {
      pack column = absolute(d[c][c]);
      for (int i = c + 1; i < N; ++i) {
        const pack a = absolute(d[i][c]);
        column = a > column ? a : column;
      }
      tiny |= !(absolute(d[c][c]) > 1e-8 * column);
      inverse_pivot[c] = 1.0 / d[c][c];
      for (int i = c + 1; i < N; ++i) {
        d[i][c] *= inverse_pivot[c];
        for (int j = c + 1; j < N; ++j) d[i][j] -= d[i][c] * d[c][j];
      }
    }
    // y ← D_k⁻¹ y for the right-hand side and the N columns of U_k.
    const auto substitute = [&](pack (&y)[N]) {
      for (int i = 1; i < N; ++i)
        for (int j = 0; j < i; ++j) y[i] -= d[i][j] * y[j];
      for (int i = N - 1; i >= 0; --i) {
        for (int j = i + 1; j < N; ++j) y[i] -= d[i][j] * y[j];
        y[i] *= inverse_pivot[i];
      }
    };
    substitute(x);
    for (int i = 0; i < N; ++i) r[k].v[i] = x[i];
    if (k + 1 < n)
      for (int c = 0; c < N; ++c) {
        pack column[N];
        for (int i = 0; i < N; ++i) column[i] = u[i][c];
        substitute(column);
        for (int i = 0; i < N; ++i) upper[k].v[i][c] = column[i];
      }
  }
  for (int w = 0; w < W; ++w)
    if (tiny[w]) return false;
  for (int k = n - 2; k >= 0; --k) {  // back-substitution: r_k −= U'_k r_{k+1}
    const auto& u = upper[k].v;
    const auto& next = r[k + 1].v;
    for (int i = 0; i < N; ++i) {
      pack x = r[k].v[i];
      for (int j = 0; j < N; ++j) x -= u[i][j] * next[j];
      r[k].v[i] = x;
    }
  }
  return true;
}

}  // namespace detail

/// Solves, in every lane w, L_k x_{k−1} + D_k x_k + U_k x_{k+1} = r_k, k = 0 … n−1 (L_0 and
/// U_{n−1} ignored), with the arithmetic of solve_block_tridiagonal (LU of each reduced diagonal
/// block without pivoting, applied to [U_k | r_k] by substitution). U is overwritten, the
/// solution is left in r. Returns false, with U and r in an unspecified state, if any lane meets
/// a pivot tiny against its column: the caller re-solves those systems one by one (the scalar
/// routine then pivots).
template <int N, int W>
[[nodiscard]] bool solve_block_tridiagonal_lanes(int n, const lane_matrix<N, W>* lower, const lane_matrix<N, W>* diag,
                                                 lane_matrix<N, W>* upper, lane_vector<N, W>* r) {
  return detail::eliminate_rows<N, W>(
      n,
      [&](int k, lanes_t<W> (&l)[N][N], lanes_t<W> (&d)[N][N], lanes_t<W> (&u)[N][N], lanes_t<W> (&x)[N]) {
        detail::copy_row(lower[k], upper[k], r[k], l, u, x);
        for (int i = 0; i < N; ++i)
          for (int j = 0; j < N; ++j) d[i][j] = diag[k].v[i][j];
      },
      upper, r);
}

/// The same with diagonal blocks D_k = diagonal[k] I (the Beam–Warming factors'), which need a
/// sixteenth of the storage.
template <int N, int W>
[[nodiscard]] bool solve_block_tridiagonal_lanes(int n, const lane_matrix<N, W>* lower, const lanes_t<W>* diagonal,
                                                 lane_matrix<N, W>* upper, lane_vector<N, W>* r) {
  return detail::eliminate_rows<N, W>(
      n,
      [&](int k, lanes_t<W> (&l)[N][N], lanes_t<W> (&d)[N][N], lanes_t<W> (&u)[N][N], lanes_t<W> (&x)[N]) {
        detail::copy_row(lower[k], upper[k], r[k], l, u, x);
        for (int i = 0; i < N; ++i)
          for (int j = 0; j < N; ++j) d[i][j] = i == j ? diagonal[k] : lanes_t<W>{};
      },
      upper, r);
}

}  // namespace tdflutter::adi
