#pragma once
/// \file aeroelastic_cascade.hpp  Typical sections on every blade of a passage group, coupled to
///                                the flow every time step (paper, "Procedure for aeroelastic
///                                analysis"): forced harmonic cycles, then release.

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "tdflutter/cascade/forced_pitching.hpp"
#include "tdflutter/cascade/pitch_schedule.hpp"
#include "tdflutter/core/concepts.hpp"
#include "tdflutter/structure/newmark.hpp"
#include "tdflutter/structure/typical_section.hpp"

namespace tdflutter::cascade {

/// Which aerodynamic load the structural step from τⁿ to τⁿ⁺¹ uses.
enum class load_coupling {
  sequential,    ///< c_mⁿ (the paper's loosely coupled scheme: the flow at n gives the load, the
                 ///< structure moves to n+1, the flow follows on the moved grid); first order in
                 ///< the coupling, a lag of ½Δτ in the load
  extrapolated,  ///< 2c_mⁿ − c_mⁿ⁻¹, a linear predictor of c_mⁿ⁺¹ (second order in the coupling)
};

struct aeroelastic_settings {
  structure::section_parameters section;  ///< μ, r_α, ζ_α, V*; section.mach is set from the case
  double sigma_deg = 180.0;               ///< interblade phase angle of the forced motion
  double forced_reduced_frequency = 0.0;  ///< k_b of the forced cycles; 0: at ω_α, k_b = 1/V*
  double amplitude_deg = 1.0;             ///< α₁ of the forced cycles
  double elastic_axis = 0.3;              ///< x'/c
  int steps_per_cycle = 400;              ///< of the forced motion; Δτ stays after release
  int forced_cycles = 3;                  ///< the paper: three
  int grids = 0;                          ///< 0: NGG of σ
  load_coupling coupling = load_coupling::sequential;
  bool aerodynamic_loads = true;          ///< false: the structure alone (aero-off check)
  int threads = 1;                        ///< threads across the group's passages (bit-identical)
};

/// NGG blades, each a `Structure` (a model of structural_model with one pitch degree of freedom)
/// integrated by `Integrator` (a model of structural_integrator), in a deforming passage group.
///
/// One step after release, per blade k: fⁿ = Structure::forces(c_m of the chosen coupling);
/// Newmark step → α_kⁿ⁺¹, α_k'ⁿ⁺¹; the schedule moves blade k's grid (and its neighbours' ghost
/// lines) to α_kⁿ⁺¹; then the whole group's flow is advanced to τⁿ⁺¹ and c_m,kⁿ⁺¹ integrated on
/// the moved grids. At release the forced law's α, α' and the last c_m are the initial conditions
/// (α'' from the equation of motion), so each blade carries its σ phase into the free response.
template <class Structure = structure::pitch_section, class Integrator = structure::newmark<>>
class aeroelastic_cascade {
  static_assert(structural_model<Structure>, "aeroelastic_cascade: Structure must model structural_model");
  static_assert(structural_integrator<Integrator, Structure::dofs>,
                "aeroelastic_cascade: Integrator must model structural_integrator");
  static_assert(Structure::dofs == 1,
                "aeroelastic_cascade: the grid motion is pitch only (eqs. 11-12); plunge needs a translating mesh motion");

 public:
  using group_type = passage_group<flux::euler<2>, adi::beam_warming<>, passage_motion<scheduled_pitch>>;
  using stepper_type = typename Integrator::template stepper<Structure::dofs>;
  using state_type = structure::motion_state<Structure::dofs>;

