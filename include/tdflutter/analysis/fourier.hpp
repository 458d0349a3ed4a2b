#pragma once
/// \file fourier.hpp  First harmonic of a periodic signal over one full cycle.

#include <cmath>
#include <complex>
#include <numbers>
#include <span>
#include <string>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::analysis {

/// Mean and first harmonic of f over one cycle, relative to a reference motion sin(ωτ + φ):
///   f(τ) ≈ mean + Re{h}·sin(ωτ + φ) + Im{h}·cos(ωτ + φ).
/// With the reference the blade's own pitch α = α₀ + α₁ sin(ωτ + φ) and f = c_m / α₁, h is the
/// paper's complex moment per radian: Re in phase with α, Im in phase with α' (for pitch,
/// Im > 0 means the flow does work on the blade: unstable).
struct harmonic {
  double mean = 0.0;
  std::complex<double> first{0.0, 0.0};
};

/// From N ≥ 3 samples f_n = f(τ₀ + nΔτ), n = 0 … N−1, covering exactly one period (NΔτ = 2π/ω).
/// The trapezoidal rule on a full period is exact for every harmonic below N/2, so h is exact to
/// round-off for band-limited signals.
[[nodiscard]] TDFLUTTER_INLINE harmonic first_harmonic(std::span<const double> f, double tau0, double omega, double phase)
#if TDFLUTTER_DEFINITIONS
{
  const auto n = f.size();
  if (n < 3) throw invalid_input("first_harmonic: need at least 3 samples per cycle, got " + std::to_string(n));
  const double dtau = 2.0 * std::numbers::pi / omega / static_cast<double>(n);
  harmonic h;
  double s = 0.0, c = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double arg = omega * (tau0 + static_cast<double>(k) * dtau) + phase;
    h.mean += f[k];
    s += f[k] * std::sin(arg);
    c += f[k] * std::cos(arg);
  }
  h.mean /= static_cast<double>(n);
  h.first = {2.0 * s / static_cast<double>(n), 2.0 * c / static_cast<double>(n)};
  return h;
}
#else
;
#endif

}  // namespace tdflutter::analysis
