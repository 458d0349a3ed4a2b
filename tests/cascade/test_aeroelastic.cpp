// Typical sections coupled to a pitching passage group: the structure alone when the loads are
// off, the σ phase relation between blades, and the flat plate's damping changing sign between
// V* = 0.6 and 1.0 (paper fig. 7) on a reduced grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <tdflutter/analysis/flutter.hpp>
#include <tdflutter/analysis/response.hpp>
#include <tdflutter/cascade/aeroelastic_cascade.hpp>

namespace {

using namespace tdflutter;

cascade::cascade_case small_flat_plate() {
  auto c = cascade::flat_plate_case();
  c.grid.ni = 101;
  c.grid.nj = 14;
  return c;
}

struct run_result {
  std::vector<std::vector<double>> alpha;  // per blade, one value per free step
  double dtau = 0.0, pitch_frequency = 0.0;
};

run_result respond(const cascade::aeroelastic_settings& s, int free_steps) {
  const auto c = small_flat_plate();
  cascade::aeroelastic_cascade<> a(c, s);
  a.initialize(a.forcing().steady_flow(5000, 8.0));
  a.run_forced([](const auto&) {});
  run_result r;
  r.alpha.resize(static_cast<std::size_t>(a.size()));
  for (int n = 0; n < free_steps; ++n) {
    a.step();
    for (int k = 0; k < a.size(); ++k) r.alpha[static_cast<std::size_t>(k)].push_back(a.alpha(k));
  }
  r.dtau = a.dtau();
  r.pitch_frequency = a.pitch_frequency();
  return r;
}

analysis::response_point damping(double v_star, int steps_per_cycle, int free_cycles, double sigma_deg = 180.0) {
  cascade::aeroelastic_settings s;
  s.section.reduced_speed = v_star;
  s.steps_per_cycle = steps_per_cycle;
  s.sigma_deg = sigma_deg;
  const auto r = respond(s, free_cycles * steps_per_cycle);
  // Skip the first free cycle (the flow's transient after release).
  const std::span<const double> window(r.alpha[0].data() + steps_per_cycle, r.alpha[0].size() - steps_per_cycle);
  const auto fit = analysis::fit_damped_sinusoid(window, r.dtau);
  return {v_star, fit.damping_ratio, fit.frequency / r.pitch_frequency};
}

}  // namespace

TEST(aeroelastic, with_the_loads_off_the_coupled_code_is_the_structure_alone) {
  cascade::aeroelastic_settings s;
  s.section.reduced_speed = 0.8;
  s.steps_per_cycle = 40;
  s.forced_cycles = 1;
  s.sigma_deg = 90.0;  // four blades, all at different phases at release
  s.aerodynamic_loads = false;
  const auto c = small_flat_plate();
  cascade::aeroelastic_cascade<> a(c, s);
  a.initialize(a.forcing().steady_flow(5000, 8.0));
  a.run_forced([](const auto&) {});
  ASSERT_TRUE(a.released());
  ASSERT_EQ(a.size(), 4);
  // The same structure integrated alone from the forced law's α, α' at release.
  const structure::pitch_section alone(a.settings().section);
  const structure::newmark<>::stepper<1> st(alone.mass(), alone.damping(), alone.stiffness(), a.dtau());
  const double omega_f = a.forcing().omega(), tau_r = a.release_tau();
  std::vector<structure::motion_state<1>> reference;
  for (int k = 0; k < 4; ++k) {
    const auto p = a.forcing().pitch(k);
    reference.push_back(st.start(Eigen::Matrix<double, 1, 1>::Constant(p(tau_r)),
                                 Eigen::Matrix<double, 1, 1>::Constant(p.amplitude * omega_f * std::cos(omega_f * tau_r + p.phase)),
                                 Eigen::Matrix<double, 1, 1>::Zero()));
  }
  const double theta = 2.0 * std::atan(a.pitch_frequency() * a.dtau() / 2.0);  // the scheme's phase per step
  double worst_exact = 0.0;
  for (int n = 1; n <= 60; ++n) {
    a.step();
    for (int k = 0; k < 4; ++k) {
      st.step(reference[static_cast<std::size_t>(k)], Eigen::Matrix<double, 1, 1>::Zero());
      EXPECT_EQ(a.alpha(k), reference[static_cast<std::size_t>(k)].x[0]) << "blade " << k << ", step " << n;
      // The discrete solution of the free oscillation in closed form.
      const auto p = a.forcing().pitch(k);
      const double x0 = p(tau_r), v0 = p.amplitude * omega_f * std::cos(omega_f * tau_r + p.phase);
      const double wd = theta / a.dtau();
      const double b = v0 * a.dtau() / (2.0 * std::tan(theta / 2.0));  // the scheme's v₀ → sine amplitude
      worst_exact = std::max(worst_exact, std::abs(a.alpha(k) - (x0 * std::cos(wd * n * a.dtau()) + b * std::sin(wd * n * a.dtau()))));
    }
  }
  EXPECT_LE(worst_exact, 1e-12);
  // And the blade's wall is the rigidly rotated airfoil at the structure's α.
  const auto& g = a.group().passage(1).grid();
  const auto& mean = a.forcing().passage().grid;
  const int i = a.group().layout().leading_edge;
  const Eigen::Vector2d r0(mean.x()(i, 0), mean.y()(i, 0));
  const Eigen::Vector2d moved = r0 + a.forcing().rigid().displacement(r0, a.alpha(1));
  EXPECT_NEAR(g.x()(i, 0), moved[0], 1e-13);
  EXPECT_NEAR(g.y()(i, 0), moved[1], 1e-13);
}

