#pragma once
/// \file passage_group.hpp  NGG passages stacked in y with interface ghost lines exchanged at the
///                          same time level and periodicity across the group (paper, "Boundary
///                          conditions", "Periodic boundary conditions and interblade phase angle").

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/adi/euler_solver.hpp"

#include "tdflutter/cascade/flow_model.hpp"

#include <algorithm>
#include <concepts>
#include <memory>
#include <numeric>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "tdflutter/cascade/concepts.hpp"
#include "tdflutter/cascade/passage_grid.hpp"
#include "tdflutter/core/thread_team.hpp"
#include "tdflutter/motion/stationary.hpp"

namespace tdflutter::cascade {

/// A group of `grids` identical passages (blade k at y = k·g), advanced together.
///
/// Each passage is an euler_solver on its passage_grid with the boundary conditions of
/// Model::conditions_type (supersonic_passage: the paper's). After every passage has been
/// updated, exchange() fills each passage's ghost lines from its neighbours by
/// Model::exchange_type (matched_ring: the paper's, periodic across the group). Only values of
/// one time level cross an interface, so the result does not depend on the order in which
/// passages are swept (the paper's rule); passages are independent between two exchanges.
/// Newton sub-iterations (numerics::subiterations > 1, e.g. with the second-order adi::bdf2)
/// exchange the ghost lines after every sub-iteration, so that the interfaces converge with the
/// interior and the group's step is the single grid's; steady iterations exchange once each.
/// \tparam Model a cascade::flow_model (flux, scheme, passage conditions, exchange)
/// \tparam Motion model of `mesh_motion` (stationary, or passage_motion for moving blades)
template <class Model = flow_model<>, class Motion = motion::stationary>
class passage_group {
 public:
  using model_type = Model;
  using flux_type = typename Model::flux_type;
  using scheme_type = typename Model::scheme_type;
  using conditions_policy = typename Model::conditions_type;
  using exchange_type = typename Model::exchange_type;
  using state_type = typename flux_type::state_type;
  using conditions_type = typename conditions_policy::template set_type<state_type>;
  using solver_type = euler_solver<flux_type, scheme_type, conditions_type, Motion>;
  static_assert(passage_conditions<conditions_policy>,
                "passage_group: Model::conditions_type must model tdflutter::passage_conditions");
  static_assert(interface_exchange<exchange_type, solver_type>,
                "passage_group: Model::exchange_type must model tdflutter::interface_exchange");
  /// The group holds only this process's passages of a row spread over processes.
  static constexpr bool distributed = distributed_exchange<exchange_type>;

  passage_group(const passage_grid& p, int grids, flux_type flux, const state_type& inflow, adi::numerics numerics = {},
                bool solid_blades = true)
    requires std::default_initializable<Motion>
      : passage_group(p, grids, std::move(flux), inflow, numerics, solid_blades, [](int) { return Motion{}; }) {}

  /// With a mesh-motion policy per passage: motion_for(k) → Motion of passage k.
  template <class MotionFor>
  passage_group(const passage_grid& p, int grids, flux_type flux, const state_type& inflow, adi::numerics numerics,
                bool solid_blades, MotionFor&& motion_for, exchange_type exchange = {})
      : passage_group(p, std::move(flux), inflow, numerics, solid_blades, motions(grids, motion_for), std::move(exchange)) {}

  /// One passage per motion (out of the class, so that the solvers' construction is compiled
  /// once per group type; the constructor above only makes the motions).
  passage_group(const passage_grid& p, flux_type flux, const state_type& inflow, adi::numerics numerics, bool solid_blades,
                std::vector<Motion> motions, exchange_type exchange = {});

  // Copy, move and destruction are the members' (defaulted below, out of the class, so that an
  // `extern template` of a group type keeps them out of the units that only use a group).
  // The moves are noexcept when the exchange's are (the solvers sit in a vector).
  static constexpr bool nothrow_movable =
      std::is_nothrow_move_constructible_v<exchange_type> && std::is_nothrow_move_assignable_v<exchange_type>;
  passage_group(const passage_group&);
  passage_group(passage_group&&) noexcept(nothrow_movable);
  passage_group& operator=(const passage_group&);
  passage_group& operator=(passage_group&&) noexcept(nothrow_movable);
  ~passage_group();

