#pragma once
/// \file interblade_phase.hpp  Interblade phase angles: Lane's set and the number of grids in a
///                             group across which periodicity closes (paper, "Periodic boundary
///                             conditions and interblade phase angle").

#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/core/error.hpp"

namespace tdflutter::cascade {

/// Lane's criterion (paper ref. 18): the N interblade phase angles σ_n = 360° n / N, n = 0 … N−1.
[[nodiscard]] TDFLUTTER_INLINE std::vector<double> lane_phase_angles_deg(int blades)
#if TDFLUTTER_DEFINITIONS
{
  if (blades < 1) throw invalid_input("lane_phase_angles_deg: the number of blades must be >= 1");
  std::vector<double> sigma(static_cast<std::size_t>(blades));
  for (int n = 0; n < blades; ++n) sigma[static_cast<std::size_t>(n)] = 360.0 * n / blades;
  return sigma;
}
#else
;
#endif

/// NGG: the smallest number of grids k ≥ 1 with k·σ a multiple of 360°, so that blade k of the
/// group moves like blade 0 and periodicity can be imposed across the group. The paper's
/// printed formula ("smallest integer[360/σ, 360/(360−σ), N]") is ambiguous; its examples
/// (0° → 1, 180° → 2, 90° → 4, 300° → 6) and Lane's set (σ = 360°n/N → N/gcd(n, N)) are what
/// this reproduces. σ need not be in Lane's set (the paper's flat plate used 300°), but the
/// phase must close within the blade row: NGG ≤ N, else invalid_input.
[[nodiscard]] TDFLUTTER_INLINE int grids_per_group(double sigma_deg, int blades)
#if TDFLUTTER_DEFINITIONS
{
  if (blades < 1) throw invalid_input("grids_per_group: the number of blades must be >= 1");
  if (!std::isfinite(sigma_deg)) throw invalid_input("grids_per_group: sigma is not a finite number");
  const double sigma = std::fmod(std::fmod(sigma_deg, 360.0) + 360.0, 360.0);
  for (int k = 1; k <= blades; ++k) {
    const double turns = k * sigma / 360.0;
    if (std::abs(turns - std::round(turns)) < 1e-9 * k) return k;
  }
  std::ostringstream m;
  m << "interblade phase angle sigma = " << sigma_deg << " deg does not close within N = " << blades
    << " blades (no k <= N with k * sigma a multiple of 360 deg); use a sigma of Lane's set 360 n / N";
  throw invalid_input(m.str());
}
#else
;
#endif

}  // namespace tdflutter::cascade
