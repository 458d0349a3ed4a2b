#pragma once
/// \file reduced_order_wheel.hpp  Every aeroelastic mode of a whole row of N pitching blades —
///                                tuned or mistuned — from the influence coefficients: an N×N
///                                eigenproblem in the frequency domain.
///
/// Blade j (eq. 4, structure/typical_section.hpp): m α_j'' + c_j α_j' + k_j α_j = f c_m,j, and
/// by the row's translation symmetry its moment is c_m,j = Σ_k C_k(k_b) α_{j+k} (cascade/
/// influence.hpp; blade indices modulo N, so a window wider than the row folds onto it). With
/// α ∝ e^{pτ} the 2N first-order system has N modes of positive frequency. Each mode's k_b
/// follows its own frequency by fixed-point iteration (the p-k method, k_b = Im p/(2M₁)), the
/// mode followed by the largest modal assurance criterion. For a tuned row the modes are the
/// traveling waves and each is the single blade's eq. 4 with c_m(σ_n) — what a tuned group
/// response at σ_n measures.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/cascade/influence.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "tdflutter/analysis/traveling_waves.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/structure/mistuned_row.hpp"

namespace tdflutter::cascade {

struct wheel_mode {
  std::complex<double> p;            ///< eigenvalue, τ units
  double damping_ratio = 0.0;        ///< −Re p/|p|: > 0 stable
  double frequency_ratio = 0.0;      ///< Im p / ω_α (nominal)
  double reduced_frequency = 0.0;    ///< k_b = Im p/(2M₁) the aerodynamics were taken at
  Eigen::VectorXcd shape;            ///< α per blade, largest entry 1
  std::vector<double> wave_content;  ///< share of each traveling wave n
  int dominant_wave = 0;
  int iterations = 0;
  bool converged = false;
};

namespace detail {
/// The eigenvalues of positive frequency and their α parts at one k_b.
struct wheel_eigen {
  Eigen::VectorXcd p;
  Eigen::MatrixXcd shapes;  ///< N × modes
};

/// The row's structure in the 2N first-order system, and each blade's mass and moment factor:
/// built once per row, while the aerodynamics change with every p-k iterate.
struct wheel_structure {
  Eigen::MatrixXcd a;
  std::vector<double> mass, moment_factor;
  explicit wheel_structure(const structure::mistuned_row& row) {
    const int n = row.blades();
    a = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
    a.topRightCorner(n, n).setIdentity();
    for (int j = 0; j < n; ++j) {
      const auto s = row.blade(j);
      const double m = s.mass()(0, 0);
      mass.push_back(m);
      moment_factor.push_back(s.forces(section_load{0.0, 1.0})[0]);
      a(n + j, j) -= s.stiffness()(0, 0) / m;
      a(n + j, n + j) -= s.damping()(0, 0) / m;
    }
  }
};

/// (A template over the coefficients' type so that the complex eigensolver is compiled only where
/// a wheel is solved, not in every unit that includes the library.)
template <class Coefficients>
wheel_eigen solve_wheel(const wheel_structure& s, const Coefficients& c) {
  const int n = static_cast<int>(s.mass.size());
  Eigen::MatrixXcd a = s.a;
  for (int j = 0; j < n; ++j) {
    const auto b = static_cast<std::size_t>(j);
    for (const auto& t : c.terms) a(n + j, ((j + t.k) % n + n) % n) += s.moment_factor[b] * t.cm / s.mass[b];
  }
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eig(a);
  wheel_eigen e;
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < 2 * n; ++i)
    if (eig.eigenvalues()[i].imag() > 0.0) keep.push_back(i);
  e.p.resize(static_cast<Eigen::Index>(keep.size()));
  e.shapes.resize(n, static_cast<Eigen::Index>(keep.size()));
  for (std::size_t m = 0; m < keep.size(); ++m) {
    const auto i = static_cast<Eigen::Index>(m);
    e.p[i] = eig.eigenvalues()[keep[m]];
    e.shapes.col(i) = eig.eigenvectors().col(keep[m]).head(n);
  }
  return e;
}

#if defined(TDFLUTTER_SEPARATE_COMPILATION)  // this project's programs: compiled once (samples/common/instances/)
extern template wheel_eigen solve_wheel(const wheel_structure&, const influence_coefficients&);
#endif

TDFLUTTER_INLINE double assurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b)
#if TDFLUTTER_DEFINITIONS
{
  return std::norm(a.dot(b)) / (a.squaredNorm() * b.squaredNorm());
}
#else
;
#endif
}  // namespace detail