  aeroelastic_cascade(const cascade_case& c, const aeroelastic_settings& s, ideal_gas gas = ideal_gas{1.4})
      : settings_(checked(c, s)),
        structure_(settings_.section),
        forced_(c, settings_.sigma_deg, forced_frequency(settings_), settings_.amplitude_deg, settings_.elastic_axis, gas),
        schedule_(std::make_shared<pitch_schedule>(forced_pitches(forced_, settings_))),
        group_(forced_.make_group_with<scheduled_pitch>(settings_.grids, true, [&](int k) {
          return scheduled_pitch{schedule_, k};
        })),
        dtau_(2.0 * std::numbers::pi / forced_.omega() / settings_.steps_per_cycle),
        stepper_(structure_.mass(), structure_.damping(), structure_.stiffness(), dtau_) {
    group_.set_threads(settings_.threads);
    const auto n = static_cast<std::size_t>(group_.size());
    blades_.resize(n);
    moment_.assign(n, 0.0);
    previous_moment_.assign(n, 0.0);
  }

  // The motion policies share the schedule: a copy would move the original's blades.
  aeroelastic_cascade(const aeroelastic_cascade&) = delete;
  aeroelastic_cascade& operator=(const aeroelastic_cascade&) = delete;
  aeroelastic_cascade(aeroelastic_cascade&&) noexcept = default;

  /// Every passage from a steady flow (forced_pitching::steady_flow), then c_m on the τ = 0 grids.
  void initialize(const structured_field<conserved<2>>& steady) {
    group_.initialize(steady);
    update_moments();
    previous_moment_ = moment_;
  }

  /// One Δτ: forced motion before release, the coupled structure after it.
  void step() {
    if (schedule_->released())
      for (int k = 0; k < size(); ++k) {
        auto& b = blades_[static_cast<std::size_t>(k)];
        stepper_.step(b, coupling_load(k));
        schedule_->set(k, Structure::pitch(b.x));
      }
    group_.advance(dtau_);
    previous_moment_ = moment_;
    update_moments();
  }

  /// The paper's start: settings.forced_cycles cycles of forced motion, then release().
  template <class Observer>
  void run_forced(Observer&& observe) {
    for (int n = 0; n < settings_.forced_cycles * settings_.steps_per_cycle; ++n) {
      step();
      observe(*this);
    }
    release();
  }

  /// Ends the forced motion now: α, α' of the forced law and the current c_m start the structure.
  void release() {
    if (schedule_->released()) return;
    const double tau = group_.passage(0).tau();
    for (int k = 0; k < size(); ++k) {
      using vec = typename stepper_type::vector;
      const vec x = vec::Constant((*schedule_)(k, tau)), v = vec::Constant(schedule_->forced_rate(k, tau));
      blades_[static_cast<std::size_t>(k)] = stepper_.start(x, v, forces(moment_[static_cast<std::size_t>(k)]));
      schedule_->set(k, (*schedule_)(k, tau));
    }
    schedule_->release();
    release_tau_ = tau;
  }

  /// The whole coupled state — the group's flow and grids, each blade's structure (x, v, a),
  /// the loads of the last two levels, the schedule — for checkpoints; a loaded cascade (built
  /// with the same case and settings) continues bit for bit.
  template <class Writer>
  void save(Writer& w) const {
    group_.save(w);
    w.value(static_cast<int>(schedule_->released())), w.value(release_tau_);
    for (int k = 0; k < size(); ++k) {
      const auto& b = blades_[static_cast<std::size_t>(k)];
      for (const auto* v : {&b.x, &b.v, &b.a})
        for (int d = 0; d < Structure::dofs; ++d) w.value((*v)[d]);
      w.value(schedule_->free_value(k));
    }
    w.doubles(moment_), w.doubles(previous_moment_);
  }
  template <class Reader>
  void load(Reader& r) {
    group_.load(r);
    const bool released = r.template value<int>() != 0;
    release_tau_ = r.template value<double>();
    for (int k = 0; k < size(); ++k) {
      auto& b = blades_[static_cast<std::size_t>(k)];
      for (auto* v : {&b.x, &b.v, &b.a})
        for (int d = 0; d < Structure::dofs; ++d) (*v)[d] = r.template value<double>();
      schedule_->set(k, r.template value<double>());
    }
    if (released) schedule_->release();
    r.doubles(moment_), r.doubles(previous_moment_);
    if (moment_.size() != static_cast<std::size_t>(size()) || previous_moment_.size() != moment_.size())
      r.fail("the checkpoint's loads do not match this group");
  }

