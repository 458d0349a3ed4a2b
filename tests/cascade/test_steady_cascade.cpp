// Steady cascade flow on stacked C-grid groups: freestream through the interfaces, flat plate
// at zero and small incidence (linear theory), multi-passage equivalence and sweep order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <tdflutter/cascade/passage_group.hpp>
#include <tdflutter/cascade/paper_cases.hpp>
#include <tdflutter/tdflutter.hpp>

namespace {

using namespace tdflutter;
using state = conserved<2>;
using group = cascade::passage_group<>;
constexpr double degree = std::numbers::pi / 180.0;

struct setup {
  cascade::passage_grid passage;
  state inflow;
};

setup make_setup(cascade::cascade_case c, double incidence_change_deg = 0.0, bool elliptic = false) {
  const ideal_gas gas{1.4};
  c.grid.elliptic = elliptic;
  const auto grid = grid::make_c_grid(c.section, c.grid);
  return {cascade::make_passage_grid(grid, c.grid.gap),
          to_conserved(inlet_state(c.inlet_mach, (c.inlet_angle_deg + incidence_change_deg) * degree, gas), gas)};
}

/// Cp = 2(p − p₁)/(ρ₁V₁²) on the airfoil nodes of passage k, with the chordwise position s ∈ [0, 1].
struct surface_cp {
  std::vector<double> s, cp;
  std::vector<bool> lower;
};
surface_cp wall_cp(const group& g, int k, double mach, double stagger_deg) {
  surface_cp r;
  const auto& p = g.passage(k);
  const auto& l = g.layout();
  const double c = std::cos(stagger_deg * degree), sn = std::sin(stagger_deg * degree);
  for (int i = l.trailing_edge_lower; i <= l.trailing_edge_upper; ++i) {
    r.s.push_back(p.grid().x()(i, 0) * c + p.grid().y()(i, 0) * sn);
    r.cp.push_back(2.0 * (p.pressure(i, 0) - 1.0 / 1.4) / (mach * mach));
    r.lower.push_back(i < l.leading_edge);
  }
  return r;
}

double max_difference(const group& a, int ka, const group& b, int kb) {
  double worst = 0.0;
  const auto& qa = a.passage(ka).state();
  const auto& qb = b.passage(kb).state();
  for (std::size_t n = 0; n < qa.size(); ++n) worst = std::max(worst, (qa[n] - qb[n]).cwiseAbs().maxCoeff());
  return worst;
}

/// Every steady check runs on the algebraic grid and on its elliptic smoothing.
class steady_cascade : public ::testing::TestWithParam<bool> {
 protected:
  [[nodiscard]] static bool elliptic() { return GetParam(); }
  [[nodiscard]] static const char* grid_name() { return GetParam() ? "elliptic" : "algebraic"; }
};

TEST_P(steady_cascade, uniform_flow_passes_through_interfaces_and_periodicity_unchanged) {
  const auto c = cascade::flat_plate_case();
  const auto s = make_setup(c, 0.0, elliptic());
  for (const int grids : {1, 2, 4}) {
    group g(s.passage, grids, flux::euler<2>{ideal_gas{1.4}}, s.inflow, {}, /*solid_blades=*/false);
    g.initialize(s.inflow);
    double worst = 0.0;
    for (int n = 0; n < 200; ++n) {
      g.iterate();
      for (int k = 0; k < grids; ++k)
        for (const auto& q : g.passage(k).state()) worst = std::max(worst, (q - s.inflow).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, 1e-12) << "NGG = " << grids;
  }
}

TEST_P(steady_cascade, flat_plate_at_zero_incidence_has_no_loading) {
  const auto c = cascade::flat_plate_case();
  const auto s = make_setup(c, 0.0, elliptic());
  group g(s.passage, 1, flux::euler<2>{ideal_gas{1.4}}, s.inflow);
  g.initialize(s.inflow);
  const auto conv = g.converge(20000, 9.0);
  const auto cp = wall_cp(g, 0, c.inlet_mach, c.grid.stagger_deg);
  double worst = 0.0;
  for (std::size_t n = 0; n < cp.s.size(); ++n)
    if (cp.s[n] > 0.03 && cp.s[n] < 0.97) worst = std::max(worst, std::abs(cp.cp[n]));
  std::printf("flat plate, alpha0 = 0, 199 x 22 %s: %.2f orders in %ld iterations, max |Cp| on 3-97 %% chord = %.4f\n",
              grid_name(), conv.orders_dropped(), conv.iterations, worst);
  EXPECT_GE(conv.orders_dropped(), 8.0);
  EXPECT_LE(worst, 0.02);
}

TEST_P(steady_cascade, flat_plate_at_one_degree_matches_ackeret_before_the_neighbours_waves_arrive) {
  const auto c = cascade::flat_plate_case();
  const double alpha = 1.0;
  const auto s = make_setup(c, alpha, elliptic());
  group g(s.passage, 1, flux::euler<2>{ideal_gas{1.4}}, s.inflow);
  g.initialize(s.inflow);
  const auto conv = g.converge(20000, 9.0);
  EXPECT_GE(conv.orders_dropped(), 8.0);
  // Where the neighbours' leading-edge Mach waves (angles β ± μ) reach this blade's surfaces.
  const double beta = (c.inlet_angle_deg + alpha) * degree, mu = std::asin(1.0 / c.inlet_mach);
  const double theta = c.grid.stagger_deg * degree, gap = c.grid.gap;
  const double x_lower = gap / (std::tan(beta + mu) - std::tan(theta));   // from the blade below
  const double x_upper = gap / (std::tan(theta) - std::tan(beta - mu));   // from the blade above
  const double s_lower = x_lower / std::cos(theta), s_upper = x_upper / std::cos(theta);
  // Sample from 10 % chord (past the rounded nose) to 3/4 of the way to the arrival.
  const auto cp = wall_cp(g, 0, c.inlet_mach, c.grid.stagger_deg);
  double sum_l = 0, sum_u = 0;
  int n_l = 0, n_u = 0;
  for (std::size_t n = 0; n < cp.s.size(); ++n) {
    if (cp.lower[n] && cp.s[n] > 0.1 && cp.s[n] < 0.75 * s_lower) { sum_l += cp.cp[n]; ++n_l; }
    if (!cp.lower[n] && cp.s[n] > 0.1 && cp.s[n] < 0.75 * s_upper) { sum_u += cp.cp[n]; ++n_u; }
  }
  const double jump = sum_l / n_l - sum_u / n_u;
  const double ackeret = 4.0 * alpha * degree / std::sqrt(c.inlet_mach * c.inlet_mach - 1.0);
  std::printf("flat plate, 1 deg, %s grid: Cp_lower - Cp_upper = %.5f (Ackeret %.5f, %+.2f %%) over %d + %d nodes "
              "(waves arrive at s = %.2f lower, %.2f upper)\n",
              grid_name(), jump, ackeret, 100 * (jump / ackeret - 1), n_l, n_u, s_lower, s_upper);
  ASSERT_GE(n_l, 5);
  ASSERT_GE(n_u, 5);
  EXPECT_NEAR(jump / ackeret, 1.0, 0.05);
}

TEST_P(steady_cascade, rotor_solution_is_the_same_in_every_passage_of_any_group_and_any_sweep_order) {
  const auto c = cascade::sstf_rotor_case();
  const auto s = make_setup(c, 0.0, elliptic());
  const flux::euler<2> f{ideal_gas{1.4}};
  group one(s.passage, 1, f, s.inflow);
  one.initialize(s.inflow);
  const auto conv = one.converge(20000, 10.0);
  std::printf("rotor section, alpha0 = 8 deg, %s grid: %.2f orders in %ld iterations\n", grid_name(), conv.orders_dropped(),
              conv.iterations);
  EXPECT_GE(conv.orders_dropped(), 10.0);
  for (const int grids : {2, 4}) {
    group many(s.passage, grids, f, s.inflow);
    many.initialize(s.inflow);
    for (long n = 0; n < conv.iterations; ++n) many.iterate();
    for (int k = 0; k < grids; ++k) EXPECT_LE(max_difference(many, k, one, 0), 1e-10) << "NGG = " << grids << ", passage " << k;
  }
  group forward(s.passage, 4, f, s.inflow), backward(s.passage, 4, f, s.inflow);
  backward.set_sweep_order({3, 1, 0, 2});
  forward.initialize(s.inflow);
  backward.initialize(s.inflow);
  for (int n = 0; n < 200; ++n) {
    forward.iterate();
    backward.iterate();
  }
  for (int k = 0; k < 4; ++k) EXPECT_EQ(max_difference(forward, k, backward, k), 0.0) << "passage " << k;
}

INSTANTIATE_TEST_SUITE_P(grids, steady_cascade, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "elliptic" : "algebraic"; });

TEST(passage_group, refuses_a_fan_that_reaches_the_leading_edge_waves_and_subsonic_axial_flow) {
  auto c = cascade::flat_plate_case();
  c.grid.fan_fraction = 0.6;
  const auto s = make_setup(c);
  EXPECT_THROW(group(s.passage, 1, flux::euler<2>{ideal_gas{1.4}}, s.inflow), invalid_input);
  const auto ok = make_setup(cascade::flat_plate_case());
  const state slow = to_conserved(inlet_state(1.05, 28.0 * degree, ideal_gas{1.4}), ideal_gas{1.4});  // axial M 0.93
  EXPECT_THROW(group(ok.passage, 1, flux::euler<2>{ideal_gas{1.4}}, slow), invalid_input);
  EXPECT_THROW(group(ok.passage, 0, flux::euler<2>{ideal_gas{1.4}}, ok.inflow), invalid_input);
  EXPECT_THROW(group(ok.passage, flux::euler<2>{ideal_gas{1.4}}, ok.inflow, {}, true, std::vector<motion::stationary>{}),
               invalid_input);
  EXPECT_EQ(group(ok.passage, flux::euler<2>{ideal_gas{1.4}}, ok.inflow, {}, true, std::vector<motion::stationary>(3)).size(), 3);
}

}  // namespace