  /// The passages this group holds (a distributed group: this process's share of the row).
  [[nodiscard]] int size() const { return static_cast<int>(passages_.size()); }
  /// The row's passage index of this group's passage 0 (0 unless distributed).
  [[nodiscard]] int first_passage() const {
    if constexpr (distributed) return exchange_.partition().first;
    else return 0;
  }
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

  void initialize(const state_type& uniform);
  /// Every passage from one passage's field (a steady solution, the same in every passage).
  void initialize(const structured_field<state_type>& q);
  /// Each passage from its own field (an earlier run's passages, in passage order).
  void initialize(std::span<const structured_field<state_type>> per_passage);

  /// One steady iteration of every passage (local time steps), then the interface exchange.
  /// Returns the L2 density residual R_ρ/V over the group's own nodes (ghost lines and the
  /// held inlet nodes left out), before the update.
  double iterate();

  [[nodiscard]] double residual_norm() const;

  /// One physical time step of every passage (grids moved by their motion policies): each
  /// sub-iteration updates every passage, then exchanges the interfaces, so the neighbours'
  /// values of one iterate feed the next (with one sub-iteration: the paper's scheme). Stops
  /// sub-iterating when max|Δq| over the group falls below numerics.subiteration_tolerance.
  void advance(double dtau);

  /// Every passage's time-level state (euler_solver::save); ghost lines included.
  template <class Writer>
  void save(Writer& w) const {
    w.value(size());
    for (const auto& s : passages_) s.save(w);
    exchange_.save(w);
  }
  template <class Reader>
  void load(Reader& r) {
    if (r.template value<int>() != size()) r.fail("the checkpoint's group has a different number of passages");
    for (auto& s : passages_) s.load(r);
    exchange_.load(r);
  }

  steady_convergence converge(long max_iterations, double orders) {
    return converge_steady([this] { return iterate(); }, max_iterations, orders, "passage_group");
  }

  /// Ghost lines of every passage from its neighbours (same time level), by the exchange policy.
  void exchange() { exchange_.exchange(std::span<solver_type>(passages_), layout_); }
  [[nodiscard]] const exchange_type& exchange_policy() const { return exchange_; }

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
        const int passage = first_passage() + k;
        throw divergence_error("passage " + std::to_string(passage) + " (blade " + std::to_string(passage + 1) + "): " + e.what());
      }
    };
    for_each_passage(task);
  }

  /// work(), then then(). Spread over processes, a divergence in work() on any of them is raised
  /// on all, after then() — which communicates, so every process must reach it — and none is
  /// left waiting in an exchange.
  template <class Work, class Then>
  void collectively(Work&& work, Then&& then) {
    if constexpr (!distributed) {
      work();
      then();
    } else {
      std::string failure;
      try {
        work();
      } catch (const divergence_error& e) {
        failure = e.what();
      }
      then();
      if (exchange_.any(!failure.empty()))
        throw divergence_error(failure.empty() ? std::string("a passage of another process diverged (its message is in that "
                                                             "process's error output)")
                                               : failure);
    }
  }
  template <class Work>
  void collectively(Work&& work) {
    collectively(std::forward<Work>(work), [] {});
  }

  template <class MotionFor>
  static std::vector<Motion> motions(int grids, MotionFor& motion_for) {  // none for grids < 1: refused below
    std::vector<Motion> m;
    m.reserve(static_cast<std::size_t>(std::max(grids, 0)));
    for (int k = 0; k < grids; ++k) m.push_back(motion_for(k));
    return m;
  }

  template <class Task>
  void for_each_passage(Task& task) {
    if (team_) team_->run(size(), task);
    else
      for (int n = 0; n < size(); ++n) task(n);
  }

  grid::c_grid_layout layout_;
  double gap_;
  exchange_type exchange_;
  std::vector<solver_type> passages_;
  std::vector<int> order_;
  std::vector<double> change_;  ///< max|Δq| of each passage's last sub-iteration
  // Shared so that a group stays copyable; a copy shares the team, which is safe as long as the
  // copies are not advanced from different threads at the same time.
  std::shared_ptr<thread_team> team_;
};