TEST(aeroelastic, at_sigma_180_the_second_blade_is_the_first_shifted_by_half_a_turn_and_four_grids_repeat_two) {
  cascade::aeroelastic_settings s;
  s.section.reduced_speed = 1.0;
  s.steps_per_cycle = 60;
  s.forced_cycles = 2;
  const auto two = respond(s, 3 * 60);
  s.grids = 4;
  const auto four = respond(s, 3 * 60);
  double antisymmetry = 0.0, amplitude = 0.0, repeat = 0.0;
  for (std::size_t n = 0; n < two.alpha[0].size(); ++n) {
    antisymmetry = std::max(antisymmetry, std::abs(two.alpha[1][n] + two.alpha[0][n]));
    amplitude = std::max(amplitude, std::abs(two.alpha[0][n]));
    for (std::size_t k = 0; k < 4; ++k) repeat = std::max(repeat, std::abs(four.alpha[k][n] - two.alpha[k % 2][n]));
  }
  std::printf("sigma = 180: max|alpha_1 + alpha_0| = %.3g of amplitude %.3g; 4 grids vs 2: %.3g\n", antisymmetry, amplitude, repeat);
  // α → −α is a symmetry of the linearized flat-plate problem, broken only at O(α₁²).
  EXPECT_LE(antisymmetry, 2e-3 * amplitude);
  EXPECT_GT(amplitude, 0.5 * std::numbers::pi / 180.0);
  EXPECT_LE(repeat, 1e-12);
}

// Recorded on the paper's 199 x 22 grid at 400 steps per cycle (README, "Aeroelastic"): the
// linear interpolation between V* = 0.6 and 1.0 gives V*_F = 0.8075 (elliptic grid; 0.8102 on
// the algebraic one).
TEST(aeroelastic, flat_plate_damping_changes_sign_between_v_0_6_and_1_0) {
  const auto low = damping(0.6, 100, 6), high = damping(1.0, 100, 6);
  const auto f = analysis::interpolate_flutter(low, high);
  std::printf("101 x 14, 100 steps/cycle: zeta(0.6) = %.4g, zeta(1.0) = %.4g, V*_F = %.4f, omega/omega_a = %.4f, k_b = %.4f\n",
              low.damping_ratio, high.damping_ratio, f.reduced_speed, f.frequency_ratio, f.reduced_frequency);
  EXPECT_GT(low.damping_ratio, 0.0) << "V* = 0.6 converges (paper fig. 7a)";
  EXPECT_LT(high.damping_ratio, 0.0) << "V* = 1.0 diverges";
  EXPECT_NEAR(f.reduced_speed, 0.8075, 0.15 * 0.8075);
  EXPECT_NEAR(low.frequency_ratio, 1.0, 0.01);
}

// Paper fig. 8: at V* = 1.0 the flat plate is stable at σ = 0°, 90° and 300° (groups of 1, 4 and
// 6 grids) and unstable only at 180°, the critical σ of the frequency domain.
TEST(aeroelastic, at_v_1_only_sigma_180_flutters) {
  for (const double sigma : {0.0, 90.0, 300.0}) {
    const auto r = damping(1.0, 100, 5, sigma);
    std::printf("101 x 14, V* = 1.0, sigma = %5.1f deg (%d grids): zeta = %+.4g, omega/omega_a = %.4f\n", sigma,
                cascade::grids_per_group(sigma, 44), r.damping_ratio, r.frequency_ratio);
    EXPECT_GT(r.damping_ratio, 0.0) << "sigma = " << sigma << " deg is stable at V* = 1.0";
  }
  EXPECT_LT(damping(1.0, 100, 5, 180.0).damping_ratio, 0.0);
}
