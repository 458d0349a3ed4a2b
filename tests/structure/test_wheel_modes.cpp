// The whole row's mode analysis against exact answers: traveling waves and coupled modes of
// synthetic responses whose modes are known, the reduced-order wheel against the single
// blade's eq. 4 with c_m(σ_n) (tuned) and against uncoupled blades (mistuned), and the
// mistuning patterns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <complex>
#include <numbers>
#include <vector>

#include <tdflutter/analysis/traveling_waves.hpp>
#include <tdflutter/cascade/reduced_order_wheel.hpp>
#include <tdflutter/structure/mistuned_row.hpp>

namespace {

using namespace tdflutter;
using complex = std::complex<double>;
using std::numbers::pi;

/// N blades, wave n with s_n = ω_n(−ζ_n + i√(1−ζ_n²)) and amplitude A_n, plus a mean.
struct synthetic_row {
  int n = 6;
  std::vector<double> zeta = {0.02, -0.004, 0.011, 0.03, 0.007, 0.015};
  std::vector<double> omega = {5.0, 5.1, 4.95, 5.2, 4.9, 5.1};  // waves 1 and 5 at one |ω|
  std::vector<complex> amplitude = {{1e-3, 2e-4}, {-5e-4, 7e-4}, {3e-4, -6e-4}, {8e-4, 1e-4}, {-2e-4, -9e-4}, {6e-4, 5e-4}};
  double dtau = 2.0 * pi / 5.0 / 50.0;
  std::vector<std::vector<double>> alpha(std::size_t samples) const {
    std::vector<std::vector<double>> a(static_cast<std::size_t>(n), std::vector<double>(samples, 1e-4));
    for (int m = 0; m < n; ++m) {
      const double z = zeta[static_cast<std::size_t>(m)], w = omega[static_cast<std::size_t>(m)];
      const complex s(-z * w, w * std::sqrt(1.0 - z * z));
      for (int k = 0; k < n; ++k)
        for (std::size_t t = 0; t < samples; ++t)
          a[static_cast<std::size_t>(k)][t] +=
              std::real(amplitude[static_cast<std::size_t>(m)] * std::exp(s * (dtau * static_cast<double>(t))) *
                        std::polar(1.0, 2.0 * pi * k * m / n));
    }
    return a;
  }
};

TEST(traveling_waves, the_spatial_dft_and_a_complex_pencil_recover_every_wave) {
  const synthetic_row row;
  const auto waves = analysis::traveling_wave_modes(row.alpha(700), 0, row.dtau);
  ASSERT_EQ(waves.size(), 6u);
  for (const auto& w : waves) {
    ASSERT_TRUE(w.found) << w.index;
    EXPECT_NEAR(w.sigma_deg, 60.0 * w.index, 1e-12);
    EXPECT_NEAR(w.mode.damping_ratio, row.zeta[static_cast<std::size_t>(w.index)], 1e-9) << "wave " << w.index;
    const double z = row.zeta[static_cast<std::size_t>(w.index)];
    EXPECT_NEAR(w.mode.frequency, row.omega[static_cast<std::size_t>(w.index)] * std::sqrt(1.0 - z * z), 1e-8) << "wave " << w.index;
  }
}

TEST(traveling_waves, the_multichannel_pencil_finds_every_coupled_mode_and_its_wave) {
  const synthetic_row row;
  const auto modes = analysis::row_modes(row.alpha(700), 0, row.dtau);
  ASSERT_EQ(modes.size(), 6u);
  std::vector<int> seen(6, 0);
  for (const auto& m : modes) {
    const int n = m.dominant_wave;
    ++seen[static_cast<std::size_t>(n)];
    EXPECT_GT(m.wave_content[static_cast<std::size_t>(n)], 1.0 - 1e-8) << "a tuned row's mode is one traveling wave";
    EXPECT_NEAR(m.mode.damping_ratio, row.zeta[static_cast<std::size_t>(n)], 1e-7) << "wave " << n;
  }
  for (int n = 0; n < 6; ++n) EXPECT_EQ(seen[static_cast<std::size_t>(n)], 1) << "wave " << n;
}

// Alternate mistuning couples wave n with n + N/2: two modes of distinct poles in the same two
// waves, beside tuned waves whose n and N − n share one frequency.
TEST(traveling_waves, coupled_modes_of_a_mistuned_row_come_with_their_wave_content) {
  const int n = 6;
  const double dtau = 2.0 * pi / 5.0 / 50.0;
  struct mode {
    double zeta, omega;
    std::vector<complex> waves;
  };
  const std::vector<mode> modes = {{0.012, 5.0, {0, 0.8, 0, 0, complex(0, 0.6), 0}},
                                   {-0.003, 5.25, {0, -0.6, 0, 0, complex(0, 0.8), 0}},
                                   {0.02, 5.1, {0, 0, 1.0, 0, 0, 0}},
                                   {0.006, 5.1, {0, 0, 0, 0, 0, 1.0}},
                                   {0.009, 4.9, {1.0, 0, 0, 0, 0, 0}},
                                   {0.015, 4.8, {0, 0, 0, complex(0.3, 0.4), 0, 0}}};
  std::vector<std::vector<double>> alpha(n, std::vector<double>(700, 0.0));
  for (const auto& m : modes) {
    const complex s(-m.zeta * m.omega, m.omega * std::sqrt(1.0 - m.zeta * m.zeta));
    for (int k = 0; k < n; ++k)
      for (std::size_t t = 0; t < 700; ++t) {
        complex shape;
        for (int w = 0; w < n; ++w) shape += m.waves[static_cast<std::size_t>(w)] * std::polar(1.0, 2.0 * pi * k * w / n);
        alpha[static_cast<std::size_t>(k)][t] += 1e-3 * std::real(shape * std::exp(s * (dtau * static_cast<double>(t))));
      }
  }
  const auto found = analysis::row_modes(alpha, 0, dtau);
  ASSERT_EQ(found.size(), modes.size());
  for (const auto& m : modes) {
    const complex s(-m.zeta * m.omega, m.omega * std::sqrt(1.0 - m.zeta * m.zeta));
    const auto distance = [&](const analysis::row_mode& f) { return std::abs(complex(f.mode.growth_rate, f.mode.frequency) - s); };
    const analysis::row_mode* best = &found.front();
    for (const auto& f : found)
      if (distance(f) < distance(*best)) best = &f;
    EXPECT_LT(distance(*best), 1e-7 * std::abs(s));
    EXPECT_NEAR(best->mode.damping_ratio, m.zeta, 1e-7) << "omega " << m.omega;
    double total = 0.0;
    for (const auto& w : m.waves) total += std::norm(w);
    for (int w = 0; w < n; ++w)
      EXPECT_NEAR(best->wave_content[static_cast<std::size_t>(w)], std::norm(m.waves[static_cast<std::size_t>(w)]) / total, 1e-6)
          << "omega " << m.omega << ", wave " << w;
  }
}

// A randomly mistuned row: every mode a mixture of all the waves (random shapes), the poles
// scattered and close (Δω down to 0.6 % of ω), a mean. One real pencil over the blades finds
// every mode, its damping and its blade shape.
TEST(traveling_waves, the_pencil_over_all_blades_finds_the_modes_of_a_randomly_mistuned_row) {
  const int n = 6;
  const double dtau = 2.0 * pi / 5.0 / 50.0;
  const std::vector<double> zeta = {0.012, -0.003, 0.02, 0.006, 0.009, 0.0015};
  const std::vector<double> omega = {5.0, 5.03, 5.1, 4.93, 4.86, 5.17};
  std::uint32_t state = 12345u;  // a fixed LCG: the same shapes on every platform
  const auto uniform = [&] {
    state = 1664525u * state + 1013904223u;
    return static_cast<double>(state) / 4294967296.0 - 0.5;
  };
  std::vector<std::vector<complex>> shapes(n, std::vector<complex>(n));
  for (auto& shape : shapes)
    for (auto& x : shape) x = complex(uniform(), uniform());
  std::vector<std::vector<double>> alpha(n, std::vector<double>(900, 2e-4));
  for (int m = 0; m < n; ++m) {
    const double z = zeta[static_cast<std::size_t>(m)], w = omega[static_cast<std::size_t>(m)];
    const complex s(-z * w, w * std::sqrt(1.0 - z * z));
    for (int k = 0; k < n; ++k)
      for (std::size_t t = 0; t < 900; ++t)
        alpha[static_cast<std::size_t>(k)][t] +=
            1e-3 * std::real(shapes[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)] * std::exp(s * (dtau * static_cast<double>(t))));
  }
  std::printf("the waves' fit (row_modes) finds %zu candidates for %d blades\n", analysis::row_modes(alpha, 0, dtau).size(), n);
  const auto found = analysis::coupled_modes(alpha, 0, dtau);
  ASSERT_EQ(found.size(), static_cast<std::size_t>(n));
  for (int m = 0; m < n; ++m) {
    const double z = zeta[static_cast<std::size_t>(m)], w = omega[static_cast<std::size_t>(m)];
    const complex s(-z * w, w * std::sqrt(1.0 - z * z));
    const auto distance = [&](const analysis::row_mode& f) { return std::abs(complex(f.mode.growth_rate, f.mode.frequency) - s); };
    const analysis::row_mode* best = &found.front();
    for (const auto& f : found)
      if (distance(f) < distance(*best)) best = &f;
    // Exact data: the poles to round-off of the SVD; ζ of 1e-3 is resolved to 1e-8.
    EXPECT_LT(distance(*best), 1e-8 * std::abs(s)) << "mode " << m;
    EXPECT_NEAR(best->mode.damping_ratio, z, 1e-8) << "mode " << m;
    // The blade shape (the pole's amplitude per blade) is the synthetic shape: A_k = 1e-3 x_k / 2.
    ASSERT_EQ(best->mode.amplitude.size(), static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
      EXPECT_LT(std::abs(best->mode.amplitude[static_cast<std::size_t>(k)] - 0.5e-3 * shapes[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)]),
                1e-9)
          << "mode " << m << ", blade " << k;
    double content = 0.0;
    for (const double c : best->wave_content) content += c;
    EXPECT_NEAR(content, 1.0, 1e-12);
  }
  EXPECT_THROW((void)analysis::coupled_modes(std::vector<std::vector<double>>{alpha[0]}, 0, dtau), invalid_input);
}

