#pragma once
/// \file traveling_waves.hpp  The modes of a whole row from one free response of all N blades:
///                            traveling waves of a tuned row by the spatial DFT, coupled modes
///                            of a mistuned row by the multi-channel matrix pencil, and each
///                            mode's content in traveling waves.
///
/// A traveling wave of interblade phase angle σ_n = 2πn/N moves blade k as
/// α_k = Re{A e^{sτ} e^{ikσ_n}} (blade k leads blade 0 by kσ_n, docs/conventions.md). Its spatial
/// DFT a_n(τ) = (1/N) Σ_k α_k e^{−ikσ_n} is A/2 e^{sτ}: the positive frequency. The conjugate
/// half of the wave N−n lands at n too, as a negative frequency; so a complex pencil of a_n that
/// keeps the sign of the frequency separates the two (analysis/matrix_pencil.hpp), even when
/// their frequencies are nearly equal.

#include <algorithm>
#include <cmath>
#include <complex>
#include <concepts>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "tdflutter/analysis/matrix_pencil.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::analysis {

/// a_n(τ) for every n, from sample `from` on: dft[n][t] = (1/N) Σ_k alpha[k][from + t] e^{−2πikn/N}.
template <std::floating_point Real>
[[nodiscard]] std::vector<std::vector<std::complex<double>>> spatial_dft(const std::vector<std::vector<Real>>& alpha,
                                                                       std::size_t from = 0) {
  const auto n = alpha.size();
  if (n < 2) throw invalid_input("spatial_dft: need at least two blades, got " + std::to_string(n));
  const std::size_t length = alpha[0].size();
  for (const auto& a : alpha)
    if (a.size() != length || length <= from) throw invalid_input("spatial_dft: the blades' histories differ in length or are empty");
  std::vector<std::vector<std::complex<double>>> dft(n, std::vector<std::complex<double>>(length - from));
  for (std::size_t m = 0; m < n; ++m)
    for (std::size_t k = 0; k < n; ++k) {
      const std::complex<double> w =
          std::polar(1.0 / static_cast<double>(n), -2.0 * std::numbers::pi * static_cast<double>((k * m) % n) / static_cast<double>(n));
      for (std::size_t t = from; t < length; ++t) dft[m][t - from] += w * static_cast<double>(alpha[k][t]);
    }
  return dft;
}

/// The unscaled spatial DFT of a blade shape: Σ_k x_k e^{−2πikm/N} for every wave m.
[[nodiscard]] TDFLUTTER_INLINE std::vector<std::complex<double>> wave_sums(std::span<const std::complex<double>> shape)
#if TDFLUTTER_DEFINITIONS
{
  const auto n = shape.size();
  std::vector<std::complex<double>> s(n);
  for (std::size_t m = 0; m < n; ++m)
    for (std::size_t k = 0; k < n; ++k)
      s[m] += shape[k] * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>((k * m) % n) / static_cast<double>(n));
  return s;
}
#else
;
#endif

/// The share of each traveling wave n in a mode shape (complex amplitude per blade, positive
/// frequency): |Σ_k a_k e^{−2πikn/N}|² normalised to sum 1.
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> wave_content(std::span<const std::complex<double>> shape)
#if TDFLUTTER_DEFINITIONS
{
  const auto sums = wave_sums(shape);
  std::vector<double> c(sums.size(), 0.0);
  double total = 0.0;
  for (std::size_t m = 0; m < sums.size(); ++m) total += c[m] = std::norm(sums[m]);
  if (total > 0.0)
    for (auto& x : c) x /= total;
  return c;
}
#else
;
#endif

/// The share of each traveling wave from a mode's wave amplitudes: |A_n|² normalised to sum 1.
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> wave_content_of(std::span<const std::complex<double>> waves)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<double> c;
  double total = 0.0;
  for (const auto& a : waves) total += std::norm(a);
  for (const auto& a : waves) c.push_back(total > 0.0 ? std::norm(a) / total : 0.0);
  return c;
}
#else
;
#endif

