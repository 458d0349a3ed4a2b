#pragma once
/// \file aeroelastic_cascade.hpp  Typical sections on every blade of a passage group, coupled to
///                                the flow every time step (paper, "Procedure for aeroelastic
///                                analysis"): forced harmonic cycles, then release.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/structure/concepts.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "tdflutter/cascade/forced_motion.hpp"
#include "tdflutter/cascade/settings.hpp"
#include "tdflutter/structure/newmark.hpp"
#include "tdflutter/structure/typical_section.hpp"

namespace tdflutter::cascade {

/// NGG blades, each a `Structure` integrated by `Integrator`, in a deforming passage group whose
/// flow is `Model`.
///
/// One step after release, per blade k: fⁿ = Structure::forces(the section load of the chosen
/// coupling: lift normal to the mean chord and moment); integrator step → x_kⁿ⁺¹; the schedule
/// moves blade k's grid (and its neighbours' ghost lines) to the pose Structure::pose(x_kⁿ⁺¹);
/// then the whole group's flow is advanced to τⁿ⁺¹ and the loads integrated on the moved grids.
/// At release the forced law's pose and its rate (through Structure::coordinates) and the last
/// loads are the initial conditions (the acceleration from the equation of motion), so each
/// blade carries its σ phase into the free response.
/// \tparam Structure model of `structural_model`
/// \tparam Integrator model of `structural_integrator`
/// \tparam Model a cascade::flow_model (e.g. bdf2_flow with settings.numerics.subiterations ≥ 2)
template <class Structure = structure::pitch_section, class Integrator = structure::newmark<>, class Model = flow_model<>>
class aeroelastic_cascade {
  static_assert(structural_model<Structure>, "aeroelastic_cascade: Structure must model tdflutter::structural_model");
  static_assert(structural_integrator<Integrator, Structure::dofs>,
                "aeroelastic_cascade: Integrator must model tdflutter::structural_integrator");

 public:
  using structure_type = Structure;
  using group_type = passage_group<Model, passage_motion>;
  using exchange_type = typename Model::exchange_type;
  using stepper_type = typename Integrator::template stepper<Structure::dofs>;
  using state_type = structure::motion_state<Structure::dofs>;
  using vector = typename stepper_type::vector;

  aeroelastic_cascade(const cascade_case& c, const aeroelastic_settings& s, ideal_gas gas = ideal_gas{1.4})
      : aeroelastic_cascade(cascade_flow(c, gas), s) {}

  /// With the flow set-up of the case (its passage grid built once).
  aeroelastic_cascade(const cascade_flow& flow, const aeroelastic_settings& s)
      : aeroelastic_cascade(flow, s, Structure(checked(flow.cascade(), s).section)) {}

  /// With a structure built by the caller (a pitch_plunge_section's x_α, ω_h/ω_α, …), on every blade.
  aeroelastic_cascade(const cascade_flow& flow, const aeroelastic_settings& s, Structure structure)
      : aeroelastic_cascade(flow, s, std::vector<Structure>{std::move(structure)}) {}

  /// With one structure per blade of the group (a mistuned row: each blade its own ω_α, ζ_α), or
  /// one for all. Δτ comes from the settings' section (the nominal blade). With a distributed
  /// exchange (mpi::ring) the group holds this process's passages only, while every blade's
  /// structure is integrated on every process from the loads gathered each step (2N numbers):
  /// the poses every passage's grid and ghost lines need are then known everywhere, and equal.
  aeroelastic_cascade(const cascade_flow& flow, const aeroelastic_settings& s, std::vector<Structure> structures,
                      exchange_type exchange = {})
      : settings_(checked(flow.cascade(), s)),
        structures_(std::move(structures)),
        forced_(flow, {settings_.sigma_deg, forced_frequency(settings_), settings_.amplitude_deg, settings_.plunge_amplitude,
                       settings_.plunge_phase_deg, settings_.elastic_axis}),
        schedule_(forced_.schedule(settings_.grids)),
        part_(partition_of(exchange, schedule_->blades())),
        group_(flow.moving_group<Model>(schedule_, forced_.blade(), settings_.numerics, part_, std::move(exchange))),
        dtau_(2.0 * std::numbers::pi / forced_.omega() / settings_.steps_per_cycle) {
    group_.set_threads(settings_.threads);
    const auto n = static_cast<std::size_t>(part_.total);
    if (structures_.size() == 1) structures_.resize(n, structures_.front());
    if (structures_.size() != n)
      throw invalid_input("aeroelastic_cascade: " + std::to_string(structures_.size()) + " structures for a group of " +
                          std::to_string(n) + " blades");
    for (const auto& b : structures_) steppers_.emplace_back(b.mass(), b.damping(), b.stiffness(), dtau_);
    blades_.resize(n);
    loads_.assign(n, section_load{});
    previous_loads_.assign(n, section_load{});
  }

