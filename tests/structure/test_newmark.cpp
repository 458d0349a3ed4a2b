// Newmark constant-average-acceleration integrator against exact SDOF/MDOF results.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "tdflutter/structure/newmark.hpp"
#include "tdflutter/structure/typical_section.hpp"

using namespace tdflutter;
using structure::newmark;
using Mat1 = Eigen::Matrix<double, 1, 1>;

namespace {
Mat1 scalar(double v) { return Mat1::Constant(v); }
using std::numbers::pi;
}  // namespace

TEST(Newmark, UndampedFreeVibrationConservesEnergyOver1000Periods) {
  const double omega = 3.0, dt = 2.0 * pi / omega / 20.0;
  const newmark<>::stepper<1> st(scalar(2.0), scalar(0.0), scalar(2.0 * omega * omega), dt);
  auto s = st.start(scalar(1.0), scalar(0.5), scalar(0.0));
  const double e0 = st.energy(s);
  double worst = 0.0;
  for (int n = 0; n < 1000 * 20; ++n) {
    st.step(s, scalar(0.0));
    worst = std::max(worst, std::abs(st.energy(s) - e0) / e0);
  }
  EXPECT_LT(worst, 1e-12) << "relative energy drift over 1000 periods";
}

// The trapezoidal rule maps a free oscillation's phase per step ωΔτ to 2 atan(ωΔτ/2): the
// measured period over 1000 periods must match that formula (and so elongate as Ω²/12).
TEST(Newmark, PeriodErrorIsTheSchemesExactFormula) {
  for (const int steps : {10, 20, 40}) {
    const double omega = 1.0, dt = 2.0 * pi / omega / steps;
    const newmark<>::stepper<1> st(scalar(1.0), scalar(0.0), scalar(1.0), dt);
    auto s = st.start(scalar(1.0), scalar(0.0), scalar(0.0));
    // Upward zero crossings of x, interpolated linearly (the discrete solution is an exact
    // sampled cosine, so fit the phase instead: count crossings to get the period).
    std::vector<double> crossings;
    double previous = s.x[0];
    for (int n = 1; n <= 1000 * steps * 11 / 10; ++n) {
      st.step(s, scalar(0.0));
      if (previous < 0.0 && s.x[0] >= 0.0) crossings.push_back((n - 1 + previous / (previous - s.x[0])) * dt);
      previous = s.x[0];
    }
    ASSERT_GT(crossings.size(), 900u);
    const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    const double theory = 2.0 * pi * dt / (2.0 * std::atan(omega * dt / 2.0));
    EXPECT_NEAR(measured / theory, 1.0, 1e-6) << steps << " steps per period";
    const double elongation = measured / (2.0 * pi / omega) - 1.0, leading = std::pow(omega * dt, 2) / 12.0;
    EXPECT_NEAR(elongation / leading, 1.0, 0.1) << steps << " steps per period";
  }
}

// m x'' + c x' + k x = F sin(Ωt): the exact response (transient + steady) at t = 10, and the
// observed order of the error as Δt halves.
TEST(Newmark, DampedForcedSdofConvergesAtOrderTwo) {
  const double m = 1.3, c = 0.4, k = 5.0, force = 0.7, big_omega = 1.7, x0 = 0.2, v0 = -0.1, t_end = 10.0;
  const double wn = std::sqrt(k / m), zeta = c / (2.0 * std::sqrt(k * m)), wd = wn * std::sqrt(1.0 - zeta * zeta);
  // Steady part X sin(Ωt − φ), transient e^{−ζω t}(A cos ω_d t + B sin ω_d t).
  const double den = std::hypot(k - m * big_omega * big_omega, c * big_omega);
  const double amp = force / den, phi = std::atan2(c * big_omega, k - m * big_omega * big_omega);
  const double a = x0 + amp * std::sin(phi);
  const double b = (v0 + zeta * wn * a - amp * big_omega * std::cos(phi)) / wd;
  const double exact = amp * std::sin(big_omega * t_end - phi) +
                       std::exp(-zeta * wn * t_end) * (a * std::cos(wd * t_end) + b * std::sin(wd * t_end));
  std::vector<double> errors;
  for (const int n : {100, 200, 400, 800}) {
    const double dt = t_end / n;
    const newmark<>::stepper<1> st(scalar(m), scalar(c), scalar(k), dt);
    auto s = st.start(scalar(x0), scalar(v0), scalar(0.0));
    for (int step = 1; step <= n; ++step) st.step(s, scalar(force * std::sin(big_omega * step * dt)));
    errors.push_back(std::abs(s.x[0] - exact));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    EXPECT_NEAR(order, 2.0, 0.1) << "refinement " << i;
  }
  EXPECT_LT(errors.back(), 2e-4);  // 800 steps over 10 time units
}