// A release in one complex mode: its modal coordinate is one damped sinusoid of that mode's ζ and
// ω, whatever the shape's phases, with the other modes' small content projected out.
TEST(traveling_waves, the_modal_coordinate_of_a_mode_is_one_damped_sinusoid) {
  const int n = 5;
  const double dtau = 2.0 * pi / 5.0 / 60.0;
  const std::vector<complex> phi = {1.0, complex(0.3, -0.8), complex(-0.6, 0.2), complex(0.1, 0.9), complex(-0.4, -0.5)};
  const complex s(-0.004 * 5.0, 5.0 * std::sqrt(1.0 - 0.004 * 0.004));
  std::vector<std::vector<double>> alpha(n, std::vector<double>(1200, 0.0));
  for (int k = 0; k < n; ++k)
    for (std::size_t t = 0; t < 1200; ++t)
      alpha[static_cast<std::size_t>(k)][t] = 1e-3 * std::real(phi[static_cast<std::size_t>(k)] * std::exp(s * (dtau * static_cast<double>(t))));
  const auto q = analysis::modal_coordinate(alpha, 100, phi);
  ASSERT_EQ(q.size(), 1100u);
  const auto fit = analysis::fit_damped_sinusoid(q, dtau);
  EXPECT_NEAR(fit.damping_ratio, 0.004, 1e-9);
  EXPECT_NEAR(fit.frequency, s.imag(), 1e-8);
  EXPECT_THROW((void)analysis::modal_coordinate(alpha, 0, std::span<const complex>(phi).first(4)), invalid_input);
}

