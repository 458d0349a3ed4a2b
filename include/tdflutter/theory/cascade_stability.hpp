#pragma once
/// \file cascade_stability.hpp  What the linear theory says about pitch flutter of the tuned row:
///                              the least stable interblade phase angle and the reduced
///                              frequency where the aerodynamic damping vanishes.
///
/// With only the two neighbours acting (supersonic_cascade.hpp), the pitching moment's imaginary
/// part is a first-degree trigonometric polynomial in σ,
///   Im c_m(σ) = Im C₀ + A cos σ + S sin σ,  A = Im C₊₁ + Im C₋₁,  S = Re C₊₁ − Re C₋₁,
/// so its maximum over σ is Im C₀ + √(A² + S²) at σ = atan2(S, A), exactly: the least stable σ
/// needs no σ grid. The flutter boundary k_b,F(σ) is the root in k_b of Im c_m(σ; k_b); the
/// row's (the worst over all σ) is the root of the maximum over σ.

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/theory/supersonic_cascade.hpp"

namespace tdflutter::theory {

/// The σ where Im{c_m} is largest for one set of pitching influence coefficients.
struct least_stable_phase {
  double sigma_rad = 0.0;     ///< in [0, 2π)
  double im_moment = 0.0;     ///< Im{c_m} there
};

[[nodiscard]] TDFLUTTER_INLINE least_stable_phase least_stable(const influence& pitching)
#if TDFLUTTER_DEFINITIONS
{
  const complex up = pitching.of(+1).moment, down = pitching.of(-1).moment;
  const double a = up.imag() + down.imag(), s = up.real() - down.real();
  double sigma = std::atan2(s, a);
  if (sigma < 0.0) sigma += 2.0 * std::numbers::pi;
  return {sigma, pitching.of(0).moment.imag() + std::hypot(a, s)};
}
#else
;
#endif

/// The root of f in k_b: the first sign change from + to − on the geometric scan k_lo·rᵐ ≤ k_hi,
/// refined by regula falsi (Illinois) to |f| < tolerance; NaN if f never changes sign there.
[[nodiscard]] TDFLUTTER_INLINE double first_downward_root(const std::function<double(double)>& f, double k_lo = 0.05,
                                                          double k_hi = 8.0, double ratio = 1.25, double tolerance = 1e-10)
#if TDFLUTTER_DEFINITIONS
{
  double a = k_lo, fa = f(a);
  double b = a, fb = fa;
  for (;;) {
    if (a >= k_hi) return NAN;
    b = std::min(a * ratio, k_hi);
    fb = f(b);
    if (fa > 0.0 && fb <= 0.0) break;
    a = b, fa = fb;
  }
  if (fb == 0.0) return b;
  double k = b - fb * (b - a) / (fb - fa);
  for (int n = 0; n < 100; ++n) {
    const double fk = f(k);
    if (std::abs(fk) < tolerance || b - a < 1e-13 * b) return k;
    if (fk > 0.0) {
      a = k, fa = fk;
      fb *= 0.5;  // Illinois: the retained end's weight halves, so convergence stays superlinear
    } else {
      b = k, fb = fk;
      fa *= 0.5;
    }
    k = b - fb * (b - a) / (fb - fa);
  }
  return k;
}
#else
;
#endif

/// The k_b at which first_downward_root evaluates its scan (the same doubles, in order): what a
/// caller can solve ahead, in parallel, for the root finders below.
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> scan_points(double k_lo = 0.05, double k_hi = 8.0, double ratio = 1.25)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<double> k{k_lo};
  while (k.back() < k_hi) k.push_back(std::min(k.back() * ratio, k_hi));
  return k;
}
#else
;
#endif

/// The pitching solution at a k_b: a supersonic_cascade's solve, or a cache of them.
using pitch_solver = std::function<influence(double)>;

/// k_b,F at one σ: the k_b where Im{c_m}(σ) of pitch changes from + (unstable, low k_b) to −
/// (stable); NaN if it does not in [0.05, 8].
[[nodiscard]] TDFLUTTER_INLINE double crossing_reduced_frequency(const pitch_solver& solve, double sigma_rad)
#if TDFLUTTER_DEFINITIONS
{
  return first_downward_root([&](double k) { return solve(k).at(sigma_rad).moment.imag(); });
}
#else
;
#endif
/// The same about `pivot`, solved by `theory`.
[[nodiscard]] TDFLUTTER_INLINE double crossing_reduced_frequency(const supersonic_cascade& theory, double sigma_rad, double pivot)
#if TDFLUTTER_DEFINITIONS
{
  return crossing_reduced_frequency([&](double k) { return theory.solve(k, {1.0, 0.0, pivot}); }, sigma_rad);
}
#else
;
#endif

/// The row's flutter boundary over all σ: the k_b where max_σ Im{c_m} changes sign, and the σ
/// that flutters there first.
struct flutter_boundary {
  double reduced_frequency = NAN;
  double sigma_rad = NAN;
};

[[nodiscard]] TDFLUTTER_INLINE flutter_boundary worst_crossing(const pitch_solver& solve)
#if TDFLUTTER_DEFINITIONS
{
  flutter_boundary b;
  b.reduced_frequency = first_downward_root([&](double k) { return least_stable(solve(k)).im_moment; });
  if (std::isfinite(b.reduced_frequency)) b.sigma_rad = least_stable(solve(b.reduced_frequency)).sigma_rad;
  return b;
}
#else
;
#endif
[[nodiscard]] TDFLUTTER_INLINE flutter_boundary worst_crossing(const supersonic_cascade& theory, double pivot)
#if TDFLUTTER_DEFINITIONS
{
  return worst_crossing([&](double k) { return theory.solve(k, {1.0, 0.0, pivot}); });
}
#else
;
#endif

}  // namespace tdflutter::theory
