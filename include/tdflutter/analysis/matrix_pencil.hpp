#pragma once
/// \file matrix_pencil.hpp  Several damped modes at once from several channels of one free
///                          response: the multi-channel matrix pencil (Hua & Sarkar 1990).
///
/// Each channel y_c(τ_n) = Σ_i a_ci z_iⁿ (+ noise), z_i = e^{s_i Δτ}: the channels' Hankel
/// matrices stacked, their SVD truncated to the model order (the dominant right singular
/// vectors span the signal), and the shift between the vectors' first and last rows gives the z_i
/// as eigenvalues; the amplitudes a_ci from least squares on the Vandermonde matrix. A coupled
/// pitch–plunge response (α, h/b) holds two modes and a mean: order 5.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/analysis/response.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <concepts>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::analysis {

namespace detail {
/// Every pole s_i (τ units) of a pencil of `order` and its amplitude per channel (unscaled).
struct pencil_poles {
  Eigen::VectorXcd s;
  Eigen::MatrixXcd amplitude;  ///< order × channels
  std::vector<double> scale;   ///< per channel: the RMS the Hankel rows were divided by
};

/// The decimation of a channel of `length` samples to at most `max_samples`: every stride-th.
TDFLUTTER_INLINE std::size_t decimation_stride(std::size_t length, std::size_t max_samples)
#if TDFLUTTER_DEFINITIONS
{
  return std::max<std::size_t>(1, (length + max_samples - 1) / max_samples);
}
#else
;
#endif

/// The largest order a record of `length` samples (decimated to `max_samples`) holds: the
/// Hankel matrices' N/3 rows must be at least twice the order.
TDFLUTTER_INLINE int largest_order(std::size_t length, std::size_t max_samples)
#if TDFLUTTER_DEFINITIONS
{
  return static_cast<int>(length / decimation_stride(length, max_samples) / 6);
}
#else
;
#endif

/// The pencil of real or complex channels: the same algebra, the eigenvalues taken complex.
template <class Scalar>
pencil_poles pencil(std::span<const std::span<const Scalar>> channels, double dtau, int order, std::size_t max_samples) {
  using matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  if (channels.empty()) throw invalid_input("matrix_pencil: no channels");
  const std::size_t length = channels[0].size();
  for (const auto& c : channels)
    if (c.size() != length) throw invalid_input("matrix_pencil: the channels have different lengths");
  const std::size_t stride = decimation_stride(length, max_samples);
  const auto n = static_cast<Eigen::Index>(length / stride);
  const Eigen::Index rows = n / 3;  // L in N/3 … N/2 keeps the noise sensitivity lowest
  if (order < 1 || rows < 2 * order)
    throw invalid_input("matrix_pencil: " + std::to_string(n) + " samples are too few for order " + std::to_string(order));
  const double step = dtau * static_cast<double>(stride);
  const auto nc = static_cast<Eigen::Index>(channels.size());
  const auto at = [&](Eigen::Index c, Eigen::Index k) {
    return channels[static_cast<std::size_t>(c)][static_cast<std::size_t>(k) * stride];
  };
  pencil_poles p;
  p.scale.assign(channels.size(), 1.0);
  matrix y(nc * (n - rows), rows + 1);
  for (Eigen::Index c = 0; c < nc; ++c) {
    double ss = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) ss += std::norm(at(c, k));
    const double scale = ss > 0.0 ? std::sqrt(ss / static_cast<double>(n)) : 1.0;
    p.scale[static_cast<std::size_t>(c)] = scale;
    for (Eigen::Index r = 0; r < n - rows; ++r)
      for (Eigen::Index k = 0; k <= rows; ++k) y(c * (n - rows) + r, k) = at(c, r + k) / scale;
  }
  // Jacobi rather than divide-and-conquer: the Hankel matrix has at most a few hundred columns,
  // where both take milliseconds, and BDCSVD with the complete orthogonal decompositions (real
  // and complex) was about 110 s of mode_fits.cpp's compile. The column-pivoting QR that
  // preconditions it also solves the two least-squares problems below: V1 has full column rank
  // (m is at most the numerical rank), and so has the Vandermonde matrix of distinct poles.
  const Eigen::JacobiSVD<matrix> svd(y, Eigen::ComputeThinV);
  const Eigen::Index m = std::min<Eigen::Index>(order, svd.rank());
  // y = U Σ Vᴴ: the rows of y, shifted copies of the exponentials' samples, span the columns of
  // conj(V) (for real channels V itself).
  const matrix v = svd.matrixV().leftCols(m).conjugate();
  const matrix v1 = v.topRows(rows), v2 = v.bottomRows(rows);
  const matrix shift = v1.colPivHouseholderQr().solve(v2);  // V1⁺ V2 (m × m)
  const Eigen::MatrixXcd shift_t = shift.transpose().template cast<std::complex<double>>();
  const Eigen::VectorXcd z = Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(shift_t, false).eigenvalues();
  // Amplitudes: least squares of every channel on z_iⁿ.
  Eigen::MatrixXcd vandermonde(n, m), data(n, nc);
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 0; i < m; ++i) vandermonde(k, i) = std::pow(z[i], static_cast<double>(k));
  for (Eigen::Index c = 0; c < nc; ++c)
    for (Eigen::Index k = 0; k < n; ++k) data(k, c) = at(c, k);
  p.amplitude = vandermonde.colPivHouseholderQr().solve(data);  // m × channels
  p.s.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) p.s[i] = std::log(z[i]) / step;
  return p;
}

