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

// The whole search (analysis::flutter_search) on ζ(V*) = 0.002 (1 − V*/V_F)·(1 + V*): a row like
// the representative rotor, whose given V* (2.8, 3.0) both diverge, with V_F = 0.98.
namespace {
constexpr double v_flutter = 0.98;
analysis::response_point rotor_like(double v) { return {v, 0.002 * (1.0 - v / v_flutter) * (1.0 + v), 1.0 - 0.001 * v}; }
}  // namespace

TEST(FlutterSearch, BracketsFromThePredictionWhenTheGivenSpeedsDoNot) {
  int calls = 0;
  const auto respond = [&](double v) { return ++calls, rotor_like(v); };
  const auto s = analysis::flutter_search(respond, {rotor_like(2.8), rotor_like(3.0)}, 1.0, 1e-7, 1e-4, 10);
  ASSERT_TRUE(s.point);
  EXPECT_NEAR(s.point->reduced_speed, v_flutter, 1e-4 * v_flutter);
  EXPECT_NE(s.ending, analysis::search_ending::no_bracket);
  EXPECT_NE(s.ending, analysis::search_ending::responses_used_up);
  EXPECT_EQ(s.responses, calls);
  // The prediction (1.0) diverges, 1.0/1.05 converges: bracketed after 2 responses, not after
  // the 6 steps of 25 % down from 2.8 that the given speeds alone would need.
  EXPECT_LE(calls, 6) << "the prediction saves the long march down from the given V*";
  const auto without = analysis::flutter_search(respond, {rotor_like(2.8), rotor_like(3.0)}, NAN, 1e-7, 1e-4, 10);
  ASSERT_TRUE(without.point);
  EXPECT_NEAR(without.point->reduced_speed, v_flutter, 1e-4 * v_flutter);
  EXPECT_GT(without.responses, s.responses);
}

TEST(FlutterSearch, ANeutralPredictionIsTheFlutterPoint) {
  int calls = 0;
  const auto respond = [&](double v) { return ++calls, rotor_like(v); };
  const auto s = analysis::flutter_search(respond, {rotor_like(0.6), rotor_like(1.5)}, 0.9801, 1e-6, 1e-4, 6);
  ASSERT_TRUE(s.point);
  EXPECT_EQ(s.ending, analysis::search_ending::neutral_response);
  EXPECT_EQ(calls, 1);
  EXPECT_DOUBLE_EQ(s.point->reduced_speed, 0.9801);
  EXPECT_EQ(s.point->responses, 3);
  // A given V* that is already neutral ends the search before any response.
  const auto given = analysis::flutter_search(respond, {rotor_like(0.6), rotor_like(0.98)}, 0.9, 1e-6, 1e-4, 6);
  EXPECT_EQ(given.responses, 0);
  EXPECT_DOUBLE_EQ(given.point->reduced_speed, 0.98);
}

TEST(FlutterSearch, ResponsesUsedUpInsideABracketGiveTheInterpolatedSpeed) {
  const auto s = analysis::flutter_search(rotor_like, {rotor_like(2.8), rotor_like(3.0)}, NAN, 1e-9, 1e-9, 6);
  // 2.8 / 1.25^5 = 0.9175 converges after five steps; the sixth response is regula falsi's first.
  ASSERT_TRUE(s.point);
  EXPECT_EQ(s.ending, analysis::search_ending::responses_used_up);
  EXPECT_EQ(s.responses, 6);
  EXPECT_LT(s.low.reduced_speed, v_flutter);
  EXPECT_GT(s.high.reduced_speed, v_flutter);
  EXPECT_GT(s.point->reduced_speed, s.low.reduced_speed);
  EXPECT_LT(s.point->reduced_speed, s.high.reduced_speed);
  EXPECT_NEAR(s.point->reduced_speed, v_flutter, 0.01);
}

TEST(FlutterSearch, NoSignChangeWithinTheResponsesIsSaid) {
  const auto s = analysis::flutter_search(rotor_like, {rotor_like(2.8), rotor_like(3.0)}, NAN, 1e-9, 1e-9, 3);
  EXPECT_FALSE(s.point);
  EXPECT_EQ(s.ending, analysis::search_ending::no_bracket);
  EXPECT_EQ(s.responses, 3);
  EXPECT_THROW((void)analysis::flutter_search(rotor_like, {}, NAN, 1e-9, 1e-9, 3), invalid_input);
}
