// The exact relations the verification tests compare with, against tabulated values
// (NACA Report 1135, γ = 1.4).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <tdflutter/analysis/gas_dynamics.hpp>
#include <tdflutter/analysis/shock_expansion.hpp>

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

TEST(shock_expansion, nose_shock_then_isentropic_turning) {
  // A 10° wedge at M 2 (NACA 1135: β 39.31°, p₂/p₁ 1.7066, M₂ 1.6405), then the surface turns
  // back 10°: the Prandtl–Meyer expansion from M₂ by 10°, p from M₂'s stagnation pressure.
  const shock_expansion wedge(2.0, 10.0 * deg, 1.4);
  EXPECT_NEAR(wedge.shock_angle() / deg, 39.31, 0.01);
  EXPECT_NEAR(wedge.pressure_ratio(10.0 * deg), 1.7066, 1e-3);
  const double m3 = prandtl_meyer_mach(prandtl_meyer(1.6405, 1.4) + 10.0 * deg, 1.4);
  EXPECT_NEAR(wedge.pressure_ratio(0.0), 1.7066 * isentropic_pressure_ratio(m3, 1.4) / isentropic_pressure_ratio(1.6405, 1.4), 1e-3);
  // An expanding nose is Prandtl–Meyer from the free stream; no turning, no change.
  const shock_expansion expanding(2.0, -5.0 * deg, 1.4);
  EXPECT_TRUE(std::isnan(expanding.shock_angle()));
  EXPECT_NEAR(expanding.pressure_ratio(-5.0 * deg),
              isentropic_pressure_ratio(prandtl_meyer_mach(prandtl_meyer(2.0, 1.4) + 5.0 * deg, 1.4), 1.4) / isentropic_pressure_ratio(2.0, 1.4),
              1e-12);
  EXPECT_NEAR(shock_expansion(2.61, 0.0, 1.4).pressure_ratio(0.0), 1.0, 1e-12);
}

}  // namespace
