#pragma once
/// \file events.hpp  What the study stages report to their observer (core/observer.hpp), and
///                   the services an observer may offer them (checkpoints, cached forced runs).
///
/// | event / service                    | when                                                        |
/// |------------------------------------|-------------------------------------------------------------|
/// | stage_started, stage_finished      | around each stage (steady, frequency_domain, time_domain)   |
/// | progress                           | after each unit of work of a stage (a forced run, a step)   |
/// | log_line                           | a line of the stage's report (what the command line prints) |
/// | forced_run_done                    | a forced run finished (the sweep's checkpoint)              |
/// | influence_run_done                 | an influence run finished (likewise)                        |
/// | response_started, response_frame,  | a response begins, after each of its steps (the flow of    |
/// | response_done                      | every passage: frames, VTK series), and when it has ended   |
/// | o.recall(σ, k_b)                   | optional: a forced run already done (restart of a sweep)    |
/// | o.recall_influence(k_b)            | optional: an influence run already done (likewise)          |
/// | o.response_checkpoint(V*)          | optional: where and how often a response checkpoints        |
///
/// Events may come from several worker threads at once (independent forced runs and responses
/// run in parallel); an observer with state guards it.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/cascade/results.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "tdflutter/cascade/influence.hpp"
#include "tdflutter/core/rigid_pose.hpp"
#include "tdflutter/core/state.hpp"
#include "tdflutter/core/structured_field.hpp"
#include "tdflutter/grid/c_grid_layout.hpp"
#include "tdflutter/core/observer.hpp"

namespace tdflutter::study {

struct stage_started {
  std::string_view name;  ///< "steady", "frequency_domain", "time_domain"
};
struct stage_finished {
  std::string_view name;
  double seconds;
};
struct progress {
  std::string_view label;
  long done;
  long total;
};
struct log_line {
  std::string text;
};
struct forced_run_done {
  const cascade::aero_coefficient& coefficient;
};
struct influence_run_done {
  const cascade::influence_coefficients& coefficients;
};

/// One passage of a group at one time level.
struct passage_view {
  const Eigen::ArrayXXd& x;  ///< current node positions, ni × (nj + 2) (ghost lines included)
  const Eigen::ArrayXXd& y;
  const structured_field<conserved<2>>& state;
  rigid_pose pose;
};
struct response_started {
  double v_star;
  long total_steps;
};
/// After step `step` of `total` of the response at `v_star`; `passages` are the group's.
struct response_frame {
  double v_star;
  long step, total;
  double tau, release_tau, dtau;
  int steps_per_cycle;
  const grid::c_grid_layout& layout;
  std::span<const passage_view> passages;
};
struct response_done {
  const cascade::time_response& response;
  double seconds;
};

/// The observer's cached result of the forced run at (σ, k_b), if it offers one.
template <class Observer>
[[nodiscard]] std::optional<cascade::aero_coefficient> recall(Observer& o, double sigma_deg, double reduced_frequency) {
  if constexpr (requires { o.recall(sigma_deg, reduced_frequency); }) return o.recall(sigma_deg, reduced_frequency);
  else return std::nullopt;
}
/// The observer's cached influence run at k_b, if it offers one.
template <class Observer>
[[nodiscard]] std::optional<cascade::influence_coefficients> recall_influence(Observer& o, double reduced_frequency) {
  if constexpr (requires { o.recall_influence(reduced_frequency); }) return o.recall_influence(reduced_frequency);
  else return std::nullopt;
}
/// The observer's checkpointing of the response at V* (none if it offers none).
template <class Observer>
[[nodiscard]] cascade::response_checkpointing response_checkpoint(Observer& o, double v_star) {
  if constexpr (requires { o.response_checkpoint(v_star); }) return o.response_checkpoint(v_star);
  else return {};
}

/// An observer behind one virtual interface (model of `run_observer`): what the command line
/// and the precompiled stages (study/instances.hpp) use, so each stage is compiled once for
/// every observer a program has. Override what you need.
class observer_base {
 public:
  virtual ~observer_base() = default;
  [[nodiscard]] virtual bool stop_requested() const { return false; }
  virtual void on(const stage_started&) {}
  virtual void on(const stage_finished&) {}
  virtual void on(const progress&) {}
  virtual void on(const log_line&) {}
  virtual void on(const forced_run_done&) {}
  virtual void on(const influence_run_done&) {}
  virtual void on(const response_started&) {}
  virtual void on(const response_frame&) {}
  virtual void on(const response_done&) {}
  [[nodiscard]] virtual std::optional<cascade::aero_coefficient> recall(double /*sigma_deg*/, double /*kb*/) {
    return std::nullopt;
  }
  [[nodiscard]] virtual std::optional<cascade::influence_coefficients> recall_influence(double /*kb*/) { return std::nullopt; }
  [[nodiscard]] virtual cascade::response_checkpointing response_checkpoint(double /*v_star*/) { return {}; }
};

}  // namespace tdflutter::study
