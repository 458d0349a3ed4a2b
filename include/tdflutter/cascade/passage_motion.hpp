#pragma once
/// \file passage_motion.hpp  Motion of a passage grid in a group of pitching blades: its own
///                           C-grid deforms with its blade, its ghost lines with the neighbours'.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <utility>

#include "tdflutter/cascade/passage_grid.hpp"
#include "tdflutter/motion/weighted_deformation.hpp"

namespace tdflutter::cascade {

/// Forced harmonic pitch α(τ) − α₀ = α₁ sin(ωτ + φ) (radians; ω in τ units, ω = 2 k_b M₁).
struct harmonic_pitch {
  double amplitude = 0.0;
  double omega = 0.0;
  double phase = 0.0;
  [[nodiscard]] double operator()(double tau) const { return amplitude * std::sin(omega * tau + phase); }
};

/// Phase of blade k for interblade phase angle σ (blade k leads blade 0 by kσ), reduced to
/// [0, 2π) so that blades whose phases differ by whole turns move bit for bit alike.
[[nodiscard]] inline double blade_phase(int k, double sigma_rad) {
  const double p = std::fmod(k * sigma_rad, 2.0 * std::numbers::pi);
  return p < 0.0 ? p + 2.0 * std::numbers::pi : p;
}

/// Mesh-motion policy (model of `mesh_motion`) for passage k of a group: the C-grid lines move by
/// weighted_deformation with this blade's pitch; the ghost lines over the periodic parts are the
/// neighbours' lines j = nj−2, nj−3 moved with *their* pitch (the neighbour below for the lower
/// periodic line, above for the upper), so metrics stay continuous across the interface as the
/// blades move; over the fan the ghosts are re-extrapolated from the moved lines.
/// \tparam Pitch callable τ ↦ α − α₀ (radians)
template <class Pitch>
class passage_motion {
 public:
  static constexpr bool moves = true;

  passage_motion(const passage_grid& p, motion::pitch_about rigid, Pitch own, Pitch below, Pitch above)
      : passage_(p), rigid_(std::move(rigid)), own_(std::move(own)), below_(std::move(below)), above_(std::move(above)) {}

  void attach(const grid::curvilinear_grid& mean) {
    if (mean.ni() != passage_.grid.ni() || mean.nj() != passage_.grid.nj())
      throw invalid_input("passage_motion: the grid is not the passage grid this motion was made for");
    const auto& l = passage_.layout;
    // Weights of eqs. 11–12 on the C-grid lines (the ghost lines get theirs from the neighbour).
    Eigen::ArrayXXd cx = mean.x().leftCols(l.nj), cy = mean.y().leftCols(l.nj);
    grid::curvilinear_grid c_grid(cx, cy);
    motion::weighted_deformation<Pitch> deformation(own_, rigid_, l);
    deformation.attach(c_grid);
    weight_ = deformation.weight();
    x0_ = mean.x();
    y0_ = mean.y();
  }

  void displace(grid::curvilinear_grid& g, double tau) const {
    const auto& l = passage_.layout;
    const int ni = l.ni, nj = l.nj;
    using rotation = motion::pitch_about::rotation;
    const rotation a_own(own_(tau)), a_below(below_(tau)), a_above(above_(tau));
    const auto moved = [&](int i, int j, const rotation& alpha) {
      const Eigen::Vector2d r0(x0_(i, j), y0_(i, j));
      const double w = weight_(i, j);
      return w == 0.0 ? r0 : Eigen::Vector2d(r0 + w * rigid_.displacement(r0, alpha));
    };
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const Eigen::Vector2d r = moved(i, j, a_own);
        g.x()(i, j) = r[0];
        g.y()(i, j) = r[1];
      }
    for (int i = 0; i < ni; ++i)
      for (int ghost = 0; ghost < 2; ++ghost) {
        const int j = nj + ghost;
        if (passage_.periodic_node(i)) {
          const bool lower = passage_.lower_periodic_node(i);
          // The neighbour's node in its own frame, moved by its pitch, then shifted by ∓g.
          const Eigen::Vector2d r = moved(l.mirror(i), nj - 2 - ghost, lower ? a_below : a_above);
          g.x()(i, j) = r[0];
          g.y()(i, j) = r[1] + (lower ? -passage_.gap : passage_.gap);
        } else {
          g.x()(i, j) = 2.0 * g.x()(i, j - 1) - g.x()(i, j - 2);
          g.y()(i, j) = 2.0 * g.y()(i, j - 1) - g.y()(i, j - 2);
        }
      }
  }

 private:
  passage_grid passage_;
  motion::pitch_about rigid_;
  Pitch own_, below_, above_;
  Eigen::ArrayXXd x0_, y0_, weight_;
};

}  // namespace tdflutter::cascade
