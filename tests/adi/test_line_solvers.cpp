// Line solvers against a dense Eigen LU solve.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include <tdflutter/adi/block_thomas.hpp>
#include <tdflutter/adi/block_thomas_lanes.hpp>
#include <tdflutter/adi/implicit_system.hpp>
#include <tdflutter/adi/pentadiagonal.hpp>
#include <tdflutter/flux/euler.hpp>
#include <tdflutter/grid/algebraic.hpp>

namespace {

using namespace tdflutter;

TEST(pentadiagonal, matches_a_dense_solve) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const int n : {1, 2, 3, 5, 40}) {
    std::vector<double> a(n), b(n), c(n), d(n), e(n), r(n);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd rhs(n);
    for (int k = 0; k < n; ++k) {
      a[k] = u(rng); b[k] = u(rng); d[k] = u(rng); e[k] = u(rng);
      c[k] = 5.0 + u(rng);  // diagonally dominant, as the ADI factors are
      r[k] = rhs[k] = u(rng);
      if (k >= 2) m(k, k - 2) = a[k];
      if (k >= 1) m(k, k - 1) = b[k];
      m(k, k) = c[k];
      if (k + 1 < n) m(k, k + 1) = d[k];
      if (k + 2 < n) m(k, k + 2) = e[k];
    }
    const Eigen::VectorXd exact = m.partialPivLu().solve(rhs);
    adi::solve_pentadiagonal(n, a.data(), b.data(), c.data(), d.data(), e.data(), r.data());
    for (int k = 0; k < n; ++k) EXPECT_NEAR(r[k], exact[k], 1e-13) << "n = " << n << ", row " << k;
  }
}

