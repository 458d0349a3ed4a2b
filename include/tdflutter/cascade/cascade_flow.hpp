#pragma once
/// \file cascade_flow.hpp  The flow set-up of one cascade: its passage grid, gas and inflow; it
///                         builds passage groups (steady or with moving blades), finds the steady
///                         flow, and measures blade loads.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/adi/steady_convergence.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "tdflutter/adi/numerics.hpp"
#include "tdflutter/cascade/blade_loads.hpp"
#include "tdflutter/cascade/flow_model.hpp"
#include "tdflutter/cascade/paper_cases.hpp"
#include "tdflutter/cascade/passage_group.hpp"
#include "tdflutter/cascade/row_partition.hpp"
#include "tdflutter/cascade/passage_motion.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/core/state.hpp"
#include "tdflutter/motion/rigid_blade.hpp"

namespace tdflutter::cascade {

/// A steady flow of one passage and how it converged.
struct steady_state {
  structured_field<conserved<2>> state;
  steady_convergence convergence;
};

class cascade_flow {
 public:
  /// Builds the case's C-grid (elliptic by default) and its passage grid.
  explicit cascade_flow(const cascade_case& c, ideal_gas gas = ideal_gas{1.4})
      : cascade_flow(c, make_passage_grid(grid::make_c_grid(c.section, c.grid), c.grid.gap), gas) {}
  /// On a passage grid already built from `c` (a sweep builds its C-grid once).
  cascade_flow(const cascade_case& c, passage_grid passage, ideal_gas gas = ideal_gas{1.4})
      : case_(c), gas_(gas), passage_(std::move(passage)),
        inflow_(to_conserved(inlet_state(c.inlet_mach, c.inlet_angle_deg * std::numbers::pi / 180.0, gas), gas)) {
    gas_.validate();
    passage_.wall = c.wall;
  }

  [[nodiscard]] const cascade_case& cascade() const { return case_; }
  [[nodiscard]] const passage_grid& passage() const { return passage_; }
  [[nodiscard]] const conserved<2>& inflow() const { return inflow_; }
  [[nodiscard]] const ideal_gas& gas() const { return gas_; }

  /// The rigid blade with its elastic axis at x'/c of the chord (0 < x'/c < 1).
  [[nodiscard]] motion::rigid_blade blade(double elastic_axis_fraction) const {
    if (!(elastic_axis_fraction > 0.0 && elastic_axis_fraction < 1.0))
      throw invalid_input("cascade_flow: the elastic axis x'/c = " + std::to_string(elastic_axis_fraction) +
                          " must lie in (0, 1)");
    return motion::make_rigid_blade(elastic_axis_fraction, case_.grid.stagger_deg * std::numbers::pi / 180.0);
  }

  /// `grids` passages with stationary grids (steady iterations, freestream checks).
  template <class Model = flow_model<>>
  [[nodiscard]] passage_group<Model> steady_group(const adi::numerics& numerics = {}, int grids = 1,
                                                  bool solid_blades = true) const {
    return passage_group<Model>(passage_, grids, typename Model::flux_type{gas_}, inflow_, numerics, solid_blades);
  }

  /// One passage per blade of `schedule`, each grid moved by its blade's pose (passage_motion).
  template <class Model = flow_model<>>
  [[nodiscard]] passage_group<Model, passage_motion> moving_group(std::shared_ptr<const pose_schedule> schedule,
                                                                  const motion::rigid_blade& blade,
                                                                  const adi::numerics& numerics = {},
                                                                  bool solid_blades = true) const {
    const auto whole = row_partition::whole(schedule->blades());
    return moving_group<Model>(std::move(schedule), blade, numerics, whole, {}, solid_blades);
  }

  /// The passages `part` of a row of one passage per blade of `schedule` (a group spread over
  /// processes holds its own share; its exchange policy connects it to the others).
  template <class Model>
  [[nodiscard]] passage_group<Model, passage_motion> moving_group(std::shared_ptr<const pose_schedule> schedule,
                                                                  const motion::rigid_blade& blade, const adi::numerics& numerics,
                                                                  row_partition part, typename Model::exchange_type exchange,
                                                                  bool solid_blades = true) const {
    const int n = schedule->blades();
    if (part.total != n || part.first < 0 || part.count < 1 || part.first + part.count > n)
      throw invalid_input("cascade_flow::moving_group: passages " + std::to_string(part.first) + " + " + std::to_string(part.count) +
                          " of a row of " + std::to_string(part.total) + " do not fit the schedule's " + std::to_string(n) + " blades");
    return passage_group<Model, passage_motion>(passage_, typename Model::flux_type{gas_}, inflow_, numerics, solid_blades,
                                                passage_motions(schedule, blade, part), std::move(exchange));
  }

  /// The motions of the passages `part` of a row of one passage per blade of `schedule` (each
  /// grid moved by its blade and its neighbours' ghost lines by theirs).
  [[nodiscard]] TDFLUTTER_INLINE std::vector<passage_motion> passage_motions(const std::shared_ptr<const pose_schedule>& schedule,
                                                                             const motion::rigid_blade& blade,
                                                                             row_partition part) const;

  /// The converged steady flow of one passage on the mean grid (every blade at α₀), local time
  /// steps: max_iterations, orders as in converge_steady.
  template <class Model = flow_model<>>
  [[nodiscard]] steady_state steady(long max_iterations, double orders, const adi::numerics& numerics = {}) const {
    auto g = steady_group<Model>(numerics);
    g.initialize(inflow_);
    steady_state s;
    s.convergence = g.converge(max_iterations, orders);
    s.state = g.passage(0).state();
    return s;
  }

  /// Loads of blade k of a group on its current grid: forces per ½ρ₁V₁²c, moment per ½ρ₁V₁²c²
  /// about the blade's elastic axis, nose-up positive.
  template <class Group>
  [[nodiscard]] blade_loads loads(const Group& g, int k, const motion::rigid_blade& blade) const {
    const auto& s = g.passage(k);
    const load_reference ref{1.0 / gas_.gamma, case_.inlet_mach, case_.inlet_angle_deg * std::numbers::pi / 180.0,
                             blade.pitch.elastic_axis, blade.normal()};
    return integrate_loads(s.grid(), g.layout(), [&](int i, int j) { return s.pressure(i, j); }, ref);
  }

 private:
  cascade_case case_;
  ideal_gas gas_;
  passage_grid passage_;
  conserved<2> inflow_;
};

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE std::vector<passage_motion> cascade_flow::passage_motions(const std::shared_ptr<const pose_schedule>& schedule,
                                                                           const motion::rigid_blade& blade,
                                                                           row_partition part) const {
  const int n = schedule->blades();
  std::vector<passage_motion> motions;
  motions.reserve(static_cast<std::size_t>(part.count));
  for (int local = 0; local < part.count; ++local) {
    const int k = part.first + local;
    motions.emplace_back(passage_, blade, schedule, k, (k + n - 1) % n, (k + 1) % n);
  }
  return motions;
}
#endif

}  // namespace tdflutter::cascade
