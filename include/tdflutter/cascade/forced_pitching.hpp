#pragma once
/// \file forced_pitching.hpp  A cascade whose blades pitch harmonically at an interblade phase
///                            angle: the set-up shared by the frequency-domain analysis, its
///                            samples and tests.

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "tdflutter/analysis/fourier.hpp"

#include "tdflutter/adi/beam_warming.hpp"
#include "tdflutter/cascade/blade_loads.hpp"
#include "tdflutter/cascade/interblade_phase.hpp"
#include "tdflutter/cascade/paper_cases.hpp"
#include "tdflutter/cascade/passage_group.hpp"
#include "tdflutter/cascade/passage_motion.hpp"
#include "tdflutter/core/state.hpp"
#include "tdflutter/flux/euler.hpp"

namespace tdflutter::cascade {

/// A forced-pitching group with the scheme `Scheme` (default: the paper's Euler implicit; with
/// adi::bdf2 and numerics::subiterations ≥ 2, second order in Δτ).
template <class Scheme = adi::beam_warming<>>
using forced_group_of = passage_group<flux::euler<2>, Scheme, passage_motion<harmonic_pitch>>;
using forced_group = forced_group_of<>;

/// Forced harmonic pitch of every blade: α_k = α₀ + α₁ sin(ωτ + kσ) (blade k leads blade 0 by kσ),
/// α nose-up positive about the elastic axis at x'/c, ω = 2 k_b M₁ in τ = t a₁/c.
class forced_pitching {
 public:
  forced_pitching(const cascade_case& c, double sigma_deg, double reduced_frequency, double amplitude_deg,
                  double elastic_axis_fraction, ideal_gas gas = ideal_gas{1.4})
      : forced_pitching(c, make_passage_grid(grid::make_c_grid(c.section, c.grid), c.grid.gap), sigma_deg,
                        reduced_frequency, amplitude_deg, elastic_axis_fraction, gas) {}

  /// The same on a passage grid already built from `c` (a sweep builds its C-grid once).
  forced_pitching(const cascade_case& c, passage_grid passage, double sigma_deg, double reduced_frequency,
                  double amplitude_deg, double elastic_axis_fraction, ideal_gas gas = ideal_gas{1.4})
      : case_(c), gas_(gas), sigma_(sigma_deg * std::numbers::pi / 180.0), amplitude_(amplitude_deg * std::numbers::pi / 180.0),
        omega_(2.0 * reduced_frequency * c.inlet_mach), grids_(cascade::grids_per_group(sigma_deg, c.blades)),
        passage_(std::move(passage)),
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
  /// Numerical parameters of the forced groups (dissipation, sub-iterations); validated here.
  void set_numerics(const adi::numerics& n) {
    n.validate();
    numerics_ = n;
  }
  [[nodiscard]] const adi::numerics& numerics() const { return numerics_; }

  /// A group of `grids` passages (0: NGG; any multiple of NGG gives the same flow per blade).
  template <class Scheme = adi::beam_warming<>>
  [[nodiscard]] forced_group_of<Scheme> make_group(int grids = 0, bool solid_blades = true) const {
    return make_group_with<harmonic_pitch, Scheme>(grids, solid_blades, [&](int k) { return pitch(k); });
  }

  /// The same group with any pitch law per blade: pitch_for(k) → Pitch (τ ↦ α − α₀).
  template <class Pitch, class Scheme = adi::beam_warming<>, class PitchFor>
  [[nodiscard]] passage_group<flux::euler<2>, Scheme, passage_motion<Pitch>> make_group_with(
      int grids, bool solid_blades, PitchFor&& pitch_for) const {
    const int n = grids > 0 ? grids : grids_;
    if (n % grids_ != 0)
      throw invalid_input("forced_pitching: a group of " + std::to_string(n) + " grids is not a multiple of NGG = " +
                          std::to_string(grids_));
    return passage_group<flux::euler<2>, Scheme, passage_motion<Pitch>>(
        passage_, n, flux::euler<2>{gas_}, inflow_, numerics_, solid_blades, [&](int k) {
          return passage_motion<Pitch>(passage_, rigid_, pitch_for(k), pitch_for((k + n - 1) % n), pitch_for((k + 1) % n));
        });
  }

