// The moving slip wall alone against an exact unsteady solution: a flat wall oscillating in its
// normal direction at small amplitude under a gas at rest is the linear-acoustic piston, whose
// wall pressure is p₀ + ρ₀a₀ v_w(t) until the wave reflected at the far boundary returns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <tdflutter/tdflutter.hpp>

namespace piston_check {  // named: the module's tests compile as one unit

using namespace tdflutter;
using state = conserved<2>;
using std::numbers::pi;

constexpr double gamma_ = 1.4, height = 1.0, amplitude = 1e-5, omega = 4.0 * pi;

/// h(τ) = ε(1 − cos ωτ): the wall starts at rest; the grid follows it, the top fixed.
struct piston_motion {
  Eigen::Vector2d operator()(double x0, double y0, double tau) const {
    return {x0, y0 + amplitude * (1.0 - std::cos(omega * tau)) * (1.0 - y0 / height)};
  }
};

/// Largest |p_wall − (p₀ + ρ₀a₀ v_w)| over τ ∈ [0.5, 1.5] (the reflection returns at 2H/a₀ = 2),
/// per ρ₀a₀εω, on a column of `nj` nodes.
double piston_error(int nj, bc::wall_closure closure) {
  const ideal_gas gas{gamma_};
  const flux::euler<2> f{gas};
  const int ni = 6;  // 4 columns periodic in x and their 2 ghosts
  Eigen::ArrayXXd x(ni, nj), y(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) x(i, j) = (i - 1.0) / (ni - 2.0) * 0.1, y(i, j) = height * j / (nj - 1.0);
  const state rest = to_conserved(inlet_state(0.0, 0.0, gas), gas);  // ρ = 1, p = 1/γ: a₀ = 1
  bc::bc_set conditions{bc::periodic(bc::periodic::direction::i), bc::slip_wall({{bc::side::j_min}}, closure),
                        bc::prescribed_state<state>(rest, {{bc::side::j_max}})};
  using moving = motion::prescribed<piston_motion>;
  adi::numerics numerics;
  numerics.subiterations = 4;
  euler_solver<flux::euler<2>, adi::beam_warming<adi::block_tridiagonal, adi::bdf2>, decltype(conditions), moving> solver(
      grid::curvilinear_grid(x, y), f, conditions, numerics, moving{piston_motion{}});
  solver.initialize(rest);
  const double p0 = f.pressure(rest), rho_a = 1.0 * std::sqrt(gamma_ * p0 / 1.0);
  const double dtau = 0.5 * height / (nj - 1.0);
  double worst = 0.0;
  for (int k = 1; k * dtau <= 1.5 + 1e-12; ++k) {
    solver.advance(dtau);
    const double tau = k * dtau;
    if (tau < 0.5) continue;
    const double v_wall = amplitude * omega * std::sin(omega * tau);
    worst = std::max(worst, std::abs(f.pressure(solver.state()(2, 0)) - p0 - rho_a * v_wall));
  }
  return worst / (rho_a * amplitude * omega);
}

// Measured: the zeroth-order wall (p_b = p₁) is first order — it misses the wall's acceleration
// term ρ a_w Δn of ∂p/∂n — with 24 % of the acoustic load still wrong at 81 nodes; the linear
// closure and the normal-momentum closure (which forms that term from the grid's acceleration) are
// second order.
TEST(moving_wall, the_normal_momentum_and_linear_closures_are_second_order_on_the_acoustic_piston) {
  double order[3] = {};
  const char* names[3] = {"zeroth-order", "linear", "normal-momentum"};
  for (const auto closure : {bc::wall_closure::zeroth_order, bc::wall_closure::linear, bc::wall_closure::normal_momentum}) {
    const double e1 = piston_error(21, closure), e2 = piston_error(41, closure), e3 = piston_error(81, closure);
    const int k = static_cast<int>(closure);
    std::printf("%s wall: relative wall-pressure error %.3e / %.3e / %.3e (21 / 41 / 81 nodes): orders %.2f, %.2f\n",
                names[k], e1, e2, e3, std::log2(e1 / e2), std::log2(e2 / e3));
    order[k] = std::log2(e2 / e3);
  }
  EXPECT_LT(order[0], 1.3);  // the zeroth-order wall's known limit, so a change to it is seen
  EXPECT_GE(order[1], 1.8);
  EXPECT_GE(order[2], 1.8);
}

}  // namespace piston_check
