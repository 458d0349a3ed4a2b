// Damping and frequency from sampled responses, and the flutter point from damping against V*.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tdflutter/analysis/flutter.hpp"
#include "tdflutter/analysis/response.hpp"

using namespace tdflutter;

namespace {

using std::numbers::pi;

// m + e^{λτ}(A cos ω_d τ + B sin ω_d τ) for a given ζ and natural ω_n.
std::vector<double> damped(double zeta, double omega_n, double mean, double dtau, int n, double phase = 0.4) {
  const double lambda = -zeta * omega_n, wd = omega_n * std::sqrt(1.0 - zeta * zeta);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i)] = mean + 0.02 * std::exp(lambda * i * dtau) * std::cos(wd * i * dtau + phase);
  return x;
}

}  // namespace

TEST(Response, LogDecrementAndFitRecoverDampingFrequencyAndMean) {
  for (const double zeta : {5e-4, -4e-4, 0.02, -0.01}) {
    const double omega_n = 6.8, dtau = 2.0 * pi / omega_n / 200.0;
    const auto x = damped(zeta, omega_n, 3e-3, dtau, 200 * 8);
    const auto ld = analysis::log_decrement(x, dtau);
    const auto fit = analysis::fit_damped_sinusoid(x, dtau);
    const double wd = omega_n * std::sqrt(1.0 - zeta * zeta);
    EXPECT_NEAR(ld.damping_ratio, zeta, 2e-3 * std::abs(zeta) + 1e-7) << "log decrement, zeta " << zeta;
    EXPECT_NEAR(ld.frequency, wd, 1e-4 * wd);
    EXPECT_NEAR(fit.damping_ratio, zeta, 1e-8) << "fit, zeta " << zeta;
    EXPECT_NEAR(fit.frequency, wd, 1e-9 * wd);
    EXPECT_NEAR(fit.mean, 3e-3, 1e-10);
    EXPECT_LT(fit.rms_residual, 1e-9);
    EXPECT_EQ(fit.cycles, 7);
  }
}

TEST(Response, TooShortAWindowIsAClearError) {
  const auto x = damped(0.0, 1.0, 0.0, 0.01, 100);  // a sixth of a cycle: no extrema
  EXPECT_THROW((void)analysis::log_decrement(x, 0.01), invalid_input);
}

// ζ(V*) = 0.3 − 0.4 V* + 0.05 V*² crosses zero at V* = 0.8377…; ω/ω_α = 1 − 0.01 V*.
TEST(Flutter, InterpolationAndSearchFindTheNeutralSpeed) {
  const auto respond = [](double v) {
    return analysis::response_point{v, 0.3 - 0.4 * v + 0.05 * v * v, 1.0 - 0.01 * v};
  };
  const double exact = (0.4 - std::sqrt(0.16 - 4 * 0.05 * 0.3)) / (2 * 0.05);
  const auto linear = analysis::interpolate_flutter(respond(0.6), respond(1.0));
  EXPECT_TRUE(linear.bracketed);
  EXPECT_NEAR(linear.reduced_speed, 0.6 + 0.4 * respond(0.6).damping_ratio /
                                              (respond(0.6).damping_ratio - respond(1.0).damping_ratio), 1e-15);
  EXPECT_NEAR(linear.reduced_frequency, linear.frequency_ratio / linear.reduced_speed, 1e-15);
  std::vector<analysis::response_point> history;
  const auto searched = analysis::search_flutter(respond, respond(0.6), respond(1.0), 1e-9, 1e-12, 20, &history);
  EXPECT_NEAR(searched.reduced_speed, exact, 1e-8);
  EXPECT_NEAR(searched.frequency_ratio, 1.0 - 0.01 * exact, 1e-9);
  EXPECT_LE(history.size(), 8u) << "Illinois regula falsi converges superlinearly";
  EXPECT_THROW((void)analysis::search_flutter(respond, respond(0.2), respond(0.4), 1e-6, 1e-6, 5), invalid_input);
}
