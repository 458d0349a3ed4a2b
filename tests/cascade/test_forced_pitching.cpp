// Forced pitching of a group of blades at an interblade phase angle: freestream on the moving
// group, and the same loads on 2 and 4 grids at σ = 180° (blade k of the larger group moves
// like blade k mod 2 of the smaller one).
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <vector>

#include <tdflutter/tdflutter.hpp>
#include <tdflutter/cascade/passage_motion.hpp>

namespace {

using namespace tdflutter;
using state = conserved<2>;
using motion_type = cascade::passage_motion<cascade::harmonic_pitch>;
using group = cascade::passage_group<flux::euler<2>, adi::beam_warming<>, motion_type>;
constexpr double degree = std::numbers::pi / 180.0;

struct pitching_run {
  cascade::cascade_case c = cascade::flat_plate_case();
  cascade::passage_grid passage;
  state inflow;
  motion::pitch_about rigid;
  double omega = 0.0;
};

pitching_run make_run(double reduced_frequency) {
  pitching_run r;
  r.c.grid.ni = 101;
  r.c.grid.nj = 14;
  const auto g = grid::make_c_grid(r.c.section, r.c.grid);
  r.passage = cascade::make_passage_grid(g, r.c.grid.gap);
  const ideal_gas gas{1.4};
  r.inflow = to_conserved(inlet_state(r.c.inlet_mach, r.c.inlet_angle_deg * degree, gas), gas);
  r.rigid = {motion::elastic_axis(0.3, r.c.grid.stagger_deg * degree)};
  r.omega = 2.0 * reduced_frequency * r.c.inlet_mach;  // k_b = ωb/V₁ → ω in τ units
  return r;
}

group make_group(const pitching_run& r, int grids, double sigma_deg, double amplitude_deg, bool solid) {
  const auto pitch = [&](int k) {
    return cascade::harmonic_pitch{amplitude_deg * degree, r.omega, cascade::blade_phase(k, sigma_deg * degree)};
  };
  return group(r.passage, grids, flux::euler<2>{ideal_gas{1.4}}, r.inflow, {}, solid, [&](int k) {
    return motion_type(r.passage, r.rigid, pitch(k), pitch((k + grids - 1) % grids), pitch((k + 1) % grids));
  });
}

double moment(const group& g, int k, const pitching_run& r) {
  const auto& s = g.passage(k);
  return cascade::integrate_loads(s.grid(), g.layout(), [&](int i, int j) { return s.pressure(i, j); }, 1.0 / 1.4,
                                  r.c.inlet_mach, r.c.inlet_angle_deg * degree, r.rigid.elastic_axis)
      .cm;
}

TEST(forced_pitching, a_uniform_flow_stays_uniform_on_a_pitching_group) {
  const auto r = make_run(1.0);
  auto g = make_group(r, 2, 180.0, 2.0, /*solid=*/false);
  g.initialize(r.inflow);
  const double dtau = 2.0 * std::numbers::pi / r.omega / 40.0;
  double worst = 0.0;
  for (int n = 0; n < 60; ++n) {
    g.advance(dtau);
    for (int k = 0; k < 2; ++k)
      for (const auto& q : g.passage(k).state()) worst = std::max(worst, (q - r.inflow).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(forced_pitching, sigma_180_gives_the_same_loads_on_two_and_four_grids) {
  const auto r = make_run(1.0);
  auto two = make_group(r, 2, 180.0, 1.0, true);
  auto four = make_group(r, 4, 180.0, 1.0, true);
  two.initialize(r.inflow);
  four.initialize(r.inflow);
  const double dtau = 2.0 * std::numbers::pi / r.omega / 40.0;
  double worst = 0.0, largest = 0.0;
  for (int n = 0; n < 80; ++n) {  // two cycles from a uniform start
    two.advance(dtau);
    four.advance(dtau);
    for (int k = 0; k < 4; ++k) {
      worst = std::max(worst, std::abs(moment(four, k, r) - moment(two, k % 2, r)));
      largest = std::max(largest, std::abs(moment(two, k % 2, r)));
    }
  }
  std::printf("sigma = 180 deg: max |cm(4 grids) - cm(2 grids)| = %.3g (cm up to %.3g)\n", worst, largest);
  EXPECT_LE(worst, 1e-8);
  EXPECT_GT(largest, 1e-4) << "the blades are loaded";
}

}  // namespace