// Newmark's other members keep their published character: γ = ½, β = 1/6 (linear acceleration)
// is second order too; γ > ½ damps a free oscillation.
TEST(Newmark, OtherFamilyMembers) {
  using linear_acceleration = newmark<std::ratio<1, 2>, std::ratio<1, 6>>;
  using damped = newmark<std::ratio<6, 10>, std::ratio<3025, 10000>>;  // γ = 0.6, β = (γ+½)²/4
  const double dt = 2.0 * pi / 40.0;
  linear_acceleration::stepper<1> la(scalar(1.0), scalar(0.0), scalar(1.0), dt);
  damped::stepper<1> dm(scalar(1.0), scalar(0.0), scalar(1.0), dt);
  auto s1 = la.start(scalar(1.0), scalar(0.0), scalar(0.0));
  auto s2 = dm.start(scalar(1.0), scalar(0.0), scalar(0.0));
  for (int n = 0; n < 40 * 50; ++n) {
    la.step(s1, scalar(0.0));
    dm.step(s2, scalar(0.0));
  }
  EXPECT_NEAR(la.energy(s1), 0.5, 1e-3);  // conditionally stable, no amplitude error at Ω = 0.157
  EXPECT_LT(dm.energy(s2), 0.5 * 0.9);    // numerical damping of γ > ½
}

TEST(TypicalSection, PitchSectionIsThePapersEquationFour) {
  structure::section_parameters p;
  p.reduced_speed = 0.8;
  p.damping_ratio = 0.02;
  const structure::pitch_section s(p);
  const double r = p.radius_of_gyration, mach = p.mach, v = p.reduced_speed;
  EXPECT_DOUBLE_EQ(s.mass()(0, 0), r * r / 4.0);
  EXPECT_DOUBLE_EQ(s.damping()(0, 0), p.damping_ratio * r * r * mach / v);
  EXPECT_DOUBLE_EQ(s.stiffness()(0, 0), std::pow(r * mach / v, 2));
  EXPECT_DOUBLE_EQ(s.forces({0.0, 0.1})[0], 2.0 * 0.1 * mach * mach / (pi * p.mass_ratio));
  // ω_α = 2M/V* in τ units and the damping ratio is ζ_α.
  EXPECT_NEAR(std::sqrt(s.stiffness()(0, 0) / s.mass()(0, 0)), p.pitch_frequency(), 1e-14);
  EXPECT_NEAR(s.damping()(0, 0) / (2.0 * std::sqrt(s.stiffness()(0, 0) * s.mass()(0, 0))), 0.02, 1e-14);
}

TEST(TypicalSection, PitchPlungeReducesToPitchAndHasItsModalFrequencies) {
  structure::section_parameters p;
  const structure::pitch_plunge_section uncoupled(p, 0.0, 0.5);
  const structure::pitch_section pitch(p);
  EXPECT_DOUBLE_EQ(uncoupled.mass()(1, 1), pitch.mass()(0, 0));
  EXPECT_DOUBLE_EQ(uncoupled.stiffness()(1, 1), pitch.stiffness()(0, 0));
  EXPECT_DOUBLE_EQ(uncoupled.forces({0.3, 0.1})[1], pitch.forces({0.3, 0.1})[0]);
  // Coupled section: a free response projected on each mode oscillates at that mode's ω.
  const structure::pitch_plunge_section s(p, 0.2, 0.6);
  // Its modes in closed form: λ = ω² are the roots of det(K − λM) = 0, a quadratic, and
  // (K − λM)φ = 0 gives φ from K's and M's first rows, scaled to φᵀMφ = 1.
  const Eigen::Matrix2d m = s.mass(), k = s.stiffness();
  const double qa = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0), qc = k(0, 0) * k(1, 1) - k(0, 1) * k(1, 0);
  const double qb = -(k(0, 0) * m(1, 1) + k(1, 1) * m(0, 0) - k(0, 1) * m(1, 0) - k(1, 0) * m(0, 1));
  const double root = std::sqrt(qb * qb - 4.0 * qa * qc);
  const Eigen::Vector2d lambda((-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa));
  const Eigen::Vector2d omega = lambda.cwiseSqrt();
  Eigen::Matrix2d phi;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d v(-(k(0, 1) - lambda[i] * m(0, 1)), k(0, 0) - lambda[i] * m(0, 0));
    phi.col(i) = v / std::sqrt(v.dot(m * v));
  }
  const double dt = 2.0 * pi / omega[1] / 400.0;
  const newmark<>::stepper<2> st(s.mass(), s.damping(), s.stiffness(), dt);
  auto state = st.start(phi.col(0) + phi.col(1), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  const double e0 = st.energy(state);
  const int n = 4000;
  for (int step = 0; step < n; ++step) st.step(state, Eigen::Vector2d::Zero());
  const Eigen::Vector2d modal = phi.transpose() * s.mass() * state.x;  // M-orthonormal modes
  for (int mode = 0; mode < 2; ++mode) {
    const double discrete = 2.0 * std::atan(omega[mode] * dt / 2.0) / dt;  // the scheme's frequency
    EXPECT_NEAR(modal[mode], std::cos(discrete * n * dt), 1e-9) << "mode " << mode;
  }
  EXPECT_NEAR(st.energy(state), e0, 1e-11 * e0);  // round-off over 4000 steps
}

TEST(TypicalSection, RejectsNonPhysicalParameters) {
  structure::section_parameters p;
  p.mass_ratio = -1.0;
  EXPECT_THROW(structure::pitch_section{p}, invalid_input);
  p = {};
  p.reduced_speed = 0.0;
  EXPECT_THROW(structure::pitch_section{p}, invalid_input);
  p = {};
  EXPECT_THROW(structure::pitch_plunge_section(p, 0.5, 1.0), invalid_input);  // |x_α| ≥ r_α
}
