#pragma once
/// \file beam_warming.hpp  The approximate-factorization scheme as a bundle of a sweep policy
///                         and a time scheme.

#include "tdflutter/adi/block_tridiagonal.hpp"
#include "tdflutter/adi/diagonal_pentadiagonal.hpp"
#include "tdflutter/adi/time_scheme.hpp"
#include "tdflutter/flux/dissipation.hpp"

namespace tdflutter::adi {

/// Beam–Warming approximate factorization in delta form (Beam & Warming 1978; the paper's
/// ref. 16 with Sankar & Tang's modifications):
///   [a₀V + Δτ δ_ξ Â][a₀V + Δτ δ_η B̂]/(a₀V) Δq = −Δτ R(qᵐ) − (a₀Vⁿ⁺¹qᵐ + a₁Vⁿqⁿ + a₂Vⁿ⁻¹qⁿ⁻¹),
/// the time-scheme coefficients a₀…a₂ coming from TimeScheme and the factor inversion from
/// Sweep, with the explicit artificial dissipation of Dissipation.
/// \tparam Sweep model of `sweep_policy`; \tparam TimeScheme model of `time_scheme`;
/// \tparam Dissipation model of `dissipation_policy`.
template <class Sweep = block_tridiagonal, class TimeScheme = euler_implicit,
          class Dissipation = flux::limited_dissipation>
struct beam_warming {
  using sweep_type = Sweep;
  using time_scheme = TimeScheme;
  using dissipation_type = Dissipation;
};

}  // namespace tdflutter::adi

#include "tdflutter/adi/instances.hpp"  // the shared sweeps and lane kernel (with TDFLUTTER_SEPARATE_COMPILATION)
