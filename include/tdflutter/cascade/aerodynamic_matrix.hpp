#pragma once
/// \file aerodynamic_matrix.hpp  The 2×2 aerodynamic matrix of a tuned row at (σ, k_b): the lift
///                               and moment per unit plunge and per radian of pitch, from one
///                               forced plunge and one forced pitch run (or from influence runs
///                               in both motions), and its interpolation in k_b.

#include <Eigen/Core>
#include <algorithm>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "tdflutter/cascade/frequency_domain.hpp"
#include "tdflutter/cascade/influence.hpp"
#include "tdflutter/core/config.hpp"

namespace tdflutter::cascade {

/// [[l_h, l_α], [m_h, m_α]] at (σ, k_b): rows the lift normal to the mean chord (c_n, per
/// ½ρ₁V₁²c) and the moment about the elastic axis (nose-up, per ½ρ₁V₁²c²); columns per unit
/// h/b of plunge (positive down) and per radian of pitch (nose-up). First harmonics relative to
/// the motion, e^{+iωτ} (docs/conventions.md): harmonic motion q̂ e^{iωτ} gives loads A q̂.
/// The columns are in the order of a pitch_plunge_section's coordinates (ξ, α).
struct aerodynamic_matrix {
  double sigma_deg = 0.0;
  double reduced_frequency = 0.0;
  Eigen::Matrix2cd loads = Eigen::Matrix2cd::Zero();
  int cycles = 0;         ///< the more of the two runs'
  bool periodic = false;  ///< both runs periodic

  [[nodiscard]] std::complex<double> lift_per_plunge() const { return loads(0, 0); }
  [[nodiscard]] std::complex<double> lift_per_pitch() const { return loads(0, 1); }
  [[nodiscard]] std::complex<double> moment_per_plunge() const { return loads(1, 0); }
  [[nodiscard]] std::complex<double> moment_per_pitch() const { return loads(1, 1); }
};

/// The forced settings of one column: pitch of s.amplitude_deg alone, or plunge of
/// `plunge_amplitude` (h₁/b) alone.
[[nodiscard]] TDFLUTTER_INLINE forced_settings single_motion(forced_settings s, bool plunge, double plunge_amplitude)
#if TDFLUTTER_DEFINITIONS
{
  if (plunge && !(plunge_amplitude > 0.0))
    throw invalid_input("aerodynamic matrix: the plunge amplitude h1/b = " + std::to_string(plunge_amplitude) + " must be > 0");
  s.plunge_phase_deg = 0.0;
  s.plunge_amplitude = plunge ? plunge_amplitude : 0.0;
  if (plunge) s.amplitude_deg = 0.0;
  return s;
}
#else
;
#endif

/// The matrix at (σ, k_b) from two group runs (forced_coefficient): pitch by s.amplitude_deg,
/// then plunge by `plunge_amplitude` h₁/b, both about/at s.elastic_axis from `steady`.
template <class Model = flow_model<>>
aerodynamic_matrix aerodynamic_matrix_at(const cascade_flow& flow, const forced_settings& s, double sigma_deg,
                                         double reduced_frequency, const structured_field<conserved<2>>& steady,
                                         double plunge_amplitude) {
  const auto pitch = forced_coefficient<Model>(flow, single_motion(s, false, 0.0), sigma_deg, reduced_frequency, steady);
  const auto plunge = forced_coefficient<Model>(flow, single_motion(s, true, plunge_amplitude), sigma_deg, reduced_frequency, steady);
  aerodynamic_matrix a;
  a.sigma_deg = sigma_deg;
  a.reduced_frequency = reduced_frequency;
  a.loads << plunge.cl, pitch.cl, plunge.cm, pitch.cm;
  a.cycles = std::max(pitch.cycles, plunge.cycles);
  a.periodic = pitch.periodic && plunge.periodic;
  return a;
}

/// Influence coefficients of both motions at one k_b: one influence run in pitch, one in plunge.
struct aerodynamic_influence {
  influence_coefficients pitch, plunge;

  [[nodiscard]] double reduced_frequency() const { return pitch.reduced_frequency; }
  /// The tuned row's matrix at any σ: every entry Σ_k C_k e^{ikσ} (docs/conventions.md).
  [[nodiscard]] aerodynamic_matrix at(double sigma_deg) const {
    const auto [pitch_cm, pitch_cl] = pitch.at(sigma_deg);
    const auto [plunge_cm, plunge_cl] = plunge.at(sigma_deg);
    aerodynamic_matrix a;
    a.sigma_deg = sigma_deg;
    a.reduced_frequency = reduced_frequency();
    a.loads << plunge_cl, pitch_cl, plunge_cm, pitch_cm;
    a.cycles = std::max(pitch.cycles, plunge.cycles);
    a.periodic = pitch.periodic && plunge.periodic;
    return a;
  }
};

/// Matrices at one σ and several k_b, interpolated in k_b between them: the Lagrange polynomial
/// through the three nearest (as influence coefficients are; cascade/influence.hpp). What the
/// p-k method (analysis/pk_flutter.hpp) evaluates at every iterate.
class aerodynamic_table {
 public:
  explicit aerodynamic_table(std::vector<aerodynamic_matrix> runs) : runs_(std::move(runs)) {
    if (runs_.empty()) throw invalid_input("aerodynamic table: no runs");
    std::sort(runs_.begin(), runs_.end(), [](const auto& a, const auto& b) { return a.reduced_frequency < b.reduced_frequency; });
    for (std::size_t n = 0; n < runs_.size(); ++n) {
      if (runs_[n].sigma_deg != runs_.front().sigma_deg)
        throw invalid_input("aerodynamic table: the runs are at different sigma (" + std::to_string(runs_[n].sigma_deg) +
                            " and " + std::to_string(runs_.front().sigma_deg) + " deg)");
      if (n > 0 && !(runs_[n].reduced_frequency > runs_[n - 1].reduced_frequency))
        throw invalid_input("aerodynamic table: two runs at k_b = " + std::to_string(runs_[n].reduced_frequency));
    }
  }
  /// The matrix at k_b (extrapolated outside the runs' range: see covers()).
  [[nodiscard]] Eigen::Matrix2cd operator()(double kb) const {
    const auto w = nearest_weights(runs_.size(), [&](std::size_t n) { return runs_[n].reduced_frequency; }, kb);
    Eigen::Matrix2cd a = w.weight[0] * runs_[w.run[0]].loads;
    for (std::size_t n = 1; n < w.count; ++n) a += w.weight[n] * runs_[w.run[n]].loads;
    return a;
  }
  [[nodiscard]] bool covers(double kb) const { return kb >= lowest() * (1.0 - 1e-9) && kb <= highest() * (1.0 + 1e-9); }
  [[nodiscard]] double lowest() const { return runs_.front().reduced_frequency; }
  [[nodiscard]] double highest() const { return runs_.back().reduced_frequency; }
  [[nodiscard]] double sigma_deg() const { return runs_.front().sigma_deg; }
  [[nodiscard]] const std::vector<aerodynamic_matrix>& runs() const { return runs_; }

 private:
  std::vector<aerodynamic_matrix> runs_;  // k_b ascending
};

}  // namespace tdflutter::cascade
