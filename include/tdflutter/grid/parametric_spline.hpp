#pragma once
/// \file parametric_spline.hpp  A cubic spline through 2-D points, parameterized by chord length:
///                              the smooth curve a coordinate file's points stand for.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "tdflutter/core/config.hpp"

namespace tdflutter::grid {

/// x(t), y(t) cubic between the points, C² at every interior point, t the accumulated chord
/// length. The end condition is parabolic run-out (the second derivative of the first and last
/// interval equal to its neighbour's), which, unlike the natural spline's zero curvature, keeps
/// a curved end (a rounded trailing edge cut at its tip) curved.
class parametric_spline {
 public:
  TDFLUTTER_INLINE explicit parametric_spline(std::vector<Eigen::Vector2d> points);

  /// The curve at `sub` equal parameter steps per interval, first and last points included.
  [[nodiscard]] TDFLUTTER_INLINE std::vector<Eigen::Vector2d> sample(int sub) const;

  [[nodiscard]] std::size_t intervals() const { return p_.size() - 1; }

 private:
  [[nodiscard]] TDFLUTTER_INLINE Eigen::Vector2d at(std::size_t k, double u) const;  // interval k, u ∈ [0, 1]

  std::vector<Eigen::Vector2d> p_;  ///< the points
  std::vector<Eigen::Vector2d> m_;  ///< second derivatives d²r/dt² there
  std::vector<double> h_;           ///< interval lengths in t
};

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE parametric_spline::parametric_spline(std::vector<Eigen::Vector2d> points)
    : p_(std::move(points)), m_(p_.size(), Eigen::Vector2d::Zero()), h_(p_.size() - 1) {
  const std::size_t n = p_.size();
  for (std::size_t k = 0; k + 1 < n; ++k) h_[k] = (p_[k + 1] - p_[k]).norm();
  if (n < 3) return;
  // h_{k-1} M_{k-1} + 2(h_{k-1} + h_k) M_k + h_k M_{k+1} = 6 (Δ_k − Δ_{k-1}), with M_0 = M_1 and
  // M_{n-1} = M_{n-2} folded into the first and last rows; solved by the Thomas algorithm.
  std::vector<double> diag(n), upper(n), lower(n);
  std::vector<Eigen::Vector2d> rhs(n, Eigen::Vector2d::Zero());
  for (std::size_t k = 1; k + 1 < n; ++k) {
    lower[k] = h_[k - 1];
    diag[k] = 2.0 * (h_[k - 1] + h_[k]);
    upper[k] = h_[k];
    rhs[k] = 6.0 * ((p_[k + 1] - p_[k]) / h_[k] - (p_[k] - p_[k - 1]) / h_[k - 1]);
  }
  diag[1] += lower[1];
  diag[n - 2] += upper[n - 2];
  for (std::size_t k = 2; k + 1 < n; ++k) {
    const double w = lower[k] / diag[k - 1];
    diag[k] -= w * upper[k - 1];
    rhs[k] -= w * rhs[k - 1];
  }
  m_[n - 2] = rhs[n - 2] / diag[n - 2];
  for (std::size_t k = n - 3; k >= 1; --k) m_[k] = (rhs[k] - upper[k] * m_[k + 1]) / diag[k];
  m_[0] = m_[1];
  m_[n - 1] = m_[n - 2];
}

TDFLUTTER_INLINE Eigen::Vector2d parametric_spline::at(std::size_t k, double u) const {
  const double h = h_[k], v = 1.0 - u;
  return v * p_[k] + u * p_[k + 1] + (h * h / 6.0) * ((v * v * v - v) * m_[k] + (u * u * u - u) * m_[k + 1]);
}

TDFLUTTER_INLINE std::vector<Eigen::Vector2d> parametric_spline::sample(int sub) const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(intervals() * static_cast<std::size_t>(sub) + 1);
  for (std::size_t k = 0; k < intervals(); ++k)
    for (int s = 0; s < sub; ++s) out.push_back(s == 0 ? p_[k] : at(k, static_cast<double>(s) / sub));
  out.push_back(p_.back());
  return out;
}
#endif

}  // namespace tdflutter::grid
