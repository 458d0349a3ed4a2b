#pragma once
/// \file concepts.hpp  The sweep and time-scheme roles (table in core/concepts.hpp).

#include <concepts>

#include "tdflutter/adi/implicit_system.hpp"
#include "tdflutter/adi/time_scheme.hpp"
#include "tdflutter/core/structured_field.hpp"

namespace tdflutter {

template <class S, class Flux>
concept sweep_policy = requires(typename S::template solver<Flux> s, const adi::implicit_system<Flux>& sys,
                                structured_field<typename Flux::state_type>& rhs) {
  s.resize(1, 1);
  s.solve(sys, rhs);
};

template <class T>
concept time_scheme = requires {
  { T::order } -> std::convertible_to<int>;
  { T::coefficients(0L) } -> std::convertible_to<adi::time_coefficients>;
};

}  // namespace tdflutter
