#pragma once
/// \file concepts.hpp  The index of tdflutter's policy roles, and the concepts of the ground floor.
///
/// Each concept is defined in the layer that owns the types it talks about, so no header
/// includes one above it (tests/compile/check_layers.cmake enforces the order core → grid, flux,
/// structure, theory → bc, motion, io → adi, analysis → cascade → study → case_file):
///
/// | concept               | header                    | associated types / facts              | valid expressions (semantics)                                        |
/// |-----------------------|---------------------------|---------------------------------------|----------------------------------------------------------------------|
/// | gas_model             | core/concepts.hpp         | g.gamma                               | g.pressure(e, ρ|u|²/2); g.total_energy(p, ρ|u|²/2); g.sound_speed(ρ, p)|
/// | flux_policy           | flux/concepts.hpp         | dim, nvars = dim + 2, state_type,     | flux(q, k) = F̂ through face k; jacobian(q, k) = ∂F̂/∂q; eigenvalues,  |
/// |                       |                           | face_type, matrix_type; f.gas         | right/left_eigenvectors (A = RΛL); spectral_radius = max|λ|;          |
/// |                       |                           | (a gas_model)                         | pressure(q); sound_speed(q); contravariant_velocity(q, k) = k_t + k·u |
/// | dissipation_policy    | flux/concepts.hpp         | —                                     | D::apply(flux, coefficients, face_stencil) → explicit face flux d and |
/// |                       |                           |                                       | the scalar implicit coefficients that go with it                     |
/// | boundary_condition    | bc/concepts.hpp           | —                                     | b.validate(grid, flux) throws invalid_input on a misfit;              |
/// |                       |                           |                                       | b.apply(q_field, grid, flux) sets boundary nodes from the interior    |
/// | mesh_motion           | motion/concepts.hpp       | M::moves (bool, compile time)         | m.attach(reference grid); m.displace(grid, τ) sets the positions      |
/// | sweep_policy          | adi/concepts.hpp          | S::solver<Flux> with resize(ni, nj)   | solver.solve(system, rhs): rhs ← Δq of the factored operator;         |
/// |                       |                           |                                       | optional solve_and_update(system, rhs, state_update, row_former):     |
/// |                       |                           |                                       | q += Δq as the last sweep stores it (adi/state_update.hpp), rhs rows  |
/// |                       |                           |                                       | formed just before the ξ sweep reads them                             |
/// | time_scheme           | adi/concepts.hpp          | T::order                              | T::coefficients(step) → a₀, a₁, a₂ of the backward difference         |
/// | structural_model      | structure/concepts.hpp    | S::dofs (N)                           | mass(), damping(), stiffness(): N×N; forces(section_load) → N;        |
/// |                       |                           |                                       | S::pose(x) → rigid_pose; S::coordinates(rigid_pose) → x               |
/// | structural_integrator | structure/concepts.hpp    | I::stepper<N>(M, C, K, Δτ)            | st.start(x, v, f) → state (a from the equation of motion);           |
/// |                       |                           |                                       | st.step(state, fⁿ⁺¹) advances one Δτ                                  |
/// | passage_conditions    | cascade/concepts.hpp      | C::set_type<State> (a bc_set)         | C::make(passage_grid, inflow, solid_blades) → the set of one passage  |
/// | interface_exchange    | cascade/concepts.hpp      | —                                     | e.exchange(passages, layout): ghost lines from the neighbours, one    |
/// |                       |                           |                                       | time level; e.save(w) / e.load(r): its own state, for checkpoints     |
/// | distributed_exchange  | cascade/concepts.hpp      | —                                     | an exchange across processes: e.partition() → row_partition;         |
/// |                       |                           |                                       | global_max, global_sum, any, all_gather (e.g. mpi::ring)              |
/// | study_observer        | study/observer.hpp        | —                                     | o.stop_requested() → bool; o.on(event) for the events it wants        |
///
/// Composites `static_assert` their arguments against these concepts with a message that names
/// the concept (tests/compile/fail/ checks that a wrong type gets that message).

#include <concepts>

namespace tdflutter {

/// A gas (ideal_gas): the equation of state the fluxes and boundary conditions call.
template <class G>
concept gas_model = requires(const G& g, double x) {
  { g.gamma } -> std::convertible_to<double>;
  { g.pressure(x, x) } -> std::convertible_to<double>;
  { g.total_energy(x, x) } -> std::convertible_to<double>;
  { g.sound_speed(x, x) } -> std::convertible_to<double>;
};

}  // namespace tdflutter
