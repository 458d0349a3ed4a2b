// Influence coefficients (cascade/influence.hpp, study/influence_sweep.hpp): the σ sign
// convention on made-up loads, the Mach-wave window, and on the reduced flat plate the
// influence answer against tuned group runs and against a window one passage wider each side.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include <tdflutter/cascade/frequency_domain.hpp>
#include <tdflutter/cascade/influence_run.hpp>
#include <tdflutter/study/frequency_domain.hpp>
#include <tdflutter/study/instances.hpp>

#include "reduced_plate.hpp"

namespace {

using namespace tdflutter;
using complex = std::complex<double>;

// Made-up loads of a window run (blade d's moment and lift when only blade 0 pitches), summed two
// ways: through from_window_loads and at(σ), and by explicit superposition over a tuned row in
// which blade m pitches as e^{imσ} (blade m leads blade 0 by mσ): by translation, blade m's
// motion loads blade 0 as blade 0's loads blade −m.
TEST(influence, sigma_sign_convention_matches_explicit_superposition) {
  const cascade::influence_window window{2, 3};
  std::vector<complex> moment, lift;
  for (int j = 0; j < window.passages(); ++j) {
    moment.emplace_back(0.1 * j - 0.3, 0.05 * j * j + 0.02);
    lift.emplace_back(1.0 / (j + 1), -0.2 * j);
  }
  const auto c = cascade::from_window_loads(1.0, window, moment, lift);
  ASSERT_EQ(c.terms.size(), 6u);
  EXPECT_EQ(c.terms.front().k, -3);  // the blade 3 above is loaded by blade 0 as blade 0 by blade −3
  EXPECT_EQ(c.terms.back().k, 2);
  const auto load_on = [&](int d) {  // blade d's load in the run (passage j with offset d)
    for (int j = 0; j < window.passages(); ++j)
      if (window.offset(j) == d) return std::pair{moment[static_cast<std::size_t>(j)], lift[static_cast<std::size_t>(j)]};
    return std::pair{complex{}, complex{}};
  };
  for (const double sigma_deg : {0.0, 37.0, 90.0, 180.0, 270.0, 331.0}) {
    const double sigma = sigma_deg * std::numbers::pi / 180.0;
    complex cm, cl;
    for (int m = -10; m <= 10; ++m) {
      const auto [bm, bl] = load_on(-m);
      cm += std::polar(1.0, m * sigma) * bm;
      cl += std::polar(1.0, m * sigma) * bl;
    }
    const auto [am, al] = c.at(sigma_deg);
    EXPECT_LT(std::abs(am - cm), 1e-14) << "sigma = " << sigma_deg;
    EXPECT_LT(std::abs(al - cl), 1e-14) << "sigma = " << sigma_deg;
  }
  // σ and 360° − σ differ (the coefficients are not symmetric in k): a sign slip would show.
  EXPECT_GT(std::abs(c.moment(90.0) - c.moment(270.0)), 0.1);
}

TEST(influence, interpolation_in_frequency_is_exact_for_a_quadratic) {
  const auto run = [](double kb) {
    cascade::influence_coefficients c;
    c.reduced_frequency = kb;
    c.terms = {{-1, {kb * kb, 1.0 - kb}, {2.0 * kb, 0.0}}, {0, {0.5, kb}, {kb * kb * 3.0, -kb}}};
    return c;
  };
  const auto c = cascade::interpolate_in_frequency({run(1.0), run(1.5), run(1.2), run(3.0)}, 1.33);
  const auto exact = run(1.33);
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_LT(std::abs(c.terms[t].cm - exact.terms[t].cm), 1e-14);
    EXPECT_LT(std::abs(c.terms[t].cl - exact.terms[t].cl), 1e-14);
  }
}

