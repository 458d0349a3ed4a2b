#pragma once
/// \file time_response.hpp  One aeroelastic response at a reduced speed V*: forced cycles,
///                          release, free cycles; histories of every blade and their damping.

#include <span>
#include <vector>

#include "tdflutter/analysis/flutter.hpp"
#include "tdflutter/analysis/response.hpp"
#include "tdflutter/cascade/aeroelastic_cascade.hpp"

namespace tdflutter::cascade {

struct time_response {
  double reduced_speed = 0.0;
  double dtau = 0.0;
  double release_tau = 0.0;
  double pitch_frequency = 0.0;  ///< ω_α in τ units
  int steps_per_cycle = 0;
  std::vector<double> tau;                 ///< every step, forced and free
  std::vector<std::vector<double>> alpha;  ///< per blade, radians from α₀
  std::vector<std::vector<double>> moment; ///< per blade, c_m about the elastic axis
  std::vector<analysis::damped_oscillation> log_decrement, fit;  ///< per blade, free window
  long first_free_step = 0;                ///< index of the first step after release
  long window_start = 0;                   ///< first step of the analysed window

  /// Blade 0's damping ratio (fit) and ω/ω_α: what the flutter interpolation uses.
  [[nodiscard]] analysis::response_point point() const {
    return {reduced_speed, fit[0].damping_ratio, fit[0].frequency / pitch_frequency};
  }
};

/// Runs `settings` (its V* in settings.section.reduced_speed) from `steady` for the forced cycles
/// and `free_cycles` after release; the damping is measured on the free response with the first
/// `skip_cycles` cycles after release left out (the flow's transient). `observe(cascade)` is
/// called after every step (progress, frames).
template <class Observer>
time_response run_time_response(const cascade_case& c, const aeroelastic_settings& settings, int free_cycles,
                                const structured_field<conserved<2>>& steady, Observer&& observe, int skip_cycles = 1,
                                ideal_gas gas = ideal_gas{1.4}) {
  if (free_cycles < skip_cycles + 2)
    throw invalid_input("run_time_response: need at least " + std::to_string(skip_cycles + 2) +
                        " free cycles to measure damping");
  aeroelastic_cascade<> a(c, settings, gas);
  a.initialize(steady);
  time_response r;
  r.reduced_speed = settings.section.reduced_speed;
  r.dtau = a.dtau();
  r.pitch_frequency = a.pitch_frequency();
  r.steps_per_cycle = settings.steps_per_cycle;
  r.alpha.resize(static_cast<std::size_t>(a.size()));
  r.moment.resize(static_cast<std::size_t>(a.size()));
  const auto record = [&] {
    r.tau.push_back(a.tau());
    for (int k = 0; k < a.size(); ++k) {
      r.alpha[static_cast<std::size_t>(k)].push_back(a.alpha(k));
      r.moment[static_cast<std::size_t>(k)].push_back(a.moment(k));
    }
  };
  record();
  a.run_forced([&](const auto& s) {
    record();
    observe(s);
  });
  r.release_tau = a.release_tau();
  r.first_free_step = static_cast<long>(r.tau.size());
  const int free_steps = free_cycles * settings.steps_per_cycle;
  for (int n = 0; n < free_steps; ++n) {
    a.step();
    record();
    observe(a);
  }
  r.window_start = r.first_free_step + static_cast<long>(skip_cycles) * settings.steps_per_cycle;
  for (int k = 0; k < a.size(); ++k) {
    const auto& x = r.alpha[static_cast<std::size_t>(k)];
    const std::span<const double> window(x.data() + r.window_start, x.size() - static_cast<std::size_t>(r.window_start));
    r.log_decrement.push_back(analysis::log_decrement(window, r.dtau));
    r.fit.push_back(analysis::fit_damped_sinusoid(window, r.dtau));
  }
  return r;
}

}  // namespace tdflutter::cascade