/// Every mode of `row` (N = row.blades() blades) with the moment influence coefficients
/// `at_kb(k_b)` (an influence_coefficients; e.g. interpolate_in_frequency between runs), least
/// stable first. `per_mode_frequency` = false takes every mode's aerodynamics at the nominal
/// k_b = 1/V* instead (one eigenproblem; the fixed-frequency approximation).
template <class InfluenceAt>
std::vector<wheel_mode> reduced_order_wheel(const structure::mistuned_row& row, InfluenceAt&& at_kb, bool per_mode_frequency = true,
                                            double tolerance = 1e-9, int max_iterations = 30) {
  row.validate();
  const double mach = row.nominal.mach, omega_alpha = row.nominal.pitch_frequency();
  const double kb0 = 1.0 / row.nominal.reduced_speed;  // ω = ω_α: k_b = ω_α/(2M₁) = 1/V*
  const detail::wheel_structure structure(row);
  const auto start = detail::solve_wheel(structure, at_kb(kb0));
  std::vector<wheel_mode> modes;
  for (Eigen::Index m = 0; m < start.p.size(); ++m) {
    wheel_mode w;
    w.p = start.p[m];
    w.shape = start.shapes.col(m);
    w.reduced_frequency = kb0;
    w.converged = !per_mode_frequency;
    for (int it = 0; per_mode_frequency && it < max_iterations; ++it) {
      const double kb = w.p.imag() / (2.0 * mach);
      const auto e = detail::solve_wheel(structure, at_kb(kb));
      Eigen::Index best = 0;
      for (Eigen::Index i = 1; i < e.p.size(); ++i)
        if (detail::assurance(e.shapes.col(i), w.shape) > detail::assurance(e.shapes.col(best), w.shape)) best = i;
      const bool settled = std::abs(e.p[best] - w.p) < tolerance * std::abs(w.p);
      w.p = e.p[best];
      w.shape = e.shapes.col(best);
      w.reduced_frequency = kb;
      w.iterations = it + 1;
      if (settled) {
        w.converged = true;
        break;
      }
    }
    Eigen::Index big = 0;
    w.shape.cwiseAbs().maxCoeff(&big);
    w.shape /= w.shape[big];
    w.damping_ratio = -w.p.real() / std::abs(w.p);
    w.frequency_ratio = w.p.imag() / omega_alpha;
    w.wave_content = analysis::wave_content({w.shape.data(), static_cast<std::size_t>(w.shape.size())});
    w.dominant_wave = analysis::dominant(w.wave_content);
    modes.push_back(std::move(w));
  }
  std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) { return a.damping_ratio < b.damping_ratio; });
  return modes;
}

/// The flutter speed of a row: the V* in [v_lo, v_hi] where its least stable mode's ζ crosses 0
/// (bisection to `tolerance` relative); NaN when ζ does not change sign over the interval.
template <class InfluenceAt>
double reduced_order_flutter_speed(const structure::mistuned_row& row, InfluenceAt&& at_kb, double v_lo, double v_hi,
                                   bool per_mode_frequency = true, double tolerance = 1e-6) {
  const auto least = [&](double v) { return reduced_order_wheel(row.at_speed(v), at_kb, per_mode_frequency).front().damping_ratio; };
  double z_lo = least(v_lo), z_hi = least(v_hi);
  if ((z_lo > 0.0) == (z_hi > 0.0)) return NAN;
  while (v_hi - v_lo > tolerance * v_hi) {
    const double v = 0.5 * (v_lo + v_hi), z = least(v);
    ((z > 0.0) == (z_lo > 0.0) ? v_lo : v_hi) = v;
  }
  return 0.5 * (v_lo + v_hi);
}

}  // namespace tdflutter::cascade
