#pragma once
/// \file pitch_schedule.hpp  Blade pitch angles that the structural model decides: forced
///                           harmonic motion until release, then whatever the integrator wrote.

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "tdflutter/cascade/passage_motion.hpp"

namespace tdflutter::cascade {

/// The pitch of every blade of a group (radians, from α₀). Before release() blade k follows its
/// forced harmonic law; after it, the value set() for the time level being solved — the
/// aeroelastic driver sets α_kⁿ⁺¹ for every blade before advancing the flow to τⁿ⁺¹, so the
/// motion policies (own grid and neighbours' ghost lines) all see the same new positions.
class pitch_schedule {
 public:
  explicit pitch_schedule(std::vector<harmonic_pitch> forced) : forced_(std::move(forced)), free_(forced_.size(), 0.0) {}

  [[nodiscard]] double operator()(int k, double tau) const {
    const auto b = static_cast<std::size_t>(k);
    return released_ ? free_[b] : forced_[b](tau);
  }
  /// dα/dτ of the forced law (the velocity handed to the structure at release).
  [[nodiscard]] double forced_rate(int k, double tau) const {
    const auto& p = forced_[static_cast<std::size_t>(k)];
    return p.amplitude * p.omega * std::cos(p.omega * tau + p.phase);
  }
  [[nodiscard]] const harmonic_pitch& forced(int k) const { return forced_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] bool released() const { return released_; }
  [[nodiscard]] int blades() const { return static_cast<int>(forced_.size()); }

  [[nodiscard]] double free_value(int k) const { return free_[static_cast<std::size_t>(k)]; }
  void release() { released_ = true; }
  void set(int k, double alpha) { free_[static_cast<std::size_t>(k)] = alpha; }

 private:
  std::vector<harmonic_pitch> forced_;
  std::vector<double> free_;
  bool released_ = false;
};

/// The `Pitch` callable of passage_motion for blade k of a shared schedule. The schedule is
/// shared (not copied) so that one set() moves the blade in its own passage and in the ghost
/// lines of both neighbours.
struct scheduled_pitch {
  std::shared_ptr<const pitch_schedule> schedule;
  int blade = 0;
  [[nodiscard]] double operator()(double tau) const { return (*schedule)(blade, tau); }
};

}  // namespace tdflutter::cascade