/// The index of the largest entry.
[[nodiscard]] TDFLUTTER_INLINE int dominant(const std::vector<double>& content)
#if TDFLUTTER_DEFINITIONS
{
  int best = 0;
  for (std::size_t m = 1; m < content.size(); ++m)
    if (content[m] > content[static_cast<std::size_t>(best)]) best = static_cast<int>(m);
  return best;
}
#else
;
#endif

/// One traveling-wave mode of a tuned row.
struct wave_mode {
  int index = 0;           ///< n
  double sigma_deg = 0.0;  ///< σ_n = 360° n/N
  damped_mode mode;        ///< ζ, ω (τ units); amplitude[0]: A/2 at the window's start
  bool found = false;      ///< a pole of positive frequency was fitted
};

/// Every traveling wave of a tuned row of N = alpha.size() blades from one free response
/// (sampled every dtau, from sample `from`): a complex pencil of order `order` on each a_n, the
/// heaviest pole of positive frequency.
///
/// This and row_modes are templates (over the sample type) for the reason matrix_pencil is.
template <std::floating_point Real>
[[nodiscard]] std::vector<wave_mode> traveling_wave_modes(const std::vector<std::vector<Real>>& alpha, std::size_t from, double dtau,
                                                          int order = 4) {
  const auto dft = spatial_dft(alpha, from);
  const auto n = static_cast<int>(alpha.size());
  std::vector<wave_mode> w(static_cast<std::size_t>(n));
  for (int m = 0; m < n; ++m) {
    auto& x = w[static_cast<std::size_t>(m)];
    x.index = m;
    x.sigma_deg = 360.0 * m / n;
    for (const auto& p : complex_pencil(dft[static_cast<std::size_t>(m)], dtau, order))
      if (p.frequency > 0.0) {  // heaviest first
        x.mode = p;
        x.found = true;
        break;
      }
  }
  return w;
}

/// One coupled mode of a (mistuned) row.
struct row_mode {
  damped_mode mode;                             ///< ζ, ω of its heaviest wave; amplitude: per blade
  std::vector<std::complex<double>> waves;      ///< its amplitude in each traveling wave n (positive frequency)
  std::vector<double> wave_content;             ///< share of each traveling wave n
  int dominant_wave = 0;                        ///< n of the largest share
};

