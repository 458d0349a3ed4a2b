#pragma once
/// \file concepts.hpp  The passage-conditions and interface-exchange roles of the cascade layer
///                     (table in core/concepts.hpp).

#include <concepts>
#include <span>

#include "tdflutter/cascade/passage_grid.hpp"
#include "tdflutter/cascade/row_partition.hpp"
#include "tdflutter/flux/euler.hpp"
#include "tdflutter/io/checkpoint.hpp"

namespace tdflutter {

/// The boundary conditions of one passage: a bc_set built from the passage grid and the inflow,
/// and the nodes that something other than the scheme sets (held nodes).
template <class C>
concept passage_conditions = requires(const cascade::passage_grid& p, const conserved<2>& inflow) {
  { C::template make<conserved<2>>(p, inflow, true) };
};

/// Fills every passage's ghost lines from its neighbours, at one time level, and saves its own
/// state (a phase-lagged exchange keeps a history) with the group's checkpoint.
template <class E, class Solver>
concept interface_exchange = requires(E& e, const E& ce, std::span<Solver> passages, const grid::c_grid_layout& l,
                                      io::checkpoint_writer& w, io::checkpoint_reader& r) {
  e.exchange(passages, l);
  ce.save(w);
  e.load(r);
};

/// An interface exchange that spans processes (e.g. mpi::ring): the passages this process owns
/// and the reductions that keep every process's decisions equal — the sub-iteration stop, a
/// divergence, the loads every blade's structure needs.
template <class E>
concept distributed_exchange = requires(const E& e, double x, bool b, std::span<double> all) {
  { e.partition() } -> std::convertible_to<cascade::row_partition>;
  { e.global_max(x) } -> std::same_as<double>;
  { e.global_sum(x) } -> std::same_as<double>;
  { e.any(b) } -> std::same_as<bool>;
  e.all_gather(all, 2);
};

}  // namespace tdflutter
