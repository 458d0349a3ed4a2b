#pragma once
/// \file passage_group.hpp  NGG passages stacked in y with interface ghost lines exchanged at the
///                          same time level and periodicity across the group (paper, "Boundary
///                          conditions", "Periodic boundary conditions and interblade phase angle").

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include <memory>

#include "tdflutter/adi/euler_solver.hpp"
#include "tdflutter/core/thread_team.hpp"
#include "tdflutter/cascade/passage_grid.hpp"
#include "tdflutter/flux/bc/bc_set.hpp"
#include "tdflutter/flux/bc/prescribed_state.hpp"
#include "tdflutter/flux/bc/slip_wall.hpp"
#include "tdflutter/flux/bc/supersonic_outflow.hpp"
#include "tdflutter/flux/bc/wake_cut.hpp"
#include "tdflutter/motion/stationary.hpp"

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

/// A group of `grids` identical passages (blade k at y = k·g), advanced together.
///
/// Each passage is an euler_solver on its passage_grid with: supersonic outflow on the exit
/// lines i = 0 and ni−1; a slip wall on the airfoil (or, with solid_blades = false, the inflow
/// state held there, for freestream tests); the wake-cut average; the supersonic inlet, which
/// also holds the periodic outer nodes of the fan (x ≤ layout.fan_end_x) at the inflow state.
/// That is exact, not an approximation, while no Mach wave from a leading edge reaches them:
/// with supersonic axial flow nothing travels upstream of the leading-edge Mach waves, and the
/// constructor checks that the fan ends upstream of where the neighbouring blade's and its own
/// leading-edge waves (angles β ± μ) cross the periodic lines, with a 20 % margin. After
/// every passage has been updated, exchange() fills each passage's ghost lines from its
/// neighbours' interior lines j = nj−2, nj−3 (passage 0's lower neighbour is passage grids−1 and
/// vice versa: periodicity across the group). Only values of one time level cross an interface,
/// so the result does not depend on the order in which passages are swept (the paper's rule);
/// passages are independent between two exchanges.
/// Newton sub-iterations (numerics::subiterations > 1, e.g. with the second-order adi::bdf2)
/// exchange the ghost lines after every sub-iteration, so that the interfaces converge with the
/// interior and the group's step is the single grid's; steady iterations exchange once each.
template <class Flux, class Scheme, class Motion = motion::stationary>
class passage_group {
 public:
  using state_type = typename Flux::state_type;
  using conditions_type = bc::bc_set<bc::supersonic_outflow, bc::slip_wall, bc::prescribed_state<state_type>, bc::wake_cut,
                                     inlet_lines<state_type>>;
  using solver_type = euler_solver<Flux, Scheme, conditions_type, Motion>;

  passage_group(const passage_grid& p, int grids, Flux flux, const state_type& inflow, adi::numerics numerics = {},
                bool solid_blades = true)
      : passage_group(p, grids, std::move(flux), inflow, numerics, solid_blades, [](int) { return Motion{}; }) {}

  /// With a mesh-motion policy per passage: motion_for(k) → Motion of passage k.
  template <class MotionFor>
  passage_group(const passage_grid& p, int grids, Flux flux, const state_type& inflow, adi::numerics numerics,
                bool solid_blades, MotionFor&& motion_for)
      : layout_(p.layout), gap_(p.gap) {
    if (grids < 1) throw invalid_input("passage_group: the group needs at least one grid, got " + std::to_string(grids));
    const auto& l = p.layout;
    check_fan_is_undisturbed(p, flux, inflow);
    const std::vector<bc::patch> blade{{bc::side::j_min, l.trailing_edge_lower, l.trailing_edge_upper}};
    const std::vector<bc::patch> none{};
    passages_.reserve(static_cast<std::size_t>(grids));
    for (int k = 0; k < grids; ++k)
      passages_.emplace_back(p.grid, flux,
                             conditions_type{bc::supersonic_outflow({{bc::side::i_min}, {bc::side::i_max}}),
                                             bc::slip_wall(solid_blades ? blade : none),
                                             bc::prescribed_state<state_type>(inflow, solid_blades ? none : blade),
                                             bc::wake_cut(l.wake_points),
                                             inlet_lines<state_type>(inflow, l.fan_first, l.fan_last, p.interface_line())},
                             numerics, motion_for(k));
    // Ghost line nj and the held fan nodes of the interface line are set by exchange() and the
    // inlet condition, not by the scheme.
    for (auto& s : passages_)
      for (int i = 1; i < l.ni - 1; ++i) {
        s.hold(i, l.nj);
        if (i >= l.fan_first && i <= l.fan_last) s.hold(i, l.nj - 1);
      }
    change_.assign(static_cast<std::size_t>(grids), 0.0);
    order_.resize(static_cast<std::size_t>(grids));
    std::iota(order_.begin(), order_.end(), 0);
  }

  [[nodiscard]] int size() const { return static_cast<int>(passages_.size()); }
  [[nodiscard]] solver_type& passage(int k) { return passages_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] const solver_type& passage(int k) const { return passages_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] const grid::c_grid_layout& layout() const { return layout_; }
  [[nodiscard]] double gap() const { return gap_; }

  /// The order in which passages are swept within an iteration (a permutation of 0 … grids−1);
  /// it must not change the result.
  void set_sweep_order(std::vector<int> order) {
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (int k = 0; k < size(); ++k)
      if (static_cast<int>(sorted.size()) != size() || sorted[static_cast<std::size_t>(k)] != k)
        throw invalid_input("passage_group::set_sweep_order: not a permutation of the group's passages");
    order_ = std::move(order);
  }