/// The coupled modes of a row (tuned or mistuned) from the blades' free responses, heaviest first.
///
/// Why not one multi-channel pencil of all blades: the waves n and N−n of a nearly tuned row
/// have nearly equal frequencies (4e-4 apart on the flat plate) and different damping, and a
/// real pencil over ~10 cycles cannot tell their poles apart (measured: a spurious ζ < 0 where
/// both are stable). In wave coordinates they do not meet: wave n sits at +ω in a_n, the
/// conjugate of wave N−n at −ω. So each a_n gets a complex pencil of `order`. The heaviest pole
/// of positive frequency of each a_n is a mode — or the same mode seen in another wave, when it
/// lies within `same`·|s| of a mode already found that has no content in this wave (strongly
/// coupled waves, e.g. n and n + N/2 under alternate mistuning). The weaker poles (≥
/// `significant` of their channel's heaviest) join the nearest mode within `tolerance`·|s| that
/// has no content in their wave (a mode's share in a wave it is not mostly in), or are modes of
/// their own. `same` must lie below the closest distinct poles: on the tuned flat plate (12
/// blades, V* = 0.6) waves 6 and 7 are 7.5e-5·|s| apart, waves 0 and 1 5e-5; with one tolerance
/// of 1e-4 they were taken for one mode and the least stable one hidden.
template <std::floating_point Real>
[[nodiscard]] std::vector<row_mode> row_modes(const std::vector<std::vector<Real>>& alpha, std::size_t from, double dtau, int order = 6,
                                              double significant = 0.1, double tolerance = 1e-4, double same = 1e-5) {
  const auto dft = spatial_dft(alpha, from);
  const auto n = dft.size();
  struct candidate {
    std::size_t wave;
    damped_mode mode;
  };
  std::vector<candidate> heaviest, weaker;
  for (std::size_t m = 0; m < n; ++m) {
    std::vector<damped_mode> positive;
    for (auto& p : complex_pencil(dft[m], dtau, order))
      if (p.frequency > 0.0) positive.push_back(std::move(p));
    for (std::size_t q = 0; q < positive.size(); ++q)
      if (q == 0) heaviest.push_back({m, positive[0]});
      else if (positive[q].weight >= significant * positive[0].weight) weaker.push_back({m, positive[q]});
  }
  const auto by_weight = [](const auto& x, const auto& y) { return x.mode.weight > y.mode.weight; };
  std::stable_sort(heaviest.begin(), heaviest.end(), by_weight);
  std::stable_sort(weaker.begin(), weaker.end(), by_weight);
  std::vector<row_mode> modes;
  const auto pole_of = [](const damped_mode& m) { return std::complex<double>(m.growth_rate, m.frequency); };
  const auto place = [&](const candidate& c, double within) {
    const auto s = pole_of(c.mode);
    std::size_t best = modes.size();
    for (std::size_t i = 0; i < modes.size(); ++i) {
      const double d = std::abs(pole_of(modes[i].mode) - s);
      if (modes[i].waves[c.wave] == std::complex<double>() && d <= within * std::abs(s) &&
          (best == modes.size() || d < std::abs(pole_of(modes[best].mode) - s)))
        best = i;
    }
    if (best == modes.size()) {  // a mode of its own, its ζ and ω from this pole
      row_mode r;
      r.waves.assign(n, {});
      r.mode = c.mode;
      modes.push_back(std::move(r));
    }
    modes[best].waves[c.wave] = c.mode.amplitude[0];
  };
  for (const auto& c : heaviest) place(c, same);
  for (const auto& c : weaker) place(c, tolerance);
  for (auto& r : modes) {
    r.wave_content = wave_content_of(r.waves);
    r.dominant_wave = dominant(r.wave_content);
    // The blade shape: the inverse DFT of the wave amplitudes (a_n = Σ_k x_k e^{−ikσ_n}/N).
    r.mode.amplitude.assign(n, {});
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t m = 0; m < n; ++m)
        r.mode.amplitude[k] += r.waves[m] * std::polar(1.0, 2.0 * std::numbers::pi * static_cast<double>((k * m) % n) / static_cast<double>(n));
    r.mode.weight = 0.0;
    for (const auto& a : r.waves) r.mode.weight += std::abs(a);
  }
  std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) { return a.mode.weight > b.mode.weight; });
  return modes;
}

