// The p-k method against exact answers: the structure alone, a pitch section whose aerodynamics
// has a closed-form flutter point, and a pitch-plunge section under quasi-steady (piston-theory)
// loads, whose aeroelastic system is an ODE with directly computable eigenvalues. And the
// multi-channel matrix pencil on an exact two-mode signal.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "tdflutter/analysis/matrix_pencil.hpp"
#include "tdflutter/analysis/pk_flutter.hpp"
#include "tdflutter/structure/newmark.hpp"
#include "tdflutter/structure/typical_section.hpp"

using namespace tdflutter;
using complex = std::complex<double>;

namespace {

structure::section_parameters section(double v_star, double mu = 456.0) {
  structure::section_parameters p;
  p.mass_ratio = mu;
  p.reduced_speed = v_star;
  return p;
}

// Piston theory on an isolated plate of unit chord pitching about x_a, plunging ξ = h/b
// (positive down): c_n = (4/M)[α + α'(½ − x_a)/M + ξ'/(2M)], c_m = −(4/M)[(½ − x_a)(α + ξ'/(2M))
// + α'(⅓ − x_a + x_a²)/M] (τ = t a₁/c). As loads = A0 q + B q', q = (ξ, α).
struct piston_theory {
  double mach = 2.61, axis = 0.3;
  [[nodiscard]] Eigen::Matrix2d stiffness_part() const {
    const double i1 = 0.5 - axis;
    return (Eigen::Matrix2d() << 0.0, 4.0 / mach, 0.0, -4.0 / mach * i1).finished();
  }
  [[nodiscard]] Eigen::Matrix2d rate_part() const {
    const double i1 = 0.5 - axis, i2 = 1.0 / 3.0 - axis + axis * axis, m2 = mach * mach;
    return (Eigen::Matrix2d() << 2.0 / m2, 4.0 * i1 / m2, -2.0 * i1 / m2, -4.0 * i2 / m2).finished();
  }
  // Harmonic q̂ e^{iωτ}, ω = 2 M k_b: loads (A0 + 2iM k_b B) q̂.
  [[nodiscard]] Eigen::Matrix2cd operator()(double kb) const {
    return stiffness_part().cast<complex>() + complex(0.0, 2.0 * mach * kb) * rate_part().cast<complex>();
  }
};

// The four p of a two-DOF system M q'' + C q' + K q = 0 (q = q̂ e^{pτ}), found without an
// eigensolver: the roots of the quartic det(M p² + C p + K) = 0 by Weierstrass' simultaneous
// iteration (Durand–Kerner), each polished by Newton's method on the quartic.
std::array<complex, 4> quadratic_eigenvalues(const Eigen::Matrix2d& m, const Eigen::Matrix2d& c, const Eigen::Matrix2d& k) {
  // (a2 p² + a1 p + a0)(b2 p² + b1 p + b0) as the coefficients of p⁰ … p⁴.
  const auto times = [](double a2, double a1, double a0, double b2, double b1, double b0) {
    return std::array<double, 5>{a0 * b0, a1 * b0 + a0 * b1, a2 * b0 + a1 * b1 + a0 * b2, a2 * b1 + a1 * b2, a2 * b2};
  };
  const auto diagonal = times(m(0, 0), c(0, 0), k(0, 0), m(1, 1), c(1, 1), k(1, 1));
  const auto coupling = times(m(0, 1), c(0, 1), k(0, 1), m(1, 0), c(1, 0), k(1, 0));
  std::array<double, 5> q{};  // monic: q[4] = 1
  for (std::size_t i = 0; i < 5; ++i) q[i] = (diagonal[i] - coupling[i]) / (diagonal[4] - coupling[4]);
  const auto value = [&](complex p) { return (((p + q[3]) * p + q[2]) * p + q[1]) * p + q[0]; };
  const auto slope = [&](complex p) { return ((4.0 * p + 3.0 * q[3]) * p + 2.0 * q[2]) * p + q[1]; };
  double bound = 0.0;  // every root lies within 1 + max |q_i| (Cauchy)
  for (std::size_t i = 0; i < 4; ++i) bound = std::max(bound, std::abs(q[i]));
  std::array<complex, 4> p;
  for (std::size_t i = 0; i < 4; ++i) p[i] = (1.0 + bound) * std::pow(complex(0.4, 0.9), static_cast<int>(i));
  for (int sweep = 0; sweep < 500; ++sweep) {
    double change = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      complex others = 1.0;
      for (std::size_t j = 0; j < 4; ++j)
        if (j != i) others *= p[i] - p[j];
      const complex step = value(p[i]) / others;
      p[i] -= step;
      change = std::max(change, std::abs(step) / std::max(std::abs(p[i]), 1e-300));
    }
    if (change < 1e-15) break;
  }
  for (auto& root : p)
    for (int n = 0; n < 3; ++n) root -= value(root) / slope(root);
  return p;
}

