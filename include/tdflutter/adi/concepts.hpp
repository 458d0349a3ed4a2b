#pragma once
/// \file concepts.hpp  The sweep and time-scheme roles (table in core/concepts.hpp).

#include <concepts>

#include "tdflutter/adi/implicit_system.hpp"
#include "tdflutter/adi/time_scheme.hpp"
#include "tdflutter/core/structured_field.hpp"

namespace tdflutter {

/// A sweep may also offer solve_and_update(sys, rhs, adi::state_update<Flux>&, adi::row_former),
/// the update of q done as the last sweep stores Δq and the right-hand side's rows formed just
/// before the ξ sweep reads them; euler_solver uses it when it is there (one pass fewer).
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
