#pragma once
/// \file matrix_pencil.hpp  Several damped modes at once from several channels of one free
///                          response: the multi-channel matrix pencil (Hua & Sarkar 1990).
///
/// Each channel y_c(τ_n) = Σ_i a_ci z_iⁿ (+ noise), z_i = e^{s_i Δτ}: the channels' Hankel
/// matrices stacked, their SVD truncated to the model order (the dominant right singular
/// vectors span the signal), and the shift between the vectors' first and last rows gives the z_i
/// as eigenvalues; the amplitudes a_ci from least squares on the Vandermonde matrix. A coupled
/// pitch–plunge response (α, h/b) holds two modes and a mean: order 5.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <span>
#include <string>
#include <vector>

#include "tdflutter/analysis/response.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::analysis {

/// The modes (oscillating ones only, ω > 0; the mean and real exponentials are fitted, not
/// returned) of `channels` sampled every `dtau`, heaviest first. `order` counts complex
/// exponentials (2 per oscillating mode, 1 per mean); samples are decimated to at most
/// `max_samples` per channel. Channels are scaled by their RMS so none dominates by its units.
inline std::vector<damped_mode> matrix_pencil(std::span<const std::span<const double>> channels, double dtau, int order,
                                              std::size_t max_samples = 480) {
  if (channels.empty()) throw invalid_input("matrix_pencil: no channels");
  const std::size_t length = channels[0].size();
  for (const auto& c : channels)
    if (c.size() != length) throw invalid_input("matrix_pencil: the channels have different lengths");
  const std::size_t stride = std::max<std::size_t>(1, (length + max_samples - 1) / max_samples);
  const auto n = static_cast<Eigen::Index>(length / stride);
  const Eigen::Index pencil = n / 3;  // L in N/3 … N/2 keeps the noise sensitivity lowest
  if (order < 1 || pencil < 2 * order)
    throw invalid_input("matrix_pencil: " + std::to_string(n) + " samples are too few for order " + std::to_string(order));
  const double step = dtau * static_cast<double>(stride);
  const auto nc = static_cast<Eigen::Index>(channels.size());
  std::vector<double> scale(channels.size(), 1.0);
  Eigen::MatrixXd y(nc * (n - pencil), pencil + 1);
  for (Eigen::Index c = 0; c < nc; ++c) {
    const auto& x = channels[static_cast<std::size_t>(c)];
    double ss = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) ss += x[static_cast<std::size_t>(k) * stride] * x[static_cast<std::size_t>(k) * stride];
    scale[static_cast<std::size_t>(c)] = ss > 0.0 ? std::sqrt(ss / static_cast<double>(n)) : 1.0;
    for (Eigen::Index r = 0; r < n - pencil; ++r)
      for (Eigen::Index k = 0; k <= pencil; ++k)
        y(c * (n - pencil) + r, k) = x[static_cast<std::size_t>(r + k) * stride] / scale[static_cast<std::size_t>(c)];
  }
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(y, Eigen::ComputeThinV);
  const Eigen::Index m = std::min<Eigen::Index>(order, svd.rank());
  const Eigen::MatrixXd v = svd.matrixV().leftCols(m);
  const Eigen::MatrixXd v1 = v.topRows(pencil), v2 = v.bottomRows(pencil);
  const Eigen::MatrixXd shift = v1.completeOrthogonalDecomposition().solve(v2);  // V1⁺ V2 (m × m)
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(shift.transpose());
  const Eigen::VectorXcd z = eig.eigenvalues();
  // Amplitudes: least squares of every channel on z_iⁿ.
  Eigen::MatrixXcd vandermonde(n, m);
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 0; i < m; ++i) vandermonde(k, i) = std::pow(z[i], static_cast<double>(k));
  const auto solver = vandermonde.completeOrthogonalDecomposition();
  Eigen::MatrixXcd data(n, nc);
  for (Eigen::Index c = 0; c < nc; ++c)
    for (Eigen::Index k = 0; k < n; ++k)
      data(k, c) = channels[static_cast<std::size_t>(c)][static_cast<std::size_t>(k) * stride];
  const Eigen::MatrixXcd a = solver.solve(data);  // m × channels
  std::vector<damped_mode> modes;
  for (Eigen::Index i = 0; i < m; ++i) {
    const std::complex<double> s = std::log(z[i]) / step;
    if (!(s.imag() > 1e-9 / step)) continue;  // the conjugate, the mean, real exponentials
    damped_mode mode;
    mode.growth_rate = s.real();
    mode.frequency = s.imag();
    mode.damping_ratio = -s.real() / std::abs(s);
    for (Eigen::Index c = 0; c < nc; ++c) {
      mode.amplitude.push_back(a(i, c));
      mode.weight += std::abs(a(i, c)) / scale[static_cast<std::size_t>(c)];
    }
    modes.push_back(std::move(mode));
  }
  std::sort(modes.begin(), modes.end(), [](const auto& p, const auto& q) { return p.weight > q.weight; });
  return modes;
}

}  // namespace tdflutter::analysis
