#pragma once
/// \file response.hpp  Damping and frequency of a sampled free response x(τ) = m + e^{λτ}(A cos ωτ
///                     + B sin ωτ): the log decrement over successive peaks and a least-squares
///                     damped-sinusoid fit over a window.

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
#if TDFLUTTER_DEFINITIONS
#include <Eigen/Dense>  // the fits' least squares (not needed by their declarations)
#endif
#include "tdflutter/core/error.hpp"

namespace tdflutter::analysis {

/// Damping ratio ζ (> 0 decaying, < 0 growing), damped angular frequency ω (τ units), growth
/// rate λ = −ζω/√(1−ζ²) (per τ), and the mean m about which the response oscillates.
struct damped_oscillation {
  double damping_ratio = 0.0;
  double frequency = 0.0;
  double growth_rate = 0.0;
  double mean = 0.0;
  double amplitude = 0.0;  ///< √(A² + B²) at the window's start (fit) or the first peak-to-peak/2
  int cycles = 0;          ///< full cycles in the window (log decrement: peak pairs used)
  double rms_residual = 0.0;  ///< fit only: RMS of data − model, relative to the amplitude
};

/// One oscillating mode of a multi-channel response: x_c(τ) ∋ Re{a_c e^{(λ + iω)τ}}·2.
struct damped_mode {
  double damping_ratio = 0.0;  ///< −λ/√(λ² + ω²): > 0 decaying
  double frequency = 0.0;      ///< ω (τ units), > 0
  double growth_rate = 0.0;    ///< λ
  std::vector<std::complex<double>> amplitude;  ///< per channel at the window's start (the real part's phasor)
  double weight = 0.0;         ///< Σ_c |a_c|/scale_c: the mode's share of the response
};

namespace detail {
/// ζ from the growth rate and damped frequency of x ∝ e^{λτ} cos ωτ: ζ = −λ/√(λ² + ω²).
TDFLUTTER_INLINE double damping_ratio(double lambda, double omega)
#if TDFLUTTER_DEFINITIONS
{ return -lambda / std::hypot(lambda, omega); }
#else
;
#endif
}  // namespace detail

/// Peaks (maxima and minima, parabolically interpolated) of x sampled every dtau; the amplitude
/// of each half cycle is half the peak-to-peak difference of successive extrema (this removes a
/// constant mean); ln(amplitude) against time is fitted by least squares, which gives λ; ω from
/// the mean spacing of the extrema. Needs at least 4 extrema.
TDFLUTTER_INLINE damped_oscillation log_decrement(std::span<const double> x, double dtau)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<double> t, v;
  for (std::size_t n = 1; n + 1 < x.size(); ++n) {
    const double a = x[n - 1], b = x[n], c = x[n + 1];
    if ((b > a && b >= c) || (b < a && b <= c)) {
      const double curvature = a - 2.0 * b + c;
      const double shift = curvature != 0.0 ? 0.5 * (a - c) / curvature : 0.0;
      t.push_back((static_cast<double>(n) + shift) * dtau);
      v.push_back(b - 0.25 * (a - c) * shift);
    }
  }
  if (t.size() < 4)
    throw invalid_input("log_decrement: " + std::to_string(t.size()) + " extrema in the window; need >= 4");
  // Half-cycle amplitudes at the midpoint times of successive extrema.
  const std::size_t m = t.size() - 1;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(m), 2);
  Eigen::VectorXd y(static_cast<Eigen::Index>(m));
  for (std::size_t k = 0; k < m; ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    a(r, 0) = 1.0;
    a(r, 1) = 0.5 * (t[k] + t[k + 1]);
    y[r] = std::log(0.5 * std::abs(v[k + 1] - v[k]));
  }
  const Eigen::Vector2d c = a.colPivHouseholderQr().solve(y);
  damped_oscillation r;
  r.growth_rate = c[1];
  r.frequency = std::numbers::pi * static_cast<double>(m) / (t.back() - t.front());
  r.damping_ratio = detail::damping_ratio(r.growth_rate, r.frequency);
  r.amplitude = 0.5 * std::abs(v[1] - v[0]);
  r.cycles = static_cast<int>(m / 2);
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) sum += 0.5 * (v[k] + v[k + 1]);
  r.mean = sum / static_cast<double>(m);
  return r;
}
#else
;
#endif

/// Least-squares fit of m + e^{λτ}(A cos ωτ + B sin ωτ) to x sampled every dtau (τ from the
/// first sample): Gauss–Newton with step halving on (λ, ω), the linear parameters (m, A, B)
/// solved exactly at every iterate (variable projection), started from the log decrement.
TDFLUTTER_INLINE damped_oscillation fit_damped_sinusoid(std::span<const double> x, double dtau)
#if TDFLUTTER_DEFINITIONS
{
  const damped_oscillation start = log_decrement(x, dtau);
  const auto n = static_cast<Eigen::Index>(x.size());
  const Eigen::Map<const Eigen::VectorXd> data(x.data(), n);
  struct projection {
    Eigen::Vector3d linear;
    Eigen::VectorXd residual;
    double cost;
  };
  const auto project = [&](double lambda, double omega) {
    Eigen::MatrixXd basis(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double tau = static_cast<double>(i) * dtau, e = std::exp(lambda * tau);
      basis(i, 0) = 1.0;
      basis(i, 1) = e * std::cos(omega * tau);
      basis(i, 2) = e * std::sin(omega * tau);
    }
    projection p;
    p.linear = basis.colPivHouseholderQr().solve(data);
    p.residual = data - basis * p.linear;
    p.cost = p.residual.squaredNorm();
    return p;
  };
  double lambda = start.growth_rate, omega = start.frequency;
  projection best = project(lambda, omega);
  for (int iteration = 0; iteration < 50; ++iteration) {
    // Jacobian of the residual in (λ, ω) by central differences of the projected problem.
    const double hl = 1e-6 * std::max(std::abs(omega), 1e-3), hw = 1e-6 * std::max(std::abs(omega), 1e-3);
    Eigen::MatrixXd j(n, 2);
    j.col(0) = (project(lambda + hl, omega).residual - project(lambda - hl, omega).residual) / (2.0 * hl);
    j.col(1) = (project(lambda, omega + hw).residual - project(lambda, omega - hw).residual) / (2.0 * hw);
    const Eigen::Vector2d delta = j.colPivHouseholderQr().solve(-best.residual);
    double scale = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
      const projection trial = project(lambda + scale * delta[0], omega + scale * delta[1]);
      if (trial.cost < best.cost) {
        lambda += scale * delta[0];
        omega += scale * delta[1];
        best = trial;
        improved = true;
        break;
      }
    }
    if (!improved || std::abs(scale * delta[1]) < 1e-13 * std::abs(omega)) break;
  }
  damped_oscillation r;
  r.growth_rate = lambda;
  r.frequency = std::abs(omega);
  r.damping_ratio = detail::damping_ratio(lambda, r.frequency);
  r.mean = best.linear[0];
  r.amplitude = std::hypot(best.linear[1], best.linear[2]);
  r.cycles = static_cast<int>(r.frequency * static_cast<double>(n - 1) * dtau / (2.0 * std::numbers::pi));
  r.rms_residual = std::sqrt(best.cost / static_cast<double>(n)) / std::max(r.amplitude, 1e-300);
  return r;
}
#else
;
#endif

}  // namespace tdflutter::analysis