// The flat plate's Mach wedge: M1 = 2.61, β = stagger = 28°, μ = 22.5°, g/c = 0.311. Over the
// chord (0.883 axially) the upper Mach line rises 0.60 chords above the blade line and the lower
// one falls 0.39 below: both meet the neighbours' chord lines (one gap), so the wedge reaches
// blades ±1 before the trailing-edge plane, and the window is [2 below, 2 above]. Past the
// trailing edges the wedge would spread over 3.2 gaps up and 2.4 down by the exit.
TEST(influence, the_flat_plate_window_follows_the_mach_wedge) {
  const auto c = study::paper_case("flat_plate");
  const auto w = cascade::mach_wave_window(c.cascade);
  EXPECT_EQ(w.below, 2);
  EXPECT_EQ(w.above, 2);
  const auto wedge = cascade::mach_wedge_of(c.cascade);
  EXPECT_EQ(wedge.above_at_trailing_edge, 1.0);
  EXPECT_EQ(wedge.below_at_trailing_edge, -1.0);
  EXPECT_NEAR(wedge.above_at_exit, 3.195, 0.005);
  EXPECT_NEAR(wedge.below_at_exit, -2.402, 0.005);
  auto subsonic = c.cascade;
  subsonic.inlet_mach = 1.1;  // M1 cos β = 0.97: disturbances run upstream, no window closes
  EXPECT_THROW((void)cascade::mach_wave_window(subsonic), invalid_input);
}

study::analysis_case reduced_flat_plate() {
  auto c = tdflutter_tests::reduced_flat_plate_case();
  c.frequency_domain.steps_per_cycle = 40;
  c.frequency_domain.sigma_step_deg = 90.0;
  return c;
}

// The reduced flat plate's steady flow and its frequency domain by both methods, shared by the
// tests below.
struct reduced_runs {
  study::analysis_case c = reduced_flat_plate();
  study::observer_base quiet;
  study::steady_result steady = study::steady_flow(c, quiet);
  study::frequency_domain_result both = [this] {
    auto b = c;
    b.frequency_domain.method = study::frequency_domain_method::both;
    return study::frequency_domain<cascade::bdf2_flow>(b, steady, quiet);
  }();
};
reduced_runs& reduced() { return tdflutter_tests::shared<reduced_runs>(); }

// Superposition against the tuned groups with the case's own settings: c_m(σ) = Σ C_k e^{ikσ}
// against NGG-passage runs at σ = 0, 90, 180, 270° and both k_b. The difference is the scheme's
// non-linearity at α₁ = 1°, mostly the SLIP limiter's (README, "Influence coefficients"): on
// this grid 1.5–1.7 % of max|c_m| and 1.5 % in the crossing; 0.9 % and 0.5 % on 199 × 22.
TEST(influence, superposition_agrees_with_group_runs_at_every_sampled_sigma) {
  auto& r = reduced();
  const auto& c = r.c;
  const auto& f = r.both;
  ASSERT_TRUE(f.influence);
  for (const double kb : c.frequency_domain.reduced_frequencies) {
    const auto* run = f.influence->run_at(kb);
    ASSERT_NE(run, nullptr);
    double largest = 0.0, worst = 0.0;
    for (const auto& p : f.coefficients) {
      if (p.reduced_frequency != kb) continue;
      largest = std::max(largest, std::abs(p.cm));
      worst = std::max(worst, std::abs(run->moment(p.sigma_deg) - p.cm));
      std::printf("k_b = %.2f, sigma = %5.1f: groups %+.4f %+.4fi, influence %+.4f %+.4fi\n", kb, p.sigma_deg, p.cm.real(),
                  p.cm.imag(), run->moment(p.sigma_deg).real(), run->moment(p.sigma_deg).imag());
    }
    std::printf("k_b = %.2f: max |c_m(influence) - c_m(groups)| = %.4f = %.2f %% of max|c_m| = %.4f\n", kb, worst,
                100.0 * worst / largest, largest);
    EXPECT_GT(largest, 0.3);
    EXPECT_LT(worst, 0.02 * largest);
  }
  // The outermost blades of the window are (nearly) unloaded: the window is wide enough.
  const auto& first = f.influence->runs.front();
  EXPECT_LT(std::abs(first.terms.front().cm), 1e-4 * first.largest_moment());
  EXPECT_LT(std::abs(first.terms.back().cm), 1e-4 * first.largest_moment());
  // Both crossings at σ = 180° from the same steady flow: the influence root vs regula falsi.
  ASSERT_TRUE(f.group_crossing_at_case_sigma && f.group_crossing_at_case_sigma->bracketed);
  const double kb_influence = f.compared().refined, kb_groups = f.group_crossing_at_case_sigma->refined;
  std::printf("sigma = 180: k_b,F = %.4f (influence), %.4f (groups), %+.2f %%\n", kb_influence, kb_groups,
              100.0 * (kb_influence / kb_groups - 1.0));
  EXPECT_NEAR(kb_influence, kb_groups, 0.02 * kb_groups);
}

