#pragma once
/// \file bending_torsion.hpp  Bending–torsion flutter of a tuned row at one σ in the frequency
///                            domain: the aerodynamic matrices at several k_b (group or influence
///                            runs), their interpolation error, and the p-k prediction of V*_F,
///                            ω/ω_α and the flutter mode, with the pitch-only p-k beside it.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "tdflutter/analysis/pk_flutter.hpp"
#include "tdflutter/cascade/aerodynamic_matrix.hpp"
#include "tdflutter/cascade/influence_run.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/study/parallel.hpp"
#include "tdflutter/study/report.hpp"
#include "tdflutter/study/settings.hpp"
#include "tdflutter/study/steady.hpp"

namespace tdflutter::study {

/// How the aerodynamic matrices are made: one group run per motion at (σ, k_b), or one influence
/// run per motion at k_b (every σ from it; the window from frequency_domain.window or the
/// Mach-wave geometry).
enum class matrix_source { groups, influence };

struct aerodynamic_matrices_result {
  std::vector<cascade::aerodynamic_matrix> runs;  ///< k_b ascending
  double plunge_amplitude = 0.0;                  ///< h₁/b of the plunge runs
  /// Leave-one-out, per run: an interior run against the table without it, max_ij |ΔA_ij| /
  /// max_ij |A_ij| (NaN at the ends). An upper bound of the table's own interpolation error
  /// there: without the run the neighbours are twice as far apart.
  std::vector<double> interpolation_errors;
  /// The largest of interpolation_errors at k_b in [from, to].
  [[nodiscard]] double interpolation_error(double from = 0.0, double to = 1e300) const {
    double worst = 0.0;
    for (std::size_t n = 0; n < runs.size(); ++n)
      if (runs[n].reduced_frequency >= from && runs[n].reduced_frequency <= to && std::isfinite(interpolation_errors[n]))
        worst = std::max(worst, interpolation_errors[n]);
    return worst;
  }
  double seconds = 0.0;
  [[nodiscard]] cascade::aerodynamic_table table() const { return cascade::aerodynamic_table(runs); }
};

/// The leave-one-out interpolation error of each of a table's runs (k_b ascending; NaN at the ends).
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> leave_one_out_errors(const std::vector<cascade::aerodynamic_matrix>& runs)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<double> e(runs.size(), NAN);
  for (std::size_t n = 1; n + 1 < runs.size(); ++n) {
    std::vector<cascade::aerodynamic_matrix> others;
    for (std::size_t m = 0; m < runs.size(); ++m)
      if (m != n) others.push_back(runs[m]);
    const Eigen::Matrix2cd a = cascade::aerodynamic_table(others)(runs[n].reduced_frequency);
    e[n] = (a - runs[n].loads).cwiseAbs().maxCoeff() / runs[n].loads.cwiseAbs().maxCoeff();
  }
  return e;
}
#else
;
#endif

/// The matrices at `sigma_deg` and every k_b of `reduced_frequencies`, in parallel over k_b. The
/// pitch runs use unsteady.amplitude_deg (1° if that is 0); the plunge runs h₁/b = α₁ in radians
/// (the same quasi-steady incidence, k_b h₁/b, as the pitch's at k_b = 1), about
/// structure.elastic_axis.
template <class Model, class Observer = null_observer>
aerodynamic_matrices_result aerodynamic_matrices(const analysis_case& c, const steady_result& steady, double sigma_deg,
                                                 std::vector<double> reduced_frequencies, matrix_source source = matrix_source::groups,
                                                 Observer&& observer = {}) {
  const stopwatch clock;
  if (reduced_frequencies.size() < 3) throw invalid_input("aerodynamic matrices: need at least three k_b to interpolate between");
  std::sort(reduced_frequencies.begin(), reduced_frequencies.end());
  aerodynamic_matrices_result r;
  // A case that starts its responses in plunge alone (unsteady.amplitude_deg = 0) still needs a
  // pitch column: 1° then.
  auto settings = c.forced();
  if (!(settings.amplitude_deg > 0.0)) settings.amplitude_deg = 1.0;
  r.plunge_amplitude = settings.amplitude_deg * std::numbers::pi / 180.0;
  const auto n = reduced_frequencies.size();
  r.runs.resize(n);
  const auto& w = c.frequency_domain.window;
  const cascade::influence_window window =
      w[0] > 0 ? cascade::influence_window{w[0], w[1]} : cascade::mach_wave_window(steady.flow.cascade());
  parallel_for(static_cast<int>(n), c.thread_count(), [&](int k) {
    const double kb = reduced_frequencies[static_cast<std::size_t>(k)];
    auto& out = r.runs[static_cast<std::size_t>(k)];
    if (source == matrix_source::groups) {
      out = cascade::aerodynamic_matrix_at<Model>(steady.flow, settings, sigma_deg, kb, steady.steady.state, r.plunge_amplitude);
    } else {
      const auto run = [&](bool plunge) {
        return cascade::influence_run<Model>(steady.flow, cascade::single_motion(settings, plunge, r.plunge_amplitude), kb,
                                             steady.steady.state, window);
      };
      out = cascade::aerodynamic_influence{run(false), run(true)}.at(sigma_deg);
    }
  });
  r.interpolation_errors = leave_one_out_errors(r.runs);
  r.seconds = clock.seconds();
  report(observer, "aerodynamic matrices at sigma = %.1f deg (%s, h1/b = %.4f): %zu k_b from %.3f to %.3f in %.1f s",
         sigma_deg, source == matrix_source::groups ? "group runs" : "influence runs", r.plunge_amplitude, n,
         reduced_frequencies.front(), reduced_frequencies.back(), r.seconds);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = r.runs[k];
    report(observer, "  k_b = %.3f: l_h %+.4f%+.4fi  l_a %+.4f%+.4fi  m_h %+.4f%+.4fi  m_a %+.4f%+.4fi  leave-one-out %.3f %%%s",
           a.reduced_frequency, a.loads(0, 0).real(), a.loads(0, 0).imag(), a.loads(0, 1).real(), a.loads(0, 1).imag(),
           a.loads(1, 0).real(), a.loads(1, 0).imag(), a.loads(1, 1).real(), a.loads(1, 1).imag(), 100.0 * r.interpolation_errors[k],
           a.periodic ? "" : "  (NOT periodic)");
  }
  return r;
}

