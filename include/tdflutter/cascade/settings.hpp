#pragma once
/// \file settings.hpp  How forced runs and aeroelastic responses are made: plain values, apart
///                     from the drivers that use them (frequency_domain.hpp, forced_motion.hpp,
///                     aeroelastic_cascade.hpp), so that study settings and results need no solver.

#include <string>

#include "tdflutter/adi/numerics.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"
#include "tdflutter/structure/typical_section.hpp"

namespace tdflutter::cascade {

/// The forced motion of every blade: α_k = α₀ + α₁ sin(ωτ + kσ), h_k/b = h₁ sin(ωτ + kσ + ψ)
/// (blade k leads blade 0 by kσ), pitch about the elastic axis at x'/c, ω = 2 k_b M₁ in τ = t a₁/c.
struct harmonic_motion {
  double sigma_deg = 0.0;
  double reduced_frequency = 1.0;   ///< k_b = ωb/V₁
  double pitch_amplitude_deg = 1.0; ///< α₁
  double plunge_amplitude = 0.0;    ///< h₁/b
  double plunge_phase_deg = 0.0;    ///< ψ, the lead of plunge over pitch
  double elastic_axis = 0.3;        ///< x'/c

  void validate() const;
};

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE void harmonic_motion::validate() const {
  if (!(reduced_frequency > 0.0)) throw invalid_input("forced motion: k_b = " + std::to_string(reduced_frequency) + " must be > 0");
  if (!(pitch_amplitude_deg >= 0.0 && plunge_amplitude >= 0.0 && pitch_amplitude_deg + plunge_amplitude > 0.0))
    throw invalid_input("forced motion: the amplitudes must be >= 0 and not both 0");
  if (!(elastic_axis > 0.0 && elastic_axis < 1.0))
    throw invalid_input("forced motion: the elastic axis x'/c = " + std::to_string(elastic_axis) + " must lie in (0, 1)");
}
#endif

/// Which aerodynamic load the structural step from τⁿ to τⁿ⁺¹ uses.
enum class load_coupling {
  sequential,    ///< the loads at n (the paper's loosely coupled scheme: the flow at n gives the
                 ///< load, the structure moves to n+1, the flow follows on the moved grid);
                 ///< first order in the coupling, a lag of ½Δτ in the load
  extrapolated,  ///< 2·loadⁿ − loadⁿ⁻¹, a linear predictor of the load at n+1 (second order)
};

struct aeroelastic_settings {
  structure::section_parameters section;  ///< μ, r_α, ζ_α, V*; section.mach is set from the case
  double sigma_deg = 180.0;               ///< interblade phase angle of the forced motion
  double forced_reduced_frequency = 0.0;  ///< k_b of the forced cycles; 0: at ω_α, k_b = 1/V*
  double amplitude_deg = 1.0;             ///< α₁ of the forced cycles
  double plunge_amplitude = 0.0;          ///< h₁/b of the forced cycles (sections with plunge)
  double plunge_phase_deg = 0.0;          ///< ψ, the lead of the forced plunge over the pitch
  double elastic_axis = 0.3;              ///< x'/c
  int steps_per_cycle = 400;              ///< of the forced motion; Δτ stays after release
  int forced_cycles = 3;                  ///< the paper: three
  int grids = 0;                          ///< 0: NGG of σ
  load_coupling coupling = load_coupling::sequential;
  bool aerodynamic_loads = true;          ///< false: the structure alone (aero-off check)
  int threads = 1;                        ///< threads across the group's passages (bit-identical)
  adi::numerics numerics{};               ///< of the flow (sub-iterations for a BDF2 flow model)
};

/// How forced runs are made (the time scheme is the flow model's, a compile-time choice).
struct forced_settings {
  double amplitude_deg = 1.0;     ///< α₁ (0 with a plunge: a plunge-only run, coefficients per h₁/b)
  double plunge_amplitude = 0.0;  ///< h₁/b
  double plunge_phase_deg = 0.0;  ///< ψ, the lead of plunge over pitch
  double elastic_axis = 0.3;
  int steps_per_cycle = 200;
  int max_cycles = 8;
  double tolerance = 0.005;  ///< first-harmonic change between cycles that counts as periodic
  adi::numerics numerics{};  ///< dissipation and sub-iterations of the forced groups
};

}  // namespace tdflutter::cascade