/// The coupled modes of a row from one multi-channel real pencil over its blades (every blade's
/// α from sample `from` a channel), heaviest first: the `count` heaviest oscillating poles
/// (default N) of `order` complex exponentials (default 2N + 16: each mode's pair, and room for
/// what is not a mode, so that it does not bend the modes' poles).
///
/// Why beside row_modes: row_modes fits each traveling wave on its own and so assumes every mode
/// lies near a few waves; a random mistuning mixes all of them, and row_modes then finds more
/// candidates than blades (12 blades, 2 % scatter: 32). Here no wave structure is assumed — each
/// mode's blade shape is its amplitude per channel, its wave content the DFT of that shape — but
/// all N modes must be told apart in one fit: the record must be long against 1/Δω of the two
/// closest (measured on that row: 60 free cycles resolve it, 13 do not). Needs the record's
/// samples (after decimation to `max_samples` per channel) ≥ 6 × order; the default order is
/// lowered to that on short records.
template <std::floating_point Real>
[[nodiscard]] std::vector<row_mode> coupled_modes(const std::vector<std::vector<Real>>& alpha, std::size_t from, double dtau,
                                                  int order = 0, std::size_t count = 0, std::size_t max_samples = 960) {
  const auto n = alpha.size();
  if (n < 2) throw invalid_input("coupled_modes: need at least two blades, got " + std::to_string(n));
  std::vector<std::span<const Real>> channels;
  for (const auto& a : alpha) {
    if (a.size() != alpha[0].size() || a.size() <= from)
      throw invalid_input("coupled_modes: the blades' histories differ in length or are empty");
    channels.emplace_back(a.data() + from, a.size() - from);
  }
  if (order <= 0) order = std::min(2 * static_cast<int>(n) + 16, detail::largest_order(alpha[0].size() - from, max_samples));
  if (count == 0) count = n;
  auto poles = matrix_pencil<Real>(channels, dtau, order, max_samples);  // oscillating only, heaviest first
  if (poles.size() > count) poles.resize(count);
  std::vector<row_mode> modes;
  for (auto& p : poles) {
    row_mode r;
    r.mode = std::move(p);  // amplitude: per blade
    r.waves = wave_sums(r.mode.amplitude);
    for (auto& a : r.waves) a /= static_cast<double>(n);  // a_n = Σ_k x_k e^{−ikσ_n}/N, as spatial_dft
    r.wave_content = wave_content_of(r.waves);
    r.dominant_wave = dominant(r.wave_content);
    modes.push_back(std::move(r));
  }
  return modes;
}

/// The modal coordinate of a blade shape φ in the row's response, from sample `from` on:
/// q(τ) = Re(φᴴ α(τ)) / |φ|². A record that holds mostly the mode of shape φ (a release in it)
/// is a single damped sinusoid in q, whatever φ's phases, so the existing one-channel fits
/// (fit_damped_sinusoid, log_decrement) give its damping. Why not the pencil over all blades
/// there: it may split one mode whose first cycles are not yet exponential (the flow's own
/// transient after the release) into two close poles — measured on a random 4-blade row: poles
/// at ζ = 1.33e-3 and 2.5e-4 for a mode that q gives as 1.168e-3 by every fit and pencil order.
template <std::floating_point Real>
[[nodiscard]] std::vector<double> modal_coordinate(const std::vector<std::vector<Real>>& alpha, std::size_t from,
                                                   std::span<const std::complex<double>> shape) {
  if (shape.size() != alpha.size() || alpha.empty())
    throw invalid_input("modal_coordinate: a shape of " + std::to_string(shape.size()) + " blades for " + std::to_string(alpha.size()));
  double norm = 0.0;
  for (const auto& x : shape) norm += std::norm(x);
  if (!(norm > 0.0)) throw invalid_input("modal_coordinate: the shape is zero");
  const std::size_t length = alpha[0].size();
  for (const auto& a : alpha)
    if (a.size() != length || length <= from) throw invalid_input("modal_coordinate: the blades' histories differ in length or are empty");
  std::vector<double> q(length - from, 0.0);
  for (std::size_t k = 0; k < alpha.size(); ++k)
    for (std::size_t t = from; t < length; ++t) q[t - from] += (std::conj(shape[k]) * static_cast<double>(alpha[k][t])).real() / norm;
  return q;
}

#if defined(TDFLUTTER_SEPARATE_COMPILATION)  // this project's programs: compiled once (samples/common/instances/)
extern template std::vector<row_mode> coupled_modes<double>(const std::vector<std::vector<double>>&, std::size_t, double, int,
                                                            std::size_t, std::size_t);
extern template std::vector<wave_mode> traveling_wave_modes<double>(const std::vector<std::vector<double>>&, std::size_t, double, int);
extern template std::vector<row_mode> row_modes<double>(const std::vector<std::vector<double>>&, std::size_t, double, int, double,
                                                        double, double);
#endif

}  // namespace tdflutter::analysis