// With linear dissipation (the SLIP limiter's threshold far above every difference, D = 1) and
// a small amplitude the scheme is linear in the motion, and superposition must hold to the
// periodicity tolerance: the sharp check of the σ convention and of the window.
TEST(influence, superposition_is_exact_for_a_linear_scheme) {
  auto& r = reduced();
  auto s = r.c.forced();
  s.amplitude_deg = 0.1;
  s.numerics.dissipation.limiter_threshold = 1e3;
  const auto ic = cascade::influence_run<cascade::bdf2_flow>(r.steady.flow, s, 1.0, r.steady.steady.state,
                                                             cascade::mach_wave_window(r.c.cascade), 2);
  for (const double sigma : {90.0, 180.0, 270.0}) {
    const auto p = cascade::forced_coefficient<cascade::bdf2_flow>(r.steady.flow, s, sigma, 1.0, r.steady.steady.state);
    const auto [cm, cl] = ic.at(sigma);
    std::printf("linear scheme, sigma = %5.1f: c_m groups %+.6f %+.6fi, influence %+.6f %+.6fi; |Delta c_l| = %.1e\n",
                sigma, p.cm.real(), p.cm.imag(), cm.real(), cm.imag(), std::abs(cl - p.cl));
    EXPECT_LT(std::abs(cm - p.cm), 2e-4) << "sigma = " << sigma;
    EXPECT_LT(std::abs(cl - p.cl), 5e-4) << "sigma = " << sigma;
  }
}

// One more passage on each side of the Mach-wave window changes no C_k by more than 1e-4.
TEST(influence, one_more_passage_each_side_changes_no_coefficient) {
  auto& r = reduced();
  auto c = r.c;
  const auto w = cascade::mach_wave_window(c.cascade);
  c.frequency_domain.window = {w.below + 1, w.above + 1};
  const auto wide = study::frequency_domain<cascade::bdf2_flow>(c, r.steady, r.quiet);
  ASSERT_TRUE(wide.influence && r.both.influence);
  for (const double kb : c.frequency_domain.reduced_frequencies) {
    const auto& n = *r.both.influence->run_at(kb);
    const auto& m = *wide.influence->run_at(kb);
    EXPECT_EQ(n.passages, w.passages());
    EXPECT_EQ(m.passages, w.passages() + 2);
    EXPECT_TRUE(n.periodic && m.periodic);
    double worst = 0.0;
    for (const auto& t : m.terms) {
      const auto narrow = n.of(t.k);  // zero outside the narrow window
      worst = std::max({worst, std::abs(t.cm - narrow.cm), std::abs(t.cl - narrow.cl)});
    }
    std::printf("k_b = %.2f, window [%d, %d] -> [%d, %d]: max |Delta C_k| = %.2e\n", kb, w.below, w.above, w.below + 1,
                w.above + 1, worst);
    EXPECT_LT(worst, 1e-4);
  }
}

// The sweep's root runs drop the window's check blades (their C_k vanished in the sweep's runs)
// and start from the flow of the nearest run (continuation in k_b). Neither may change a C_k:
// the last root run against a run of the whole Mach-wave window from the steady flow, at the
// same k_b, to the window-invariance bar (1e-4 per radian).
TEST(influence, root_runs_from_a_neighbours_flow_in_the_narrowed_window_change_no_coefficient) {
  auto& r = reduced();
  const auto& s = *r.both.influence;
  const auto w = cascade::mach_wave_window(r.c.cascade);
  ASSERT_EQ(s.root_window.passages(), w.passages() - 2) << "the check blades carried load: no narrowing";
  ASSERT_GT(s.runs.size(), 2u);
  const auto& root = s.runs.back();
  EXPECT_EQ(root.passages, s.root_window.passages());
  EXPECT_TRUE(root.periodic);
  const auto fresh = cascade::influence_run<cascade::bdf2_flow>(r.steady.flow, r.c.forced(), root.reduced_frequency,
                                                                r.steady.steady.state, w, 2);
  double worst = 0.0;
  for (const auto& t : fresh.terms) {
    const auto narrow = root.of(t.k);  // zero outside the narrowed window
    worst = std::max({worst, std::abs(t.cm - narrow.cm), std::abs(t.cl - narrow.cl)});
  }
  std::printf("root run at k_b = %.4f: %d passages, %d cycles from the neighbour's flow; from the steady flow %d passages, "
              "%d cycles; max |Delta C_k| = %.2e\n", root.reduced_frequency, root.passages, root.cycles, fresh.passages,
              fresh.cycles, worst);
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
