// The exact relations the verification tests compare with, against tabulated values
// (NACA Report 1135, γ = 1.4).
#include <gtest/gtest.h>

#include <numbers>

#include <tdflutter/analysis/gas_dynamics.hpp>

namespace {

using namespace tdflutter::analysis;
constexpr double deg = std::numbers::pi / 180.0;

TEST(oblique_shock, matches_naca_1135) {
  const double beta = oblique_shock_angle(2.0, 10.0 * deg, 1.4);
  EXPECT_NEAR(beta / deg, 39.31, 0.01);
  EXPECT_NEAR(shock_pressure_ratio(2.0, beta, 1.4), 1.7066, 1e-3);
  EXPECT_NEAR(shock_downstream_mach(2.0, beta, 10.0 * deg, 1.4), 1.6405, 1e-3);
  EXPECT_NEAR(oblique_shock_angle(3.0, 10.0 * deg, 1.4) / deg, 27.38, 0.01);
}

TEST(oblique_shock, angle_inverts_the_deflection_relation) {
  for (const double mach : {1.5, 2.0, 2.61, 4.0})
    for (const double theta : {2.0, 5.0, 10.0})
      EXPECT_NEAR(oblique_shock_deflection(mach, oblique_shock_angle(mach, theta * deg, 1.4), 1.4), theta * deg, 1e-12);
  EXPECT_THROW((void)oblique_shock_angle(1.5, 20.0 * deg, 1.4), tdflutter::invalid_input);
}

TEST(prandtl_meyer, matches_naca_1135) {
  EXPECT_NEAR(prandtl_meyer(2.0, 1.4) / deg, 26.380, 1e-3);
  EXPECT_NEAR(prandtl_meyer(3.0, 1.4) / deg, 49.757, 1e-3);
  EXPECT_NEAR(prandtl_meyer_mach(26.380 * deg, 1.4), 2.0, 1e-4);
  EXPECT_NEAR(isentropic_pressure_ratio(2.0, 1.4), 0.12780, 1e-5);
}

}  // namespace
