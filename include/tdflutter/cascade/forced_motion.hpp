#pragma once
/// \file forced_motion.hpp  A cascade whose blades move harmonically at an interblade phase
///                          angle, and the run to a periodic state: the set-up of the frequency
///                          domain (paper, "Procedure for aeroelastic analysis").

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tdflutter/analysis/fourier.hpp"
#include "tdflutter/cascade/cascade_flow.hpp"
#include "tdflutter/cascade/interblade_phase.hpp"
#include "tdflutter/cascade/results.hpp"
#include "tdflutter/cascade/settings.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/core/observer.hpp"

namespace tdflutter::cascade {

class forced_motion {
 public:
  forced_motion(cascade_flow flow, const harmonic_motion& m)
      : flow_(std::move(flow)), motion_(checked(m)), sigma_(m.sigma_deg * std::numbers::pi / 180.0),
        omega_(2.0 * m.reduced_frequency * flow_.cascade().inlet_mach),
        grids_(cascade::grids_per_group(m.sigma_deg, flow_.cascade().blades)), blade_(flow_.blade(m.elastic_axis)) {}

  /// The forced law of blade k (phase reduced to [0, 2π): whole turns move bit for bit alike).
  [[nodiscard]] harmonic_pose pose(int k) const {
    return {motion_.pitch_amplitude_deg * std::numbers::pi / 180.0, motion_.plunge_amplitude, omega_, blade_phase(k, sigma_),
            motion_.plunge_phase_deg * std::numbers::pi / 180.0};
  }
  /// The amplitude the coefficients are per: α₁ in radians when the blades pitch, else h₁/b.
  [[nodiscard]] double amplitude() const {
    return motion_.pitch_amplitude_deg > 0.0 ? motion_.pitch_amplitude_deg * std::numbers::pi / 180.0 : motion_.plunge_amplitude;
  }
  [[nodiscard]] double omega() const { return omega_; }
  [[nodiscard]] int grids_per_group() const { return grids_; }
  [[nodiscard]] const cascade_flow& flow() const { return flow_; }
  [[nodiscard]] const harmonic_motion& motion() const { return motion_; }
  [[nodiscard]] const motion::rigid_blade& blade() const { return blade_; }
  [[nodiscard]] const passage_grid& passage() const { return flow_.passage(); }

  /// Numerical parameters of the forced groups (dissipation, sub-iterations); validated here.
  void set_numerics(const adi::numerics& n) {
    n.validate();
    numerics_ = n;
  }
  [[nodiscard]] const adi::numerics& numerics() const { return numerics_; }

  /// The forced laws of `grids` blades (0: NGG; any multiple of NGG gives the same flow per blade).
  [[nodiscard]] std::shared_ptr<pose_schedule> schedule(int grids = 0) const {
    const int n = grids > 0 ? grids : grids_;
    if (n % grids_ != 0)
      throw invalid_input("forced_motion: a group of " + std::to_string(n) + " grids is not a multiple of NGG = " +
                          std::to_string(grids_));
    std::vector<harmonic_pose> laws;
    for (int k = 0; k < n; ++k) laws.push_back(pose(k));
    return std::make_shared<pose_schedule>(std::move(laws));
  }

  /// A group of `grids` passages following the forced laws.
  template <class Model = flow_model<>>
  [[nodiscard]] passage_group<Model, passage_motion> make_group(int grids = 0, bool solid_blades = true) const {
    return flow_.moving_group<Model>(schedule(grids), blade_, numerics_, solid_blades);
  }

  template <class Group>
  [[nodiscard]] blade_loads loads(const Group& g, int k) const {
    return flow_.loads(g, k, blade_);
  }
  /// c_m of blade k about the elastic axis (nose-up positive, per ½ρ₁V₁²c²) on its current grid.
  template <class Group>
  [[nodiscard]] double moment(const Group& g, int k) const {
    return loads(g, k).cm;
  }

 private:
  static harmonic_motion checked(const harmonic_motion& m) {
    m.validate();
    return m;
  }