/// Influence coefficients that vary with k_b (so that the p-k iteration matters).
cascade::influence_coefficients synthetic_influence(double kb) {
  cascade::influence_coefficients c;
  c.reduced_frequency = kb;
  c.terms = {{-1, complex(0.02, 0.01) * kb, {}}, {0, complex(-0.12, 0.05) + 0.01 * kb, {}}, {1, complex(0.03, -0.02 * kb), {}},
             {2, complex(0.004, 0.002), {}}};
  return c;
}

structure::section_parameters light_blade(double v_star) {
  structure::section_parameters p;
  p.mass_ratio = 45.6;  // a light blade: strong aerodynamic coupling
  p.radius_of_gyration = 0.4311;
  p.damping_ratio = 0.001;
  p.reduced_speed = v_star;
  p.mach = 2.61;
  return p;
}

TEST(reduced_order_wheel, a_tuned_row_has_the_single_blade_root_of_every_traveling_wave) {
  const int n = 7;
  const structure::mistuned_row row{light_blade(0.9), std::vector<double>(n, 0.0)};
  const auto modes = cascade::reduced_order_wheel(row, synthetic_influence);
  ASSERT_EQ(modes.size(), static_cast<std::size_t>(n));
  const auto s = row.blade(0);
  const double m = s.mass()(0, 0), c = s.damping()(0, 0), k = s.stiffness()(0, 0), f = s.p.load_factor();
  for (int w = 0; w < n; ++w) {
    // eq. 4 of one blade with c_m(σ_w) at its own k_b: m p² + c p + k − f c_m = 0, fixed point in k_b.
    complex p(0.0, s.p.pitch_frequency());
    for (int it = 0; it < 200; ++it) {
      const complex cm = synthetic_influence(p.imag() / (2.0 * s.p.mach)).moment(360.0 * w / n);
      const complex disc = std::sqrt(complex(c * c) - 4.0 * m * (k - f * cm));
      const complex r1 = (-c + disc) / (2.0 * m), r2 = (-c - disc) / (2.0 * m);
      p = r1.imag() > 0.0 ? r1 : r2;
    }
    const cascade::wheel_mode* found = nullptr;
    for (const auto& x : modes)
      if (x.dominant_wave == w) found = &x;
    ASSERT_NE(found, nullptr) << "wave " << w;
    EXPECT_TRUE(found->converged);
    EXPECT_GT(found->wave_content[static_cast<std::size_t>(w)], 1.0 - 1e-10);
    EXPECT_NEAR(std::abs(found->p - p) / std::abs(p), 0.0, 1e-9) << "wave " << w;
  }
  for (std::size_t i = 1; i < modes.size(); ++i) EXPECT_LE(modes[i - 1].damping_ratio, modes[i].damping_ratio) << "least stable first";
}

