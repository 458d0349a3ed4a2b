// The whole row on the reduced flat plate: the mistuned wheel's structures alone reproduce the
// Newmark integrator bit for bit, a tuned wheel's every traveling wave from one random start
// agrees with the tuned group response at that σ_n, and the reduced-order model from influence
// coefficients agrees with the time-domain wheel, tuned and mistuned.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include <tdflutter/study/instances.hpp>
#include <tdflutter/study/steady.hpp>
#include <tdflutter/study/time_domain.hpp>
#include <tdflutter/study/wheel.hpp>

#include "reduced_plate.hpp"

namespace {

using namespace tdflutter;

struct wheel_plate {
  study::analysis_case c = tdflutter_tests::reduced_flat_plate_case(50);
  study::observer_base quiet;
  study::steady_result steady = study::steady_flow(c, quiet);
  study::wheel_settings wheel(int blades) const {
    study::wheel_settings w;
    w.blades = blades;
    w.free_cycles = 10;
    return w;
  }
  std::vector<cascade::influence_coefficients> influence;
  const std::vector<cascade::influence_coefficients>& influence_runs(const study::wheel_settings& w) {
    if (influence.empty())
      influence = study::influence_runs<cascade::bdf2_flow>(c, steady, study::wheel_influence_frequencies(w), quiet);
    return influence;
  }
  // The tuned 4-blade wheel's response at V*, computed once for the two tests that use it.
  std::map<double, study::wheel_response_result> tuned;
  const study::wheel_response_result& tuned_wheel(double v) {
    auto it = tuned.find(v);
    if (it == tuned.end()) it = tuned.emplace(v, study::wheel_response<cascade::bdf2_flow>(c, wheel(4), steady, v, quiet)).first;
    return it->second;
  }
};
wheel_plate& wheel_case() { return tdflutter_tests::shared<wheel_plate>(); }

TEST(wheel, mistuned_structures_alone_are_the_newmark_integrator_bit_for_bit) {
  auto& r = wheel_case();
  const std::vector<double> deviation = {0.04, -0.04, 0.02, 0.0};
  auto s = r.c.response(1.0);
  s.section.mach = r.c.cascade.inlet_mach;
  s.sigma_deg = 0.0;
  s.grids = 4;
  s.forced_cycles = 0;
  s.aerodynamic_loads = false;
  const structure::mistuned_row row{s.section, deviation};
  cascade::aeroelastic_cascade<structure::pitch_section, structure::newmark<>, cascade::bdf2_flow> a(r.steady.flow, s, row.sections());
  a.initialize(r.steady.steady.state);
  using vector = structure::pitch_section::vector;
  std::vector<vector> x(4, vector::Zero()), v;
  for (int k = 0; k < 4; ++k) v.push_back(vector::Constant(0.01 * (k + 1)));
  a.release(x, v);
  std::vector<structure::newmark<>::stepper<1>> alone;
  std::vector<structure::motion_state<1>> state;
  for (int k = 0; k < 4; ++k) {
    const auto b = row.blade(k);
    alone.emplace_back(b.mass(), b.damping(), b.stiffness(), a.dtau());
    state.push_back(alone.back().start(x[static_cast<std::size_t>(k)], v[static_cast<std::size_t>(k)], vector::Zero()));
  }
  for (int n = 0; n < 60; ++n) {
    a.step();
    for (int k = 0; k < 4; ++k) {
      alone[static_cast<std::size_t>(k)].step(state[static_cast<std::size_t>(k)], vector::Zero());
      ASSERT_EQ(a.alpha(k), state[static_cast<std::size_t>(k)].x[0]) << "blade " << k << ", step " << n + 1;
    }
  }
}

TEST(wheel, every_traveling_wave_from_one_random_start_is_the_tuned_group_response) {
  auto& r = wheel_case();
  const auto w = r.wheel(4);
  for (const double v : {0.6, 1.0}) {
    const auto& wheel = r.tuned_wheel(v);
    ASSERT_EQ(wheel.waves.size(), 4u);
    double least_wheel = 1e300, least_tuned = 1e300;
    int least_wheel_n = -1, least_tuned_n = -1;
    for (const auto& x : wheel.waves) {
      auto c = r.c;
      c.unsteady.sigma_deg = x.sigma_deg;
      c.unsteady.free_cycles = w.free_cycles;
      const auto tuned = study::response<cascade::bdf2_flow>(c, r.steady, v, 2, r.quiet);
      const double zt = tuned.wave_fit.damping_ratio, zw = x.mode.damping_ratio;
      std::printf("V* = %.1f, sigma = %5.1f: zeta wheel %+.5e, tuned group %+.5e (%+.2f %%); omega/omega_alpha %.5f vs %.5f\n", v,
                  x.sigma_deg, zw, zt, 100.0 * (zw - zt) / std::abs(zt), x.mode.frequency / wheel.response.pitch_frequency,
                  tuned.wave_fit.frequency / tuned.pitch_frequency);
      ASSERT_TRUE(x.found);
      EXPECT_LE(std::abs(zw - zt), std::max(0.05 * std::abs(zt), 2e-5)) << "V* = " << v << ", sigma = " << x.sigma_deg;
      if (zw < least_wheel) least_wheel = zw, least_wheel_n = x.index;
      if (zt < least_tuned) least_tuned = zt, least_tuned_n = x.index;
    }
    EXPECT_EQ(least_wheel_n, least_tuned_n) << "the least stable wave, V* = " << v;
  }
}

// Every mode of the model against the time-domain mode of its frequency and shape, and the
// least stable ζ of each (two modes of nearly equal ζ may swap which is least stable). Alternate
// mistuning of ±4 % on 4 blades nearly decouples the even and odd blades: its modes come in
// degenerate pairs, which one free response shows as one mode.
TEST(wheel, the_reduced_order_model_agrees_with_the_time_domain_wheel) {
  auto& r = wheel_case();
  for (const double delta : {0.0, 0.04}) {
    auto w = r.wheel(4);
    if (delta > 0.0) w.mistuning = study::mistuning_pattern::alternate, w.mistuning_delta = delta;
    const auto& runs = r.influence_runs(w);
    for (const double v : {0.6, 1.0}) {
      std::optional<study::wheel_response_result> mistuned;
      if (delta > 0.0) mistuned = study::wheel_response<cascade::bdf2_flow>(r.c, w, r.steady, v, r.quiet);
      const auto& wheel = mistuned ? *mistuned : r.tuned_wheel(v);
      const auto model = study::wheel_reduced_order(r.c, w, runs, v);
      ASSERT_EQ(model.size(), 4u);
      for (const auto& x : wheel.modes) {
        std::printf("  time mode: omega %.5f zeta %+.4e waves", x.mode.frequency / wheel.response.pitch_frequency, x.mode.damping_ratio);
        for (double c : x.wave_content) std::printf(" %.3f", c);
        std::printf("\n");
      }
      for (const auto& m : model) {
        std::printf("  model mode: omega %.5f zeta %+.4e waves", m.frequency_ratio, m.damping_ratio);
        for (double c : m.wave_content) std::printf(" %.3f", c);
        std::printf("\n");
      }
      for (const auto& m : model) {
        // The time-domain mode of the most similar shape (modal assurance criterion over the blades).
        const auto assurance = [&](const analysis::row_mode& x) {
          std::complex<double> dot;
          double a = 0.0, b = 0.0;
          for (std::size_t k = 0; k < x.mode.amplitude.size(); ++k) {
            dot += std::conj(x.mode.amplitude[k]) * m.shape[static_cast<Eigen::Index>(k)];
            a += std::norm(x.mode.amplitude[k]), b += std::norm(m.shape[static_cast<Eigen::Index>(k)]);
          }
          return std::norm(dot) / (a * b);
        };
        // Among the time-domain modes within 0.5 % of its frequency, the most similar shape.
        const double omega = m.p.imag();
        const analysis::row_mode* t = nullptr;
        for (const auto& x : wheel.modes)
          if (std::abs(x.mode.frequency - omega) <= 5e-3 * omega && (!t || assurance(x) > assurance(*t))) t = &x;
        ASSERT_NE(t, nullptr) << "no time-domain mode near omega/omega_alpha = " << m.frequency_ratio;
        // Degenerate model modes (another within 0.1 % in frequency) are any combination of each
        // other: the response shows one mode for the pair, and the shape is not compared.
        bool degenerate = false;
        for (const auto& other : model)
          if (&other != &m && std::abs(other.p.imag() - omega) < 1e-3 * omega) degenerate = true;
        std::printf("alternate %.2f, V* = %.1f: model zeta %+.5e (wave %d, %.0f %%), time domain %+.5e (wave %d, MAC %.3f): %+.2f %%\n",
                    delta, v, m.damping_ratio, m.dominant_wave, 100.0 * m.wave_content[static_cast<std::size_t>(m.dominant_wave)],
                    t->mode.damping_ratio, t->dominant_wave, assurance(*t), 100.0 * (t->mode.damping_ratio - m.damping_ratio) / std::abs(m.damping_ratio));
        EXPECT_LE(std::abs(t->mode.damping_ratio - m.damping_ratio), std::max(0.10 * std::abs(m.damping_ratio), 2e-5))
            << "alternate " << delta << ", V* = " << v << ", wave " << m.dominant_wave;
        if (!degenerate) {
          EXPECT_GT(assurance(*t), 0.9);
        }
      }
      const double zt = wheel.least_stable().mode.damping_ratio, zm = model.front().damping_ratio;
      EXPECT_LE(std::abs(zt - zm), 0.10 * std::abs(zm)) << "least stable, alternate " << delta << ", V* = " << v;
    }
  }
}

// A seeded random row released in the model's least stable mode (study::modal_start): the record
// holds mostly that mode, and its damping from the pencil over all blades is the model's.
TEST(wheel, a_random_row_released_in_the_models_least_stable_mode_decays_as_the_model_says) {
  auto& r = wheel_case();
  auto w = r.wheel(4);
  w.mistuning = study::mistuning_pattern::random, w.mistuning_delta = 0.03, w.mistuning_seed = 3;
  const auto& runs = r.influence_runs(w);
  const double v = 1.0;
  const auto model = study::wheel_reduced_order(r.c, w, runs, v);
  w.start_states = study::modal_start(model.front(), w.start_amplitude_deg);
  ASSERT_EQ(w.start_states.size(), 4u);
  // The release is the mode at τ = 0: α = a Re φ, α' = a Re(p φ), the largest |φ_k| = 1.
  double largest = 0.0;
  for (const auto& x : w.start_states) largest = std::max(largest, std::abs(x[0]));
  EXPECT_LE(largest, w.start_amplitude_deg * std::numbers::pi / 180.0 * (1.0 + 1e-12));
  w.identification = study::mode_identification::blades;
  const auto wheel = study::wheel_response<cascade::bdf2_flow>(r.c, w, r.steady, v, r.quiet);
  ASSERT_FALSE(wheel.modes.empty());
  EXPECT_EQ(wheel.identified_by, study::mode_identification::blades);
  // The record's dominant mode (the pencil over all blades) has the model's blade shape ...
  const auto& heaviest = wheel.modes.front();
  const Eigen::VectorXcd shape =
      Eigen::Map<const Eigen::VectorXcd>(heaviest.mode.amplitude.data(), static_cast<Eigen::Index>(heaviest.mode.amplitude.size()));
  const double mac = cascade::detail::assurance(shape, model.front().shape);
  EXPECT_GT(mac, 0.99) << "the time domain's dominant mode has the model's blade shape";
  // ... and its modal coordinate decays as the model says (measured +2.3 %; the tuned modes of
  // this reduced plate agree within 2–5 %, as in the test above).
  const auto& phi = model.front().shape;
  const auto q = analysis::modal_coordinate(wheel.response.alpha, static_cast<std::size_t>(wheel.response.window_start),
                                            std::span<const std::complex<double>>(phi.data(), static_cast<std::size_t>(phi.size())));
  const auto fit = analysis::fit_damped_sinusoid(q, wheel.response.dtau);
  const double zt = fit.damping_ratio, zm = model.front().damping_ratio;
  std::printf("random 0.03 (seed 3), V* = 1: released in the model's least stable mode (omega/omega_alpha %.5f): modal coordinate "
              "zeta %+.5e (omega/omega_alpha %.5f; the pencil's heaviest mode: zeta %+.5e, MAC %.4f) vs model %+.5e: %+.2f %%\n",
              model.front().frequency_ratio, zt, fit.frequency / wheel.response.pitch_frequency, heaviest.mode.damping_ratio, mac, zm,
              100.0 * (zt - zm) / std::abs(zm));
  EXPECT_LE(std::abs(zt - zm), std::max(0.10 * std::abs(zm), 2e-5));
  EXPECT_NEAR(fit.frequency / wheel.response.pitch_frequency, model.front().frequency_ratio, 0.005);
  // Bad start states are refused with the key named.
  w.start_states.pop_back();
  EXPECT_THROW(w.validate(r.c.cascade.blades), invalid_input);
}

}  // namespace
