#pragma once
/// \file passage_conditions.hpp  The boundary conditions of a passage grid in supersonic axial
///                               flow (paper, "Boundary conditions"), as a policy of the group.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/bc/supersonic_outflow.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tdflutter/bc/bc_set.hpp"
#include "tdflutter/bc/prescribed_state.hpp"
#include "tdflutter/bc/slip_wall.hpp"
#include "tdflutter/bc/wake_cut.hpp"
#include "tdflutter/cascade/passage_grid.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::cascade {

/// Supersonic inlet of a passage grid (model of `boundary_condition`): the inflow state on the
/// outer nodes of the fan (inlet plane and the periodic lines upstream of the blades' fronts)
/// and on the two ghost lines beyond them.
template <class State>
class inlet_lines {
 public:
  inlet_lines(State inflow, int first, int last, int interface_line)
      : inflow_(std::move(inflow)), first_(first), last_(last), line_(interface_line) {}

  template <class Flux>
  void validate(const grid::curvilinear_grid& g, const Flux&) const {
    if (first_ < 0 || last_ >= g.ni() || first_ > last_ || line_ + 2 >= g.nj() + 1)
      throw invalid_input("inlet_lines: inlet nodes " + std::to_string(first_) + ".." + std::to_string(last_) +
                          " do not fit the passage grid");
  }
  template <class Flux>
  void apply(structured_field<State>& q, const grid::curvilinear_grid&, const Flux&) const {
    for (int j = line_; j <= line_ + 2; ++j)
      for (int i = first_; i <= last_; ++i) q(i, j) = inflow_;
  }

 private:
  State inflow_;
  int first_, last_, line_;
};

/// The conditions of the paper's passages (model of `passage_conditions`): supersonic outflow on
/// the exit lines i = 0 and ni−1; a slip wall on the airfoil (closed as p.wall says; or, with solid_blades = false, the
/// inflow state held there, for freestream tests); the wake-cut average; the supersonic inlet,
/// which also holds the periodic outer nodes of the fan (x ≤ layout.fan_end_x) at the inflow
/// state. That is exact, not an approximation, while no Mach wave from a leading edge reaches
/// them: with supersonic axial flow nothing travels upstream of the leading-edge Mach waves, and
/// validate() checks that the fan ends upstream of where the neighbouring blade's and its own
/// leading-edge waves (angles β ± μ) cross the periodic lines, with a 20 % margin.
struct supersonic_passage {
  template <class State>
  using set_type = bc::bc_set<bc::supersonic_outflow, bc::slip_wall, bc::prescribed_state<State>, bc::wake_cut,
                              inlet_lines<State>>;

  template <class State>
  [[nodiscard]] static set_type<State> make(const passage_grid& p, const State& inflow, bool solid_blades) {
    const auto& l = p.layout;
    const std::vector<bc::patch> blade{{bc::side::j_min, l.trailing_edge_lower, l.trailing_edge_upper}};
    const std::vector<bc::patch> none{};
    return set_type<State>{bc::supersonic_outflow({{bc::side::i_min}, {bc::side::i_max}}),
                           bc::slip_wall(solid_blades ? blade : none, p.wall),
                           bc::prescribed_state<State>(inflow, solid_blades ? none : blade), bc::wake_cut(l.wake_points),
                           inlet_lines<State>(inflow, l.fan_first, l.fan_last, p.interface_line())};
  }

  /// Ghost line nj and the held fan nodes of the interface line are set by the exchange and
  /// the inlet condition, not by the scheme.
  template <class Solver>
  static void hold(Solver& s, const grid::c_grid_layout& l) {
    for (int i = 1; i < l.ni - 1; ++i) {
      s.hold(i, l.nj);
      if (i >= l.fan_first && i <= l.fan_last) s.hold(i, l.nj - 1);
    }
  }

  /// The inlet and exit are supersonic, and no leading-edge Mach wave reaches the held fan nodes.
  template <class Flux, class State>
  static void validate(const passage_grid& p, const Flux& flux, const State& inflow) {
    const double rho = inflow[0];
    const Eigen::Vector2d u(inflow[1] / rho, inflow[2] / rho);
    const double c = flux.sound_speed(inflow), axial_mach = u[0] / c;
    if (!(axial_mach > 1.0))
      throw invalid_input("passage_group: the axial inflow Mach number is " + std::to_string(axial_mach) +
                          "; the supersonic inlet and exit conditions need it > 1");
    const double beta = std::atan2(u[1], u[0]), mu = std::asin(c / u.norm());
    // Stagger of the periodic lines from the grid itself (their slope over the wakes).
    const auto& g = p.grid;
    const int top = p.interface_line();
    const double tan_theta = (g.y()(0, top) - g.y()(p.layout.wake_points - 1, top)) /
                             (g.x()(0, top) - g.x()(p.layout.wake_points - 1, top));
    double reach = 1e300;
    for (const double slope : {std::tan(beta + mu) - tan_theta, tan_theta - std::tan(beta - mu)})
      if (slope > 0.0) reach = std::min(reach, 0.5 * p.gap / slope);
    if (!(p.layout.fan_end_x < 0.8 * reach))
      throw invalid_input("passage_group: the C-grid's fan reaches x = " + std::to_string(p.layout.fan_end_x) +
                          " along the periodic lines, but leading-edge Mach waves cross them at x = " +
                          std::to_string(reach) + "; lower grid.fan_fraction");
  }
};

}  // namespace tdflutter::cascade
