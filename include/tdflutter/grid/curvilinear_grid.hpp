#pragma once
/// \file curvilinear_grid.hpp  A body-fitted 2-D structured grid, its metrics (paper eqs. 9–10)
///                             and its grid velocities.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/core/face.hpp"

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <string>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::grid {

/// Node positions x(i, j), y(i, j) (i along ξ, j along η, i fastest in memory), the node
/// velocities (x_τ, y_τ), and the volume-weighted metrics at every node:
///   ξ̂_x = ξ_x/J = y_η,  ξ̂_y = ξ_y/J = −x_η,  η̂_x = −y_ξ,  η̂_y = x_ξ,      (eq. 10)
///   1/J = x_ξ y_η − x_η y_ξ,                                                  (eq. 9)
///   ξ̂_t = −(x̄_τ ξ̂_x + ȳ_τ ξ̂_y),  η̂_t = −(x̄_τ η̂_x + ȳ_τ η̂_y),
/// with x̄_τ the mean velocity of the two nodes a central metric differences (see
/// update_time_metrics). Derivatives are second-order central differences, second-order
/// one-sided on the edges. With these, δ_ξ δ_η = δ_η δ_ξ at every interior node, so the metric
/// identities δ_ξ ξ̂_x + δ_η η̂_x = 0 hold to round-off there: a uniform flow has zero residual
/// on any grid.
class curvilinear_grid {
 public:
  curvilinear_grid() = default;
  /// Checks the shape, computes the metrics, and refuses a folded or left-handed grid.
  curvilinear_grid(Eigen::ArrayXXd x, Eigen::ArrayXXd y);
  // Copy, move and destruction are the arrays' (defaulted below, with the definitions: a grid is
  // copied wherever a passage, a flow set-up or a forced motion is, and the implicit ones, thirteen
  // arrays each, were compiled in every unit that does).
  curvilinear_grid(const curvilinear_grid&);
  curvilinear_grid(curvilinear_grid&&) noexcept;
  curvilinear_grid& operator=(const curvilinear_grid&);
  curvilinear_grid& operator=(curvilinear_grid&&) noexcept;
  ~curvilinear_grid();

  [[nodiscard]] int ni() const { return static_cast<int>(x_.rows()); }
  [[nodiscard]] int nj() const { return static_cast<int>(x_.cols()); }
  [[nodiscard]] int size() const { return ni() * nj(); }

  [[nodiscard]] const Eigen::ArrayXXd& x() const { return x_; }
  [[nodiscard]] const Eigen::ArrayXXd& y() const { return y_; }
  /// Mutable positions, for mesh-motion policies; call update_metrics() afterwards.
  Eigen::ArrayXXd& x() { return x_; }
  Eigen::ArrayXXd& y() { return y_; }
  [[nodiscard]] const Eigen::ArrayXXd& x_velocity() const { return x_dot_; }
  [[nodiscard]] const Eigen::ArrayXXd& y_velocity() const { return y_dot_; }
  Eigen::ArrayXXd& x_velocity() { return x_dot_; }
  Eigen::ArrayXXd& y_velocity() { return y_dot_; }
  /// Node accelerations over the last step of a moving grid, for a wall's normal-momentum
  /// condition (bc::slip_wall); empty, read as zero, until a moving solver sets them.
  [[nodiscard]] const Eigen::ArrayXXd& x_acceleration() const { return x_ddot_; }
  [[nodiscard]] const Eigen::ArrayXXd& y_acceleration() const { return y_ddot_; }
  Eigen::ArrayXXd& x_acceleration() { return x_ddot_; }
  Eigen::ArrayXXd& y_acceleration() { return y_ddot_; }

  [[nodiscard]] const Eigen::ArrayXXd& xi_x() const { return xi_x_; }
  [[nodiscard]] const Eigen::ArrayXXd& xi_y() const { return xi_y_; }
  [[nodiscard]] const Eigen::ArrayXXd& xi_t() const { return xi_t_; }
  [[nodiscard]] const Eigen::ArrayXXd& eta_x() const { return eta_x_; }
  [[nodiscard]] const Eigen::ArrayXXd& eta_y() const { return eta_y_; }
  [[nodiscard]] const Eigen::ArrayXXd& eta_t() const { return eta_t_; }
  /// Geometric node volume 1/J of the current positions.
  [[nodiscard]] const Eigen::ArrayXXd& volume() const { return volume_; }

  [[nodiscard]] tdflutter::face<2> xi_face(int i, int j) const {
    return {Eigen::Vector2d(xi_x_(i, j), xi_y_(i, j)), xi_t_(i, j)};
  }
  [[nodiscard]] tdflutter::face<2> eta_face(int i, int j) const {
    return {Eigen::Vector2d(eta_x_(i, j), eta_y_(i, j)), eta_t_(i, j)};
  }
  /// The same faces by flat node index i + ni·j (the layout of every field), for line sweeps.
  [[nodiscard]] tdflutter::face<2> xi_face(int flat) const {
    return {Eigen::Vector2d(xi_x_.data()[flat], xi_y_.data()[flat]), xi_t_.data()[flat]};
  }
  [[nodiscard]] tdflutter::face<2> eta_face(int flat) const {
    return {Eigen::Vector2d(eta_x_.data()[flat], eta_y_.data()[flat]), eta_t_.data()[flat]};
  }

  /// Recomputes ξ̂_x … 1/J from the current positions and ξ̂_t, η̂_t from the current velocities.
  void update_metrics();

  /// ξ̂_t, η̂_t from the node velocities and the current spatial metrics. The central residual
  /// ½(F̂ᵢ₊₁ − F̂ᵢ₋₁) + ½(Ĝⱼ₊₁ − Ĝⱼ₋₁) is a finite volume on the quadrilateral of the four
  /// diagonal neighbours (control_volumes): node (i+1, j)'s ξ̂ metric is half the normal of the
  /// straight face (i+1, j−1)–(i+1, j+1). That face sweeps area at the mean of its two end
  /// nodes' velocities, so that mean, not node (i+1, j)'s own velocity, is the speed in ξ̂_t;
  /// then the discrete GCL keeps the solver's volumes equal to those quadrilaterals' areas
  /// (to O(Δτ²)). With the node's own velocity they drifted from any area by a spatial
  /// defect that, in the thin, bent cells round a trailing-edge cap, turned a volume negative
  /// on a grid that had not folded (flat plate 797 × 22 at 2°). Where a metric is one-sided
  /// (the first and last lines across it) the node's own velocity is kept.
  void update_time_metrics() {
    for (int j = 0; j < nj(); ++j) time_metrics_of_row(j);
  }

  /// The volumes the flux balance belongs to: at an interior node a quarter of the area of the
  /// quadrilateral (i−1, j−1), (i+1, j−1), (i+1, j+1), (i−1, j+1) whose faces the central
  /// metrics are (update_time_metrics); on the edges the node Jacobian 1/J. Both are 1/J to
  /// second order on a smooth grid; in thin, bent cells only the first is the volume the
  /// discrete geometric conservation law preserves.
  [[nodiscard]] Eigen::ArrayXXd control_volumes() const;

  /// Throws invalid_input naming the first node whose 1/J is not positive (folded or
  /// left-handed grid: ξ, η must form a right-handed system).
  void check_positive_volume() const;

 private:
  [[nodiscard]] double d_xi(const Eigen::ArrayXXd& f, int i, int j) const {
    const int n = ni();
    if (i == 0) return 0.5 * (-3.0 * f(0, j) + 4.0 * f(1, j) - f(2, j));
    if (i == n - 1) return 0.5 * (3.0 * f(n - 1, j) - 4.0 * f(n - 2, j) + f(n - 3, j));
    return 0.5 * (f(i + 1, j) - f(i - 1, j));
  }
  [[nodiscard]] double d_eta(const Eigen::ArrayXXd& f, int i, int j) const {
    const int n = nj();
    if (j == 0) return 0.5 * (-3.0 * f(i, 0) + 4.0 * f(i, 1) - f(i, 2));
    if (j == n - 1) return 0.5 * (3.0 * f(i, n - 1) - 4.0 * f(i, n - 2) + f(i, n - 3));
    return 0.5 * (f(i, j + 1) - f(i, j - 1));
  }
  /// ξ̂_t, η̂_t of row j (update_time_metrics): the ξ̂ metrics difference j ± 1, across the
  /// rows, the η̂ metrics i ± 1, along it; on the first and last row and column the node's own
  /// velocity. A row at a time so that update_metrics forms them with the row's spatial metrics,
  /// while those are in cache (a pass over the grid fewer than after all of them).
  void time_metrics_of_row(int j) {
    const int n_i = ni(), row = j * n_i;
    const double *xd = x_dot_.data() + row, *yd = y_dot_.data() + row;
    const double *xx = xi_x_.data() + row, *xy = xi_y_.data() + row, *ex = eta_x_.data() + row, *ey = eta_y_.data() + row;
    double *xt = xi_t_.data() + row, *et = eta_t_.data() + row;
    if (j == 0 || j == nj() - 1) {
      for (int i = 0; i < n_i; ++i) xt[i] = -(xd[i] * xx[i] + yd[i] * xy[i]);
    } else {
      for (int i = 0; i < n_i; ++i)
        xt[i] = -(0.5 * (xd[i + n_i] + xd[i - n_i]) * xx[i] + 0.5 * (yd[i + n_i] + yd[i - n_i]) * xy[i]);
    }
    et[0] = -(xd[0] * ex[0] + yd[0] * ey[0]);
    for (int i = 1; i < n_i - 1; ++i) et[i] = -(0.5 * (xd[i + 1] + xd[i - 1]) * ex[i] + 0.5 * (yd[i + 1] + yd[i - 1]) * ey[i]);
    et[n_i - 1] = -(xd[n_i - 1] * ex[n_i - 1] + yd[n_i - 1] * ey[n_i - 1]);
  }
  static std::string shape(const Eigen::ArrayXXd& a) {
    return std::to_string(a.rows()) + " x " + std::to_string(a.cols());
  }

  Eigen::ArrayXXd x_, y_, x_dot_, y_dot_, x_ddot_, y_ddot_;
  Eigen::ArrayXXd xi_x_, xi_y_, xi_t_, eta_x_, eta_y_, eta_t_, volume_;
};

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE curvilinear_grid::curvilinear_grid(const curvilinear_grid&) = default;
TDFLUTTER_INLINE curvilinear_grid::curvilinear_grid(curvilinear_grid&&) noexcept = default;
TDFLUTTER_INLINE curvilinear_grid& curvilinear_grid::operator=(const curvilinear_grid&) = default;
TDFLUTTER_INLINE curvilinear_grid& curvilinear_grid::operator=(curvilinear_grid&&) noexcept = default;
TDFLUTTER_INLINE curvilinear_grid::~curvilinear_grid() = default;

TDFLUTTER_INLINE curvilinear_grid::curvilinear_grid(Eigen::ArrayXXd x, Eigen::ArrayXXd y) : x_(std::move(x)), y_(std::move(y)) {
  if (x_.rows() != y_.rows() || x_.cols() != y_.cols())
    throw invalid_input("curvilinear_grid: x is " + shape(x_) + " but y is " + shape(y_));
  if (x_.rows() < 3 || x_.cols() < 3)
    throw invalid_input("curvilinear_grid: need at least 3 x 3 nodes, got " + shape(x_));
  if (!x_.allFinite() || !y_.allFinite())
    throw invalid_input("curvilinear_grid: node coordinates contain NaN or Inf");
  const auto n = [&] { return Eigen::ArrayXXd::Zero(x_.rows(), x_.cols()); };
  x_dot_ = n();
  y_dot_ = n();
  xi_x_ = n(); xi_y_ = n(); xi_t_ = n(); eta_x_ = n(); eta_y_ = n(); eta_t_ = n(); volume_ = n();
  update_metrics();
  check_positive_volume();
}

TDFLUTTER_INLINE void curvilinear_grid::update_metrics() {
  const int n_i = ni(), n_j = nj();
  const auto set = [&](int i, int j, double x_xi, double y_xi, double x_eta, double y_eta) {
    xi_x_(i, j) = y_eta;
    xi_y_(i, j) = -x_eta;
    eta_x_(i, j) = -y_xi;
    eta_y_(i, j) = x_xi;
    volume_(i, j) = x_xi * y_eta - x_eta * y_xi;
  };
  const auto at_node = [&](int i, int j) { set(i, j, d_xi(x_, i, j), d_xi(y_, i, j), d_eta(x_, i, j), d_eta(y_, i, j)); };
  for (int j = 0; j < n_j; ++j) {
    if (j == 0 || j == n_j - 1) {  // one-sided in η: node by node
      for (int i = 0; i < n_i; ++i) at_node(i, j);
      time_metrics_of_row(j);
      continue;
    }
    at_node(0, j);
    // Interior: central in both directions, the same arithmetic as d_xi / d_eta without their
    // branches, so that the loop vectorizes.
    const double *x = x_.data() + j * n_i, *y = y_.data() + j * n_i;
    for (int i = 1; i < n_i - 1; ++i)
      set(i, j, 0.5 * (x[i + 1] - x[i - 1]), 0.5 * (y[i + 1] - y[i - 1]), 0.5 * (x[i + n_i] - x[i - n_i]),
          0.5 * (y[i + n_i] - y[i - n_i]));
    at_node(n_i - 1, j);
    time_metrics_of_row(j);
  }
}

TDFLUTTER_INLINE Eigen::ArrayXXd curvilinear_grid::control_volumes() const {
  Eigen::ArrayXXd v = volume_;
  for (int j = 1; j < nj() - 1; ++j)
    for (int i = 1; i < ni() - 1; ++i) {
      // half the cross product of the diagonals, over 4
      const double d1x = x_(i + 1, j + 1) - x_(i - 1, j - 1), d1y = y_(i + 1, j + 1) - y_(i - 1, j - 1);
      const double d2x = x_(i - 1, j + 1) - x_(i + 1, j - 1), d2y = y_(i - 1, j + 1) - y_(i + 1, j - 1);
      v(i, j) = 0.125 * (d1x * d2y - d1y * d2x);
    }
  return v;
}

TDFLUTTER_INLINE void curvilinear_grid::check_positive_volume() const {
  for (int j = 0; j < nj(); ++j)
    for (int i = 0; i < ni(); ++i)
      if (!(volume_(i, j) > 0.0)) {
        std::ostringstream m;
        m << "curvilinear_grid: cell Jacobian 1/J = " << volume_(i, j) << " <= 0 at node (i, j) = ("
          << i << ", " << j << "), x = " << x_(i, j) << ", y = " << y_(i, j)
          << ": the grid folds there or (xi, eta) is left-handed";
        throw invalid_input(m.str());
      }
}
#endif

}  // namespace tdflutter::grid
