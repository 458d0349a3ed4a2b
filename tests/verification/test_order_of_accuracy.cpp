// Observed orders of accuracy. Space: a manufactured steady solution on nested, smoothly
// distorted grids. Time: an entropy wave convected through a doubly periodic, deforming grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <tdflutter/tdflutter.hpp>

namespace {

using namespace tdflutter;
using state = conserved<2>;
using std::numbers::pi;
constexpr double gamma_ = 1.4;

/// Manufactured solution: smooth, supersonic in x (u ≈ 2, c ≈ 1), all four variables varying.
struct manufactured {
  struct value {
    primitive<2> w;
    Eigen::Vector4d dx, dy;  // ∂(ρ, u, v, p)/∂x and ∂/∂y
  };
  static value at(double x, double y) {
    value r;
    const double rho = 1.0 + 0.1 * std::sin(1.3 * pi * x + 0.4) * std::cos(1.1 * pi * y);
    const double u = 2.0 + 0.1 * std::cos(1.2 * pi * x) * std::sin(pi * y + 0.3);
    const double v = 0.3 + 0.1 * std::sin(0.9 * pi * x + 0.2) * std::cos(1.4 * pi * y);
    const double p = 1.0 / gamma_ + 0.05 * std::cos(pi * x + 0.5) * std::sin(1.3 * pi * y);
    r.w.density = rho;
    r.w.velocity = Eigen::Vector2d(u, v);
    r.w.pressure = p;
    r.dx << 0.13 * pi * std::cos(1.3 * pi * x + 0.4) * std::cos(1.1 * pi * y),
        -0.12 * pi * std::sin(1.2 * pi * x) * std::sin(pi * y + 0.3),
        0.09 * pi * std::cos(0.9 * pi * x + 0.2) * std::cos(1.4 * pi * y),
        -0.05 * pi * std::sin(pi * x + 0.5) * std::sin(1.3 * pi * y);
    r.dy << -0.11 * pi * std::sin(1.3 * pi * x + 0.4) * std::sin(1.1 * pi * y),
        0.1 * pi * std::cos(1.2 * pi * x) * std::cos(pi * y + 0.3),
        -0.14 * pi * std::sin(0.9 * pi * x + 0.2) * std::sin(1.4 * pi * y),
        0.065 * pi * std::cos(pi * x + 0.5) * std::cos(1.3 * pi * y);
    return r;
  }
  /// ∂q/∂s from ∂(ρ, u, v, p)/∂s by the chain rule.
  static state conserved_derivative(const primitive<2>& w, const Eigen::Vector4d& d) {
    const double rho = w.density, u = w.velocity[0], v = w.velocity[1];
    return state(d[0], d[0] * u + rho * d[1], d[0] * v + rho * d[2],
                 d[3] / (gamma_ - 1.0) + 0.5 * d[0] * (u * u + v * v) + rho * (u * d[1] + v * d[2]));
  }
  /// S = ∂F/∂x + ∂G/∂y = A_x q_x + A_y q_y, so that q_t + F_x + G_y = S is steady at the solution.
  static state source(const flux::euler<2>& f, double x, double y) {
    const auto m = at(x, y);
    const state q = to_conserved(m.w, f.gas);
    const tdflutter::face<2> ex{Eigen::Vector2d(1.0, 0.0), 0.0}, ey{Eigen::Vector2d(0.0, 1.0), 0.0};
    return f.jacobian(q, ex) * conserved_derivative(m.w, m.dx) + f.jacobian(q, ey) * conserved_derivative(m.w, m.dy);
  }
};

double manufactured_density_error(int n) {
  const ideal_gas gas{gamma_};
  const flux::euler<2> f{gas};
  const auto g = grid::smoothly_distorted(grid::rectangle(n, n, 0.0, 1.0, 0.0, 1.0), 0.04, 21);
  const auto exact = [&](double x, double y) { return to_conserved(manufactured::at(x, y).w, gas); };
  using boundary = bc::prescribed_state<state>;
  bc::bc_set conditions{boundary(exact, {{bc::side::i_min}, {bc::side::i_max}, {bc::side::j_min}, {bc::side::j_max}}, g)};
  euler_solver<flux::euler<2>, adi::beam_warming<>, decltype(conditions)> solver(g, f, conditions);
  structured_field<state> source(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) source(i, j) = manufactured::source(f, g.x()(i, j), g.y()(i, j));
  solver.set_source(std::move(source));
  solver.initialize(state(1.0, 2.0, 0.3, 1.0 / gamma_ / (gamma_ - 1.0) + 0.5 * (4.0 + 0.09)));
  const auto c = solver.converge(20000, 11.0);
  EXPECT_GE(c.orders_dropped(), 10.0) << "grid " << n;
  double sum = 0.0;
  for (int j = 1; j < n - 1; ++j)
    for (int i = 1; i < n - 1; ++i) sum += std::pow(solver.state()(i, j)[0] - exact(g.x()(i, j), g.y()(i, j))[0], 2);
  return std::sqrt(sum / ((n - 2.0) * (n - 2.0)));
}

TEST(spatial_order, manufactured_solution_converges_at_second_order) {
  const double e1 = manufactured_density_error(17), e2 = manufactured_density_error(33), e3 = manufactured_density_error(65);
  const double order_12 = std::log2(e1 / e2), order_23 = std::log2(e2 / e3);
  std::printf("L2 density error: %.4e (17^2)  %.4e (33^2)  %.4e (65^2); observed orders %.3f, %.3f\n", e1, e2, e3,
              order_12, order_23);
  EXPECT_GE(order_23, 1.8);
  EXPECT_GE(order_12, 1.5);
}

/// Interior and ghost nodes move together so periodicity holds (period 1 in x and y).
struct periodic_wobble {
  Eigen::Vector2d operator()(double x0, double y0, double tau) const {
    const double b = std::sin(2.0 * pi * x0) * std::sin(2.0 * pi * y0);
    return {x0 + 0.01 * b * std::sin(2.0 * pi * tau), y0 + 0.01 * b * std::cos(2.0 * pi * tau) - 0.01 * b};
  }
};

template <class TimeScheme>
structured_field<state> entropy_wave(double dtau, double tau_end, int subiterations) {
  const ideal_gas gas{gamma_};
  const int n = 34;  // 32 unique lines + 2 ghosts in each direction
  Eigen::ArrayXXd x(n, n), y(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      x(i, j) = (i - 1.0) / (n - 2.0);
      y(i, j) = (j - 1.0) / (n - 2.0);
    }
  bc::bc_set conditions{bc::periodic(bc::periodic::direction::i), bc::periodic(bc::periodic::direction::j)};
  using moving = motion::prescribed<periodic_wobble>;
  adi::numerics numerics;
  numerics.subiterations = subiterations;
  numerics.subiteration_tolerance = 1e-13;
  euler_solver<flux::euler<2>, adi::beam_warming<adi::block_tridiagonal, TimeScheme>, decltype(conditions), moving> solver(
      grid::curvilinear_grid(x, y), flux::euler<2>{gas}, conditions, numerics, moving{periodic_wobble{}});
  solver.initialize_with([&](double px, double py) {
    primitive<2> w;
    w.density = 1.0 + 0.2 * std::sin(2.0 * pi * px) * std::sin(2.0 * pi * py);
    w.velocity = Eigen::Vector2d(1.0, 0.5);
    w.pressure = 1.0 / gamma_;
    return to_conserved(w, gas);
  });
  const int steps = static_cast<int>(std::lround(tau_end / dtau));
  for (int k = 0; k < steps; ++k) solver.advance(dtau);
  return solver.state();
}

double difference(const structured_field<state>& a, const structured_field<state>& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

template <class TimeScheme>
double observed_time_order(double dtau, int subiterations) {
  const double tau = 0.4;
  const auto q1 = entropy_wave<TimeScheme>(dtau, tau, subiterations);
  const auto q2 = entropy_wave<TimeScheme>(dtau / 2, tau, subiterations);
  const auto q3 = entropy_wave<TimeScheme>(dtau / 4, tau, subiterations);
  const double d12 = difference(q1, q2), d23 = difference(q2, q3);
  std::printf("successive differences %.4e, %.4e -> observed order %.3f\n", d12, d23, std::log2(d12 / d23));
  return std::log2(d12 / d23);
}

TEST(temporal_order, euler_implicit_is_first_order_on_a_deforming_grid) {
  EXPECT_GE(observed_time_order<adi::euler_implicit>(0.005, 1), 0.9);
}

TEST(temporal_order, three_level_backward_scheme_with_subiterations_is_second_order) {
  EXPECT_GE(observed_time_order<adi::bdf2>(0.02, 30), 1.8);
}

}  // namespace
