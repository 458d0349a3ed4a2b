#pragma once
/// \file influence.hpp  Aerodynamic influence coefficients of a cascade as plain values: C_k, the
///                      load on blade 0 per radian of blade k's pitch, and what they give — c_m and
///                      c_l at any interblade phase angle, and between runs at any k_b.
///
/// Superposition (linear in the amplitude): with blade k pitching as α₁ e^{i(ωτ + kσ)} (blade k
/// leads blade 0 by kσ, docs/conventions.md), blade 0 feels
///   c(σ) = Σ_k C_k e^{ikσ}.
/// An influence run moves only the window's reference blade; by the row's translation symmetry
/// the load it causes on blade d is the load blade −d's motion causes on blade 0, so C_k is the
/// run's load on blade −k (influence_run.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::cascade {

/// C_k of one neighbour: first harmonics per radian of blade k's pitch, relative to that pitch
/// (Re in phase with α_k, Im with α_k'), of blade 0's moment (about its elastic axis, nose-up +)
/// and lift (normal to the mean chord).
struct influence_term {
  int k = 0;
  std::complex<double> cm, cl;
};

/// Every C_k of one influence run at one k_b, k ascending.
struct influence_coefficients {
  double reduced_frequency = 0.0;
  std::vector<influence_term> terms;
  int passages = 0;       ///< of the window
  int cycles = 0;         ///< forced cycles run
  bool periodic = false;  ///< the cycle-to-cycle criterion was met within the cap

  /// Blade 0's (c_m, c_l) when every blade pitches at interblade phase angle σ (degrees).
  [[nodiscard]] std::pair<std::complex<double>, std::complex<double>> at(double sigma_deg) const {
    const double sigma = sigma_deg * std::numbers::pi / 180.0;
    std::complex<double> cm, cl;
    for (const auto& t : terms) {
      const std::complex<double> phase = std::polar(1.0, t.k * sigma);
      cm += t.cm * phase;
      cl += t.cl * phase;
    }
    return {cm, cl};
  }
  [[nodiscard]] std::complex<double> moment(double sigma_deg) const { return at(sigma_deg).first; }

  /// C_k of neighbour k (zero outside the window).
  [[nodiscard]] influence_term of(int k) const {
    for (const auto& t : terms)
      if (t.k == k) return t;
    return {k, {}, {}};
  }
  /// max_k |C_k| of the moment: the scale on which the coefficients are compared.
  [[nodiscard]] double largest_moment() const {
    double m = 0.0;
    for (const auto& t : terms) m = std::max(m, std::abs(t.cm));
    return m;
  }
};

/// The Lagrange weights at `kb` of the (at most) three runs nearest in k_b: what C_k, and any
/// quantity linear in them such as c_m(σ), are interpolated with (each C_k is a smooth function
/// of k_b). Without allocation: the boundary k_b,F(σ) evaluates them some 10⁵ times.
struct frequency_weights {
  std::array<std::size_t, 3> run{};
  std::array<double, 3> weight{};
  std::size_t count = 0;

  /// Σ weight · value(run) for a value per run.
  template <class Value>
  [[nodiscard]] auto apply(Value&& value) const {
    auto sum = weight[0] * value(run[0]);
    for (std::size_t a = 1; a < count; ++a) sum += weight[a] * value(run[a]);
    return sum;
  }
};

/// The same for any `count` runs whose k_b is `kb_of(n)` (aerodynamic matrices, …).
template <class KbOf>
[[nodiscard]] frequency_weights nearest_weights(std::size_t count, KbOf&& kb_of, double kb) {
  if (count == 0) throw invalid_input("interpolate_in_frequency: no runs to interpolate between");
  frequency_weights w;
  const auto distance = [&](std::size_t n) { return std::abs(kb_of(n) - kb); };
  for (std::size_t n = 0; n < count; ++n) {  // insertion into the three nearest, nearest first
    std::size_t at = std::min<std::size_t>(w.count, 2);
    if (w.count == 3 && distance(n) >= distance(w.run[2])) continue;
    while (at > 0 && distance(n) < distance(w.run[at - 1])) {
      w.run[at] = w.run[at - 1];
      --at;
    }
    w.run[at] = n;
    w.count = std::min<std::size_t>(w.count + 1, 3);
  }
  for (std::size_t a = 0; a < w.count; ++a) {
    w.weight[a] = 1.0;
    for (std::size_t b = 0; b < w.count; ++b)
      if (b != a) w.weight[a] *= (kb - kb_of(w.run[b])) / (kb_of(w.run[a]) - kb_of(w.run[b]));
  }
  return w;
}

