#pragma once
/// \file pose_schedule.hpp  Every blade's rigid pose in time: a forced harmonic law until
///                          release, then whatever the structural integrator decides.

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/rigid_pose.hpp"

namespace tdflutter::cascade {

/// Forced harmonic motion of one blade (ω in τ units, ω = 2 k_b M₁):
///   α − α₀ = α₁ sin(ωτ + φ),   h/b = h₁ sin(ωτ + φ + ψ),
/// φ the blade's interblade phase, ψ the lead of plunge over pitch.
struct harmonic_pose {
  double pitch_amplitude = 0.0;   ///< α₁ (rad)
  double plunge_amplitude = 0.0;  ///< h₁/b
  double omega = 0.0;
  double phase = 0.0;             ///< φ
  double plunge_phase = 0.0;      ///< ψ
  [[nodiscard]] rigid_pose operator()(double tau) const {
    return {pitch_amplitude * std::sin(omega * tau + phase), plunge_amplitude * std::sin(omega * tau + phase + plunge_phase)};
  }
  /// d/dτ of the pose (the velocities handed to the structure at release).
  [[nodiscard]] rigid_pose rate(double tau) const {
    return {pitch_amplitude * omega * std::cos(omega * tau + phase),
            plunge_amplitude * omega * std::cos(omega * tau + phase + plunge_phase)};
  }
};

/// Phase of blade k for interblade phase angle σ (blade k leads blade 0 by kσ), reduced to
/// [0, 2π) so that blades whose phases differ by whole turns move bit for bit alike.
[[nodiscard]] TDFLUTTER_INLINE double blade_phase(int k, double sigma_rad)
#if TDFLUTTER_DEFINITIONS
{
  const double p = std::fmod(k * sigma_rad, 2.0 * std::numbers::pi);
  return p < 0.0 ? p + 2.0 * std::numbers::pi : p;
}
#else
;
#endif

/// The poses of every blade of a group. Before release() blade k follows its forced law; after
/// it, the pose set() for the time level being solved — the aeroelastic driver sets the poses
/// at τⁿ⁺¹ of every blade before advancing the flow to τⁿ⁺¹, so the motion policies (own grid
/// and the neighbours' ghost lines) all see the same new positions. Shared by the passages'
/// motion policies (not copied), so one set() moves a blade in its own passage and in the ghost
/// lines of both neighbours.
class pose_schedule {
 public:
  explicit pose_schedule(std::vector<harmonic_pose> forced) : forced_(std::move(forced)), free_(forced_.size()) {}

  [[nodiscard]] rigid_pose operator()(int k, double tau) const {
    const auto b = static_cast<std::size_t>(k);
    return released_ ? free_[b] : forced_[b](tau);
  }
  [[nodiscard]] rigid_pose forced_rate(int k, double tau) const { return forced_[static_cast<std::size_t>(k)].rate(tau); }
  [[nodiscard]] const harmonic_pose& forced(int k) const { return forced_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] bool released() const { return released_; }
  [[nodiscard]] int blades() const { return static_cast<int>(forced_.size()); }

  [[nodiscard]] const rigid_pose& free_value(int k) const { return free_[static_cast<std::size_t>(k)]; }
  void release() { released_ = true; }
  void set(int k, const rigid_pose& pose) { free_[static_cast<std::size_t>(k)] = pose; }

 private:
  std::vector<harmonic_pose> forced_;
  std::vector<rigid_pose> free_;
  bool released_ = false;
};

}  // namespace tdflutter::cascade
