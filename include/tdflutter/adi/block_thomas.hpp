#pragma once
/// \file block_thomas.hpp  Block tridiagonal elimination with fixed-size Eigen blocks.

#include <Eigen/Core>
#include <Eigen/LU>

namespace tdflutter::adi {

/// Solves L_k x_{k−1} + D_k x_k + U_k x_{k+1} = r_k, k = 0 … n−1 (L_0, U_{n−1} ignored) by the
/// block Thomas algorithm. Fixed-size N×N blocks: Eigen inverts them in closed form, no heap.
/// D and U are overwritten (U by D'⁻¹U), the solution is left in r.
template <int N>
void solve_block_tridiagonal(int n, const Eigen::Matrix<double, N, N>* lower, Eigen::Matrix<double, N, N>* diag,
                             Eigen::Matrix<double, N, N>* upper, Eigen::Matrix<double, N, 1>* r) {
  using matrix = Eigen::Matrix<double, N, N>;
  for (int k = 0; k < n; ++k) {
    if (k > 0) {
      diag[k].noalias() -= lower[k] * upper[k - 1];
      r[k].noalias() -= lower[k] * r[k - 1];
    }
    const matrix inv = diag[k].inverse();
    r[k] = (inv * r[k]).eval();
    if (k + 1 < n) upper[k] = (inv * upper[k]).eval();
  }
  for (int k = n - 2; k >= 0; --k) r[k].noalias() -= upper[k] * r[k + 1];
}

}  // namespace tdflutter::adi
