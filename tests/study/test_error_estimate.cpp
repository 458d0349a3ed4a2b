// Error bars of the frequency domain (study/error_estimate.hpp): the coarse member of a grid
// family, the two-grid Richardson and GCI arithmetic, and a whole estimate on a reduced case.
#include <gtest/gtest.h>

#include <cmath>

#include <tdflutter/study/error_estimate.hpp>
#include <tdflutter/study/instances.hpp>

namespace {

using namespace tdflutter;

TEST(error_estimate, the_coarse_grid_halves_the_eta_intervals_and_scales_xi_alike) {
  auto c = study::paper_case("flat_plate");
  const auto coarse = study::coarse_grid_case(c);
  EXPECT_EQ(coarse.cascade.grid.nj, 11);   // 21 intervals → 10
  EXPECT_EQ(coarse.cascade.grid.ni, 95);   // 198 / 2.1 = 94.3 → 94 intervals
  EXPECT_EQ(coarse.cascade.grid.wall_spacing, 0.0);  // still scaled with nj: the same stretching
  c.cascade.grid.wall_spacing = 0.03;     // an explicit spacing is scaled by the ratio
  EXPECT_NEAR(study::coarse_grid_case(c).cascade.grid.wall_spacing, 0.03 * 2.1, 1e-15);
}

// f = f* + C h: two grids with r = 2 and p = 1 give f* exactly; the GCI is 3|Δ|/(r − 1).
TEST(error_estimate, two_grid_richardson_is_exact_for_a_first_order_error) {
  const double exact = 1.15, c = 0.4, h = 0.05;
  const auto b = study::detail::two_grid_bar(exact + c * h, exact + c * 2.0 * h, 2.0, 1.0);
  EXPECT_NEAR(b.richardson, exact, 1e-15);
  EXPECT_NEAR(b.grid_index, 3.0 * c * h, 1e-15);
  EXPECT_GE(b.grid_index, std::abs(b.value - exact));  // the band holds the true error
}

// On the reduced flat plate the whole estimate runs, its crossing is the frequency domain's, and
// the parts have the signs of the discretization: with the normal-momentum wall the coarse grid
// is more damped (Im{c_m} rises under refinement, as in the README's 199 × 22 → 793 × 85 study;
// with the zeroth-order wall it was the other way round).
TEST(error_estimate, runs_on_a_reduced_case_and_brackets_its_own_crossing) {
  auto c = study::paper_case("flat_plate");
  c.cascade.grid.ni = 101;
  c.cascade.grid.nj = 14;
  c.frequency_domain.sigma_step_deg = 180.0;
  c.frequency_domain.steps_per_cycle = 60;
  c.threads = 2;
  study::observer_base quiet;
  const auto steady = study::steady_flow(c, quiet);
  const auto f = study::frequency_domain<cascade::bdf2_flow>(c, steady, quiet);
  const auto e = study::error_estimate<cascade::bdf2_flow>(c, steady, f, quiet);
  EXPECT_EQ(e.crossing.value, f.compared().refined);
  EXPECT_TRUE(std::isfinite(e.crossing.coarse));
  EXPECT_LT(e.im_cm.coarse, e.im_cm.value);
  EXPECT_GT(e.crossing.band(), e.crossing.grid_index - 1e-15);
  EXPECT_TRUE(std::isfinite(e.crossing.time_part));
  std::printf("101 x 14 against %d x %d: k_b,F = %.4f (coarse %.4f, Richardson %.4f, GCI %.4f, dtau %.5f)\n", e.coarse_ni,
              e.coarse_nj, e.crossing.value, e.crossing.coarse, e.crossing.richardson, e.crossing.grid_index, e.crossing.time_part);
}

}  // namespace