TEST(reduced_order_wheel, uncoupled_mistuned_blades_keep_their_own_roots) {
  const std::vector<double> deviation = {0.03, -0.02, 0.01, -0.04, 0.0};
  const structure::mistuned_row row{light_blade(1.1), deviation};
  const auto own = [](double kb) {
    auto c = synthetic_influence(kb);
    c.terms = {{0, complex(-0.12, 0.05) + 0.01 * kb, {}}};  // each blade feels only its own motion
    return c;
  };
  const auto modes = cascade::reduced_order_wheel(row, own);
  ASSERT_EQ(modes.size(), deviation.size());
  for (std::size_t b = 0; b < deviation.size(); ++b) {
    const auto s = row.blade(static_cast<int>(b));
    const double m = s.mass()(0, 0), c = s.damping()(0, 0), k = s.stiffness()(0, 0), f = s.p.load_factor();
    complex p(0.0, s.p.pitch_frequency());
    for (int it = 0; it < 200; ++it) {
      const complex cm = own(p.imag() / (2.0 * s.p.mach)).moment(0.0);
      const complex disc = std::sqrt(complex(c * c) - 4.0 * m * (k - f * cm));
      const complex r1 = (-c + disc) / (2.0 * m), r2 = (-c - disc) / (2.0 * m);
      p = r1.imag() > 0.0 ? r1 : r2;
    }
    double closest = 1e300;
    for (const auto& x : modes) closest = std::min(closest, std::abs(x.p - p) / std::abs(p));
    EXPECT_LT(closest, 1e-9) << "blade " << b;
  }
}

TEST(mistuned_row, patterns_are_as_documented) {
  const auto a = structure::alternate_mistuning(6, 0.02);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(a[static_cast<std::size_t>(k)], k % 2 == 0 ? 0.02 : -0.02);
  const auto r1 = structure::random_mistuning(12, 0.03, 5), r2 = structure::random_mistuning(12, 0.03, 5),
             r3 = structure::random_mistuning(12, 0.03, 6);
  EXPECT_EQ(r1, r2) << "seeded: reproducible";
  EXPECT_NE(r1, r3);
  double mean = 0.0;
  for (double x : r1) mean += x;
  EXPECT_NEAR(mean, 0.0, 1e-15) << "the mean is removed";
  const structure::mistuned_row row{light_blade(1.0), {0.05, -0.05}};
  EXPECT_NEAR(row.blade(0).p.pitch_frequency() / row.nominal.pitch_frequency(), 1.05, 1e-14);
  EXPECT_NEAR(row.blade(1).p.pitch_frequency() / row.nominal.pitch_frequency(), 0.95, 1e-14);
  EXPECT_THROW((structure::mistuned_row{light_blade(1.0), {0.0, -0.6}}.validate()), invalid_input);
}

}  // namespace