[[nodiscard]] TDFLUTTER_INLINE frequency_weights nearest_weights(const std::vector<influence_coefficients>& runs, double kb)
#if TDFLUTTER_DEFINITIONS
{
  return nearest_weights(runs.size(), [&](std::size_t n) { return runs[n].reduced_frequency; }, kb);
}
#else
;
#endif

/// C_k at `kb` from runs at other k_b: the Lagrange polynomial through the (at most) three runs
/// nearest in k_b, term by term. Runs of narrower windows count as zero beyond their window (the
/// sweep's root runs leave out blades whose C_k the wider runs showed to vanish); the result has
/// the widest window's terms. With one run, that run.
[[nodiscard]] TDFLUTTER_INLINE influence_coefficients interpolate_in_frequency(const std::vector<influence_coefficients>& runs,
                                                                               double kb)
#if TDFLUTTER_DEFINITIONS
{
  const auto w = nearest_weights(runs, kb);
  const auto widest = std::max_element(runs.begin(), runs.end(), [](auto& a, auto& b) { return a.terms.size() < b.terms.size(); });
  influence_coefficients r = *widest;
  r.reduced_frequency = kb;
  for (auto& t : r.terms) {
    t.cm = w.apply([&](std::size_t a) { return runs[a].of(t.k).cm; });
    t.cl = w.apply([&](std::size_t a) { return runs[a].of(t.k).cl; });
  }
  return r;
}
#else
;
#endif

/// The passages of an influence window: `below` and `above` the reference blade.
struct influence_window {
  int below = 0;
  int above = 0;
  [[nodiscard]] int passages() const { return below + above + 1; }
  /// One passage fewer on each side (the blades the Mach wedge reaches, without the check blades).
  [[nodiscard]] influence_window narrowed() const { return {below - 1, above - 1}; }
  /// The neighbour offset d (−below … above) of passage j of the periodic window (j = 0 is the
  /// reference blade; passages beyond `above` wrap to the blades below).
  [[nodiscard]] int offset(int j) const { return j <= above ? j : j - passages(); }
};

/// The C_k of a window run from the loads it measured: `moment[j]`, `lift[j]` on passage j's
/// blade per radian of the reference blade's pitch (first harmonics relative to that pitch).
/// Passage j is neighbour d = window.offset(j), and the load on blade d is C_{−d}.
[[nodiscard]] TDFLUTTER_INLINE influence_coefficients from_window_loads(double reduced_frequency, const influence_window& window,
                                                                        const std::vector<std::complex<double>>& moment,
                                                                        const std::vector<std::complex<double>>& lift)
#if TDFLUTTER_DEFINITIONS
{
  const auto n = static_cast<std::size_t>(window.passages());
  if (moment.size() != n || lift.size() != n)
    throw invalid_input("from_window_loads: " + std::to_string(moment.size()) + " moments and " +
                        std::to_string(lift.size()) + " lifts for a window of " + std::to_string(n) + " passages");
  influence_coefficients c;
  c.reduced_frequency = reduced_frequency;
  c.passages = window.passages();
  for (std::size_t j = 0; j < n; ++j) c.terms.push_back({-window.offset(static_cast<int>(j)), moment[j], lift[j]});
  std::sort(c.terms.begin(), c.terms.end(), [](const auto& a, const auto& b) { return a.k < b.k; });
  return c;
}
#else
;
#endif

}  // namespace tdflutter::cascade
