#pragma once
/// \file pk_flutter.hpp  The p-k method: the flutter speed of a typical section from its
///                       aerodynamic matrices at a few reduced frequencies, in the frequency domain.
///
/// A section of N coordinates q (structure/typical_section.hpp: M q'' + C q' + K q = D l, with
/// l = (c_n, c_m) and D its forces()) under harmonic loads l = A(k_b) q, A the 2×N aerodynamic
/// matrix per coordinate (cascade/aerodynamic_matrix.hpp), has eigenvalues p (q ∝ e^{pτ}) from
///   (p² M + p C + K − D A(k_b)) q̂ = 0,   k_b = Im p / (2 M₁)   (ω_τ = 2 k_b M₁),
/// solved by fixed-point iteration on k_b for each mode: the aerodynamics of the mode's own
/// frequency, exact where Re p = 0, i.e. at the flutter point. Damping ζ = −Re p/|p|.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/core/rigid_pose.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "tdflutter/core/error.hpp"

namespace tdflutter::analysis {

/// One aeroelastic mode at one V*.
template <int N>
struct pk_mode {
  std::complex<double> p;               ///< eigenvalue, τ units
  double damping_ratio = 0.0;           ///< −Re p/|p|: > 0 stable
  double frequency_ratio = 0.0;         ///< Im p / ω_α
  double reduced_frequency = 0.0;       ///< k_b = Im p/(2M₁)
  Eigen::Matrix<std::complex<double>, N, 1> shape;  ///< q̂, scaled so that its last coordinate (α) is 1
  int iterations = 0;
  bool converged = false;
};

namespace detail {
/// The section's generalized forces per unit lift and per unit moment: D (N×2).
template <class Structure>
Eigen::Matrix<double, Structure::dofs, 2> load_map(const Structure& s) {
  Eigen::Matrix<double, Structure::dofs, 2> d;
  d.col(0) = s.forces(section_load{1.0, 0.0});
  d.col(1) = s.forces(section_load{0.0, 1.0});
  return d;
}

/// The eigensystem of a section's 2n × 2n first-order form, and its undamped eigenvalues ω²
/// (K x = ω² M x), whatever the structure and aerodynamics types (compiled once in this
/// project's programs: the complex Schur form is most of a p-k unit's compile). Solved at
/// dynamic size: one instance of each eigensolver for every section size, the complex one the
/// matrix pencil's and the reduced-order wheel's too (fixed 2 × 2 and 4 × 4 instances were 23 s
/// of mode_fits.cpp's 55 s).
template <int n>
Eigen::ComplexEigenSolver<Eigen::MatrixXcd> first_order_eigen(const Eigen::Matrix<std::complex<double>, 2 * n, 2 * n>& a) {
  return Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(Eigen::MatrixXcd(a));
}
template <int n>
Eigen::Matrix<double, n, 1> undamped_eigenvalues(const Eigen::Matrix<double, n, n>& stiffness, const Eigen::Matrix<double, n, n>& mass) {
  const Eigen::MatrixXd k = stiffness, m = mass;
  return Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(k, m).eigenvalues();
}
#if defined(TDFLUTTER_SEPARATE_COMPILATION)  // this project's programs: compiled once (samples/common/instances/)
extern template Eigen::ComplexEigenSolver<Eigen::MatrixXcd> first_order_eigen<1>(const Eigen::Matrix2cd&);
extern template Eigen::ComplexEigenSolver<Eigen::MatrixXcd> first_order_eigen<2>(const Eigen::Matrix4cd&);
extern template Eigen::Matrix<double, 1, 1> undamped_eigenvalues<1>(const Eigen::Matrix<double, 1, 1>&, const Eigen::Matrix<double, 1, 1>&);
extern template Eigen::Vector2d undamped_eigenvalues<2>(const Eigen::Matrix2d&, const Eigen::Matrix2d&);
#endif

/// The eigenvalues and eigenvectors (their q part) of the first-order form at k_b.
template <class Structure, class Aero>
auto state_eigen(const Structure& s, const Aero& aero, double kb) {
  constexpr int n = Structure::dofs;
  using complex_matrix = Eigen::Matrix<std::complex<double>, n, n>;
  const Eigen::Matrix<double, n, n> m = s.mass();
  const complex_matrix minv = m.inverse().template cast<std::complex<double>>();
  const complex_matrix q = load_map(s).template cast<std::complex<double>>() * aero(kb);
  Eigen::Matrix<std::complex<double>, 2 * n, 2 * n> a = Eigen::Matrix<std::complex<double>, 2 * n, 2 * n>::Zero();
  a.template topRightCorner<n, n>().setIdentity();
  a.template bottomLeftCorner<n, n>() = -minv * (s.stiffness().template cast<std::complex<double>>() - q);
  a.template bottomRightCorner<n, n>() = -minv * s.damping().template cast<std::complex<double>>();
  return first_order_eigen<n>(a);
}
}  // namespace detail

/// The structure's undamped natural frequencies in τ units, ascending (the p-k's starting points).
template <class Structure>
std::vector<double> natural_frequencies(const Structure& s) {
  const Eigen::Matrix<double, Structure::dofs, 1> omega2 = detail::undamped_eigenvalues<Structure::dofs>(s.stiffness(), s.mass());
  std::vector<double> w;
  for (int j = 0; j < Structure::dofs; ++j) w.push_back(std::sqrt(std::max(0.0, omega2[j])));
  return w;
}

/// The mode that continues from `start` (τ units, Im > 0): the p-k iteration k_b ← Im p/(2M₁),
/// each time the eigenvalue of the aeroelastic system at k_b nearest the previous p.
/// \tparam Aero callable k_b → Eigen::Matrix<complex, 2, N>: (c_n, c_m) per unit coordinate
template <class Structure, class Aero>
pk_mode<Structure::dofs> pk_track(const Structure& s, const Aero& aero, std::complex<double> start, double tolerance = 1e-11,
                                  int max_iterations = 200) {
  constexpr int n = Structure::dofs;
  const double mach = s.p.mach, omega_alpha = s.p.pitch_frequency();
  pk_mode<n> mode;
  std::complex<double> p = start;
  for (mode.iterations = 1; mode.iterations <= max_iterations; ++mode.iterations) {
    const auto e = detail::state_eigen(s, aero, std::abs(p.imag()) / (2.0 * mach));
    int best = 0;
    for (int j = 1; j < 2 * n; ++j)
      if (std::abs(e.eigenvalues()[j] - p) < std::abs(e.eigenvalues()[best] - p)) best = j;
    std::complex<double> next = e.eigenvalues()[best];
    if (next.imag() < 0.0) next = std::conj(next);  // the conjugate pair's upper member
    const bool done = std::abs(next - p) <= tolerance * std::abs(next);
    p = next;
    mode.shape = e.eigenvectors().col(best).template head<n>();
    if (done) {
      mode.converged = true;
      break;
    }
  }
  if (std::abs(mode.shape[n - 1]) > 0.0) mode.shape /= mode.shape[n - 1];
  mode.p = p;
  mode.damping_ratio = -p.real() / std::abs(p);
  mode.frequency_ratio = p.imag() / omega_alpha;
  mode.reduced_frequency = p.imag() / (2.0 * mach);
  return mode;
}

/// Every mode of the section, each started from one natural frequency.
template <class Structure, class Aero>
std::vector<pk_mode<Structure::dofs>> pk_modes(const Structure& s, const Aero& aero) {
  std::vector<pk_mode<Structure::dofs>> modes;
  for (const double w : natural_frequencies(s)) modes.push_back(pk_track(s, aero, {0.0, w}));
  return modes;
}

/// A mode's damping through zero: where, at which frequency, in which shape.
template <int N>
struct pk_flutter_point {
  double reduced_speed = 0.0;      ///< V*_F
  double frequency_ratio = 0.0;    ///< ω/ω_α
  double reduced_frequency = 0.0;  ///< k_b,F
  int mode = 0;                    ///< index of the mode (its structural start, ascending)
  Eigen::Matrix<std::complex<double>, N, 1> shape;  ///< q̂ with α = 1 (for N = 2: ξ/α first)
};

/// The modes of a V* sweep, each tracked from the speed before (in units of ω_α, which scale
/// with 1/V*), and every stable-to-unstable crossing refined by bisection on V*.
template <int N>
struct pk_sweep_result {
  std::vector<double> speeds;
  std::vector<std::vector<pk_mode<N>>> modes;  ///< [speed][mode]
  std::vector<pk_flutter_point<N>> flutter;    ///< by ascending V*
  /// Modes already unstable at the first speed: their flutter speed lies below the sweep (a
  /// first() that is not the lowest V*_F).
  std::vector<int> unstable_at_start;
  /// The lowest V*_F, if any mode flutters within the sweep.
  [[nodiscard]] const pk_flutter_point<N>* first() const { return flutter.empty() ? nullptr : &flutter.front(); }
};

/// The p-k method over `speeds` (ascending V*): `make(V*)` builds the section at V*.
template <class Make, class Aero>
auto pk_sweep(const Make& make, const Aero& aero, std::span<const double> speeds, double speed_tolerance = 1e-9) {
  using structure_type = std::remove_cvref_t<decltype(make(1.0))>;
  constexpr int n = structure_type::dofs;
  if (speeds.size() < 2) throw invalid_input("pk_sweep: need at least two reduced speeds");
  for (std::size_t k = 1; k < speeds.size(); ++k)
    if (!(speeds[k] > speeds[k - 1] && speeds[k - 1] > 0.0)) throw invalid_input("pk_sweep: the V* must be positive and ascending");
  pk_sweep_result<n> r;
  r.speeds.assign(speeds.begin(), speeds.end());
  // Each mode continues from its ω/ω_α at the speed before.
  const auto track_at = [&](double v, const std::vector<pk_mode<n>>& before) {
    const auto s = make(v);
    std::vector<pk_mode<n>> now;
    const double omega_alpha = s.p.pitch_frequency();
    for (const auto& m : before) {
      const std::complex<double> start{-m.damping_ratio * m.frequency_ratio * omega_alpha, m.frequency_ratio * omega_alpha};
      now.push_back(pk_track(s, aero, start));
    }
    return now;
  };
  r.modes.push_back(pk_modes(make(speeds[0]), aero));
  for (int j = 0; j < static_cast<int>(r.modes[0].size()); ++j)
    if (r.modes[0][static_cast<std::size_t>(j)].damping_ratio <= 0.0) r.unstable_at_start.push_back(j);
  for (std::size_t k = 1; k < speeds.size(); ++k) r.modes.push_back(track_at(speeds[k], r.modes[k - 1]));
  for (std::size_t k = 1; k < speeds.size(); ++k)
    for (int j = 0; j < static_cast<int>(r.modes[k].size()); ++j) {
      const auto& lo = r.modes[k - 1][static_cast<std::size_t>(j)];
      const auto& hi = r.modes[k][static_cast<std::size_t>(j)];
      if (!(lo.damping_ratio > 0.0 && hi.damping_ratio <= 0.0)) continue;
      double a = speeds[k - 1], b = speeds[k];
      std::vector<pk_mode<n>> at_a(1, lo);
      pk_mode<n> m = hi;
      while (b - a > speed_tolerance * b) {  // bisection: each midpoint tracked from the stable end
        const double c = 0.5 * (a + b);
        auto mc = track_at(c, at_a).front();
        if (mc.damping_ratio > 0.0) {
          a = c;
          at_a.front() = mc;
        } else {
          b = c;
          m = mc;
        }
      }
      r.flutter.push_back({b, m.frequency_ratio, m.reduced_frequency, j, m.shape});
    }
  std::sort(r.flutter.begin(), r.flutter.end(), [](const auto& x, const auto& y) { return x.reduced_speed < y.reduced_speed; });
  return r;
}

}  // namespace tdflutter::analysis
