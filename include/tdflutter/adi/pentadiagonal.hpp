#pragma once
/// \file pentadiagonal.hpp  Gaussian elimination for (block-diagonal) pentadiagonal systems.

namespace tdflutter::adi {

/// Solves row k: a_k x_{k−2} + b_k x_{k−1} + c_k x_k + d_k x_{k+1} + e_k x_{k+2} = r_k, k = 0 … n−1,
/// without pivoting (the ADI operators are diagonally dominant). T is double or an Eigen array
/// (several independent systems solved at once, element by element). Entries that reach
/// outside 0 … n−1 are ignored. c, d, r are overwritten; the solution is left in r.
template <class T>
void solve_pentadiagonal(int n, const T* a, T* b, T* c, T* d, const T* e, T* r) {
  for (int k = 0; k < n; ++k) {
    if (k >= 2) {
      const T m = a[k] / c[k - 2];
      b[k] -= m * d[k - 2];
      c[k] -= m * e[k - 2];
      r[k] -= m * r[k - 2];
    }
    if (k >= 1) {
      const T m = b[k] / c[k - 1];
      c[k] -= m * d[k - 1];
      if (k + 1 < n) d[k] -= m * e[k - 1];
      r[k] -= m * r[k - 1];
    }
  }
  r[n - 1] /= c[n - 1];
  if (n >= 2) r[n - 2] = (r[n - 2] - d[n - 2] * r[n - 1]) / c[n - 2];
  for (int k = n - 3; k >= 0; --k) r[k] = (r[k] - d[k] * r[k + 1] - e[k] * r[k + 2]) / c[k];
}

}  // namespace tdflutter::adi