// The largest growth rate of M q'' + (C − D B) q' + (K − D A0) q = 0 at V*.
double direct_growth(double v_star, double mu, double x_alpha, double omega_ratio, const piston_theory& aero) {
  const structure::pitch_plunge_section s(section(v_star, mu), x_alpha, omega_ratio);
  const Eigen::Matrix<double, 2, 2> d = analysis::detail::load_map(s);
  double growth = -1e300;
  for (const complex p : quadratic_eigenvalues(s.mass(), s.damping() - d * aero.rate_part(), s.stiffness() - d * aero.stiffness_part()))
    growth = std::max(growth, p.real());
  return growth;
}

}  // namespace

TEST(pk_flutter, with_no_aerodynamics_the_modes_are_the_structures) {
  auto p = section(1.3);
  p.damping_ratio = 0.02;
  const structure::pitch_plunge_section s(p, 0.2, 0.6, 0.01);
  const auto none = [](double) { return Eigen::Matrix2cd::Zero().eval(); };
  const auto modes = analysis::pk_modes(s, none);
  // The exact eigenvalues of the damped structure.
  const auto exact = quadratic_eigenvalues(s.mass(), s.damping(), s.stiffness());
  ASSERT_EQ(modes.size(), 2u);
  for (const auto& m : modes) {
    double nearest = 1e300;
    for (const complex e : exact) nearest = std::min(nearest, std::abs(e - m.p));
    EXPECT_LT(nearest, 1e-12 * std::abs(m.p));
    EXPECT_TRUE(m.converged);
    EXPECT_GT(m.damping_ratio, 0.0);
  }
  EXPECT_LT(modes[0].frequency_ratio, modes[1].frequency_ratio);
}

// Pitch alone with m_α(k) = m0 + m1 k + i(c0 − c1 k): neutral where Im m_α = 0, k_F = c0/c1,
// and there (r_α M/V*)² = (r_α M k_F)² + (2M²/πμ) Re m_α(k_F) (eq. 4 with α = e^{iωτ}, ω = 2Mk).
TEST(pk_flutter, a_pitch_section_flutters_where_its_closed_form_says) {
  const double m0 = -0.6, m1 = 0.2, c0 = 0.3, c1 = 0.25;
  const auto aero = [&](double k) {
    Eigen::Matrix<complex, 2, 1> a;
    a << 0.0, complex(m0 + m1 * k, c0 - c1 * k);
    return a;
  };
  const structure::section_parameters p = section(1.0);
  const double kf = c0 / c1, r = p.radius_of_gyration, mach = p.mach;
  const double v_exact = r * mach / std::sqrt(std::pow(r * mach * kf, 2) + p.load_factor() * (m0 + m1 * kf));
  std::vector<double> speeds;
  for (double v = 0.3; v <= 2.0; v += 0.1) speeds.push_back(v);
  const auto make = [&](double v) { return structure::pitch_section(section(v)); };
  const auto sweep = analysis::pk_sweep(make, aero, speeds);
  ASSERT_NE(sweep.first(), nullptr);
  std::printf("pitch section: p-k V*_F = %.12f, closed form %.12f; k_b,F = %.10f (exact %.10f)\n", sweep.first()->reduced_speed,
              v_exact, sweep.first()->reduced_frequency, kf);
  EXPECT_NEAR(sweep.first()->reduced_speed, v_exact, 1e-8 * v_exact);
  EXPECT_NEAR(sweep.first()->reduced_frequency, kf, 1e-7);
}

