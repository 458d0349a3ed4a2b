#pragma once
/// \file results.hpp  What the cascade drivers return: forced-run coefficients, the crossing of
///                    Im{c_m}, periodic responses, aeroelastic histories with their damping, and a
///                    passage's state. Plain values, apart from the solvers that produce them.

#include <complex>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tdflutter/analysis/flutter.hpp"
#include "tdflutter/analysis/response.hpp"
#include "tdflutter/core/state.hpp"
#include "tdflutter/core/structured_field.hpp"

namespace tdflutter::cascade {

/// Blade 0's first harmonics per radian at one (σ, k_b).
struct aero_coefficient {
  double sigma_deg = 0.0;
  double reduced_frequency = 0.0;
  std::complex<double> cm;
  std::complex<double> cl;  ///< lift normal to the mean chord
  int cycles = 0;
  int grids = 0;
  bool periodic = false;
};

/// The zero of Im{c_m}(k_b) at one σ between k_lo (Im > 0) and k_hi (Im < 0): the paper's linear
/// interpolation, then regula falsi on further forced runs until |Im| < tolerance.
struct reduced_frequency_crossing {
  double linear = 0.0;   ///< the paper's method
  double refined = 0.0;  ///< regula falsi
  int runs = 0;
  bool bracketed = false;
};

/// The periodic state of a forced group: first harmonics per unit amplitude (forced_motion::amplitude).
struct periodic_response {
  std::vector<std::complex<double>> moment;  ///< per blade: c_m / amplitude = Re sin(ωτ + kσ) + Im cos(ωτ + kσ)
  std::vector<std::complex<double>> lift;    ///< per blade: c_l (normal to the mean chord) / amplitude, likewise
  std::vector<double> mean_moment;           ///< per blade, over the last cycle
  int cycles = 0;                            ///< cycles run
  bool periodic = false;                     ///< the criterion was met within the cap
};

/// One passage's grid and flow at one time level (what a diverged run keeps of its last good level).
struct passage_snapshot {
  Eigen::ArrayXXd x, y;                 ///< ni × (nj + 2) nodes, ghost lines included
  structured_field<conserved<2>> state;
  double gamma = 1.4;
};

struct time_response {
  double reduced_speed = 0.0;
  double dtau = 0.0;
  double release_tau = 0.0;
  double pitch_frequency = 0.0;  ///< ω_α in τ units
  int steps_per_cycle = 0;
  int dofs = 1;                            ///< of the structure: 1 pitch, 2 pitch and plunge
  std::vector<double> tau;                 ///< every step, forced and free
  std::vector<std::vector<double>> alpha;  ///< per blade, radians from α₀
  std::vector<std::vector<double>> moment; ///< per blade, c_m about the elastic axis
  std::vector<std::vector<double>> plunge; ///< per blade, h/b (positive down); empty for dofs = 1
  std::vector<std::vector<double>> lift;   ///< per blade, c_l normal to the mean chord; empty for dofs = 1
  std::vector<analysis::damped_oscillation> log_decrement, fit;  ///< per blade, free window of α
  /// The tuned wave the forced cycles excite, q = (1/N) Σ_k cos(kσ) α_k over the group's N blades
  /// (blade k leading blade 0 by kσ), over the same window. A blade's own α also holds the group's
  /// other waves, which a loaded row starts at release: its steady moment shifts the blades'
  /// equilibrium alike, a σ = 0 motion (stator: 0.03° beside 1°) at nearly the same frequency,
  /// whose beating biased each blade's fitted ζ by ±1.4e-5, with opposite signs on the two blades.
  /// At σ = 0° or 180° q is exactly the tuned mode; at other σ it also holds the backward wave
  /// (−σ) if that was excited (the forced cycles excite the forward one).
  analysis::damped_oscillation wave_log_decrement, wave_fit;
  long first_free_step = 0;                ///< index of the first step after release
  long window_start = 0;                   ///< first step of the analysed window
  long restarted_at = -1;                  ///< the step a restart continued from (−1: none)
  bool diverged = false;                   ///< the flow failed (NaN, ρ ≤ 0, p ≤ 0, a folded grid) before the end
  std::string divergence;                  ///< where and when
  long last_good_step = -1;                ///< the level `last_good` holds (diverged runs)
  std::vector<passage_snapshot> last_good; ///< every passage at the last completed level (diverged runs)

  /// dofs > 1: the tuned wave's coupled modes from its (α, h/b) together (analysis::matrix_pencil),
  /// heaviest first; the lightest ones (below 1 % of the heaviest's weight) are left out.
  std::vector<analysis::damped_mode> modes;

  /// (V*, ζ, ω/ω_α) of the tuned wave: of its pitch fit, or with plunge of its least damped
  /// coupled mode.
  [[nodiscard]] analysis::response_point point() const {
    if (dofs > 1 && !modes.empty()) {
      const auto* m = &modes.front();
      for (const auto& x : modes)
        if (x.damping_ratio < m->damping_ratio) m = &x;
      return {reduced_speed, m->damping_ratio, m->frequency / pitch_frequency};
    }
    return {reduced_speed, wave_fit.damping_ratio, wave_fit.frequency / pitch_frequency};
  }
};

/// Checkpoints of a response run. With `file` set: written every `every_steps` steps (0: only
/// when stopped), atomically (io/checkpoint); with `restart`, a run continues from `file` when it
/// exists (after checking it belongs to this run). When the observer's stop_requested() becomes
/// true (a signal handler sets it) the run writes its checkpoint and throws run_interrupted.
struct response_checkpointing {
  std::filesystem::path file;
  long every_steps = 0;
  bool restart = false;
};

}  // namespace tdflutter::cascade
