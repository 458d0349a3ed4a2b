// Typical sections coupled to a pitching passage group: the structure alone when the loads are
// off, the σ phase relation between blades, and the flat plate's damping changing sign between
// V* = 0.6 and 1.0 (paper fig. 7) on a reduced grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <tdflutter/analysis/flutter.hpp>
#include <tdflutter/analysis/response.hpp>
#include <tdflutter/cascade/aeroelastic_cascade.hpp>
#include <tdflutter/cascade/time_response.hpp>

namespace {

using namespace tdflutter;

/// Values recorded on the reduced grids (this machine: AVX-512, g++ 12 -O3 -march=native). They
/// are held to 1e-6 relative: the same binary reproduces them bit for bit, and compiling the
/// same scheme in another translation unit (a different contraction of multiply-adds into FMAs)
/// moved c_m by at most 2.3e-12 relative, so 1e-6 leaves room for other instruction sets while
/// any change of the numerics (1 % in a dissipation coefficient moves these by ~1e-3) fails.
/// Recorded again 2026-12-21 when the time metrics took each face's mean velocity (ζ moved by
/// ≈ 3e-6, V*_F 0.8295 → 0.8280 on this coarse grid).
void expect_recorded(double value, double recorded, const char* what) {
  EXPECT_NEAR(value, recorded, 1e-6 * std::abs(recorded)) << what;
}

cascade::cascade_case small_flat_plate() {
  auto c = cascade::flat_plate_case();
  c.grid.ni = 101;
  c.grid.nj = 14;
  c.grid.wall_spacing = 0.04;  // the spacing the recorded values were taken with (not nj-scaled)
  c.wall = bc::wall_closure::zeroth_order;  // and the wall closure (the default is normal_momentum)
  return c;
}

struct run_result {
  std::vector<std::vector<double>> alpha;  // per blade, one value per free step
  double dtau = 0.0, pitch_frequency = 0.0;
};

run_result respond(const cascade::aeroelastic_settings& s, int free_steps) {
  const auto c = small_flat_plate();
  cascade::aeroelastic_cascade<> a(c, s);
  a.initialize(a.forcing().flow().steady(5000, 8.0).state);
  a.run_forced();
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
  a.initialize(a.forcing().flow().steady(5000, 8.0).state);
  a.run_forced();
  ASSERT_TRUE(a.released());
  ASSERT_EQ(a.size(), 4);
  // The same structure integrated alone from the forced law's α, α' at release.
  const structure::pitch_section alone(a.settings().section);
  const structure::newmark<>::stepper<1> st(alone.mass(), alone.damping(), alone.stiffness(), a.dtau());
  const double omega_f = a.forcing().omega(), tau_r = a.release_tau();
  std::vector<structure::motion_state<1>> reference;
  for (int k = 0; k < 4; ++k) {
    const auto p = a.forcing().pose(k);
    reference.push_back(st.start(Eigen::Matrix<double, 1, 1>::Constant(p(tau_r).pitch),
                                 Eigen::Matrix<double, 1, 1>::Constant(p.pitch_amplitude * omega_f * std::cos(omega_f * tau_r + p.phase)),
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
      const auto p = a.forcing().pose(k);
      const double x0 = p(tau_r).pitch, v0 = p.pitch_amplitude * omega_f * std::cos(omega_f * tau_r + p.phase);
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
  const Eigen::Vector2d moved = r0 + a.forcing().blade().pitch.displacement(r0, a.alpha(1));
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

// Paper fig. 7 on the reduced grid: V* = 0.6 converges, V* = 1.0 diverges, and the paper's
// linear interpolation between them.
TEST(aeroelastic, flat_plate_damping_changes_sign_between_v_0_6_and_1_0) {
  const auto low = damping(0.6, 100, 6), high = damping(1.0, 100, 6);
  const auto f = analysis::interpolate_flutter(low, high);
  std::printf("101 x 14, 100 steps/cycle: zeta(0.6) = %.12g, zeta(1.0) = %.12g, V*_F = %.12g, omega/omega_a = %.12g, k_b = %.4f\n",
              low.damping_ratio, high.damping_ratio, f.reduced_speed, f.frequency_ratio, f.reduced_frequency);
  expect_recorded(low.damping_ratio, 5.70888860588e-4, "zeta at V* = 0.6 (converges, paper fig. 7a)");
  expect_recorded(high.damping_ratio, -4.30574494328e-4, "zeta at V* = 1.0 (diverges)");
  expect_recorded(f.reduced_speed, 0.828021867315, "V*_F by the paper's linear interpolation");
  expect_recorded(f.frequency_ratio, 1.00018333644, "omega/omega_alpha at flutter");
}

// Paper fig. 8: at V* = 1.0 the flat plate is stable at σ = 0°, 90° and 300° (groups of 1, 4 and
// 6 grids) and unstable only at 180°, the critical σ of the frequency domain.
TEST(aeroelastic, at_v_1_only_sigma_180_flutters) {
  for (const auto& [sigma, recorded] : {std::pair{0.0, 2.46350940227e-3}, {90.0, 1.02443383200e-3}, {300.0, 1.74361479376e-3},
                                        {180.0, -4.30561129202e-4}}) {
    const auto r = damping(1.0, 100, 5, sigma);
    std::printf("101 x 14, V* = 1.0, sigma = %5.1f deg (%d grids): zeta = %+.12g, omega/omega_a = %.4f\n", sigma,
                cascade::grids_per_group(sigma, 44), r.damping_ratio, r.frequency_ratio);
    EXPECT_EQ(r.damping_ratio > 0.0, sigma != 180.0) << "at V* = 1.0 only sigma = 180 deg flutters (sigma = " << sigma << ")";
    expect_recorded(r.damping_ratio, recorded, "zeta");
  }
}

namespace {

/// Two degrees of freedom whose plunge is held: the pitch row is pitch_section's (the same
/// arithmetic), the plunge row has no load, so h stays exactly 0 while the pose, the 2-DOF
/// Newmark step and the section loads (lift included) all carry the plunge coordinate.
struct held_plunge_section {
  static constexpr int dofs = 2;
  using matrix = Eigen::Matrix2d;
  using vector = Eigen::Vector2d;
  structure::pitch_section pitch;
  double* largest_lift;  ///< what the loads brought in, for the test
  explicit held_plunge_section(const structure::section_parameters& p, double* lift = nullptr) : pitch(p), largest_lift(lift) {}
  [[nodiscard]] matrix mass() const { return vector(0.25, pitch.mass()(0, 0)).asDiagonal(); }
  [[nodiscard]] matrix damping() const { return vector(0.0, pitch.damping()(0, 0)).asDiagonal(); }
  [[nodiscard]] matrix stiffness() const { return vector(1.0, pitch.stiffness()(0, 0)).asDiagonal(); }
  [[nodiscard]] vector forces(const section_load& l) const {
    if (largest_lift != nullptr) *largest_lift = std::max(*largest_lift, std::abs(l.lift));
    return {0.0, pitch.forces(l)[0]};
  }
  [[nodiscard]] static rigid_pose pose(const vector& x) { return {x[1], x[0]}; }
  [[nodiscard]] static vector coordinates(const rigid_pose& p) { return {p.plunge, p.pitch}; }
};

cascade::aeroelastic_settings short_response(double v_star) {
  cascade::aeroelastic_settings s;
  s.section.reduced_speed = v_star;
  s.steps_per_cycle = 60;
  s.forced_cycles = 1;
  return s;
}

}  // namespace

TEST(aeroelastic, a_plunge_held_at_zero_carries_through_pose_and_loads_and_leaves_pitch_bit_identical) {
  const cascade::cascade_flow flow(small_flat_plate());
  const auto steady = flow.steady(5000, 8.0).state;
  const auto s = short_response(0.9);
  const auto pitch_only = cascade::run_time_response(flow, s, 3, steady);
  double largest_lift = 0.0;
  cascade::aeroelastic_cascade<held_plunge_section> two(flow, s, held_plunge_section(s.section, &largest_lift));
  two.initialize(steady);
  const auto with_plunge = cascade::run_time_response(two, 3);
  ASSERT_EQ(with_plunge.dofs, 2);
  ASSERT_EQ(with_plunge.alpha[0].size(), pitch_only.alpha[0].size());
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(with_plunge.alpha[k], pitch_only.alpha[k]) << "blade " << k;
    EXPECT_EQ(with_plunge.moment[k], pitch_only.moment[k]) << "blade " << k;
    for (const double h : with_plunge.plunge[k]) ASSERT_EQ(h, 0.0);
  }
  const double lift = *std::max_element(with_plunge.lift[0].begin(), with_plunge.lift[0].end());
  std::printf("plunge held: alpha and c_m bit-identical to the pitch section; c_l up to %.4g reached the structure (%.4g)\n",
              lift, largest_lift);
  EXPECT_GT(lift, 1e-3) << "the lift is measured on the pitching blades";
  EXPECT_GT(largest_lift, 0.5 * lift) << "and handed to the structure's generalized forces";
}

TEST(aeroelastic, a_coupled_response_runs_with_bdf2_and_sub_iterations) {
  const cascade::cascade_flow flow(small_flat_plate());
  const auto steady = flow.steady(5000, 8.0).state;
  auto s = short_response(1.0);
  s.numerics.subiterations = 3;
  const auto euler = cascade::run_time_response<cascade::paper_flow>(flow, s, 4, steady);
  const auto bdf2 = cascade::run_time_response<cascade::bdf2_flow>(flow, s, 4, steady);
  std::printf("V* = 1.0, 101 x 14, 60 steps per cycle: zeta = %+.12e (Euler implicit), %+.12e (BDF2, 3 sub-iterations); "
              "omega/omega_alpha %.5f, %.5f\n", euler.fit[0].damping_ratio, bdf2.fit[0].damping_ratio,
              euler.fit[0].frequency / euler.pitch_frequency, bdf2.fit[0].frequency / bdf2.pitch_frequency);
  ASSERT_FALSE(bdf2.diverged);
  expect_recorded(euler.fit[0].damping_ratio, -4.844915139436e-04, "zeta, Euler implicit");
  expect_recorded(bdf2.fit[0].damping_ratio, -5.852146798076e-04, "zeta, BDF2 with 3 sub-iterations");
}

// Bending–torsion with the loads off: every blade's (h/b, α) is the 2-DOF section integrated
// alone from the forced law's pose and rate at release, bit for bit, and the grid follows.
TEST(aeroelastic, pitch_plunge_with_the_loads_off_is_the_two_dof_structure_alone) {
  cascade::aeroelastic_settings s;
  s.section.reduced_speed = 0.8;
  s.steps_per_cycle = 40;
  s.forced_cycles = 1;
  s.sigma_deg = 180.0;
  s.plunge_amplitude = 0.02;
  s.plunge_phase_deg = 60.0;
  s.aerodynamic_loads = false;
  const cascade::cascade_flow flow(small_flat_plate());
  s.section.mach = flow.cascade().inlet_mach;
  const structure::pitch_plunge_section section(s.section, 0.2, 0.6, 0.01);
  cascade::aeroelastic_cascade<structure::pitch_plunge_section> a(flow, s, section);
  a.initialize(flow.steady(5000, 8.0).state);
  a.run_forced();
  const structure::newmark<>::stepper<2> st(section.mass(), section.damping(), section.stiffness(), a.dtau());
  const double tau_r = a.release_tau();
  std::vector<structure::motion_state<2>> reference;
  for (int k = 0; k < a.size(); ++k) {
    const auto p = a.forcing().pose(k);
    reference.push_back(st.start(structure::pitch_plunge_section::coordinates(p(tau_r)),
                                 structure::pitch_plunge_section::coordinates(p.rate(tau_r)), Eigen::Vector2d::Zero()));
  }
  double largest_plunge = 0.0;
  for (int n = 1; n <= 60; ++n) {
    a.step();
    for (int k = 0; k < a.size(); ++k) {
      auto& r = reference[static_cast<std::size_t>(k)];
      st.step(r, Eigen::Vector2d::Zero());
      ASSERT_EQ(a.pose(k).plunge, r.x[0]) << "blade " << k << ", step " << n;
      ASSERT_EQ(a.pose(k).pitch, r.x[1]) << "blade " << k << ", step " << n;
      largest_plunge = std::max(largest_plunge, std::abs(r.x[0]));
    }
  }
  EXPECT_GT(largest_plunge, 0.01);  // the plunge moved
  // The wall is the airfoil rotated about the elastic axis and moved by h/2 chords along −n.
  const auto& g = a.group().passage(1).grid();
  const auto& mean = a.forcing().passage().grid;
  const int i = a.group().layout().leading_edge;
  const Eigen::Vector2d r0(mean.x()(i, 0), mean.y()(i, 0));
  const double theta = flow.cascade().grid.stagger_deg * std::numbers::pi / 180.0;
  const Eigen::Vector2d down(std::sin(theta), -std::cos(theta));  // −n (docs/conventions.md)
  EXPECT_LT((a.forcing().blade().down - down).norm(), 1e-15);
  const Eigen::Vector2d moved = r0 + a.forcing().blade().pitch.displacement(r0, a.pose(1).pitch) + 0.5 * a.pose(1).plunge * down;
  EXPECT_NEAR(g.x()(i, 0), moved[0], 1e-13);
  EXPECT_NEAR(g.y()(i, 0), moved[1], 1e-13);
}

namespace {

// Two blades free at σ = 180° beside a small σ = 0 motion of almost the same frequency and
// another damping (what a loaded row's steady moment starts at release): each blade's own fit
// mixes the two and is biased, with opposite signs on the two blades; the tuned wave
// (1/N) Σ_k cos(kσ) α_k holds the σ = 180° mode alone and gives its damping exactly.
TEST(time_response, the_tuned_wave_separates_the_mode_from_a_beating_sigma_0_motion) {
  const double dtau = 0.01, w180 = 1.0, w0 = 0.9995, z180 = 2e-5, z0 = 4e-4;
  std::vector<std::vector<double>> alpha(2);
  for (int n = 0; n < 20000; ++n) {
    const double t = n * dtau;
    const double mode = 1.0 * std::exp(-z180 * w180 * t) * std::sin(w180 * t);
    const double common = 0.03 + 0.03 * std::exp(-z0 * w0 * t) * std::sin(w0 * t + 0.4);
    alpha[0].push_back(mode + common);   // blade 0
    alpha[1].push_back(-mode + common);  // blade 1 lags by 180°
  }
  const auto wave = cascade::detail::tuned_wave(alpha, 0, 180.0);
  const auto fit = analysis::fit_damped_sinusoid(wave, dtau);
  const auto blade0 = analysis::fit_damped_sinusoid(alpha[0], dtau), blade1 = analysis::fit_damped_sinusoid(alpha[1], dtau);
  std::printf("zeta: tuned wave %.4e, blade 0 %.4e, blade 1 %.4e (exact %.1e)\n", fit.damping_ratio, blade0.damping_ratio,
              blade1.damping_ratio, z180);
  EXPECT_NEAR(fit.damping_ratio, z180, 1e-8);
  EXPECT_NEAR(fit.frequency, w180 * std::sqrt(1.0 - z180 * z180), 1e-7);
  EXPECT_GT(std::abs(blade0.damping_ratio - z180), 1e-6) << "a blade's own fit is biased by the beating";
  const auto at_zero = cascade::detail::tuned_wave(alpha, 0, 0.0);  // σ = 0: the common motion and its mean
  EXPECT_NEAR(analysis::fit_damped_sinusoid(at_zero, dtau).mean, 0.03, 1e-3);
}

}  // namespace