  cascade_flow flow_;
  harmonic_motion motion_;
  double sigma_, omega_;
  int grids_;
  motion::rigid_blade blade_;
  adi::numerics numerics_{};
};

/// Harmonic pitch of every blade of case `c` (the paper's forced motion): α₁ in degrees, the
/// elastic axis at x'/c; builds the case's C-grid.
[[nodiscard]] TDFLUTTER_INLINE forced_motion forced_pitching(const cascade_case& c, double sigma_deg, double reduced_frequency,
                                                             double amplitude_deg, double elastic_axis_fraction,
                                                             ideal_gas gas = ideal_gas{1.4})
#if TDFLUTTER_DEFINITIONS
{
  return forced_motion(cascade_flow(c, gas), {sigma_deg, reduced_frequency, amplitude_deg, 0.0, 0.0, elastic_axis_fraction});
}
#else
;
#endif

/// After every step of run_to_periodic: the group, the step within the cycle, the cycle.
template <class Group>
struct forced_step {
  const Group& group;
  int step;
  int cycle;
};

/// How run_to_periodic judges that a cycle repeats the one before.
enum class periodicity_scale {
  own_blade,  ///< each blade's change relative to its own first harmonic (every blade moves alike)
  largest,    ///< every blade's change relative to the largest first harmonic of the group (an
              ///< influence window, where far blades are barely loaded and would never pass)
};

/// Runs whole cycles of `steps_per_cycle` steps until the first harmonic of every blade's c_m
/// over the last cycle differs by less than `tolerance`/2 (relative, on `scale`) from the first
/// harmonic over the cycle-long window half a cycle earlier, or `max_cycles`. The observer
/// (core/observer.hpp) receives forced_step after every step.
///
/// Why half a cycle: the start-up transient of a supersonic passage leaves through the exit in
/// about one period, so cycle 2 is periodic to ~1e-5 (flat plate, 199 × 22), but a test against
/// cycle 1 — which holds the transient — can only pass at cycle 3. The window [0.5, 1.5] holds
/// the transient's tail only, so the test passes at cycle 2 when the tail is gone. Half the shift,
/// half the tolerance: for a slowly drifting harmonic the test means what the cycle-to-cycle test
/// with `tolerance` meant. Any window one period long gives the same harmonic of a periodic signal.
template <class Group, class Observer = null_observer>
periodic_response run_to_periodic(const forced_motion& f, Group& g, int steps_per_cycle, int max_cycles, double tolerance,
                                  Observer&& observer = {}) {
  return run_to_periodic(f, g, steps_per_cycle, max_cycles, tolerance, periodicity_scale::own_blade,
                         std::forward<Observer>(observer));
}

template <class Group, class Observer = null_observer>
periodic_response run_to_periodic(const forced_motion& f, Group& g, int steps_per_cycle, int max_cycles, double tolerance,
                                  periodicity_scale scale, Observer&& observer = {}) {
  static_assert(run_observer<std::remove_cvref_t<Observer>>, "run_to_periodic: Observer must model tdflutter::run_observer");
  if (steps_per_cycle < 8 || max_cycles < 2)
    throw invalid_input("run_to_periodic: need >= 8 steps per cycle and >= 2 cycles");
  const int n = g.size();
  const auto blades = static_cast<std::size_t>(n), steps = static_cast<std::size_t>(steps_per_cycle), half = steps / 2;
  const double dtau = 2.0 * std::numbers::pi / f.omega() / steps_per_cycle;
  // The loads of the cycle before and of this one: the half-shifted window spans both.
  std::vector<std::vector<double>> moment(blades, std::vector<double>(2 * steps)), lift(blades, std::vector<double>(steps));
  periodic_response r;
  r.moment.assign(blades, {0.0, 0.0});
  r.lift.assign(blades, {0.0, 0.0});
  r.mean_moment.assign(blades, 0.0);
  std::vector<double> change(blades);
  for (r.cycles = 0; r.cycles < max_cycles && !r.periodic;) {
    for (auto& m : moment) std::copy(m.begin() + static_cast<long>(steps), m.end(), m.begin());
    for (int step = 0; step < steps_per_cycle; ++step) {
      g.advance(dtau);
      for (int k = 0; k < n; ++k) {
        const auto loads = f.loads(g, k);
        moment[static_cast<std::size_t>(k)][steps + static_cast<std::size_t>(step)] = loads.cm;
        lift[static_cast<std::size_t>(k)][static_cast<std::size_t>(step)] = loads.cn;
      }
      notify(observer, forced_step<Group>{g, step, r.cycles});
    }
    ++r.cycles;
    const double tau0 = g.passage(0).tau() - (steps_per_cycle - 1) * dtau, earlier = tau0 - static_cast<double>(half) * dtau;
    double largest = 1e-300;
    for (std::size_t k = 0; k < blades; ++k) {
      const double phase = f.pose(static_cast<int>(k)).phase;
      const std::span<const double> loads(moment[k]);
      const auto h = analysis::first_harmonic(loads.subspan(steps), tau0, f.omega(), phase);
      const std::complex<double> c = h.first / f.amplitude();
      const auto before = analysis::first_harmonic(loads.subspan(steps - half, steps), earlier, f.omega(), phase);
      change[k] = std::abs(c - before.first / f.amplitude());
      r.moment[k] = c;
      r.mean_moment[k] = h.mean;
      r.lift[k] = analysis::first_harmonic(lift[k], tau0, f.omega(), phase).first / f.amplitude();
      largest = std::max(largest, std::abs(c));
    }
    double worst = 0.0;
    for (std::size_t k = 0; k < blades; ++k)
      worst = std::max(worst, change[k] / (scale == periodicity_scale::largest ? largest : std::max(std::abs(r.moment[k]), 1e-300)));
    r.periodic = r.cycles > 1 && worst < 0.5 * tolerance;
  }
  return r;
}

}  // namespace tdflutter::cascade
