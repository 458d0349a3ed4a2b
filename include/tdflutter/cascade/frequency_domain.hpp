#pragma once
/// \file frequency_domain.hpp  The frequency-domain analysis from forced runs (paper figs. 6, 9b,
///                             11): c_m per radian at (σ, k_b), and the k_b where Im{c_m} = 0.

#include <complex>
#include <functional>

#include "tdflutter/cascade/forced_motion.hpp"
#include "tdflutter/cascade/results.hpp"
#include "tdflutter/cascade/settings.hpp"
#include "tdflutter/core/config.hpp"

namespace tdflutter::cascade {

/// One forced run of the flow model `Model` (its scheme: Euler implicit is the paper's, first
/// order in Δτ; bdf2_flow with numerics.subiterations ≥ 2 is second order) from the steady flow
/// `steady` (the same field in every passage) of `flow`: the paper's pitching, or plunge
/// (s.amplitude_deg = 0, coefficients per h₁/b), or both together (per α₁).
template <class Model = flow_model<>>
aero_coefficient forced_coefficient(const cascade_flow& flow, const forced_settings& s, double sigma_deg,
                                    double reduced_frequency, const structured_field<conserved<2>>& steady) {
  forced_motion f(flow, {sigma_deg, reduced_frequency, s.amplitude_deg, s.plunge_amplitude, s.plunge_phase_deg, s.elastic_axis});
  f.set_numerics(s.numerics);
  auto g = f.template make_group<Model>();
  g.initialize(steady);
  const auto r = run_to_periodic(f, g, s.steps_per_cycle, s.max_cycles, s.tolerance);
  return {sigma_deg, reduced_frequency, r.moment[0], r.lift[0], r.cycles, g.size(), r.periodic};
}

TDFLUTTER_INLINE reduced_frequency_crossing find_crossing(const std::function<double(double)>& im_cm, double k_lo, double im_lo,
                                                          double k_hi, double im_hi, double tolerance = 1e-4, int max_runs = 8)
#if TDFLUTTER_DEFINITIONS
{
  reduced_frequency_crossing r;
  r.bracketed = im_lo > 0.0 && im_hi < 0.0;
  if (!r.bracketed) return r;
  r.linear = k_lo + (k_hi - k_lo) * im_lo / (im_lo - im_hi);
  double a = k_lo, fa = im_lo, b = k_hi, fb = im_hi, k = r.linear;
  for (r.runs = 1; r.runs <= max_runs; ++r.runs) {
    const double fk = im_cm(k);
    if (std::abs(fk) < tolerance) break;
    if ((fk > 0.0) == (fa > 0.0)) {
      a = k;
      fa = fk;
    } else {
      b = k;
      fb = fk;
    }
    k = a + (b - a) * fa / (fa - fb);
  }
  r.refined = k;
  return r;
}
#else
;
#endif

}  // namespace tdflutter::cascade
