#pragma once
/// \file observer.hpp  The one observer concept of every driver (forced runs, responses, study
///                     stages), in the way Boost.Odeint hands an observer to integrate().
///
/// | concept      | valid expressions                 | semantics                                                |
/// |--------------|-----------------------------------|----------------------------------------------------------|
/// | run_observer | o.stop_requested() → bool         | polled between steps or runs; true ends the run cleanly  |
/// |              | o.on(event) (optional, any event) | called for the events the observer has an overload for  |
///
/// A driver reports through notify(o, event); events an observer has no `on` overload for are
/// dropped at compile time. Events are plain structs defined next to the driver that emits them
/// (cascade/forced_motion.hpp, cascade/time_response.hpp, study/events.hpp). Drivers that run
/// work on several threads may call on() from any of them: an observer that keeps state
/// guards it.

#include <concepts>
#include <utility>

namespace tdflutter {

template <class O>
concept run_observer = requires(const O& o) {
  { o.stop_requested() } -> std::convertible_to<bool>;
};

/// o.on(e) if the observer takes this event, nothing otherwise.
template <class Observer, class Event>
void notify(Observer& o, const Event& e) {
  if constexpr (requires { o.on(e); }) o.on(e);
}

/// Observes nothing, never stops.
struct null_observer {
  [[nodiscard]] constexpr bool stop_requested() const { return false; }
};

/// An observer from a callable: f(event) for every event f can take; never stops.
///   run_to_periodic(f, g, 64, 8, 0.005, observe([&](const auto& step) { … step.group … }));
template <class F>
struct callback_observer {
  F f;
  [[nodiscard]] constexpr bool stop_requested() const { return false; }
  template <class Event>
    requires std::invocable<F&, const Event&>
  void on(const Event& e) {
    f(e);
  }
};
template <class F>
[[nodiscard]] callback_observer<F> observe(F f) {
  return {std::move(f)};
}

}  // namespace tdflutter
