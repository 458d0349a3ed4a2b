// Boundary-condition policies: slip wall (moving), inflow validation, outflow, periodic.
#include <gtest/gtest.h>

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
