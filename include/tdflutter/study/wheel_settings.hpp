#pragma once
/// \file wheel_settings.hpp  A whole row in the time domain as plain values ([wheel] of a case
///                           file): how many blades, their mistuning, the start, the speeds.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/structure/mistuned_row.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::study {

/// How the blades' pitch frequencies scatter: not at all, ±Δ on alternate blades, a seeded
/// normal scatter of standard deviation Δ, or an explicit list.
enum class mistuning_pattern { none, alternate, random, list };
inline constexpr std::array<std::string_view, 4> mistuning_pattern_names = {"none", "alternate", "random", "list"};

/// How the free response starts: every blade with a random pitch rate (its grid still at rest:
/// no impulse on the flow), with a random pitch (the grids jump to it in the first step), or
/// after forced cycles in one traveling wave (unsteady.forced_cycles at σ_n, then release).
enum class wheel_start { random_rate, random_pitch, mode };
inline constexpr std::array<std::string_view, 3> wheel_start_names = {"random_rate", "random_pitch", "mode"};

/// How the coupled modes are found in the free response (analysis/traveling_waves.hpp): a complex
/// pencil per traveling wave (row_modes; the default) or one real pencil over all blades
/// (coupled_modes). Why the waves by default, measured on the 12-blade flat plate over 13 free
/// cycles: on alternately mistuned rows the waves' fit gave the least stable ζ within 5.5 % of
/// the reduced-order model at all 15 points, even where it found 14–17 candidates for 12 blades,
/// while the blades' pencil on the same records was off by 33–125 % at three of them (a rule
/// "the blades' pencil when the waves find too many" was tried and dropped for that). On a
/// randomly mistuned row neither parts the 12 modes in 13 cycles; a release in one mode of the
/// model does (study::modal_start, analysis::modal_coordinate).
enum class mode_identification { waves, blades };
inline constexpr std::array<std::string_view, 2> mode_identification_names = {"waves", "blades"};

template <class Enum, std::size_t N>
[[nodiscard]] std::optional<Enum> enum_named(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t n = 0; n < N; ++n)
    if (names[n] == name) return static_cast<Enum>(n);
  return std::nullopt;
}

struct wheel_settings {
  int blades = 12;  ///< N: passages around the wheel (σ_n = 360° n/N); at most geometry.blades
  mistuning_pattern mistuning = mistuning_pattern::none;
  double mistuning_delta = 0.02;       ///< alternate: ±Δ; random: the standard deviation (of Δω_α/ω_α)
  std::vector<double> mistuning_list;  ///< list: Δω_α/ω_α of every blade
  std::uint32_t mistuning_seed = 1;
  wheel_start start = wheel_start::random_rate;
  double start_amplitude_deg = 0.5;  ///< random starts: |α| ≤ this (rates: |α'| ≤ ω_α times it)
  std::uint32_t start_seed = 7;
  int start_mode = 0;                ///< mode start: n of σ_n
  int free_cycles = 13;
  int skip_cycles = 1;               ///< free cycles left out of the fits
  mode_identification identification = mode_identification::waves;
  /// Set by programs (not a case-file key): every blade's (α, dα/dτ) at the release, rad and rad
  /// per τ unit — e.g. one mode of the reduced-order model (study::modal_start); overrides `start`.
  std::vector<std::array<double, 2>> start_states;
  std::vector<double> reduced_speeds = {0.6, 1.0};
  /// k_b of the influence runs of the reduced-order model; empty: 0.8/V* … 1.25/V* over the speeds.
  std::vector<double> influence_frequencies;

  /// Δω_α/ω_α of every blade.
  [[nodiscard]] std::vector<double> deviation() const {
    switch (mistuning) {
      case mistuning_pattern::alternate: return structure::alternate_mistuning(blades, mistuning_delta);
      case mistuning_pattern::random: return structure::random_mistuning(blades, mistuning_delta, mistuning_seed);
      case mistuning_pattern::list: return mistuning_list;
      case mistuning_pattern::none: break;
    }
    return std::vector<double>(static_cast<std::size_t>(blades), 0.0);
  }

  /// Ranges, named by the case file's keys; throws invalid_input.
  void validate(int geometry_blades) const;
};

#if TDFLUTTER_DEFINITIONS
TDFLUTTER_INLINE void wheel_settings::validate(int geometry_blades) const {
  const auto need = [](bool ok, const std::string& what) {
    if (!ok) throw invalid_input(what);
  };
  need(blades >= 2 && blades <= geometry_blades && blades <= 128,
       "wheel.blades = " + std::to_string(blades) + " must lie in [2, min(geometry.blades = " + std::to_string(geometry_blades) +
           ", 128)]");
  if (mistuning == mistuning_pattern::list)
    need(static_cast<int>(mistuning_list.size()) == blades,
         "wheel.mistuning_list has " + std::to_string(mistuning_list.size()) + " entries for wheel.blades = " +
             std::to_string(blades) + " (one Delta omega/omega per blade)");
  if (mistuning == mistuning_pattern::alternate) need(blades % 2 == 0, "wheel.mistuning = \"alternate\" needs an even wheel.blades");
  need(mistuning_delta >= 0.0 && mistuning_delta < 0.2, "wheel.mistuning_delta = " + std::to_string(mistuning_delta) +
                                                            " must lie in [0, 0.2)");
  const auto d = deviation();
  for (std::size_t k = 0; k < d.size(); ++k)
    need(d[k] > -0.5 && d[k] < 0.5, "wheel.mistuning_list: blade " + std::to_string(k) + "'s Delta omega/omega = " +
                                        std::to_string(d[k]) + " must lie in (-0.5, 0.5) (a positive frequency)");
  need(start_amplitude_deg > 0.0 && start_amplitude_deg <= 1.0,
       "wheel.start_amplitude_deg = " + std::to_string(start_amplitude_deg) + " must lie in (0, 1]");
  need(start_mode >= 0 && start_mode < blades,
       "wheel.start_mode = " + std::to_string(start_mode) + " must lie in [0, wheel.blades)");
  need(start_states.empty() || static_cast<int>(start_states.size()) == blades,
       "wheel: " + std::to_string(start_states.size()) + " start states for wheel.blades = " + std::to_string(blades));
  need(skip_cycles >= 0 && free_cycles >= skip_cycles + 3,
       "wheel.free_cycles = " + std::to_string(free_cycles) + " must be >= wheel.skip_cycles + 3");
  need(!reduced_speeds.empty(), "wheel.reduced_speeds must not be empty");
  for (double v : reduced_speeds) need(v > 0.0, "wheel.reduced_speeds must be > 0");
  for (double k : influence_frequencies) need(k > 0.0, "wheel.influence_frequencies must be > 0");
  need(influence_frequencies.empty() || influence_frequencies.size() >= 3,
       "wheel.influence_frequencies: give none (from the speeds) or at least three k_b to interpolate between");
}
#endif

}  // namespace tdflutter::study
