// NGG and Lane's set.
#include <gtest/gtest.h>

#include <numeric>

#include <tdflutter/cascade/interblade_phase.hpp>

namespace {

using namespace tdflutter;
using cascade::grids_per_group;

TEST(grids_per_group, reproduces_the_papers_examples) {
  EXPECT_EQ(grids_per_group(0.0, 44), 1);
  EXPECT_EQ(grids_per_group(180.0, 44), 2);
  EXPECT_EQ(grids_per_group(90.0, 44), 4);
  EXPECT_EQ(grids_per_group(300.0, 44), 6);  // the flat-plate study's σ, outside Lane's set for 44
  EXPECT_EQ(grids_per_group(-60.0, 44), 6);  // same as 300°
  EXPECT_EQ(grids_per_group(720.0, 8), 1);
}

TEST(grids_per_group, on_lanes_set_is_n_over_gcd) {
  for (const int blades : {44, 52}) {
    const auto sigma = cascade::lane_phase_angles_deg(blades);
    ASSERT_EQ(static_cast<int>(sigma.size()), blades);
    for (int n = 0; n < blades; ++n)
      EXPECT_EQ(grids_per_group(sigma[static_cast<std::size_t>(n)], blades), blades / std::gcd(n, blades))
          << "N = " << blades << ", n = " << n;
  }
}

TEST(grids_per_group, rejects_a_phase_that_does_not_close) {
  EXPECT_THROW((void)grids_per_group(300.0, 4), invalid_input);  // needs 6 > 4 grids
  EXPECT_THROW((void)grids_per_group(100.0 / 3.0 + 1e-3, 52), invalid_input);
  try {
    (void)grids_per_group(7.3, 44);
    FAIL();
  } catch (const invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("7.3"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)grids_per_group(90.0, 0), invalid_input);
}

}  // namespace
