#pragma once
/// \file rigid_blade.hpp  The rigid-body motion of a blade section: pitch about the elastic axis
///                        and plunge normal to the mean chord (core/rigid_pose.hpp).

#include <Eigen/Core>
#include <cmath>

#include "tdflutter/core/rigid_pose.hpp"

namespace tdflutter::motion {

/// Pitch about an elastic axis, the blade's rigid-body rotation.
/// α > 0 is nose-up, i.e. it increases the incidence β − θ, which turns the chord clockwise in
/// the (x axial, y tangential) plane: a point r moves to r_ea + R(−α)(r − r_ea).
struct pitch_about {
  Eigen::Vector2d elastic_axis = Eigen::Vector2d::Zero();
  [[nodiscard]] Eigen::Vector2d operator()(const Eigen::Vector2d& r, double alpha) const { return r + displacement(r, alpha); }
  /// cos α − 1 = −2 sin²(α/2) and sin α of one pitch angle: exactly zero at α = 0 and free of
  /// cancellation for small α. Formed once per grid and step, not per node.
  struct rotation {
    double cos_minus_one, sin;
    explicit rotation(double alpha) : cos_minus_one(-2.0 * std::pow(std::sin(0.5 * alpha), 2)), sin(std::sin(alpha)) {}
  };
  /// R(−α)(r − r_ea) − (r − r_ea).
  [[nodiscard]] Eigen::Vector2d displacement(const Eigen::Vector2d& r, const rotation& a) const {
    const Eigen::Vector2d d = r - elastic_axis;
    return {a.cos_minus_one * d[0] + a.sin * d[1], -a.sin * d[0] + a.cos_minus_one * d[1]};
  }
  [[nodiscard]] Eigen::Vector2d displacement(const Eigen::Vector2d& r, double alpha) const {
    return displacement(r, rotation(alpha));
  }
};

/// Elastic axis at x'/c along the chord of a blade with its leading edge at the origin and
/// stagger θ (the paper: x'/c = 0.3 for the flat plate, "near mid-chord" for the SSTF sections).
[[nodiscard]] inline Eigen::Vector2d elastic_axis(double chord_fraction, double stagger_rad) {
  return chord_fraction * Eigen::Vector2d(std::cos(stagger_rad), std::sin(stagger_rad));
}

/// Pitch about the elastic axis, then plunge h (per semichord b = ½, positive down) along
/// −n = (sin θ, −cos θ), the mean chord's normal turned away from the lift direction:
///   r ↦ r_ea + R(−α)(r − r_ea) − (h/2) n.
/// The plunge direction is that of the *mean* chord, so h is a fixed generalized coordinate and
/// the load that does work on it is the force along n (section_load::lift).
struct rigid_blade {
  pitch_about pitch;
  Eigen::Vector2d down = Eigen::Vector2d(0.0, -1.0);  ///< −n, unit

  /// One pose's rotation and translation, formed once per grid and step.
  struct transform {
    pitch_about::rotation rotation;
    Eigen::Vector2d translation;
    bool translates;  ///< h ≠ 0: without plunge the displacement is the pitch's alone, bit for bit
    transform(const rigid_blade& b, const rigid_pose& p)
        : rotation(p.pitch), translation(0.5 * p.plunge * b.down), translates(p.plunge != 0.0) {}
  };

  [[nodiscard]] Eigen::Vector2d displacement(const Eigen::Vector2d& r, const transform& t) const {
    const Eigen::Vector2d d = pitch.displacement(r, t.rotation);
    return t.translates ? Eigen::Vector2d(d + t.translation) : d;
  }
  [[nodiscard]] Eigen::Vector2d operator()(const Eigen::Vector2d& r, const rigid_pose& p) const {
    return r + displacement(r, transform(*this, p));
  }
  /// The unit normal n of the mean chord (the lift direction).
  [[nodiscard]] Eigen::Vector2d normal() const { return -down; }
};

/// The rigid blade of a cascade: elastic axis at x'/c of the chord, stagger θ.
[[nodiscard]] inline rigid_blade make_rigid_blade(double elastic_axis_fraction, double stagger_rad) {
  return {pitch_about{elastic_axis(elastic_axis_fraction, stagger_rad)}, Eigen::Vector2d(std::sin(stagger_rad), -std::cos(stagger_rad))};
}

}  // namespace tdflutter::motion
