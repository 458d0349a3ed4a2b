#pragma once
/// \file forced_pitching.hpp  A cascade whose blades pitch harmonically at an interblade phase
///                            angle: the set-up shared by the frequency-domain analysis, its
///                            samples and tests.

#include <cmath>
#include <numbers>
#include <string>

#include "tdflutter/adi/beam_warming.hpp"
#include "tdflutter/cascade/blade_loads.hpp"
#include "tdflutter/cascade/interblade_phase.hpp"
#include "tdflutter/cascade/paper_cases.hpp"
#include "tdflutter/cascade/passage_group.hpp"
#include "tdflutter/cascade/passage_motion.hpp"
#include "tdflutter/core/state.hpp"
#include "tdflutter/flux/euler.hpp"

namespace tdflutter::cascade {

using forced_group = passage_group<flux::euler<2>, adi::beam_warming<>, passage_motion<harmonic_pitch>>;

/// Forced harmonic pitch of every blade: α_k = α₀ + α₁ sin(ωτ + kσ) (blade k leads blade 0 by kσ),
/// α nose-up positive about the elastic axis at x'/c, ω = 2 k_b M₁ in τ = t a₁/c.
class forced_pitching {
 public:
  forced_pitching(const cascade_case& c, double sigma_deg, double reduced_frequency, double amplitude_deg,
                  double elastic_axis_fraction, ideal_gas gas = ideal_gas{1.4})
      : case_(c), gas_(gas), sigma_(sigma_deg * std::numbers::pi / 180.0), amplitude_(amplitude_deg * std::numbers::pi / 180.0),
        omega_(2.0 * reduced_frequency * c.inlet_mach), grids_(cascade::grids_per_group(sigma_deg, c.blades)),
        passage_(make_passage_grid(grid::make_c_grid(c.section, c.grid), c.grid.gap)),
        inflow_(to_conserved(inlet_state(c.inlet_mach, c.inlet_angle_deg * std::numbers::pi / 180.0, gas), gas)),
        rigid_{motion::elastic_axis(elastic_axis_fraction, c.grid.stagger_deg * std::numbers::pi / 180.0)} {
    if (!(reduced_frequency > 0.0)) throw invalid_input("forced_pitching: k_b must be > 0");
    if (!(elastic_axis_fraction > 0.0 && elastic_axis_fraction < 1.0))
      throw invalid_input("forced_pitching: the elastic axis x'/c must lie in (0, 1)");
  }

  /// Pitch of blade k (phase reduced to [0, 2π) so whole turns move bit for bit alike).
  [[nodiscard]] harmonic_pitch pitch(int k) const { return {amplitude_, omega_, blade_phase(k, sigma_)}; }
  [[nodiscard]] double omega() const { return omega_; }
  [[nodiscard]] double amplitude() const { return amplitude_; }
  [[nodiscard]] int grids_per_group() const { return grids_; }
  [[nodiscard]] const passage_grid& passage() const { return passage_; }
  [[nodiscard]] const conserved<2>& inflow() const { return inflow_; }
  [[nodiscard]] const motion::pitch_about& rigid() const { return rigid_; }

  /// A group of `grids` passages (0: NGG; any multiple of NGG gives the same flow per blade).
  [[nodiscard]] forced_group make_group(int grids = 0, bool solid_blades = true) const {
    const int n = grids > 0 ? grids : grids_;
    if (n % grids_ != 0)
      throw invalid_input("forced_pitching: a group of " + std::to_string(n) + " grids is not a multiple of NGG = " +
                          std::to_string(grids_));
    return forced_group(passage_, n, flux::euler<2>{gas_}, inflow_, {}, solid_blades, [&](int k) {
      return passage_motion<harmonic_pitch>(passage_, rigid_, pitch(k), pitch((k + n - 1) % n), pitch((k + 1) % n));
    });
  }

  /// c_m of blade k about the elastic axis (nose-up positive, per ½ρ₁V₁²c²) on its current grid.
  [[nodiscard]] double moment(const forced_group& g, int k) const {
    const auto& s = g.passage(k);
    return integrate_loads(s.grid(), g.layout(), [&](int i, int j) { return s.pressure(i, j); }, 1.0 / gas_.gamma,
                           case_.inlet_mach, case_.inlet_angle_deg * std::numbers::pi / 180.0, rigid_.elastic_axis)
        .cm;
  }

 private:
  cascade_case case_;
  ideal_gas gas_;
  double sigma_, amplitude_, omega_;
  int grids_;
  passage_grid passage_;
  conserved<2> inflow_;
  motion::pitch_about rigid_;
};

}  // namespace tdflutter::cascade