  // The motion policies share the schedule: a copy would move the original's blades.
  aeroelastic_cascade(const aeroelastic_cascade&) = delete;
  aeroelastic_cascade& operator=(const aeroelastic_cascade&) = delete;
  aeroelastic_cascade(aeroelastic_cascade&&) noexcept = default;

  /// Every passage from a steady flow (cascade_flow::steady), then the loads on the τ = 0 grids.
  void initialize(const structured_field<conserved<2>>& steady) {
    group_.initialize(steady);
    update_loads();
    previous_loads_ = loads_;
  }

  /// One Δτ: forced motion before release, the coupled structure after it.
  void step() {
    if (schedule_->released())
      for (int k = 0; k < size(); ++k) {
        auto& b = blades_[static_cast<std::size_t>(k)];
        steppers_[static_cast<std::size_t>(k)].step(b, coupling_load(k));
        schedule_->set(k, Structure::pose(b.x));
      }
    group_.advance(dtau_);
    previous_loads_ = loads_;
    update_loads();
  }

  /// The paper's start: settings.forced_cycles cycles of forced motion, then release().
  void run_forced() {
    for (int n = 0; n < settings_.forced_cycles * settings_.steps_per_cycle; ++n) step();
    release();
  }

  /// Ends the forced motion now: the forced law's pose and rate and the current loads start the structure.
  void release() {
    if (schedule_->released()) return;
    const double tau = group_.passage(0).tau();
    for (int k = 0; k < size(); ++k) {
      const rigid_pose pose = (*schedule_)(k, tau);
      const vector x = Structure::coordinates(pose), v = Structure::coordinates(schedule_->forced_rate(k, tau));
      start_blade(k, x, v);
    }
    schedule_->release();
    release_tau_ = tau;
  }

  /// Ends the forced motion now from given coordinates x[k] and rates v[k] of every blade (a
  /// wheel's random start), the accelerations from the current loads. The grids follow from the
  /// next step on: a start with x ≠ 0 moves them to it within that step (an impulsive start).
  void release(std::span<const vector> x, std::span<const vector> v) {
    if (schedule_->released()) throw invalid_input("aeroelastic_cascade::release: already released");
    if (x.size() != blades_.size() || v.size() != blades_.size())
      throw invalid_input("aeroelastic_cascade::release: " + std::to_string(x.size()) + " initial states for " +
                          std::to_string(blades_.size()) + " blades");
    for (int k = 0; k < size(); ++k) start_blade(k, x[static_cast<std::size_t>(k)], v[static_cast<std::size_t>(k)]);
    schedule_->release();
    release_tau_ = tau();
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
    for (const auto* l : {&loads_, &previous_loads_}) {
      w.value(static_cast<std::int64_t>(l->size()));
      for (const auto& x : *l) w.value(x);
    }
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
      schedule_->set(k, r.template value<rigid_pose>());
    }
    if (released) schedule_->release();
    for (auto* l : {&loads_, &previous_loads_}) {
      if (r.template value<std::int64_t>() != size()) r.fail("the checkpoint's loads do not match this group");
      for (auto& x : *l) x = r.template value<section_load>();
    }
  }

