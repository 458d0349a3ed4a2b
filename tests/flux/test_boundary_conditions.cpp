// Boundary-condition policies: slip wall (moving), inflow validation, outflow, periodic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <tdflutter/tdflutter.hpp>

namespace {

using namespace tdflutter;
using state = conserved<2>;

TEST(slip_wall, removes_the_normal_velocity_relative_to_a_moving_wall) {
  const ideal_gas gas{1.4};
  const flux::euler<2> f{gas};
  auto g = grid::smoothly_distorted(grid::rectangle(9, 7, 0.0, 1.0, 0.0, 0.6), 0.03, 3);
  for (int i = 0; i < g.ni(); ++i) {
    g.x()(i, 0) = static_cast<double>(i) / (g.ni() - 1);
    g.y()(i, 0) = 0.05 * std::sin(3.0 * g.x()(i, 0));  // a curved wall
    g.x_velocity()(i, 0) = 0.1;
    g.y_velocity()(i, 0) = -0.3;
  }
  g.update_metrics();
  structured_field<state> q(g.ni(), g.nj(), to_conserved(inlet_state(2.0, 0.3, gas), gas));
  bc::slip_wall wall({{bc::side::j_min}});
  wall.validate(g, f);
  wall.apply(q, g, f);
  for (int i = 0; i < g.ni(); ++i) {
    const auto face = g.eta_face(i, 0);
    const Eigen::Vector2d n = face.normal.normalized();
    const Eigen::Vector2d u = q(i, 0).segment<2>(1) / q(i, 0)[0];
    const Eigen::Vector2d wall_velocity(0.1, -0.3);
    EXPECT_NEAR((u - wall_velocity).dot(n), 0.0, 1e-14) << "node " << i;
    EXPECT_NEAR(f.pressure(q(i, 0)), f.pressure(q(i, 1)), 1e-14);
    EXPECT_NEAR(q(i, 0)[0], q(i, 1)[0], 1e-15);
  }
}

// The linear closure carries a wall-normal pressure gradient to the wall exactly (a field linear
// along the grid lines, on a stretched grid), where the zeroth-order closure is off by the
// gradient times the first spacing.
TEST(slip_wall, the_linear_closure_extrapolates_a_wall_normal_pressure_gradient_exactly) {
  const ideal_gas gas{1.4};
  const flux::euler<2> f{gas};
  auto g = grid::rectangle(9, 7, 0.0, 1.0, 0.0, 0.6);
  for (int j = 0; j < g.nj(); ++j)
    for (int i = 0; i < g.ni(); ++i) g.y()(i, j) = 0.6 * std::pow(j / 6.0, 1.5);  // stretched in η
  g.update_metrics();
  const auto pressure_at = [](double y) { return 1.0 / 1.4 + 0.2 * y; };
  structured_field<state> q(g.ni(), g.nj(), to_conserved(inlet_state(2.0, 0.0, gas), gas));
  for (int j = 0; j < g.nj(); ++j)
    for (int i = 0; i < g.ni(); ++i) {
      const double rho = q(i, j)[0];
      const Eigen::Vector2d u = q(i, j).segment<2>(1) / rho;
      q(i, j)[3] = gas.total_energy(pressure_at(g.y()(i, j)), 0.5 * rho * u.squaredNorm());
    }
  auto linear = q, zeroth = q;
  bc::slip_wall({{bc::side::j_min}}, bc::wall_closure::linear).apply(linear, g, f);
  bc::slip_wall({{bc::side::j_min}}).apply(zeroth, g, f);
  for (int i = 0; i < g.ni(); ++i) {
    EXPECT_NEAR(f.pressure(linear(i, 0)), pressure_at(0.0), 1e-14) << "node " << i;
    EXPECT_NEAR(f.pressure(zeroth(i, 0)), pressure_at(g.y()(i, 1)), 1e-14) << "node " << i;
  }
}

/// Largest wall-pressure error of `closure` over the interior wall nodes of a circular arc of
/// radius 1 (the wall, j = 0) in a swirling flow with tangential velocity w everywhere, whose exact
/// pressure p = p₀ + ρw² ln r satisfies ∂p/∂r = ρw²/r, while the wall (and the grid with it)
/// rotates at Ω: the centripetal, Coriolis and wall-acceleration terms of the normal-momentum
/// closure all act. Per ρw² (the size of the pressure gradient times the radius).
double swirl_wall_error(int n, double omega, bc::wall_closure closure) {
  const ideal_gas gas{1.4};
  const flux::euler<2> f{gas};
  const double rho = 1.0, w = 0.8, p0 = 1.0 / 1.4, arc = 1.0, depth = 0.2;
  Eigen::ArrayXXd x(n, n), y(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double theta = arc * i / (n - 1.0) - 0.5 * arc, r = 1.0 + depth * std::pow(j / (n - 1.0), 1.3);
      x(i, j) = r * std::sin(theta), y(i, j) = r * std::cos(theta);  // ξ clockwise, η outward: right-handed
    }
  grid::curvilinear_grid g(x, y);
  structured_field<state> q(g.ni(), g.nj(), state::Zero());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d position(x(i, j), y(i, j));
      const double r = position.norm();
      const Eigen::Vector2d tangent(-position.y() / r, position.x() / r), rotation(-position.y(), position.x());
      const Eigen::Vector2d u = w * tangent;
      q(i, j) << rho, rho * u, gas.total_energy(p0 + rho * w * w * std::log(r), 0.5 * rho * w * w);
      g.x_velocity()(i, j) = omega * rotation.x(), g.y_velocity()(i, j) = omega * rotation.y();
    }
  g.x_acceleration() = -omega * omega * x;  // the rigid rotation's centripetal acceleration
  g.y_acceleration() = -omega * omega * y;
  g.update_metrics();
  bc::slip_wall({{bc::side::j_min}}, closure).apply(q, g, f);
  double worst = 0.0;
  for (int i = 1; i < n - 1; ++i) worst = std::max(worst, std::abs(f.pressure(q(i, 0)) - p0));
  return worst / (rho * w * w);
}

