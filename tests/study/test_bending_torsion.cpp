// Bending–torsion on the reduced flat plate: forced plunge against an identity that needs no
// outside reference (pitch about a = pitch about b plus a plunge 2(b − a)α per semichord), the
// aerodynamic matrix from group runs against influence runs in both motions, and the p-k method
// on the Euler aerodynamics recovering the frequency domain's pitch-only flutter point.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include <tdflutter/analysis/pk_flutter.hpp>
#include <tdflutter/cascade/aerodynamic_matrix.hpp>
#include <tdflutter/cascade/influence_run.hpp>
#include <tdflutter/study/instances.hpp>
#include <tdflutter/study/bending_torsion.hpp>
#include <tdflutter/study/steady.hpp>
#include <tdflutter/study/time_domain.hpp>

#include "reduced_plate.hpp"

namespace {

using namespace tdflutter;
using complex = std::complex<double>;

struct reduced_plate {
  study::analysis_case c = tdflutter_tests::reduced_flat_plate_case();
  study::observer_base quiet;
  study::steady_result steady = study::steady_flow(c, quiet);
  /// The plate's blades in bending–torsion (x_α = 0.2), 50 steps per cycle in both domains.
  study::analysis_case bending(double frequency_ratio, int free_cycles) const {
    auto b = c;
    b.structure.model = study::structure_model::pitch_plunge;
    b.structure.static_unbalance = 0.2;
    b.structure.frequency_ratio = frequency_ratio;
    b.frequency_domain.steps_per_cycle = 50;
    b.unsteady.steps_per_cycle = 50;
    b.unsteady.free_cycles = free_cycles;
    return b;
  }
  cascade::forced_settings forced(double amplitude_deg) const {
    auto s = c.forced();
    s.steps_per_cycle = 40;
    s.amplitude_deg = amplitude_deg;
    return s;
  }
};
reduced_plate& plate() { return tdflutter_tests::shared<reduced_plate>(); }

// Pitch α₁ about x_a/c = a, against pitch α₁ about b with a plunge ξ₁ = 2(b − a)α₁ in phase
// (docs/conventions.md: z = −α(x − x_ea) − ξ/2). The lift normal to the mean chord is the same;
// the nose-up moment moves with the axis: c_m,a = c_m,b − (b − a)c_n.
TEST(forced_plunge, pitch_about_one_axis_is_pitch_about_another_plus_a_plunge) {
  auto& r = plate();
  const double a = 0.3, b = 0.5, alpha_deg = 0.5, alpha = alpha_deg * std::numbers::pi / 180.0;
  for (const double sigma : {0.0, 180.0})
    for (const double kb : {0.5, 1.0}) {
      auto about_a = r.forced(alpha_deg);
      about_a.elastic_axis = a;
      auto about_b = about_a;
      about_b.elastic_axis = b;
      about_b.plunge_amplitude = 2.0 * (b - a) * alpha;
      const auto pa = cascade::forced_coefficient<cascade::bdf2_flow>(r.steady.flow, about_a, sigma, kb, r.steady.steady.state);
      const auto pb = cascade::forced_coefficient<cascade::bdf2_flow>(r.steady.flow, about_b, sigma, kb, r.steady.steady.state);
      ASSERT_TRUE(pa.periodic && pb.periodic);
      const complex cm_b_about_a = pb.cm - (b - a) * pb.cl;
      const double lift_error = std::abs(pb.cl - pa.cl) / std::abs(pa.cl);
      const double moment_error = std::abs(cm_b_about_a - pa.cm) / std::abs(pa.cm);
      std::printf("sigma = %3.0f, k_b = %.1f: c_n %.5f%+.5fi vs %.5f%+.5fi (%.3f %%), c_m about a %.5f%+.5fi vs "
                  "%.5f%+.5fi (%.3f %%)\n", sigma, kb, pa.cl.real(), pa.cl.imag(), pb.cl.real(), pb.cl.imag(), 100 * lift_error,
                  pa.cm.real(), pa.cm.imag(), cm_b_about_a.real(), cm_b_about_a.imag(), 100 * moment_error);
      EXPECT_LT(lift_error, 0.01) << "sigma " << sigma << ", k_b " << kb;
      EXPECT_LT(moment_error, 0.01) << "sigma " << sigma << ", k_b " << kb;
    }
}

// Both columns by influence coefficients (one run per motion, every σ from it) against the group
// runs at σ = 180° and 90°: the scheme's non-linearity at α₁ = 1° separates them by about a
// percent (README, "Influence coefficients").
TEST(aerodynamic_matrix, influence_runs_in_both_motions_agree_with_group_runs) {
  auto& r = plate();
  const auto s = r.forced(1.0);
  const double h = 1.0 * std::numbers::pi / 180.0;
  const auto window = cascade::mach_wave_window(r.steady.flow.cascade());
  const auto run = [&](bool plunge) {
    return cascade::influence_run<cascade::bdf2_flow>(r.steady.flow, cascade::single_motion(s, plunge, h), 1.0, r.steady.steady.state,
                                                      window, 2);
  };
  const cascade::aerodynamic_influence influence{run(false), run(true)};
  for (const double sigma : {90.0, 180.0}) {
    const auto groups = cascade::aerodynamic_matrix_at<cascade::bdf2_flow>(r.steady.flow, s, sigma, 1.0, r.steady.steady.state, h);
    const auto from_influence = influence.at(sigma);
    const double scale = groups.loads.cwiseAbs().maxCoeff();
    const double worst = (from_influence.loads - groups.loads).cwiseAbs().maxCoeff() / scale;
    std::printf("sigma = %.0f, k_b = 1: max |A(influence) - A(groups)| = %.3f %% of max|A| = %.4f; m_h %.4f%+.4fi vs %.4f%+.4fi\n",
                sigma, 100.0 * worst, scale, from_influence.loads(1, 0).real(), from_influence.loads(1, 0).imag(),
                groups.loads(1, 0).real(), groups.loads(1, 0).imag());
    EXPECT_LT(worst, 0.03) << "sigma " << sigma;
    EXPECT_TRUE(groups.periodic);
  }
}

// The coupled time domain (2-DOF Newmark, c_n and c_m every step, a forced start in the p-k mode)
// and the p-k method on the same aerodynamics find the same V*_F, at a bending mode below and
// above the torsion mode: at ω_h/ω_α = 0.5 the upper (torsion) branch flutters, at 1.2 the lower,
// coupled branch (as on 199 × 22: samples/bending_torsion). 50 steps per cycle in both domains.
// Measured: +0.00 % at 0.5, −0.66 % at 1.2.
TEST(bending_torsion, time_domain_and_pk_agree_on_the_flutter_speed) {
  auto& r = plate();
  auto c = r.bending(0.5, 8);
  const auto matrices = study::aerodynamic_matrices<cascade::bdf2_flow>(c, r.steady, 180.0, {0.3, 0.45, 0.6, 0.8, 1.0, 1.2, 1.4, 1.7, 2.0, 2.5},
                                                                         study::matrix_source::groups, r.quiet);
  const auto table = matrices.table();
  std::printf("leave-one-out interpolation error at k_b 0.45 … 1.4: %.2f %%\n", 100.0 * matrices.interpolation_error(0.45, 1.4));
  for (const double ratio : {0.5, 1.2}) {
    c.structure.frequency_ratio = ratio;
    const auto pk = study::pk_bending_torsion(c, table, study::covered_speeds(c.pitch_plunge(1.0), table));
    ASSERT_NE(pk.first(), nullptr) << "ratio " << ratio;
    EXPECT_EQ(pk.first()->mode, ratio < 1.0 ? 1 : 0) << "the branch that flutters, ratio " << ratio;
    ASSERT_TRUE(pk.unstable_at_start.empty()) << "a branch flutters below the V* the runs cover, ratio " << ratio;
    const auto& f = *pk.first();
    auto t = c;
    t.unsteady.plunge_amplitude = std::abs(f.shape[0]) * c.unsteady.amplitude_deg * std::numbers::pi / 180.0;
    t.unsteady.plunge_phase_deg = std::arg(f.shape[0]) * 180.0 / std::numbers::pi;
    t.unsteady.forced_reduced_frequency = f.reduced_frequency;
    t.validate();
    const auto td = study::time_domain<cascade::bdf2_flow>(t, r.steady, r.quiet, {0.92 * f.reduced_speed, 1.08 * f.reduced_speed},
                                                           f.reduced_speed);
    ASSERT_TRUE(td.searched.has_value()) << "ratio " << ratio;
    ASSERT_FALSE(td.responses.front().modes.empty());
    const double v = td.searched->reduced_speed;
    std::printf("omega_h/omega_alpha = %.1f: p-k V*_F = %.4f (branch %d, omega/omega_alpha %.4f), time domain %.4f (%+.2f %%, "
                "omega/omega_alpha %.4f), %zu responses\n", ratio, f.reduced_speed, f.mode, f.frequency_ratio, v,
                100.0 * (v / f.reduced_speed - 1.0), td.searched->frequency_ratio, td.responses.size());
    EXPECT_NEAR(v, f.reduced_speed, 0.02 * f.reduced_speed) << "ratio " << ratio;
    EXPECT_NEAR(td.searched->frequency_ratio, f.frequency_ratio, 0.01 * f.frequency_ratio) << "ratio " << ratio;
  }
}

// A plunge-only forced start excites both coupled modes; the matrix pencil on one response's
// (α, h/b) separates them, and each has the p-k mode's frequency (1 %). The damping of the mode
// the start excites (the bending mode) is the p-k's within 10 %; the weakly excited torsion mode
// is damped too, but measured 4.77e-4 against the p-k's 3.43e-4 (+39 %, the table refined to
// 0.1 in k_b changes the p-k by 1 %): away from neutral damping the two are not held to agree
// (the p-k is exact only at ζ = 0, which the flutter-speed test checks; README).
TEST(bending_torsion, a_plunge_start_shows_both_coupled_modes_as_the_pk_predicts) {
  auto& r = plate();
  auto c = r.bending(0.6, 12);
  c.unsteady.amplitude_deg = 0.0;
  c.unsteady.plunge_amplitude = 0.02;
  c.validate();
  const double v_star = 0.9;
  // k_b every 0.1 around both modes' (0.64 and 1.32 at this V*): the torsion mode's damping is a
  // small difference of Im{m_α} near its zero, sensitive to the interpolation.
  const auto table = study::aerodynamic_matrices<cascade::bdf2_flow>(c, r.steady, 180.0,
                                                                      {0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.7},
                                                                      study::matrix_source::groups, r.quiet)
                         .table();
  const auto pk = analysis::pk_modes(c.pitch_plunge(v_star), [&](double kb) { return table(kb); });
  const auto response = study::response<cascade::bdf2_flow>(c, r.steady, v_star, 2, r.quiet);
  ASSERT_FALSE(response.diverged);
  ASSERT_EQ(response.modes.size(), 2u) << "both coupled modes";
  for (const auto& m : pk) {
    const auto* nearest = &response.modes.front();
    for (const auto& x : response.modes)
      if (std::abs(x.frequency / response.pitch_frequency - m.frequency_ratio) <
          std::abs(nearest->frequency / response.pitch_frequency - m.frequency_ratio))
        nearest = &x;
    const double w = nearest->frequency / response.pitch_frequency;
    std::printf("V* = %.2f: p-k mode omega/omega_alpha = %.4f, zeta = %+.4e; time domain %.4f, %+.4e\n", v_star, m.frequency_ratio,
                m.damping_ratio, w, nearest->damping_ratio);
    EXPECT_NEAR(w, m.frequency_ratio, 0.01 * m.frequency_ratio);
    EXPECT_GT(nearest->damping_ratio, 0.0);
    if (&m == &pk.front()) {
      EXPECT_NEAR(nearest->damping_ratio, m.damping_ratio, 0.1 * std::abs(m.damping_ratio)) << "bending mode";
    }
  }
}

}  // namespace
