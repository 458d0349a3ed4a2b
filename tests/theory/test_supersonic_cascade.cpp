// The linearized theory of the supersonic flat-plate cascade (theory/supersonic_cascade.hpp)
// against a second, independent method (a finite-difference march of the potential on a grid of
// characteristics) and against the limits it must reach: the isolated plate of Garrick & Rubinow
// (by quadrature), Ackeret's quasi-steady plate and piston theory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tdflutter/theory/cascade_stability.hpp"
#include "tdflutter/theory/isolated_plate.hpp"
#include "tdflutter/theory/potential_marching.hpp"
#include "tdflutter/theory/supersonic_cascade.hpp"

namespace th = tdflutter::theory;

namespace {

struct table_row {
  double mach, stagger_deg, gap, k, pivot;
};

double largest_difference(const th::influence& a, const th::influence& b) {
  double e = 0.0;
  for (int k = -1; k <= 1; ++k)
    e = std::max({e, std::abs(a.of(k).lift - b.of(k).lift), std::abs(a.of(k).moment - b.of(k).moment)});
  return e;
}

}  // namespace

// Mach 1.3–3, stagger −20° to 50°, gap 0.3–0.8, k_b 0.1–2, pivot 0.25–0.6, pitch and plunge
// together (so c_l and c_m of both motions enter): the Bessel-kernel march and the
// characteristic-grid finite differences share no code but the problem statement.
TEST(supersonic_cascade, agrees_with_the_characteristic_finite_differences_to_1e_4) {
  const table_row rows[] = {{2.61, 28.0, 0.311, 1.0, 0.3}, {2.61, 28.0, 0.311, 0.1, 0.5}, {2.0, 40.0, 0.6, 0.7, 0.4},
                            {1.5, 10.0, 0.8, 1.5, 0.25},   {3.0, 50.0, 0.5, 2.0, 0.6},   {2.72, 11.7, 0.295, 0.4, 0.5},
                            {1.3, 0.0, 0.5, 0.5, 0.3},     {2.2, -20.0, 0.4, 1.2, 0.35}};
  for (const auto& r : rows) {
    const th::flat_plate_cascade c{r.mach, r.stagger_deg, r.gap};
    const th::section_motion motion{1.0, 0.5, r.pivot};
    const auto bessel = th::supersonic_cascade(c).solve(r.k, motion);
    const auto marched = th::potential_marching(c, 160).solve(r.k, motion);
    const double e = largest_difference(bessel, marched);
    EXPECT_LT(e, 1e-4) << "M " << r.mach << ", stagger " << r.stagger_deg << ", gap " << r.gap << ", k_b " << r.k;
    // Both neighbours act in every row of the table (the comparison is not of zeros).
    EXPECT_GT(std::abs(bessel.of(+1).moment) + std::abs(bessel.of(-1).moment), 1e-3);
    char key[64], value[32];
    std::snprintf(key, sizeof key, "difference_M%.2f_stagger%.1f_gap%.3f", r.mach, r.stagger_deg, r.gap);
    std::snprintf(value, sizeof value, "%.2e", e);
    RecordProperty(key, value);
  }
}

// What leaves the channel beyond a trailing edge reaches no blade: a different condition on the
// band's open edge changes nothing on the blades.
TEST(potential_marching, the_wake_condition_does_not_reach_the_blades) {
  const th::flat_plate_cascade c{2.61, 28.0, 0.311};
  const th::section_motion motion{1.0, 0.3, 0.3};
  const auto mirror = th::potential_marching(c, 80, th::wake_condition::mirror).solve(0.8, motion);
  const auto zero = th::potential_marching(c, 80, th::wake_condition::zero).solve(0.8, motion);
  EXPECT_LT(largest_difference(mirror, zero), 1e-13);
}

// When the neighbours' waves pass behind blade 0's trailing edge (B h > 2 + |d| in semichords:
// g/c > 1/(B cos θ − |sin θ|) = 0.60 here), the cascade is the isolated plate exactly: C±1 = 0
// and C₀ is Garrick & Rubinow's plate.
TEST(supersonic_cascade, at_a_gap_beyond_the_neighbours_waves_is_the_isolated_plate_of_garrick_and_rubinow) {
  for (const double k : {0.3, 1.0, 2.5})
    for (const double pivot : {0.3, 0.6}) {
      const th::section_motion motion{1.0, 0.4, pivot};
      const auto r = th::supersonic_cascade({2.61, 28.0, 1.0}).solve(k, motion);
      const auto plate = th::isolated_plate(2.61, k, motion);
      EXPECT_LT(std::abs(r.of(0).lift - plate.lift), 1e-8) << "k_b " << k;
      EXPECT_LT(std::abs(r.of(0).moment - plate.moment), 1e-8) << "k_b " << k;
      EXPECT_EQ(std::abs(r.of(+1).lift) + std::abs(r.of(-1).lift) + std::abs(r.of(+1).moment) + std::abs(r.of(-1).moment), 0.0);
    }
  // Just inside that gap the neighbours do act.
  const auto near = th::supersonic_cascade({2.61, 28.0, 0.5}).solve(1.0, {1.0, 0.0, 0.3});
  EXPECT_GT(std::abs(near.of(-1).moment), 1e-3);
}