// The group's work, out of the class so that an `extern template` of a group type
// (cascade/instances.hpp) keeps it out of the translation units that only call it.

template <class Model, class Motion>
passage_group<Model, Motion>::passage_group(const passage_grid& p, flux_type flux, const state_type& inflow,
                                            adi::numerics numerics, bool solid_blades, std::vector<Motion> motions,
                                            exchange_type exchange)
    : layout_(p.layout), gap_(p.gap), exchange_(std::move(exchange)) {
  if (motions.empty()) throw invalid_input("passage_group: the group needs at least one grid, got none");
  conditions_policy::validate(p, flux, inflow);
  passages_.reserve(motions.size());
  for (auto& m : motions) passages_.emplace_back(p.grid, flux, conditions_policy::make(p, inflow, solid_blades), numerics, std::move(m));
  for (auto& s : passages_) conditions_policy::hold(s, layout_);
  change_.assign(passages_.size(), 0.0);
  order_.resize(passages_.size());
  std::iota(order_.begin(), order_.end(), 0);
}
template <class Model, class Motion>
passage_group<Model, Motion>::passage_group(const passage_group&) = default;
template <class Model, class Motion>
passage_group<Model, Motion>::passage_group(passage_group&&) noexcept(nothrow_movable) = default;
template <class Model, class Motion>
auto passage_group<Model, Motion>::operator=(const passage_group&) -> passage_group& = default;
template <class Model, class Motion>
auto passage_group<Model, Motion>::operator=(passage_group&&) noexcept(nothrow_movable) -> passage_group& = default;
template <class Model, class Motion>
passage_group<Model, Motion>::~passage_group() = default;

template <class Model, class Motion>
void passage_group<Model, Motion>::initialize(const state_type& uniform) {
  for (auto& s : passages_) s.initialize(uniform);
  exchange();
}

template <class Model, class Motion>
void passage_group<Model, Motion>::initialize(const structured_field<state_type>& q) {
  for (auto& s : passages_) s.initialize(q);
  exchange();
}

template <class Model, class Motion>
void passage_group<Model, Motion>::initialize(std::span<const structured_field<state_type>> per_passage) {
  if (per_passage.size() != passages_.size())
    throw invalid_input("passage_group::initialize: " + std::to_string(per_passage.size()) + " fields for " +
                        std::to_string(passages_.size()) + " passages");
  for (std::size_t k = 0; k < passages_.size(); ++k) passages_[k].initialize(per_passage[k]);
  exchange();
}

template <class Model, class Motion>
double passage_group<Model, Motion>::iterate() {
  collectively([this] { on_each_passage([](solver_type& s) { s.iterate(); }); }, [this] { exchange(); });
  return residual_norm();
}

template <class Model, class Motion>
double passage_group<Model, Motion>::residual_norm() const {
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
  if constexpr (distributed) return std::sqrt(exchange_.global_sum(sum) / exchange_.global_sum(static_cast<double>(count)));
  else return std::sqrt(sum / static_cast<double>(count));
}

template <class Model, class Motion>
void passage_group<Model, Motion>::advance(double dtau) {
  const auto& numerics = passages_.front().numerics();
  collectively([&] { on_each_passage([dtau](solver_type& s) { s.begin_step(dtau); }); });
  for (int m = 0; m < numerics.subiterations; ++m) {
    collectively([&] { on_each_passage([this, dtau](solver_type& s) { change_[index_of(s)] = s.subiterate(dtau); }); },
                 [this] { exchange(); });
    double change = *std::max_element(change_.begin(), change_.end());
    if constexpr (distributed) change = exchange_.global_max(change);  // every process sub-iterates alike
    if (change < numerics.subiteration_tolerance) break;
  }
  for (auto& s : passages_) s.end_step(dtau);
}

}  // namespace tdflutter::cascade

#include "tdflutter/cascade/instances.hpp"  // the precompiled passage solvers (with TDFLUTTER_SEPARATE_COMPILATION)