/// V* geometrically spaced from `lowest` to `highest` (a p-k sweep's speeds).
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> speed_grid(double lowest, double highest, int count)
#if TDFLUTTER_DEFINITIONS
{
  std::vector<double> v;
  for (int k = 0; k < count; ++k) v.push_back(lowest * std::pow(highest / lowest, k / (count - 1.0)));
  return v;
}
#else
;
#endif

/// The V* at which the table's k_b cover the modes' frequencies (k_b = (ω/ω_α)/V*, the natural
/// frequencies' ratios do not depend on V*), with 2 % to spare: all modes, or only the one
/// nearest ω_α (the torsion mode, e.g. beside a plunge too stiff for the table). Geometric.
template <class Structure>
[[nodiscard]] std::vector<double> covered_speeds(const Structure& s, const cascade::aerodynamic_table& t, bool all_modes = true,
                                                 int count = 160) {
  std::vector<double> ratios;
  for (const double w : analysis::natural_frequencies(s)) ratios.push_back(w / s.p.pitch_frequency());
  if (!all_modes) {
    const auto torsion = std::min_element(ratios.begin(), ratios.end(),
                                          [](double a, double b) { return std::abs(std::log(a)) < std::abs(std::log(b)); });
    ratios = {*torsion};
  }
  const double lo = *std::max_element(ratios.begin(), ratios.end()) / t.highest() * 1.02;
  const double hi = *std::min_element(ratios.begin(), ratios.end()) / t.lowest() / 1.02;
  if (!(hi > lo))
    throw invalid_input("aerodynamic matrices: the runs' k_b " + std::to_string(t.lowest()) + " … " + std::to_string(t.highest()) +
                        " cover the modes (omega/omega_alpha from " + std::to_string(*std::min_element(ratios.begin(), ratios.end())) +
                        " to " + std::to_string(*std::max_element(ratios.begin(), ratios.end())) +
                        ") at no V*: widen the k_b range");
  return speed_grid(lo, hi, count);
}

/// The aerodynamics of a bending–torsion section at k_b: the 2×2 complex matrix of (c_n, m_α) per
/// (h/b, α), as cascade::aerodynamic_table interpolates it between runs (or a theory gives it).
template <class A>
concept section_aerodynamics = requires(const A& a, double kb) {
  { a(kb) } -> std::convertible_to<Eigen::Matrix2cd>;
};

/// The p-k method on the case's bending–torsion section (structure.frequency_ratio,
/// static_unbalance, …) with the table's aerodynamics. (The p-k functions are templates so that
/// their complex eigensolvers are compiled only where they are called: inline, they added ~30 s
/// to every translation unit that included the library.)
template <section_aerodynamics Aerodynamics>
[[nodiscard]] analysis::pk_sweep_result<2> pk_bending_torsion(const analysis_case& c, const Aerodynamics& table,
                                                              const std::vector<double>& speeds) {
  const auto make = [&](double v) { return c.pitch_plunge(v); };
  const auto aero = [&](double kb) { return Eigen::Matrix2cd(table(kb)); };
  return analysis::pk_sweep(make, aero, speeds);
}

/// The p-k method on the paper's pitch section (eq. 4) with the table's m_α, c_n per α.
template <section_aerodynamics Aerodynamics>
[[nodiscard]] analysis::pk_sweep_result<1> pk_pitch(const analysis_case& c, const Aerodynamics& table, const std::vector<double>& speeds) {
  const auto make = [&](double v) {
    auto p = c.response(v).section;
    p.mach = c.cascade.inlet_mach;
    return structure::pitch_section(p);
  };
  const auto aero = [&](double kb) { return Eigen::Matrix<std::complex<double>, 2, 1>(Eigen::Matrix2cd(table(kb)).col(1)); };
  return analysis::pk_sweep(make, aero, speeds);
}

#if defined(TDFLUTTER_SEPARATE_COMPILATION)  // this project's programs: compiled once (samples/common/instances/)
extern template analysis::pk_sweep_result<2> pk_bending_torsion(const analysis_case&, const cascade::aerodynamic_table&,
                                                                const std::vector<double>&);
extern template analysis::pk_sweep_result<1> pk_pitch(const analysis_case&, const cascade::aerodynamic_table&, const std::vector<double>&);
#endif

}  // namespace tdflutter::study