/// Solves the block system by solve_block_tridiagonal and checks it against a dense pivoted LU
/// of the same matrix to 1e-13.
template <int nb>
void expect_block_thomas_matches_dense(std::vector<Eigen::Matrix<double, nb, nb>> lower,
                                       std::vector<Eigen::Matrix<double, nb, nb>> diag,
                                       std::vector<Eigen::Matrix<double, nb, nb>> upper,
                                       std::vector<Eigen::Matrix<double, nb, 1>> r) {
  const int n = static_cast<int>(r.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(nb * n, nb * n);
  Eigen::VectorXd rhs(nb * n);
  for (int k = 0; k < n; ++k) {
    rhs.segment<nb>(nb * k) = r[k];
    if (k > 0) m.block<nb, nb>(nb * k, nb * (k - 1)) = lower[k];
    m.block<nb, nb>(nb * k, nb * k) = diag[k];
    if (k + 1 < n) m.block<nb, nb>(nb * k, nb * (k + 1)) = upper[k];
  }
  const Eigen::VectorXd exact = m.partialPivLu().solve(rhs);
  adi::solve_block_tridiagonal<nb>(n, lower.data(), diag.data(), upper.data(), r.data());
  for (int k = 0; k < n; ++k) EXPECT_LE((r[k] - exact.segment<nb>(nb * k)).norm(), 1e-13) << "n = " << n << ", row " << k;
}

TEST(block_tridiagonal, matches_a_dense_solve) {
  constexpr int nb = 4;
  using block = Eigen::Matrix<double, nb, nb>;
  using vec = Eigen::Matrix<double, nb, 1>;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto random_block = [&] { return block::NullaryExpr([&] { return u(rng); }).eval(); };
  for (const int n : {1, 2, 17}) {
    std::vector<block> lower(n), diag(n), upper(n);
    std::vector<vec> r(n);
    for (int k = 0; k < n; ++k) {
      lower[k] = random_block();
      upper[k] = random_block();
      diag[k] = random_block() + 6.0 * block::Identity();
      r[k] = vec::NullaryExpr([&] { return u(rng); });
    }
    expect_block_thomas_matches_dense<nb>(lower, diag, upper, r);
  }
}

// The blocks are LU-factored without pivoting unless a pivot is tiny; a diagonal block whose
// (0, 0) entry vanishes (rows 0 and 1 of a dominant block swapped) takes the pivoted path and
// still gives the dense solution.
TEST(block_tridiagonal, falls_back_to_pivoting_when_a_block_pivot_vanishes) {
  constexpr int nb = 4;
  using block = Eigen::Matrix<double, nb, nb>;
  using vec = Eigen::Matrix<double, nb, 1>;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const int n = 9;
  std::vector<block> lower(n), diag(n), upper(n);
  std::vector<vec> r(n);
  for (int k = 0; k < n; ++k) {
    lower[k] = block::NullaryExpr([&] { return u(rng); });
    upper[k] = block::NullaryExpr([&] { return u(rng); });
    block d = 6.0 * block::Identity() + block::NullaryExpr([&] { return u(rng); });
    d.row(0).swap(d.row(1));
    d(0, 0) = 0.0;
    diag[k] = d;
    r[k] = vec::NullaryExpr([&] { return u(rng); });
  }
  expect_block_thomas_matches_dense<nb>(lower, diag, upper, r);
}

// W systems side by side give, lane by lane, what the one-line routine gives (to round-off: the
// compiler may fuse multiply-adds differently), including lane counts the sweep does not use.
template <int W>
void expect_lanes_match_one_by_one(int n, unsigned seed) {
  constexpr int nb = 4;
  using block = Eigen::Matrix<double, nb, nb>;
  using vec = Eigen::Matrix<double, nb, 1>;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<adi::lane_matrix<nb, W>> lower(n), diag(n), upper(n);
  std::vector<adi::lane_vector<nb, W>> r(n);
  std::vector<std::vector<vec>> expected(W);
  for (int w = 0; w < W; ++w) {
    std::vector<block> l(n), d(n), up(n);
    std::vector<vec> x(n);
    for (int k = 0; k < n; ++k) {
      l[k] = block::NullaryExpr([&] { return u(rng); });
      up[k] = block::NullaryExpr([&] { return u(rng); });
      d[k] = block::NullaryExpr([&] { return u(rng); }) + 6.0 * block::Identity();
      x[k] = vec::NullaryExpr([&] { return u(rng); });
      for (int a = 0; a < nb; ++a) {
        for (int b = 0; b < nb; ++b) {
          lower[k].v[a][b][w] = l[k](a, b);
          diag[k].v[a][b][w] = d[k](a, b);
          upper[k].v[a][b][w] = up[k](a, b);
        }
        r[k].v[a][w] = x[k](a);
      }
    }
    adi::solve_block_tridiagonal<nb>(n, l.data(), d.data(), up.data(), x.data());
    expected[w] = x;
  }
  ASSERT_TRUE((adi::solve_block_tridiagonal_lanes<nb, W>(n, lower.data(), diag.data(), upper.data(), r.data())));
  for (int w = 0; w < W; ++w)
    for (int k = 0; k < n; ++k)
      for (int a = 0; a < nb; ++a)
        EXPECT_NEAR(r[k].v[a][w], expected[w][k](a), 1e-14) << "W = " << W << ", lane " << w << ", row " << k;
}

TEST(block_tridiagonal, lanes_side_by_side_match_the_one_line_solve) {
  for (const int n : {1, 2, 17, 197}) {
    expect_lanes_match_one_by_one<4>(n, 11u + static_cast<unsigned>(n));
    expect_lanes_match_one_by_one<8>(n, 23u + static_cast<unsigned>(n));
    expect_lanes_match_one_by_one<1>(n, 31u + static_cast<unsigned>(n));
  }
}

// A sweep's scalar fields along a pack of ξ-lines, gathered chunk by chunk (two alternating buffers,
// 8 × 8 transposes and a strided tail), are the values the strided loads give, at every node of
// lines long enough for four chunks; along η (adjacent lines) they are loaded directly.
TEST(line_fields, gathered_along_xi_equal_the_strided_loads) {
  constexpr int W = 8;
  const int ni = 101, nj = 12;
  const auto g = grid::smoothly_distorted(grid::rectangle(ni, nj, 0.0, 2.0, 0.0, 1.0), 0.04, 9);
  const flux::euler<2> f{ideal_gas{1.4}};
  structured_field<flux::euler<2>::state_type> q(ni, nj, flux::euler<2>::state_type::Ones());
  std::vector<structured_field<double>> scalar(5, structured_field<double>(ni, nj, 0.0));
  for (std::size_t m = 0; m < scalar.size(); ++m)
    for (int k = 0; k < g.size(); ++k) scalar[m][k] = static_cast<double>(m) + 1e-3 * k;
  const adi::implicit_system<flux::euler<2>> sys{f, g, q, scalar[0], scalar[1], scalar[2], scalar[3], scalar[4], 0.5};
  using fields = adi::line_fields<flux::euler<2>, W>;
  const double* expected[] = {g.xi_x().data(), g.xi_y().data(), g.xi_t().data(), scalar[0].data(), scalar[1].data(),
                              scalar[2].data()};
  fields at;
  for (const int count : {8, 3, 1}) {
    const auto lead = adi::line::xi_line(g, 1);
    at.begin(sys, lead, count > 1 ? ni : 0, count);
    for (int k = 0; k < ni; ++k)
      for (int field = 0; field < fields::fields; ++field) {
        const lanes_t<W> v = at(static_cast<typename fields::field>(field), k);
        for (int w = 0; w < W; ++w)
          EXPECT_EQ(v[w], expected[field][lead.at(k) + ni * std::min(w, count - 1)]) << "count " << count << " node " << k;
      }
  }
  const auto eta = adi::line::eta_line(g, 1);
  at.begin(sys, eta, 1, 5);
  for (int k = 0; k < nj; ++k)
    for (int w = 0; w < W; ++w) EXPECT_EQ(at(fields::second, k)[w], scalar[3][eta.at(k) + std::min(w, 4)]);
}

// A tiny pivot in one lane stops the side-by-side solve, so the caller can re-solve one by one.
TEST(block_tridiagonal, lanes_report_a_tiny_pivot_in_any_lane) {
  constexpr int nb = 4, W = 4, n = 5;
  std::vector<adi::lane_matrix<nb, W>> lower(n), diag(n), upper(n);
  std::vector<adi::lane_vector<nb, W>> r(n);
  for (int k = 0; k < n; ++k)
    for (int a = 0; a < nb; ++a) {
      for (int b = 0; b < nb; ++b)
        for (int w = 0; w < W; ++w) {
          lower[k].v[a][b][w] = upper[k].v[a][b][w] = 0.0;  // so D_3 reaches its factorization as set
          diag[k].v[a][b][w] = a == b ? 5.0 : 0.1;
        }
      for (int w = 0; w < W; ++w) r[k].v[a][w] = 1.0;
    }
  diag[3].v[0][0][2] = 0.0;  // lane 2, row 3
  EXPECT_FALSE((adi::solve_block_tridiagonal_lanes<nb, W>(n, lower.data(), diag.data(), upper.data(), r.data())));
}

}  // namespace