  /// The converged steady flow of one passage on the mean grid (every blade at α₀), the start
  /// of the forced motion: max_iterations, orders as in converge_steady.
  [[nodiscard]] structured_field<conserved<2>> steady_flow(long max_iterations, double orders,
                                                          steady_convergence* report = nullptr) const {
    passage_group<flux::euler<2>, adi::beam_warming<>> steady(passage_, 1, flux::euler<2>{gas_}, inflow_, numerics_);
    steady.initialize(inflow_);
    const auto convergence = steady.converge(max_iterations, orders);
    if (report != nullptr) *report = convergence;
    return steady.passage(0).state();
  }

  /// c_m of blade k about the elastic axis (nose-up positive, per ½ρ₁V₁²c²) on its current grid.
  template <class Group>
  [[nodiscard]] double moment(const Group& g, int k) const {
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
  adi::numerics numerics_{};
};

/// The periodic state of a forced-pitching group.
struct periodic_response {
  std::vector<std::complex<double>> moment;  ///< per blade: c_m / α₁ = Re sin(ωτ + kσ) + Im cos(ωτ + kσ)
  std::vector<double> mean_moment;           ///< per blade, over the last cycle
  int cycles = 0;                            ///< cycles run
  bool periodic = false;                     ///< the criterion was met within the cap
};

/// Runs whole cycles of `steps_per_cycle` steps until the first harmonic of every blade's c_m
/// changes by less than `tolerance` (relative) between two consecutive cycles, or `max_cycles`.
/// `observe(group, step_in_cycle, cycle)` is called after every step (histories, progress).
template <class Group, class Observer>
periodic_response run_to_periodic(const forced_pitching& f, Group& g, int steps_per_cycle, int max_cycles,
                                  double tolerance, Observer&& observe) {
  if (steps_per_cycle < 8 || max_cycles < 2)
    throw invalid_input("run_to_periodic: need >= 8 steps per cycle and >= 2 cycles");
  const int n = g.size();
  const double dtau = 2.0 * std::numbers::pi / f.omega() / steps_per_cycle;
  std::vector<std::vector<double>> cycle(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(steps_per_cycle)));
  periodic_response r;
  r.moment.assign(static_cast<std::size_t>(n), {0.0, 0.0});
  r.mean_moment.assign(static_cast<std::size_t>(n), 0.0);
  for (r.cycles = 0; r.cycles < max_cycles && !r.periodic;) {
    for (int step = 0; step < steps_per_cycle; ++step) {
      g.advance(dtau);
      for (int k = 0; k < n; ++k) cycle[static_cast<std::size_t>(k)][static_cast<std::size_t>(step)] = f.moment(g, k);
      observe(g, step, r.cycles);
    }
    ++r.cycles;
    const double tau0 = g.passage(0).tau() - (steps_per_cycle - 1) * dtau;
    double change = 0.0;
    for (int k = 0; k < n; ++k) {
      const auto h = analysis::first_harmonic(cycle[static_cast<std::size_t>(k)], tau0, f.omega(), f.pitch(k).phase);
      const std::complex<double> c = h.first / f.amplitude();
      change = std::max(change, std::abs(c - r.moment[static_cast<std::size_t>(k)]) / std::max(std::abs(c), 1e-300));
      r.moment[static_cast<std::size_t>(k)] = c;
      r.mean_moment[static_cast<std::size_t>(k)] = h.mean;
    }
    r.periodic = r.cycles > 1 && change < tolerance;
  }
  return r;
}

}  // namespace tdflutter::cascade