// k_b → 0: Ackeret, c_l = 4/B per radian at mid-chord.
TEST(isolated_plate, tends_to_ackeret_as_the_reduced_frequency_vanishes) {
  for (const double mach : {1.5, 2.61})
    for (const double pivot : {0.25, 0.5}) {
      const th::section_motion motion{1.0, 0.0, pivot};
      const auto plate = th::isolated_plate(mach, 1e-7, motion);
      const auto ackeret = th::ackeret_plate(mach, motion);
      EXPECT_NEAR(plate.lift.real(), ackeret.lift.real(), 1e-9);
      EXPECT_NEAR(plate.moment.real(), ackeret.moment.real(), 1e-9);
      EXPECT_NEAR(ackeret.lift.real(), 4.0 / std::sqrt(mach * mach - 1.0), 1e-15);
    }
  // The cascade's own quasi-steady limit, isolated geometry: the same numbers.
  const auto r = th::supersonic_cascade({2.61, 28.0, 1.0}).solve(1e-7, {1.0, 0.0, 0.3});
  EXPECT_NEAR(r.of(0).lift.real(), 4.0 / std::sqrt(2.61 * 2.61 - 1.0), 1e-8);
}

// k_b → ∞: piston theory, with a relative error that falls like 1/k_b.
TEST(isolated_plate, tends_to_piston_theory_at_high_reduced_frequency) {
  const th::section_motion motion{1.0, 0.0, 0.3};
  const auto relative_error = [&](double k) {
    const auto exact = th::isolated_plate(2.61, k, motion, 96);
    const auto piston = th::piston_plate(2.61, k, motion);
    return std::max(std::abs(piston.lift - exact.lift) / std::abs(exact.lift),
                    std::abs(piston.moment - exact.moment) / std::abs(exact.moment));
  };
  const double e4 = relative_error(4.0), e32 = relative_error(32.0);
  EXPECT_LT(e32, 2e-3);
  EXPECT_LT(e32, e4 / 5.0);
}

// Linearity across motions: pitch α about a equals pitch α about b plus a plunge h/b = 2α(b − a)
// (down), with the moment moved from b to a: c_m,a = c_m,b + c_l (a − b).
TEST(supersonic_cascade, pitch_about_one_axis_is_pitch_about_another_plus_plunge) {
  const th::supersonic_cascade theory({2.61, 28.0, 0.311});
  const double a = 0.3, b = 0.55, k = 0.9;
  const auto about_a = theory.solve(k, {1.0, 0.0, a});
  const auto about_b = theory.solve(k, {1.0, 2.0 * (b - a), b});
  for (int n = -1; n <= 1; ++n) {
    EXPECT_LT(std::abs(about_a.of(n).lift - about_b.of(n).lift), 1e-10);
    EXPECT_LT(std::abs(about_a.of(n).moment - (about_b.of(n).moment + about_b.of(n).lift * (a - b))), 1e-10);
  }
}

// The least stable σ is exact (no σ grid), and the crossing is a root.
TEST(cascade_stability, the_least_stable_phase_is_the_maximum_over_a_fine_sigma_grid) {
  const th::supersonic_cascade theory({2.61, 28.0, 0.311});
  const auto r = theory.solve(1.0, {1.0, 0.0, 0.3});
  const auto worst = th::least_stable(r);
  double best = -1e9;
  for (int n = 0; n < 36000; ++n) best = std::max(best, r.at(n * std::numbers::pi / 18000.0).moment.imag());
  EXPECT_NEAR(worst.im_moment, best, 1e-8);  // the grid's own error: ½·0.4·(0.005°)² ≈ 1.5e-9
  EXPECT_NEAR(r.at(worst.sigma_rad).moment.imag(), worst.im_moment, 1e-12);

  const double kf = th::crossing_reduced_frequency(theory, std::numbers::pi, 0.3);
  ASSERT_TRUE(std::isfinite(kf));
  EXPECT_LT(std::abs(theory.solve(kf, {1.0, 0.0, 0.3}).at(std::numbers::pi).moment.imag()), 1e-9);
  EXPECT_GT(theory.solve(0.95 * kf, {1.0, 0.0, 0.3}).at(std::numbers::pi).moment.imag(), 0.0);
  const auto row = th::worst_crossing(theory, 0.3);
  EXPECT_GE(row.reduced_frequency, kf);  // the row's boundary is no lower than any one σ's
  EXPECT_NEAR(th::least_stable(theory.solve(row.reduced_frequency, {1.0, 0.0, 0.3})).im_moment, 0.0, 1e-9);
}