// The normal-momentum closure is second order in the wall spacing on a curved, rotating wall
// (n and the wall spacing refined together); the zeroth-order wall is first order there.
TEST(slip_wall, the_normal_momentum_closure_is_second_order_on_a_curved_rotating_wall) {
  for (const double omega : {0.0, 0.5}) {
    const double nm[3] = {swirl_wall_error(11, omega, bc::wall_closure::normal_momentum),
                          swirl_wall_error(21, omega, bc::wall_closure::normal_momentum),
                          swirl_wall_error(41, omega, bc::wall_closure::normal_momentum)};
    const double zeroth[2] = {swirl_wall_error(21, omega, bc::wall_closure::zeroth_order),
                              swirl_wall_error(41, omega, bc::wall_closure::zeroth_order)};
    std::printf("Omega %.1f: normal momentum %.3e / %.3e / %.3e (orders %.2f, %.2f), zeroth order %.3e / %.3e (%.2f)\n",
                omega, nm[0], nm[1], nm[2], std::log2(nm[0] / nm[1]), std::log2(nm[1] / nm[2]), zeroth[0], zeroth[1],
                std::log2(zeroth[0] / zeroth[1]));
    EXPECT_GE(std::log2(nm[1] / nm[2]), 1.8) << "Omega " << omega;
    EXPECT_LT(nm[2], 0.05 * zeroth[1]) << "Omega " << omega;
    EXPECT_LT(std::log2(zeroth[0] / zeroth[1]), 1.5) << "Omega " << omega;  // the first spacing goes as n^-1.3
  }
}

// The normal acceleration of a particle on a wall whose nodes move: a circle of radius R turning
// at Ω with the particle at absolute speed w has n·a = −w²/R, whatever Ω (exact discrete check of
// the centripetal, Coriolis and wall terms together, up to the chord-versus-arc error of the nodes).
TEST(slip_wall, the_normal_acceleration_on_a_turning_circle_is_the_absolute_centripetal_one) {
  const double radius = 2.0, omega = 0.7, w = 1.3, step = 1e-3;
  const auto on = [&](double theta) { return Eigen::Vector2d(radius * std::cos(theta), radius * std::sin(theta)); };
  const auto wall_velocity = [&](double theta) { return Eigen::Vector2d(omega * Eigen::Vector2d(-on(theta).y(), on(theta).x())); };
  const Eigen::Vector2d normal = on(0.0) / radius, tangent(0.0, 1.0);
  const double a = bc::normal_acceleration(normal, -omega * omega * on(0.0), (w - omega * radius) * tangent, on(-step), on(0.0),
                                           on(step), wall_velocity(-step), wall_velocity(step));
  EXPECT_NEAR(a, -w * w / radius, 1e-6);
}

TEST(supersonic_inflow, rejects_a_subsonic_normal_mach_number_naming_the_side) {
  const ideal_gas gas{1.4};
  const flux::euler<2> f{gas};
  const auto g = grid::rectangle(5, 5, 0.0, 1.0, 0.0, 1.0);
  bc::supersonic_inflow<state> subsonic(to_conserved(inlet_state(0.8, 0.0, gas), gas), {{bc::side::i_min}});
  try {
    subsonic.validate(g, f);
    FAIL() << "expected invalid_input";
  } catch (const invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("i_min"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("> 1"), std::string::npos) << e.what();
  }
  bc::supersonic_inflow<state> leaving(to_conserved(inlet_state(2.0, 0.0, gas), gas), {{bc::side::i_max}});
  EXPECT_THROW(leaving.validate(g, f), invalid_input);
  bc::supersonic_inflow<state> fine(to_conserved(inlet_state(2.0, 0.2, gas), gas), {{bc::side::i_min}});
  EXPECT_NO_THROW(fine.validate(g, f));
}

TEST(patch, out_of_range_is_reported) {
  const ideal_gas gas{1.4};
  const flux::euler<2> f{gas};
  const auto g = grid::rectangle(5, 4, 0.0, 1.0, 0.0, 1.0);
  bc::supersonic_outflow outflow({{bc::side::j_max, 2, 9}});
  EXPECT_THROW(outflow.validate(g, f), invalid_input);
}

TEST(periodic, copies_the_lines_one_inside_the_opposite_side) {
  const ideal_gas gas{1.4};
  const flux::euler<2> f{gas};
  const auto g = grid::rectangle(6, 5, 0.0, 1.0, 0.0, 1.0);
  structured_field<state> q(g.ni(), g.nj());
  for (int j = 0; j < g.nj(); ++j)
    for (int i = 0; i < g.ni(); ++i) q(i, j) = state::Constant(10.0 * i + j + 1.0);
  bc::periodic(bc::periodic::direction::i).apply(q, g, f);
  for (int j = 0; j < g.nj(); ++j) {
    EXPECT_EQ(q(0, j), q(4, j));
    EXPECT_EQ(q(5, j), q(1, j));
  }
}

}  // namespace
