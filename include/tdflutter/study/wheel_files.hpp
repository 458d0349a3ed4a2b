#pragma once
/// \file wheel_files.hpp  The files of a whole-row response (study/wheel.hpp), apart from its
///                        computation: every blade's pitch history, its traveling waves and its
///                        coupled modes, as CSV.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/wheel.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "tdflutter/core/config.hpp"
#include "tdflutter/io/atomic_file.hpp"

namespace tdflutter::study {

/// "v0.6000": the V* part of a wheel's file names.
/// Inline in both views of core/config.hpp: the render module, compiled in the declaration view, calls it.
[[nodiscard]] inline std::string speed_tag(double v_star) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "v%.4f", v_star);
  return tag;
}

/// alpha_v<V>.csv: τ and every blade's α (deg) at every step.
TDFLUTTER_INLINE void write_wheel_histories(const std::filesystem::path& file, const wheel_response_result& w)
#if TDFLUTTER_DEFINITIONS
{
  io::atomic_ofstream csv(file);
  const auto& r = w.response;
  csv.precision(17);
  csv << "# every blade's pitch (deg) against tau; V* = " << w.reduced_speed << "\ntau";
  for (std::size_t k = 0; k < r.alpha.size(); ++k) csv << ",alpha_" << k;
  csv << '\n';
  for (std::size_t n = 0; n < r.tau.size(); ++n) {
    csv << r.tau[n];
    for (const auto& a : r.alpha) csv << ',' << a[n] * 180.0 / std::numbers::pi;
    csv << '\n';
  }
  csv.commit();
}
#else
;
#endif

/// waves_v<V>.csv: each traveling wave's damping and frequency from the spatial DFT.
TDFLUTTER_INLINE void write_wheel_waves(const std::filesystem::path& file, const wheel_response_result& w)
#if TDFLUTTER_DEFINITIONS
{
  io::atomic_ofstream csv(file);
  csv.precision(10);
  csv << "# traveling waves of the wheel's free response (spatial DFT over blades, complex matrix pencil per wave); V* = "
      << w.reduced_speed << "\nn,sigma_deg,zeta,omega_over_omega_alpha\n";
  for (const auto& x : w.waves)
    csv << x.index << ',' << x.sigma_deg << ',' << x.mode.damping_ratio << ',' << x.mode.frequency / w.response.pitch_frequency << '\n';
  csv.commit();
}
#else
;
#endif

/// mode_map_v<V>.csv: the coupled modes, each with its blade amplitudes and traveling-wave shares.
TDFLUTTER_INLINE void write_wheel_mode_map(const std::filesystem::path& file, const wheel_response_result& w)
#if TDFLUTTER_DEFINITIONS
{
  io::atomic_ofstream csv(file);
  csv.precision(10);
  csv << "# the coupled modes from all blades (matrix pencil): |amplitude| per blade normalised to the largest, then the "
         "share of each traveling wave n\nmode,zeta,omega_over_omega_alpha,dominant_wave";
  const auto n = w.response.alpha.size();
  for (std::size_t k = 0; k < n; ++k) csv << ",blade_" << k;
  for (std::size_t k = 0; k < n; ++k) csv << ",wave_" << k;
  csv << '\n';
  for (std::size_t m = 0; m < w.modes.size(); ++m) {
    const auto& x = w.modes[m];
    double big = 0.0;
    for (const auto& a : x.mode.amplitude) big = std::max(big, std::abs(a));
    csv << m << ',' << x.mode.damping_ratio << ',' << x.mode.frequency / w.response.pitch_frequency << ',' << x.dominant_wave;
    for (const auto& a : x.mode.amplitude) csv << ',' << std::abs(a) / big;
    for (double c : x.wave_content) csv << ',' << c;
    csv << '\n';
  }
  csv.commit();
}
#else
;
#endif

}  // namespace tdflutter::study