/// The damped_mode of pole i (amplitudes per channel and the weight Σ|a_c|/scale_c).
TDFLUTTER_INLINE damped_mode mode_of(const pencil_poles& p, Eigen::Index i)
#if TDFLUTTER_DEFINITIONS
{
  damped_mode mode;
  const std::complex<double> s = p.s[i];
  mode.growth_rate = s.real();
  mode.frequency = s.imag();
  mode.damping_ratio = -s.real() / std::abs(s);
  for (Eigen::Index c = 0; c < p.amplitude.cols(); ++c) {
    mode.amplitude.push_back(p.amplitude(i, c));
    mode.weight += std::abs(p.amplitude(i, c)) / p.scale[static_cast<std::size_t>(c)];
  }
  return mode;
}
#else
;
#endif
}  // namespace detail

/// The modes (oscillating ones only, ω > 0; the mean and real exponentials are fitted, not
/// returned) of `channels` sampled every `dtau`, heaviest first. `order` counts complex
/// exponentials (2 per oscillating mode, 1 per mean); samples are decimated to at most
/// `max_samples` per channel. Channels are scaled by their RMS so none dominates by its units.
///
/// The two fits are function templates (over the sample type, double unless named) so that
/// Eigen's SVD and eigensolvers are compiled only where a pencil is fitted: called from inline
/// functions they were instantiated in every translation unit that included the library, which
/// was 60–90 s of each one's compile (BDCSVD then, real and complex: 55 s at -O0).
template <std::floating_point Real = double>
std::vector<damped_mode> matrix_pencil(std::span<const std::span<const std::type_identity_t<Real>>> channels, double dtau, int order,
                                       std::size_t max_samples = 480) {
  const auto p = detail::pencil<Real>(channels, dtau, order, max_samples);
  const double step = dtau * static_cast<double>(detail::decimation_stride(channels[0].size(), max_samples));
  std::vector<damped_mode> modes;
  for (Eigen::Index i = 0; i < p.s.size(); ++i)
    if (p.s[i].imag() > 1e-9 / step) modes.push_back(detail::mode_of(p, i));  // not the conjugate, the mean, real exponentials
  std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) { return a.weight > b.weight; });
  return modes;
}

/// The poles of one complex signal x(τ_n) = Σ_i a_i e^{s_i τ_n}: both signs of frequency are
/// kept (a traveling wave's positive and negative frequencies are different modes), heaviest
/// first; damping_ratio = −Re s/|s| and `frequency` = Im s (negative for the backward content).
template <std::floating_point Real = double>
std::vector<damped_mode> complex_pencil(std::span<const std::complex<std::type_identity_t<Real>>> x, double dtau, int order,
                                        std::size_t max_samples = 480) {
  const std::span<const std::complex<Real>> one[] = {x};
  const auto p = detail::pencil<std::complex<Real>>(one, dtau, order, max_samples);
  std::vector<damped_mode> modes;
  for (Eigen::Index i = 0; i < p.s.size(); ++i) modes.push_back(detail::mode_of(p, i));
  std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) { return a.weight > b.weight; });
  return modes;
}

#if defined(TDFLUTTER_SEPARATE_COMPILATION)  // this project's programs: compiled once (samples/common/instances/)
extern template std::vector<damped_mode> matrix_pencil<double>(std::span<const std::span<const double>>, double, int, std::size_t);
extern template std::vector<damped_mode> complex_pencil<double>(std::span<const std::complex<double>>, double, int, std::size_t);
#endif

}  // namespace tdflutter::analysis
