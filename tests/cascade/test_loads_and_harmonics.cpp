// First harmonic over a cycle; blade loads from wall pressure.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <tdflutter/analysis/fourier.hpp>
#include <tdflutter/cascade/blade_loads.hpp>
#include <tdflutter/cascade/paper_cases.hpp>

namespace {

using namespace tdflutter;
using std::numbers::pi;

TEST(first_harmonic, is_exact_for_a_band_limited_signal_and_gives_the_energy_method) {
  const double omega = 2.0 * 1.311 * 2.61, phase = 0.7, tau0 = 3.1;
  const int n = 64;
  const double re = 0.3, im = -0.12;
  std::vector<double> f(n);
  const double dtau = 2 * pi / omega / n;
  double work = 0.0;  // ∮ f dα with α = sin(ωτ + φ), α1 = 1
  for (int k = 0; k < n; ++k) {
    const double a = omega * (tau0 + k * dtau) + phase;
    f[static_cast<std::size_t>(k)] = 0.05 + re * std::sin(a) + im * std::cos(a) + 0.02 * std::sin(3 * a + 1.0);
    work += f[static_cast<std::size_t>(k)] * omega * std::cos(a) * dtau;
  }
  const auto h = analysis::first_harmonic(f, tau0, omega, phase);
  EXPECT_NEAR(h.mean, 0.05, 1e-15);
  EXPECT_NEAR(h.first.real(), re, 1e-14);
  EXPECT_NEAR(h.first.imag(), im, 1e-14);
  EXPECT_NEAR(work, pi * h.first.imag(), 1e-13);  // work per cycle = π α1² Im{c_m}
  EXPECT_THROW((void)analysis::first_harmonic(std::vector<double>{1.0, 2.0}, 0.0, 1.0, 0.0), invalid_input);
}

TEST(blade_loads, vanish_for_uniform_pressure_and_follow_a_pressure_jump) {
  const auto c = cascade::flat_plate_case();
  const auto g = grid::make_c_grid(c.section, c.grid);
  const double theta = c.grid.stagger_deg * pi / 180.0;
  const Eigen::Vector2d ea = 0.3 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  const cascade::load_reference ref{0.7, 2.61, theta, ea, Eigen::Vector2d(-std::sin(theta), std::cos(theta))};
  const auto uniform = cascade::integrate_loads(g.grid, g.layout, [](int, int) { return 0.7; }, ref);
  EXPECT_NEAR(uniform.cl, 0.0, 1e-15);
  EXPECT_NEAR(uniform.cn, 0.0, 1e-15);
  EXPECT_NEAR(uniform.cm, 0.0, 1e-15);
  // A constant pressure difference Δ on the lower surface only: lift Δ·c/q normal to the chord
  // (flow along the chord), centre of pressure at mid-chord, so about x'/c = 0.3 the moment is
  // −(0.5 − 0.3)·lift: nose-down. Rounded edges make it approximate at the 1 % level.
  const double q = 0.5 * 2.61 * 2.61, delta = 0.01;
  const auto lower = cascade::integrate_loads(
      g.grid, g.layout, [&](int i, int) { return i <= g.layout.leading_edge ? 0.7 + delta : 0.7; }, ref);
  EXPECT_NEAR(lower.cl, delta / q, 0.01 * delta / q);
  EXPECT_EQ(lower.cn, lower.cl) << "the flow is along the chord: lift normal to it";
  EXPECT_NEAR(lower.cm, -0.2 * delta / q, 0.01 * delta / q);
}

}  // namespace