  /// Advance the passages on `threads` threads between exchanges (1: on the caller only). The
  /// result is bit-identical for any thread count: passages only read each other's ghost lines,
  /// which exchange() fills after all have finished.
  void set_threads(int threads) {
    if (threads < 1) throw invalid_input("passage_group::set_threads: need >= 1 thread, got " + std::to_string(threads));
    team_ = threads > 1 ? std::make_shared<thread_team>(threads) : nullptr;
  }
  [[nodiscard]] int threads() const { return team_ ? team_->size() : 1; }

  void initialize(const state_type& uniform) {
    for (auto& s : passages_) s.initialize(uniform);
    exchange();
  }
  /// Every passage from one passage's field (a steady solution, the same in every passage).
  void initialize(const structured_field<state_type>& q) {
    for (auto& s : passages_) s.initialize(q);
    exchange();
  }

  /// One steady iteration of every passage (local time steps), then the interface exchange.
  /// Returns the L2 density residual R_ρ/V over the group's own nodes (ghost lines and the
  /// held inlet nodes left out), before the update.
  double iterate() {
    auto task = [this](int n) { passages_[static_cast<std::size_t>(order_[static_cast<std::size_t>(n)])].iterate(); };
    for_each_passage(task);
    exchange();
    return residual_norm();
  }

  [[nodiscard]] double residual_norm() const {
    double sum = 0.0;
    long count = 0;
    const int ni = layout_.ni, nj = layout_.nj;
    for (const auto& s : passages_)
      for (int j = 1; j < nj; ++j)
        for (int i = 1; i < ni - 1; ++i) {
          if (j == nj - 1 && i >= layout_.fan_first && i <= layout_.fan_last) continue;
          const double r = s.residual()(i, j)[0] / s.volume()(i, j);
          sum += r * r;
          ++count;
        }
    return std::sqrt(sum / static_cast<double>(count));
  }

  /// One physical time step of every passage (grids moved by their motion policies): each
  /// sub-iteration updates every passage, then exchanges the interfaces, so the neighbours'
  /// values of one iterate feed the next (with one sub-iteration: the paper's scheme). Stops
  /// sub-iterating when max|Δq| over the group falls below numerics.subiteration_tolerance.
  void advance(double dtau) {
    const auto& numerics = passages_.front().numerics();
    on_each_passage([dtau](solver_type& s) { s.begin_step(dtau); });
    for (int m = 0; m < numerics.subiterations; ++m) {
      on_each_passage([this, dtau](solver_type& s) { change_[index_of(s)] = s.subiterate(dtau); });
      exchange();
      if (*std::max_element(change_.begin(), change_.end()) < numerics.subiteration_tolerance) break;
    }
    for (auto& s : passages_) s.end_step(dtau);
  }

  /// Every passage's time-level state (euler_solver::save); ghost lines included.
  template <class Writer>
  void save(Writer& w) const {
    w.value(size());
    for (const auto& s : passages_) s.save(w);
  }
  template <class Reader>
  void load(Reader& r) {
    if (r.template value<int>() != size()) r.fail("the checkpoint's group has a different number of passages");
    for (auto& s : passages_) s.load(r);
  }

  steady_convergence converge(long max_iterations, double orders) {
    return converge_steady([this] { return iterate(); }, max_iterations, orders, "passage_group");
  }

  /// Ghost lines of every passage from its neighbours' interior lines (same time level).
  void exchange() {
    const int n = size(), ni = layout_.ni, nj = layout_.nj;
    for (int k = 0; k < n; ++k) {
      auto& q = passages_[static_cast<std::size_t>(k)].state();
      const auto& below = passages_[static_cast<std::size_t>((k + n - 1) % n)].state();
      const auto& above = passages_[static_cast<std::size_t>((k + 1) % n)].state();
      for (int i = 0; i < ni; ++i) {
        if (i >= layout_.fan_first && i <= layout_.fan_last) continue;
        const auto& neighbour = i < layout_.fan_first ? below : above;
        const int m = layout_.mirror(i);
        q(i, nj) = neighbour(m, nj - 2);
        q(i, nj + 1) = neighbour(m, nj - 3);
      }
    }
  }

 private:
  [[nodiscard]] std::size_t index_of(const solver_type& s) const { return static_cast<std::size_t>(&s - passages_.data()); }

  /// work(passage) on every passage in the sweep order (threads: in parallel), with a diverging
  /// passage named in the error.
  template <class Work>
  void on_each_passage(Work&& work) {
    auto task = [this, &work](int n) {
      const int k = order_[static_cast<std::size_t>(n)];
      try {
        work(passages_[static_cast<std::size_t>(k)]);
      } catch (const divergence_error& e) {
        throw divergence_error("passage " + std::to_string(k) + " (blade " + std::to_string(k + 1) + "): " + e.what());
      }
    };
    for_each_passage(task);
  }

  template <class Task>
  void for_each_passage(Task& task) {
    if (team_) team_->run(size(), task);
    else
      for (int n = 0; n < size(); ++n) task(n);
  }

  static void check_fan_is_undisturbed(const passage_grid& p, const Flux& flux, const state_type& inflow) {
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
                          std::to_string(reach) + "; lower c_grid_options.fan_fraction");
  }

  grid::c_grid_layout layout_;
  double gap_;
  std::vector<solver_type> passages_;
  std::vector<int> order_;
  std::vector<double> change_;  ///< max|Δq| of each passage's last sub-iteration
  // Shared so that a group stays copyable; a copy shares the team, which is safe as long as the
  // copies are not advanced from different threads at the same time.
  std::shared_ptr<thread_team> team_;
};

}  // namespace tdflutter::cascade
