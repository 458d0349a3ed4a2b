#pragma once
/// \file mistuned_row.hpp  The typical sections of a whole blade row whose blades differ in
///                         pitch frequency (mistuning): blade k has ω_α,k = ω_α (1 + δ_k).
///
/// In eq. 4 ω_α enters through V* = V₁/(bω_α) only, so blade k is the nominal section at
/// V*_k = V*/(1 + δ_k), with its own ζ_α relative to its own ω_α. The patterns people study:
/// alternate mistuning (±Δ, the known stabiliser), a seeded random scatter, or a measured list.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/structure/typical_section.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::structure {

struct mistuned_row {
  section_parameters nominal;     ///< μ, r_α, ζ_α, V*, M₁ of the nominal blade
  std::vector<double> deviation;  ///< δ_k = Δω_α,k/ω_α per blade (all 0: a tuned row)

  [[nodiscard]] int blades() const { return static_cast<int>(deviation.size()); }
  /// Blade k's section: the nominal one at V*/(1 + δ_k).
  [[nodiscard]] pitch_section blade(int k) const {
    section_parameters p = nominal;
    p.reduced_speed = nominal.reduced_speed / (1.0 + deviation[static_cast<std::size_t>(k)]);
    return pitch_section(p);
  }
  [[nodiscard]] std::vector<pitch_section> sections() const {
    std::vector<pitch_section> s;
    for (int k = 0; k < blades(); ++k) s.push_back(blade(k));
    return s;
  }
  /// The same row at another reduced speed (the δ_k are the blades', not the flow's).
  [[nodiscard]] mistuned_row at_speed(double v_star) const {
    mistuned_row r = *this;
    r.nominal.reduced_speed = v_star;
    return r;
  }
  [[nodiscard]] bool tuned() const {
    for (double d : deviation)
      if (d != 0.0) return false;
    return true;
  }
  void validate() const {
    if (deviation.size() < 2) throw invalid_input("mistuned row: need at least 2 blades, got " + std::to_string(deviation.size()));
    for (std::size_t k = 0; k < deviation.size(); ++k)
      if (!(std::isfinite(deviation[k]) && deviation[k] > -0.5 && deviation[k] < 0.5))
        throw invalid_input("mistuned row: blade " + std::to_string(k) + "'s frequency deviation " + std::to_string(deviation[k]) +
                            " must lie in (-0.5, 0.5) (omega_alpha,k = omega_alpha (1 + delta_k) > 0)");
    nominal.validate();
  }
};

/// δ_k = +Δ on even blades, −Δ on odd ones.
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> alternate_mistuning(int blades, double delta)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<double> d(static_cast<std::size_t>(blades));
  for (int k = 0; k < blades; ++k) d[static_cast<std::size_t>(k)] = k % 2 == 0 ? delta : -delta;
  return d;
}
#else
;
#endif

/// δ_k drawn from a normal distribution of standard deviation `deviation` with the Mersenne
/// twister seeded by `seed`, then the row's mean removed (the scatter, not a shift of ω_α).
/// std::normal_distribution is the library's: the same seed gives the same row with one
/// standard library (GCC's here), not necessarily with another.
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> random_mistuning(int blades, double deviation, std::uint32_t seed)
#if TDFLUTTER_DEFINITIONS
{
  std::mt19937 engine(seed);
  std::normal_distribution<double> normal(0.0, deviation);
  std::vector<double> d(static_cast<std::size_t>(blades));
  double mean = 0.0;
  for (auto& x : d) mean += (x = normal(engine));
  mean /= static_cast<double>(blades);
  for (auto& x : d) x -= mean;
  return d;
}
#else
;
#endif

}  // namespace tdflutter::structure
