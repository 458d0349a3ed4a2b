#pragma once
/// \file frames.hpp  The frames of an animation as data: every passage's grid and field at one
///                   instant, collected while a response runs (frame_recorder). Free of OpenCV
///                   and OSMesa, so a program records frames without loading either; the
///                   pictures are drawn from them later (cascade_scene.hpp, render_plugin.hpp).

#include <Eigen/Core>
#include <algorithm>
#include <mutex>
#include <numbers>
#include <utility>
#include <vector>

#include "tdflutter/analysis/flow_fields.hpp"
#include "tdflutter/study/events.hpp"
#include "tdflutter/study/picture_settings.hpp"

namespace tdflutter::render {

/// One passage of the computed group at one instant: its C-grid nodes (ghost lines left out)
/// and the nodal value to contour; the airfoil is j = 0 between the trailing-edge nodes.
struct passage_snapshot {
  Eigen::ArrayXXd x, y, value;
  int trailing_edge_lower = 0, trailing_edge_upper = 0;
  double alpha_deg = 0.0;
};

struct cascade_frame {
  double tau = 0.0;
  int cycle = 0;                           ///< < 0: not known (left out of the label)
  std::vector<passage_snapshot> passages;  ///< the computed group (NGG passages)
};

/// Collects the frames of one response (the last settings.cycles free cycles of the response at
/// V* = v_star, settings.frames_per_cycle a cycle) from study::response_frame events.
class frame_recorder {
 public:
  frame_recorder(const study::picture_settings& s, double v_star, double gamma, double mach)
      : settings_(s), v_star_(v_star), fields_{gamma, mach} {}

  void on(const study::response_frame& e) {
    if (e.v_star != v_star_) return;
    const long frame_every = std::max(1, e.steps_per_cycle / settings_.frames_per_cycle);
    const long first_frame = e.total - static_cast<long>(settings_.cycles) * e.steps_per_cycle;
    if (e.step < first_frame || (e.step - first_frame) % frame_every != 0) return;
    const auto& l = e.layout;
    cascade_frame f;
    f.tau = e.tau;
    f.cycle = static_cast<int>((e.tau - e.release_tau) / (e.dtau * e.steps_per_cycle)) + 1;
    for (const auto& p : e.passages) {
      passage_snapshot snap;
      snap.x = p.x.leftCols(l.nj);
      snap.y = p.y.leftCols(l.nj);
      snap.value.resize(l.ni, l.nj);
      for (int j = 0; j < l.nj; ++j)
        for (int i = 0; i < l.ni; ++i) snap.value(i, j) = fields_.value(settings_.field, p.state(i, j));
      snap.trailing_edge_lower = l.trailing_edge_lower;
      snap.trailing_edge_upper = l.trailing_edge_upper;
      snap.alpha_deg = p.pose.pitch * 180.0 / std::numbers::pi;
      f.passages.push_back(std::move(snap));
    }
    std::lock_guard lock(mutex_);
    frames_.push_back(std::move(f));
  }
  [[nodiscard]] const std::vector<cascade_frame>& frames() const { return frames_; }
  [[nodiscard]] double v_star() const { return v_star_; }

 private:
  study::picture_settings settings_;
  double v_star_;
  analysis::flow_fields fields_;
  std::mutex mutex_;
  std::vector<cascade_frame> frames_;
};

/// The 1st and 99th percentiles of a field over all frames: the colour range, so that a few
/// extreme nodes (the stagnation point, a shock's overshoot) do not wash out the rest.
[[nodiscard]] inline std::pair<double, double> robust_range(const std::vector<cascade_frame>& frames) {
  std::vector<double> all;
  for (const auto& f : frames)
    for (const auto& q : f.passages) all.insert(all.end(), q.value.data(), q.value.data() + q.value.size());
  if (all.empty()) return {0.0, 1.0};
  // The two percentiles by selection, not a sort of the ~10^6 values: the same two values.
  const auto low = all.begin() + static_cast<std::ptrdiff_t>(all.size() / 100);
  const auto high = all.end() - 1 - static_cast<std::ptrdiff_t>(all.size() / 100);
  std::nth_element(all.begin(), low, all.end());
  const double lowest = *low;  // before the second selection reorders [low, end)
  std::nth_element(low, high, all.end());
  return {lowest, *high};
}

}  // namespace tdflutter::render
