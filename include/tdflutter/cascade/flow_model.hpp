#pragma once
/// \file flow_model.hpp  The flow of a cascade as one named bundle of policies: the flux, the
///                       scheme, the passage boundary conditions and the interface exchange.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/flux/euler.hpp"

#include "tdflutter/adi/beam_warming.hpp"
#include "tdflutter/cascade/exchange.hpp"
#include "tdflutter/cascade/passage_conditions.hpp"

namespace tdflutter::cascade {

/// \tparam Flux model of `flux_policy` (dim 2)
/// \tparam Scheme an adi::beam_warming<Sweep, TimeScheme, Dissipation>
/// \tparam Conditions model of `passage_conditions`
/// \tparam Exchange model of `interface_exchange`
template <class Flux = flux::euler<2>, class Scheme = adi::beam_warming<>, class Conditions = supersonic_passage,
          class Exchange = matched_ring>
struct flow_model {
  using flux_type = Flux;
  using scheme_type = Scheme;
  using conditions_type = Conditions;
  using exchange_type = Exchange;
};

/// The paper's flow: Euler flux, Beam–Warming block sweeps, Euler implicit in time, SLIP dissipation.
using paper_flow = flow_model<>;
/// The same, second order in time (BDF2; second order with numerics.subiterations ≥ 2).
using bdf2_flow = flow_model<flux::euler<2>, adi::beam_warming<adi::block_tridiagonal, adi::bdf2>>;

}  // namespace tdflutter::cascade
