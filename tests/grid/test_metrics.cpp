// Metrics (paper eqs. 9–10): exact for affine maps, identities on curved grids, folded grids.
#include <gtest/gtest.h>

#include <tdflutter/grid/algebraic.hpp>

namespace {

using namespace tdflutter;

TEST(metrics, are_exact_for_an_affine_grid) {
  // x = 2ξ/(ni−1)·a + …: constant metrics, 1/J = determinant of the map.
  const int ni = 7, nj = 5;
  Eigen::ArrayXXd x(ni, nj), y(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      x(i, j) = 0.3 * i + 0.1 * j;
      y(i, j) = -0.05 * i + 0.2 * j;
    }
  const grid::curvilinear_grid g(x, y);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      EXPECT_NEAR(g.xi_x()(i, j), 0.2, 1e-14);    // y_η
      EXPECT_NEAR(g.xi_y()(i, j), -0.1, 1e-14);   // −x_η
      EXPECT_NEAR(g.eta_x()(i, j), 0.05, 1e-14);  // −y_ξ
      EXPECT_NEAR(g.eta_y()(i, j), 0.3, 1e-14);   // x_ξ
      EXPECT_NEAR(g.volume()(i, j), 0.3 * 0.2 + 0.1 * 0.05, 1e-14);
    }
}

TEST(metrics, satisfy_the_discrete_metric_identities_on_a_curved_grid) {
  const auto g = grid::smoothly_distorted(grid::rectangle(21, 17, 0.0, 2.0, 0.0, 1.0), 0.04, 5);
  double worst = 0.0;
  for (int j = 1; j < g.nj() - 1; ++j)
    for (int i = 1; i < g.ni() - 1; ++i) {
      const double ix = 0.5 * (g.xi_x()(i + 1, j) - g.xi_x()(i - 1, j)) + 0.5 * (g.eta_x()(i, j + 1) - g.eta_x()(i, j - 1));
      const double iy = 0.5 * (g.xi_y()(i + 1, j) - g.xi_y()(i - 1, j)) + 0.5 * (g.eta_y()(i, j + 1) - g.eta_y()(i, j - 1));
      worst = std::max({worst, std::abs(ix), std::abs(iy)});
    }
  EXPECT_LE(worst, 1e-15);
}

TEST(metrics, second_order_one_sided_differences_at_the_edges) {
  // x = ξ², y = η: x_ξ at ξ = 0 is 0 exactly with the second-order one-sided formula.
  const int ni = 6, nj = 4;
  Eigen::ArrayXXd x(ni, nj), y(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      x(i, j) = 1.0 + i + 0.01 * i * i;
      y(i, j) = j;
    }
  const grid::curvilinear_grid g(x, y);
  EXPECT_NEAR(g.eta_y()(0, 1), 1.0, 1e-14);
  EXPECT_NEAR(g.eta_y()(ni - 1, 1), 1.0 + 0.02 * (ni - 1), 1e-14);
}

TEST(curvilinear_grid, a_folded_grid_is_rejected_with_the_node_named) {
  auto x = grid::rectangle(6, 5, 0.0, 1.0, 0.0, 1.0).x();
  auto y = grid::rectangle(6, 5, 0.0, 1.0, 0.0, 1.0).y();
  x(3, 2) = x(1, 2) - 0.1;  // pulls a node behind its neighbour
  try {
    grid::curvilinear_grid g(x, y);
    FAIL() << "expected invalid_input";
  } catch (const invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("(i, j) = ("), std::string::npos) << e.what();
  }
  EXPECT_THROW(grid::curvilinear_grid(Eigen::ArrayXXd::Zero(2, 5), Eigen::ArrayXXd::Zero(2, 5)), invalid_input);
  EXPECT_THROW(grid::curvilinear_grid(Eigen::ArrayXXd::Zero(4, 5), Eigen::ArrayXXd::Zero(5, 4)), invalid_input);
}

TEST(curvilinear_grid, a_left_handed_grid_is_rejected) {
  const auto g = grid::rectangle(5, 5, 0.0, 1.0, 0.0, 1.0);
  EXPECT_THROW(grid::curvilinear_grid(g.x(), Eigen::ArrayXXd(-g.y())), invalid_input);
}

}  // namespace