// Quasi-steady loads make the aeroelastic system an ODE: its eigenvalues cross the axis where
// the p-k method's neutral point is (the p-k is exact at Re p = 0 for any A(k)).
TEST(pk_flutter, bending_torsion_under_piston_theory_matches_the_direct_eigenvalues) {
  const double mu = 50.0, x_alpha = 0.2, ratio = 0.8;
  const piston_theory aero;
  std::vector<double> speeds;
  for (double v = 0.5; v <= 12.0; v *= 1.1) speeds.push_back(v);
  const auto make = [&](double v) { return structure::pitch_plunge_section(section(v, mu), x_alpha, ratio); };
  const auto sweep = analysis::pk_sweep(make, aero, speeds);
  ASSERT_NE(sweep.first(), nullptr) << "a coupled-mode flutter within V* = 0.5 … 12";
  // The direct crossing by bisection on the growth rate.
  double lo = speeds.front(), hi = speeds.back();
  ASSERT_LT(direct_growth(lo, mu, x_alpha, ratio, aero), 0.0);
  ASSERT_GT(direct_growth(hi, mu, x_alpha, ratio, aero), 0.0);
  for (int n = 0; n < 200 && hi - lo > 1e-13 * hi; ++n)
    (direct_growth(0.5 * (lo + hi), mu, x_alpha, ratio, aero) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const auto& f = *sweep.first();
  std::printf("piston theory, mu = %.0f, x_alpha = %.2f, omega_h/omega_alpha = %.2f: p-k V*_F = %.10f (mode %d, "
              "omega/omega_alpha = %.5f, xi/alpha = %.4f at %.1f deg), direct %.10f\n",
              mu, x_alpha, ratio, f.reduced_speed, f.mode, f.frequency_ratio, std::abs(f.shape[0]),
              std::arg(f.shape[0]) * 180.0 / std::numbers::pi, lo);
  EXPECT_NEAR(f.reduced_speed, lo, 1e-7 * lo);
}

TEST(matrix_pencil, recovers_two_damped_modes_and_a_mean_from_two_channels) {
  const double dtau = 0.01, l1 = -0.02, w1 = 1.3, l2 = 0.005, w2 = 2.1;
  std::vector<double> a, b;
  for (int n = 0; n < 3000; ++n) {
    const double t = n * dtau;
    a.push_back(0.1 + 0.7 * std::exp(l1 * t) * std::cos(w1 * t + 0.3) + 0.2 * std::exp(l2 * t) * std::sin(w2 * t));
    b.push_back(-0.01 + 0.05 * std::exp(l1 * t) * std::sin(w1 * t) + 0.4 * std::exp(l2 * t) * std::cos(w2 * t - 1.0));
  }
  const std::vector<std::span<const double>> channels{a, b};
  const auto modes = analysis::matrix_pencil(channels, dtau, 5);
  ASSERT_EQ(modes.size(), 2u);
  const auto& m1 = modes[0].frequency < modes[1].frequency ? modes[0] : modes[1];
  const auto& m2 = modes[0].frequency < modes[1].frequency ? modes[1] : modes[0];
  EXPECT_NEAR(m1.growth_rate, l1, 1e-9);
  EXPECT_NEAR(m1.frequency, w1, 1e-9);
  EXPECT_NEAR(m2.growth_rate, l2, 1e-9);
  EXPECT_NEAR(m2.frequency, w2, 1e-9);
  EXPECT_NEAR(2.0 * std::abs(m1.amplitude[0]), 0.7, 1e-8);  // the real signal is 2 Re{a z^n}
  EXPECT_NEAR(2.0 * std::abs(m2.amplitude[1]), 0.4, 1e-8);
  EXPECT_LT(m2.damping_ratio, 0.0);
}

TEST(matrix_pencil, too_few_samples_for_the_order_is_a_clear_error) {
  const std::vector<double> a(20, 1.0);
  const std::vector<std::span<const double>> channels{a};
  EXPECT_THROW((void)analysis::matrix_pencil(channels, 0.1, 5), invalid_input);
}

// An undamped bending-torsion section conserves its energy under Newmark's average acceleration
// (the coupled mass matrix included) over 1000 periods of its slower mode.
TEST(pk_flutter, an_undamped_two_dof_section_conserves_energy_over_1000_periods) {
  const structure::pitch_plunge_section s(section(1.0), 0.25, 0.7);
  const auto w = analysis::natural_frequencies(s);
  const int per_period = 40;
  const double dt = 2.0 * std::numbers::pi / w[1] / per_period;
  const long steps = static_cast<long>(std::ceil(1000.0 * w[1] / w[0])) * per_period;
  const structure::newmark<>::stepper<2> st(s.mass(), s.damping(), s.stiffness(), dt);
  auto state = st.start(Eigen::Vector2d(0.01, 0.02), Eigen::Vector2d(0.0, 0.01), Eigen::Vector2d::Zero());
  const double e0 = st.energy(state);
  double worst = 0.0;
  for (long n = 0; n < steps; ++n) {
    st.step(state, Eigen::Vector2d::Zero());
    worst = std::max(worst, std::abs(st.energy(state) - e0) / e0);
  }
  // The scheme conserves energy exactly, so the drift is round-off: at most one rounding per
  // step, N·ε = 1.9e-11 (measured 1.3e-12 without FMA contraction, below 1e-12 with it). Any
  // numerical damping (Newmark with γ > 1/2, HHT-α) drifts by orders of magnitude more.
  const double round_off = static_cast<double>(steps) * std::numeric_limits<double>::epsilon();
  std::printf("2-DOF section, %ld steps (1000 periods of the slower mode): relative energy drift %.3g (N eps = %.2g)\n", steps,
              worst, round_off);
  EXPECT_LT(worst, round_off);
}
