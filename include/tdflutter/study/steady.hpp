#pragma once
/// \file steady.hpp  Stage 1: the cascade's C-grid and steady flow (every blade at α₀).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/report.hpp"

#include "tdflutter/cascade/cascade_flow.hpp"
#include "tdflutter/study/settings.hpp"

namespace tdflutter::study {

struct steady_result {
  cascade::cascade_flow flow;  ///< the passage grid, gas and inflow every later stage starts from
  cascade::steady_state steady;
  double seconds = 0.0;
};

/// Builds the case's passage grid and converges its steady flow (Euler implicit in pseudo-time
/// with local steps at steady.cfl; the scheme does not change a converged steady state).
template <class Observer = null_observer>
steady_result steady_flow(const analysis_case& c, Observer&& observer = {}) {
  static_assert(run_observer<std::remove_cvref_t<Observer>>, "steady_flow: Observer must model tdflutter::run_observer");
  c.validate();
  const stopwatch clock;
  notify(observer, stage_started{"steady"});
  cascade::cascade_flow flow(c.cascade, c.gas());
  adi::numerics n;
  n.cfl = c.steady.cfl;
  auto steady = flow.steady(c.steady.max_iterations, c.steady.orders, n);
  report(observer, "[1/4] steady flow: %.1f orders in %ld iterations", steady.convergence.orders_dropped(),
         steady.convergence.iterations);
  steady_result r{std::move(flow), std::move(steady), clock.seconds()};
  notify(observer, stage_finished{"steady", r.seconds});
  return r;
}

}  // namespace tdflutter::study
