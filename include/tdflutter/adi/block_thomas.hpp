#pragma once
/// \file block_thomas.hpp  Block tridiagonal elimination with fixed-size Eigen blocks.

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace tdflutter::adi {

namespace detail {

/// In-place LU factorization of an N×N block without pivoting (Doolittle: unit lower L below the
/// diagonal, U on and above it, the pivots stored as reciprocals in `inverse_pivot`). Returns
/// false when a pivot is tiny against its column, so the caller falls back to a pivoted solve.
// always_inline: g++ 12 keeps both helpers out of line (a call and a spill of the 4 × 4 block
// per row and column), which cost 10 % of a step.
template <int N>
[[gnu::always_inline]] inline bool factor_without_pivoting(Eigen::Matrix<double, N, N>& a, double (&inverse_pivot)[N]) {
  for (int k = 0; k < N; ++k) {
    double column = 0.0;
    for (int r = k; r < N; ++r) column = std::max(column, std::abs(a(r, k)));  // not fmax: a libm call
    if (!(std::abs(a(k, k)) > 1e-8 * column)) return false;
    inverse_pivot[k] = 1.0 / a(k, k);
    for (int r = k + 1; r < N; ++r) {
      const double l = a(r, k) * inverse_pivot[k];
      a(r, k) = l;
      for (int c = k + 1; c < N; ++c) a(r, c) -= l * a(k, c);
    }
  }
  return true;
}

/// x ← A⁻¹ x for a factored block (forward then backward substitution), one column at a time.
template <int N, class Column>
[[gnu::always_inline]] inline void substitute(const Eigen::Matrix<double, N, N>& lu, const double (&inverse_pivot)[N], Column&& x) {
  for (int r = 1; r < N; ++r)
    for (int c = 0; c < r; ++c) x(r) -= lu(r, c) * x(c);
  for (int r = N - 1; r >= 0; --r) {
    for (int c = r + 1; c < N; ++c) x(r) -= lu(r, c) * x(c);
    x(r) *= inverse_pivot[r];
  }
}

}  // namespace detail

/// Solves L_k x_{k−1} + D_k x_k + U_k x_{k+1} = r_k, k = 0 … n−1 (L_0, U_{n−1} ignored) by the
/// block Thomas algorithm. Each reduced diagonal block is LU-factored in place and applied to the
/// N + 1 columns [U_k | r_k] by substitution: about 60 % of the flops of forming D⁻¹ and
/// multiplying by it. The blocks of the Beam–Warming factors are diagonally dominant in practice;
/// a block whose pivot is tiny is solved by partial-pivoting LU instead (same result, slower).
/// Fixed-size N×N blocks, no heap. D is overwritten by D − L U', U by U' = D'⁻¹U; the solution is left in r.
template <int N>
void solve_block_tridiagonal(int n, const Eigen::Matrix<double, N, N>* lower, Eigen::Matrix<double, N, N>* diag,
                             Eigen::Matrix<double, N, N>* upper, Eigen::Matrix<double, N, 1>* r) {
  using matrix = Eigen::Matrix<double, N, N>;
  for (int k = 0; k < n; ++k) {
    if (k > 0) {
      diag[k].noalias() -= lower[k] * upper[k - 1];
      r[k].noalias() -= lower[k] * r[k - 1];
    }
    double inverse_pivot[N];
    matrix lu = diag[k];  // a local copy: it stays in registers, and diag[k] is there for the fallback
    if (detail::factor_without_pivoting<N>(lu, inverse_pivot)) {
      detail::substitute<N>(lu, inverse_pivot, r[k]);
      if (k + 1 < n)
        for (int c = 0; c < N; ++c) detail::substitute<N>(lu, inverse_pivot, upper[k].col(c));
    } else {
      const Eigen::PartialPivLU<matrix> pivoted(diag[k]);
      r[k] = pivoted.solve(r[k]).eval();
      if (k + 1 < n) upper[k] = pivoted.solve(upper[k]).eval();
    }
  }
  for (int k = n - 2; k >= 0; --k) r[k].noalias() -= upper[k] * r[k + 1];
}

}  // namespace tdflutter::adi
