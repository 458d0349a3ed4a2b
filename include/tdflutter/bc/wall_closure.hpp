#pragma once
/// \file wall_closure.hpp  How a slip wall carries the interior flow to the wall nodes.

#include <string_view>

namespace tdflutter::bc {

/// How the interior values ρ, p, u are carried to the wall nodes (bc::slip_wall):
/// - zeroth_order (the paper era's): the first interior node's. For p this is the zeroth-order
///   form of the normal-momentum equation: it neglects wall curvature and acceleration, an
///   error of first order in the wall-normal spacing.
/// - linear: p extrapolated linearly from nodes 1 and 2 along the grid line (ρ and u as zeroth_order),
///   second order in p on smooth flow (∂p/∂n = −ρ a_w·n + ρκ|w|² is then carried without being
///   formed); where it would leave p non-positive (a strong expansion at a sharp corner) the node
///   keeps p₁. Extrapolating ρ and u as well was tried and rejected: on the flat plate at
///   199 × 43 it moved Im{c_m}(180°, k_b = 1) to +0.161 against +0.118 / +0.107 at 22 / 85 points.
/// - normal_momentum: p_b = p₁ − (x₁ − x_b)·∇p with the wall-normal part of ∇p from the normal-
///   momentum equation of a particle sliding along the moving wall (bc::normal_acceleration in slip_wall.hpp) and
///   the tangential part from line 1; ρ_b = ρ₁(p_b/p₁)^{1/γ} (isentropic along the short normal).
///   Second order, and local: it adds a source to the zeroth-order wall instead of extrapolating
///   across a shock or the nose's entropy layer. Where the grid does not resolve the wall's
///   curvature (Δn ≫ radius at a round nose) the linear correction would be meaningless, so its
///   relative size is bounded smoothly: p_b = p₁(1 + r_max tanh(r/r_max)), r = Δp/p₁, r_max = ½
///   (second order wherever |r| ≪ ½). The patch's end nodes (a trailing edge's corner), a
///   sharp edge (the wall turns by more than 45° at the node) and nodes without both wall
///   neighbours keep the acceleration term only.
enum class wall_closure { zeroth_order, linear, normal_momentum };

/// The names of the case file's flow.wall, in the order of wall_closure.
inline constexpr std::string_view wall_closure_names[] = {"zeroth_order", "linear", "normal_momentum"};

}  // namespace tdflutter::bc