  /// Blades of the row (all of them, also when this process's group holds only some passages).
  [[nodiscard]] int size() const { return part_.total; }
  /// The row's index of this process's first passage; its group holds group().size() passages.
  [[nodiscard]] int first_passage() const { return part_.first; }
  [[nodiscard]] double tau() const { return group_.passage(0).tau(); }
  [[nodiscard]] double dtau() const { return dtau_; }
  [[nodiscard]] bool released() const { return schedule_->released(); }
  [[nodiscard]] double release_tau() const { return release_tau_; }
  /// Pose of blade k at the current time level.
  [[nodiscard]] rigid_pose pose(int k) const {
    return released() ? Structure::pose(blades_[static_cast<std::size_t>(k)].x) : (*schedule_)(k, tau());
  }
  /// Pitch of blade k (radians from α₀) at the current time level.
  [[nodiscard]] double alpha(int k) const { return pose(k).pitch; }
  /// Loads of blade k (lift normal to the mean chord, moment about the elastic axis) at the current level.
  [[nodiscard]] const section_load& loads(int k) const { return loads_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] double moment(int k) const { return loads(k).moment; }
  [[nodiscard]] const state_type& structure_state(int k) const { return blades_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] const stepper_type& stepper(int k = 0) const { return steppers_[static_cast<std::size_t>(k)]; }
  /// Blade k's structure (blade 0's: the nominal one of a tuned group).
  [[nodiscard]] const Structure& structure(int k = 0) const { return structures_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] const forced_motion& forcing() const { return forced_; }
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
    s.numerics.validate();
    return s;
  }
  static double forced_frequency(const aeroelastic_settings& s) {
    return s.forced_reduced_frequency > 0.0 ? s.forced_reduced_frequency : 1.0 / s.section.reduced_speed;
  }

  [[nodiscard]] vector forces(int k, const section_load& l) const {
    return settings_.aerodynamic_loads ? structure(k).forces(l) : vector::Zero().eval();
  }
  [[nodiscard]] vector coupling_load(int k) const {
    const auto b = static_cast<std::size_t>(k);
    if (settings_.coupling == load_coupling::sequential) return forces(k, loads_[b]);
    const section_load& n = loads_[b];
    const section_load& m = previous_loads_[b];
    return forces(k, {2.0 * n.lift - m.lift, 2.0 * n.moment - m.moment});
  }
  void start_blade(int k, const vector& x, const vector& v) {
    const auto b = static_cast<std::size_t>(k);
    blades_[b] = steppers_[b].start(x, v, forces(k, loads_[b]));
    schedule_->set(k, Structure::pose(x));
  }
  static row_partition partition_of(const exchange_type& e, int blades) {
    if constexpr (distributed_exchange<exchange_type>) {
      if (e.partition().total != blades)
        throw invalid_input("aeroelastic_cascade: the exchange spreads a row of " + std::to_string(e.partition().total) +
                            " passages, the group has " + std::to_string(blades) + " blades");
      return e.partition();
    } else {
      return row_partition::whole(blades);
    }
  }
  /// The loads of this process's blades, then (distributed) everyone's from everyone.
  void update_loads() {
    for (int k = 0; k < group_.size(); ++k) loads_[static_cast<std::size_t>(part_.first + k)] = forced_.loads(group_, k).section();
    if constexpr (distributed_exchange<exchange_type>) {
      static_assert(sizeof(section_load) == 2 * sizeof(double), "section_load: two doubles, gathered as such");
      group_.exchange_policy().all_gather({reinterpret_cast<double*>(loads_.data()), 2 * loads_.size()}, 2);
    }
  }

  aeroelastic_settings settings_;
  std::vector<Structure> structures_;
  forced_motion forced_;
  std::shared_ptr<pose_schedule> schedule_;
  row_partition part_;
  group_type group_;
  double dtau_;
  std::vector<stepper_type> steppers_;
  std::vector<state_type> blades_;
  std::vector<section_load> loads_, previous_loads_;
  double release_tau_ = 0.0;
};

}  // namespace tdflutter::cascade
