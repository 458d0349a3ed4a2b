#pragma once
/// \file passage_motion.hpp  Motion of a passage grid in a group of moving blades: its own C-grid
///                           deforms with its blade, its ghost lines with the neighbours'.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/motion/weighted_deformation.hpp"

#include <Eigen/Core>
#include <memory>
#include <utility>

#include "tdflutter/cascade/passage_grid.hpp"
#include "tdflutter/cascade/pose_schedule.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/motion/rigid_blade.hpp"

namespace tdflutter::cascade {

/// Mesh-motion policy (model of `mesh_motion`) for passage k of a group: the C-grid lines move by
/// the weighted deformation of eqs. 11–12 with blade k's rigid pose (pitch about the elastic
/// axis and plunge, motion::rigid_blade) in place of the paper's rotation; the ghost lines over
/// the periodic parts are the neighbours' lines j = nj−2, nj−3 moved with *their* poses (the
/// neighbour below for the lower periodic line, above for the upper), so metrics stay
/// continuous across the interface as the blades move; over the fan the ghosts are
/// re-extrapolated from the moved lines. The poses come from a shared pose_schedule.
class passage_motion {
 public:
  static constexpr bool moves = true;

  passage_motion(const passage_grid& p, motion::rigid_blade blade, std::shared_ptr<const pose_schedule> schedule, int own,
                 int below, int above)
      : layout_(p.layout), gap_(p.gap), blade_(std::move(blade)), schedule_(std::move(schedule)), own_(own), below_(below),
        above_(above) {
    if (!schedule_ || own < 0 || below < 0 || above < 0 || own >= schedule_->blades() || below >= schedule_->blades() ||
        above >= schedule_->blades())
      throw invalid_input("passage_motion: the blades of this passage are not in the pose schedule");
  }

  void attach(const grid::curvilinear_grid& mean) {
    const auto& l = layout_;
    if (mean.ni() != l.ni || mean.nj() != l.nj + 2)
      throw invalid_input("passage_motion: the grid is not the passage grid this motion was made for");
    // Weights of eqs. 11–12 on the C-grid lines (the ghost lines get theirs from the neighbour).
    weight_ = motion::deformation_weights(grid::curvilinear_grid(mean.x().leftCols(l.nj), mean.y().leftCols(l.nj)), l);
    x0_ = mean.x();
    y0_ = mean.y();
  }

  void displace(grid::curvilinear_grid& g, double tau) const {
    const auto& l = layout_;
    const int ni = l.ni, nj = l.nj;
    using transform = motion::rigid_blade::transform;
    const transform own(blade_, (*schedule_)(own_, tau)), below(blade_, (*schedule_)(below_, tau)),
        above(blade_, (*schedule_)(above_, tau));
    const auto moved = [&](int i, int j, const transform& t) {
      const Eigen::Vector2d r0(x0_(i, j), y0_(i, j));
      const double w = weight_(i, j);
      return w == 0.0 ? r0 : Eigen::Vector2d(r0 + w * blade_.displacement(r0, t));
    };
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const Eigen::Vector2d r = moved(i, j, own);
        g.x()(i, j) = r[0];
        g.y()(i, j) = r[1];
      }
    for (int i = 0; i < ni; ++i)
      for (int ghost = 0; ghost < 2; ++ghost) {
        const int j = nj + ghost;
        if (i < l.fan_first || i > l.fan_last) {
          const bool lower = i < l.fan_first;
          // The neighbour's node in its own frame, moved by its pose, then shifted by ∓g.
          const Eigen::Vector2d r = moved(l.mirror(i), nj - 2 - ghost, lower ? below : above);
          g.x()(i, j) = r[0];
          g.y()(i, j) = r[1] + (lower ? -gap_ : gap_);
        } else {
          g.x()(i, j) = 2.0 * g.x()(i, j - 1) - g.x()(i, j - 2);
          g.y()(i, j) = 2.0 * g.y()(i, j - 1) - g.y()(i, j - 2);
        }
      }
  }

  [[nodiscard]] const motion::rigid_blade& blade() const { return blade_; }

 private:
  grid::c_grid_layout layout_;
  double gap_;
  motion::rigid_blade blade_;
  std::shared_ptr<const pose_schedule> schedule_;
  int own_, below_, above_;
  Eigen::ArrayXXd x0_, y0_, weight_;
};

}  // namespace tdflutter::cascade
