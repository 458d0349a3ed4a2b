#pragma once
/// \file weighted_deformation.hpp  Deforming C-grid of a pitching blade (paper eqs. 11–12).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/motion/rigid_blade.hpp"

#include "tdflutter/grid/c_grid.hpp"

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <utility>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/grid/curvilinear_grid.hpp"

namespace tdflutter::motion {

/// The weights w(i, j) of eqs. 11–12 on a mean C-grid (lines beyond the C-grid's nj get 0):
/// w = |s/s_max − 1| along each η-line, times the cosine fade f(i) along the wake cuts.
[[nodiscard]] TDFLUTTER_INLINE Eigen::ArrayXXd deformation_weights(const grid::curvilinear_grid& mean, const grid::c_grid_layout& layout)
#if TDFLUTTER_DEFINITIONS
{
  if (mean.ni() != layout.ni || mean.nj() < layout.nj)
    throw invalid_input("weighted_deformation: the grid does not have the C-grid layout it was built for");
  const Eigen::ArrayXXd& x0 = mean.x();
  const Eigen::ArrayXXd& y0 = mean.y();
  Eigen::ArrayXXd weight = Eigen::ArrayXXd::Zero(mean.ni(), mean.nj());
  const int ni = layout.ni, nj = layout.nj;
  // Fade along the wake cuts by arc length from the trailing edge.
  Eigen::ArrayXd fade = Eigen::ArrayXd::Ones(ni);
  const int te = layout.trailing_edge_lower;
  Eigen::ArrayXd arc = Eigen::ArrayXd::Zero(te + 1);
  for (int i = te - 1; i >= 0; --i) arc[i] = arc[i + 1] + std::hypot(x0(i, 0) - x0(i + 1, 0), y0(i, 0) - y0(i + 1, 0));
  const double wake = arc[0];
  for (int i = 0; i < te; ++i) {
    fade[i] = 0.5 * (1.0 + std::cos(std::numbers::pi * arc[i] / wake));
    fade[layout.mirror(i)] = fade[i];
  }
  for (int i = 0; i < ni; ++i) {
    double total = 0.0;
    Eigen::ArrayXd s = Eigen::ArrayXd::Zero(nj);
    for (int j = 1; j < nj; ++j) {
      total += std::hypot(x0(i, j) - x0(i, j - 1), y0(i, j) - y0(i, j - 1));
      s[j] = total;
    }
    for (int j = 0; j < nj; ++j) weight(i, j) = std::abs(s[j] / total - 1.0) * fade[i];
    weight(i, nj - 1) = 0.0;  // exactly fixed, not 1e-17
  }
  return weight;
}
#else
;
#endif

/// Mesh-motion policy (model of `mesh_motion`) for the C-grid of a pitching blade (eqs. 11–12):
/// every node moves by w times the displacement the rigid pitch would give it,
///   w(i, j) = |s(i, j)/s(i, jmax) − 1| · f(i),
/// with s the arc length from the wall along the η-line of the *mean* grid, so the wall follows
/// the blade exactly (w = 1) and the outer boundary stays put (w = 0). Two decisions the paper
/// leaves open: (1) w comes from the mean grid, so the grid is a function of the current α and
/// the incremental form of eq. 11 sums exactly — after a cycle the grid is the mean grid again;
/// (2) along the wake cut f(i) fades from 1 at the trailing edge to 0 at the exit plane (cosine in
/// arc length), so the exit plane stays fixed like the rest of the outer boundary instead of the
/// cut swinging rigidly by up to ~1.6 chords × α. On the airfoil's η-lines f = 1.
/// \tparam Pitch callable τ ↦ α(τ) − α_mean in radians (the forced motion of the unsteady issue,
/// or the structure's state in the coupled run).
template <class Pitch>
class weighted_deformation {
 public:
  static constexpr bool moves = true;

  weighted_deformation(Pitch pitch, pitch_about rigid, grid::c_grid_layout layout)
      : pitch_(std::move(pitch)), rigid_(std::move(rigid)), layout_(layout) {}

  void attach(const grid::curvilinear_grid& mean) {
    x0_ = mean.x();
    y0_ = mean.y();
    weight_ = deformation_weights(mean, layout_);
  }

  /// Positions at τ: x = x₀ + w·(rigid displacement of x₀ at α(τ)). Lines beyond the C-grid (ghost lines of a
  /// passage grid) keep weight 0 here; a passage group moves them with the neighbour.
  void displace(grid::curvilinear_grid& g, double tau) const {
    const pitch_about::rotation alpha(pitch_(tau));
    for (int j = 0; j < g.nj(); ++j)
      for (int i = 0; i < g.ni(); ++i) {
        const double w = weight_(i, j);
        if (w == 0.0) {
          g.x()(i, j) = x0_(i, j);
          g.y()(i, j) = y0_(i, j);
          continue;
        }
        const Eigen::Vector2d r0(x0_(i, j), y0_(i, j));
        const Eigen::Vector2d r = r0 + w * rigid_.displacement(r0, alpha);
        g.x()(i, j) = r[0];
        g.y()(i, j) = r[1];
      }
  }

  [[nodiscard]] const Eigen::ArrayXXd& weight() const { return weight_; }
  [[nodiscard]] const pitch_about& rigid() const { return rigid_; }

 private:
  Pitch pitch_;
  pitch_about rigid_;
  grid::c_grid_layout layout_;
  Eigen::ArrayXXd x0_, y0_, weight_;
};

}  // namespace tdflutter::motion