  [[nodiscard]] int size() const { return group_.size(); }
  [[nodiscard]] double tau() const { return group_.passage(0).tau(); }
  [[nodiscard]] double dtau() const { return dtau_; }
  [[nodiscard]] bool released() const { return schedule_->released(); }
  [[nodiscard]] double release_tau() const { return release_tau_; }
  /// Pitch of blade k (radians from α₀) at the current time level.
  [[nodiscard]] double alpha(int k) const {
    return released() ? Structure::pitch(blades_[static_cast<std::size_t>(k)].x) : (*schedule_)(k, tau());
  }
  /// c_m of blade k about the elastic axis at the current time level.
  [[nodiscard]] double moment(int k) const { return moment_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] const state_type& structure_state(int k) const { return blades_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] const stepper_type& stepper() const { return stepper_; }
  [[nodiscard]] const Structure& structure() const { return structure_; }
  [[nodiscard]] const forced_pitching& forcing() const { return forced_; }
  [[nodiscard]] const aeroelastic_settings& settings() const { return settings_; }
  [[nodiscard]] const group_type& group() const { return group_; }
  [[nodiscard]] group_type& group() { return group_; }
  /// ω_α in τ units (2M₁/V*), to express response frequencies as ω/ω_α.
  [[nodiscard]] double pitch_frequency() const { return settings_.section.pitch_frequency(); }

 private:
  static aeroelastic_settings checked(const cascade_case& c, aeroelastic_settings s) {
    s.section.mach = c.inlet_mach;
    s.section.validate();
    if (s.steps_per_cycle < 8) throw invalid_input("aeroelastic_cascade: steps_per_cycle must be >= 8");
    if (s.forced_cycles < 0) throw invalid_input("aeroelastic_cascade: forced_cycles must be >= 0");
    if (s.forced_reduced_frequency < 0.0) throw invalid_input("aeroelastic_cascade: the forced k_b must be >= 0");
    if (s.threads < 1) throw invalid_input("aeroelastic_cascade: threads must be >= 1");
    return s;
  }
  static double forced_frequency(const aeroelastic_settings& s) {
    return s.forced_reduced_frequency > 0.0 ? s.forced_reduced_frequency : 1.0 / s.section.reduced_speed;
  }
  static std::vector<harmonic_pitch> forced_pitches(const forced_pitching& f, const aeroelastic_settings& s) {
    const int n = s.grids > 0 ? s.grids : f.grids_per_group();
    std::vector<harmonic_pitch> p;
    for (int k = 0; k < n; ++k) p.push_back(f.pitch(k));
    return p;
  }

  [[nodiscard]] typename stepper_type::vector forces(double c_m) const {
    return settings_.aerodynamic_loads ? structure_.forces(0.0, c_m) : stepper_type::vector::Zero().eval();
  }
  [[nodiscard]] typename stepper_type::vector coupling_load(int k) const {
    const auto b = static_cast<std::size_t>(k);
    const double c = settings_.coupling == load_coupling::sequential ? moment_[b] : 2.0 * moment_[b] - previous_moment_[b];
    return forces(c);
  }
  void update_moments() {
    for (int k = 0; k < size(); ++k) moment_[static_cast<std::size_t>(k)] = forced_.moment(group_, k);
  }

  aeroelastic_settings settings_;
  Structure structure_;
  forced_pitching forced_;
  std::shared_ptr<pitch_schedule> schedule_;
  group_type group_;
  double dtau_;
  stepper_type stepper_;
  std::vector<state_type> blades_;
  std::vector<double> moment_, previous_moment_;
  double release_tau_ = 0.0;
};

}  // namespace tdflutter::cascade
