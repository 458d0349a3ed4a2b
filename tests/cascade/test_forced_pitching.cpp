// Forced pitching of a group of blades at an interblade phase angle: freestream on the moving
// group, and the same loads on 2 and 4 grids at σ = 180° (blade k of the larger group moves
// like blade k mod 2 of the smaller one).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <span>
#include <cstdio>
#include <numbers>
#include <vector>

#include <tdflutter/cascade/frequency_domain.hpp>
#include <tdflutter/io/checkpoint.hpp>

namespace {

using namespace tdflutter;

cascade::forced_motion make_run(double sigma_deg, double amplitude_deg) {
  auto c = cascade::flat_plate_case();
  c.grid.ni = 101;
  c.grid.nj = 14;
  c.grid.wall_spacing = 0.04;  // the spacing the recorded values were taken with (not nj-scaled)
  c.wall = bc::wall_closure::zeroth_order;  // and the wall closure (the default is normal_momentum)
  return cascade::forced_pitching(c, sigma_deg, 1.0, amplitude_deg, 0.3);
}

TEST(forced_pitching, a_uniform_flow_stays_uniform_on_a_pitching_group) {
  const auto r = make_run(180.0, 2.0);
  auto g = r.make_group(2, /*solid_blades=*/false);
  g.initialize(r.flow().inflow());
  const double dtau = 2.0 * std::numbers::pi / r.omega() / 40.0;
  double worst = 0.0;
  for (int n = 0; n < 60; ++n) {
    g.advance(dtau);
    for (int k = 0; k < 2; ++k)
      for (const auto& q : g.passage(k).state()) worst = std::max(worst, (q - r.flow().inflow()).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(forced_pitching, a_group_must_be_a_multiple_of_ngg) {
  const auto r = make_run(90.0, 1.0);
  EXPECT_EQ(r.grids_per_group(), 4);
  EXPECT_THROW((void)r.make_group(6), invalid_input);
}

TEST(forced_pitching, sigma_180_gives_the_same_loads_on_two_and_four_grids) {
  const auto r = make_run(180.0, 1.0);
  auto two = r.make_group(2), four = r.make_group(4);
  two.initialize(r.flow().inflow());
  four.initialize(r.flow().inflow());
  const double dtau = 2.0 * std::numbers::pi / r.omega() / 40.0;
  double worst = 0.0, largest = 0.0;
  for (int n = 0; n < 80; ++n) {  // two cycles from a uniform start
    two.advance(dtau);
    four.advance(dtau);
    for (int k = 0; k < 4; ++k) {
      worst = std::max(worst, std::abs(r.moment(four, k) - r.moment(two, k % 2)));
      largest = std::max(largest, std::abs(r.moment(two, k % 2)));
    }
  }
  std::printf("sigma = 180 deg: max |cm(4 grids) - cm(2 grids)| = %.3g (cm up to %.3g)\n", worst, largest);
  EXPECT_LE(worst, 1e-8);
  EXPECT_GT(largest, 1e-4) << "the blades are loaded";
}

}  // namespace

namespace {

TEST(forced_pitching, becomes_periodic_and_every_blade_sees_the_same_coefficient_relative_to_its_motion) {
  const auto r = make_run(180.0, 1.0);
  auto g = r.make_group();
  g.initialize(r.flow().inflow());
  (void)g.converge(5000, 8.0);
  const auto response = cascade::run_to_periodic(r, g, 60, 8, 0.005);
  std::printf("sigma = 180, k_b = 1, 101 x 14, 60 steps/cycle: periodic after %d cycles, cm/alpha1 = %.12g %+.12gi\n",
              response.cycles, response.moment[0].real(), response.moment[0].imag());
  EXPECT_TRUE(response.periodic);
  EXPECT_EQ(response.cycles, 3);
  // Recorded here (AVX-512, g++ 12 -O3 -march=native), held to 1e-6 relative: another
  // translation unit's FMA contraction moved c_m by ≤ 2.3e-12, a change of the scheme by ~1e-3.
  // Recorded again 2026-12-21 with each face's mean velocity in the time metrics (was
  // −0.184679 + 0.068676i: the 101 × 14 grid's thin, bent edge cells feel it most).
  EXPECT_NEAR(response.moment[0].real(), -0.185432836659, 1e-6 * 0.1854);
  EXPECT_NEAR(response.moment[0].imag(), 0.0700097929127, 1e-6 * 0.0700) << "unstable (paper fig. 6: sigma = 180 deg, k_b = 1)";
  EXPECT_LE(std::abs(response.moment[1] - response.moment[0]), 1e-3 * std::abs(response.moment[0]));
}

TEST(forced_pitching, sigma_0_on_one_and_two_grids_is_the_same_flow) {
  const auto r = make_run(0.0, 1.0);
  auto one = r.make_group(1), two = r.make_group(2);
  one.initialize(r.flow().inflow());
  two.initialize(r.flow().inflow());
  const double dtau = 2.0 * std::numbers::pi / r.omega() / 40.0;
  double worst = 0.0;
  for (int n = 0; n < 40; ++n) {
    one.advance(dtau);
    two.advance(dtau);
    worst = std::max({worst, std::abs(r.moment(two, 0) - r.moment(one, 0)), std::abs(r.moment(two, 1) - r.moment(one, 0))});
  }
  EXPECT_LE(worst, 1e-12);
}

}  // namespace

namespace {

// Passages advance in parallel between exchanges; the result must not depend on the threads.
TEST(forced_pitching, two_threads_give_bit_identical_loads_and_task_errors_reach_the_caller) {
  const auto r = make_run(90.0, 1.0);
  auto one = r.make_group(), two = r.make_group();
  two.set_threads(2);
  EXPECT_EQ(two.threads(), 2);
  one.initialize(r.flow().inflow());
  two.initialize(r.flow().inflow());
  const double dtau = 2.0 * std::numbers::pi / r.omega() / 40.0;
  double worst = 0.0;
  for (int n = 0; n < 30; ++n) {
    one.advance(dtau);
    two.advance(dtau);
    for (int k = 0; k < one.size(); ++k) worst = std::max(worst, std::abs(r.moment(two, k) - r.moment(one, k)));
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_THROW(two.advance(-1.0), invalid_input) << "an exception thrown on a worker is rethrown by advance()";
  EXPECT_THROW(two.set_threads(0), invalid_input);
}

}  // namespace

namespace {

// Blade k leads blade 0 by kσ, so once periodic its c_m history is blade 0's shifted by kσ/ω;
// and the work the flow does on each blade over the last cycle, ∮ c_m dα, is π α₁² Im{c_m}
// (the energy method: only the first harmonic does work on a harmonic motion).
TEST(forced_pitching, blade_k_is_blade_0_shifted_by_k_sigma_and_the_work_per_cycle_is_pi_alpha1_squared_im_cm) {
  const auto r = make_run(90.0, 1.0);
  auto g = r.make_group();
  g.initialize(r.flow().inflow());
  (void)g.converge(5000, 8.0);
  const int steps = 64;  // a multiple of 4: σ = 90° is a whole number of steps
  std::vector<std::vector<double>> cm(4), alpha(4);
  const auto response = cascade::run_to_periodic(r, g, steps, 8, 0.005, observe([&](const auto& step) {
    for (int k = 0; k < 4; ++k) {
      cm[static_cast<std::size_t>(k)].push_back(r.moment(step.group, k));
      alpha[static_cast<std::size_t>(k)].push_back(r.pose(k)(step.group.passage(0).tau()).pitch);
    }
  }));
  ASSERT_TRUE(response.periodic);
  const std::size_t n = cm[0].size(), last = n - steps;
  double shift_error = 0.0, scale = 0.0;
  for (int k = 1; k < 4; ++k)
    for (std::size_t m = last - steps; m < last; ++m) {  // the last but one cycle against the last
      const std::size_t lead = m + static_cast<std::size_t>(k * steps / 4);
      shift_error = std::max(shift_error, std::abs(cm[static_cast<std::size_t>(k)][m] - cm[0][lead]));
      scale = std::max(scale, std::abs(cm[0][m]));
    }
  std::printf("sigma = 90: max |cm_k(tau) - cm_0(tau + k sigma/omega)| = %.3g (cm up to %.3g)\n", shift_error, scale);
  EXPECT_LE(shift_error, 0.005 * scale);
  for (int k = 0; k < 4; ++k) {
    // ∮ c_m dα over the last cycle by the trapezoidal rule on the step values.
    double work = 0.0;
    const auto& a = alpha[static_cast<std::size_t>(k)];
    const auto& c = cm[static_cast<std::size_t>(k)];
    for (std::size_t m = last; m < n; ++m) work += 0.5 * (c[m] + c[m - 1]) * (a[m] - a[m - 1]);
    const double energy = std::numbers::pi * r.amplitude() * r.amplitude() * response.moment[static_cast<std::size_t>(k)].imag();
    EXPECT_NEAR(work, energy, 0.01 * std::abs(energy)) << "blade " << k;
  }
}

}  // namespace

namespace {

cascade::forced_motion with_subiterations(cascade::forced_motion r, int subiterations) {
  adi::numerics n;
  n.subiterations = subiterations;
  r.set_numerics(n);
  return r;
}

// Sub-iterations exchange the interfaces after every update: a uniform flow stays uniform on the
// pitching group and σ = 180° still gives the same loads on 2 and 4 grids.
TEST(forced_pitching, bdf2_sub_iterations_keep_a_uniform_flow_and_the_same_loads_on_two_and_four_grids) {
  const auto r = with_subiterations(make_run(180.0, 2.0), 3);
  auto uniform = r.make_group<cascade::bdf2_flow>(2, /*solid_blades=*/false);
  uniform.initialize(r.flow().inflow());
  const double dtau = 2.0 * std::numbers::pi / r.omega() / 40.0;
  double drift = 0.0;
  for (int n = 0; n < 40; ++n) {
    uniform.advance(dtau);
    for (int k = 0; k < 2; ++k)
      for (const auto& q : uniform.passage(k).state()) drift = std::max(drift, (q - r.flow().inflow()).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(drift, 1e-12);

  auto two = r.make_group<cascade::bdf2_flow>(2), four = r.make_group<cascade::bdf2_flow>(4);
  two.initialize(r.flow().inflow());
  four.initialize(r.flow().inflow());
  double worst = 0.0, largest = 0.0;
  for (int n = 0; n < 60; ++n) {
    two.advance(dtau);
    four.advance(dtau);
    for (int k = 0; k < 4; ++k) {
      worst = std::max(worst, std::abs(r.moment(four, k) - r.moment(two, k % 2)));
      largest = std::max(largest, std::abs(r.moment(two, k % 2)));
    }
  }
  EXPECT_LE(worst, 1e-8);
  EXPECT_GT(largest, 1e-4);
}

// Observed order in Δτ of the periodic first harmonic of c_m (σ = 180°, k_b = 1, coarse grid):
// the paper's Euler implicit is first order; BDF2 with sub-iterations (the frequency-domain
// default) second order, and already far closer to the limit at the coarsest step.
TEST(forced_pitching, bdf2_with_sub_iterations_is_second_order_in_the_time_step_and_euler_implicit_first) {
  auto c = cascade::flat_plate_case();
  c.grid.ni = 101;
  c.grid.nj = 14;
  c.grid.wall_spacing = 0.04;  // the spacing the recorded values were taken with (not nj-scaled)
  c.wall = bc::wall_closure::zeroth_order;  // and the wall closure (the default is normal_momentum)
  cascade::forced_settings s;
  s.max_cycles = 10;
  s.tolerance = 1e-4;
  const cascade::cascade_flow flow(c);
  const auto steady = flow.steady(20000, 10.0).state;
  const auto harmonics = [&]<class Model>(Model, int subiterations) {
    s.numerics.subiterations = subiterations;
    std::vector<std::complex<double>> cm;
    for (int steps : {80, 160, 320}) {
      s.steps_per_cycle = steps;
      const auto a = cascade::forced_coefficient<Model>(flow, s, 180.0, 1.0, steady);
      EXPECT_TRUE(a.periodic) << steps << " steps per cycle";
      cm.push_back(a.cm);
    }
    return cm;
  };
  const auto order = [](const std::vector<std::complex<double>>& cm) {
    return std::log2(std::abs(cm[0] - cm[1]) / std::abs(cm[1] - cm[2]));
  };
  const auto euler = harmonics(cascade::paper_flow{}, 1);
  const auto bdf2 = harmonics(cascade::bdf2_flow{}, 3);
  std::printf("c_m per rad at 80/160/320 steps: Euler implicit %+.5f%+.5fi %+.5f%+.5fi %+.5f%+.5fi (order %.2f); "
              "BDF2 %+.5f%+.5fi %+.5f%+.5fi %+.5f%+.5fi (order %.2f)\n",
              euler[0].real(), euler[0].imag(), euler[1].real(), euler[1].imag(), euler[2].real(), euler[2].imag(), order(euler),
              bdf2[0].real(), bdf2[0].imag(), bdf2[1].real(), bdf2[1].imag(), bdf2[2].real(), bdf2[2].imag(), order(bdf2));
  EXPECT_NEAR(order(euler), 1.0, 0.25);
  EXPECT_NEAR(order(bdf2), 2.0, 0.35);
  EXPECT_LT(std::abs(bdf2[1] - bdf2[2]), 0.2 * std::abs(euler[1] - euler[2]));
}

}  // namespace

namespace {

/// An exchange with a time history, as phase-lagged periodicity needs: the paper's ring, plus
/// the last `depth` values of passage 0's upper ghost line kept and checkpointed. It is written
/// without touching the solver or the group.
struct recording_ring {
  static constexpr std::size_t depth = 3;
  std::vector<std::vector<double>> history;
  template <class Solver>
  void exchange(std::span<Solver> passages, const grid::c_grid_layout& l) {
    cascade::matched_ring{}.exchange(passages, l);
    std::vector<double> line;
    for (int i = 0; i < l.ni; ++i) line.push_back(passages[0].state()(i, l.nj)[0]);
    history.push_back(std::move(line));
    if (history.size() > depth) history.erase(history.begin());
  }
  template <class Writer>
  void save(Writer& w) const {
    w.value(history.size());
    for (const auto& h : history) w.doubles(h);
  }
  template <class Reader>
  void load(Reader& r) {
    history.resize(r.template value<std::size_t>());
    for (auto& h : history) r.doubles(h);
  }
};
using recording_flow = cascade::flow_model<flux::euler<2>, adi::beam_warming<>, cascade::supersonic_passage, recording_ring>;

TEST(forced_pitching, an_exchange_with_a_history_fits_the_group_and_its_checkpoint_and_changes_nothing) {
  static_assert(interface_exchange<recording_ring, cascade::passage_group<recording_flow>::solver_type>);
  const auto r = make_run(180.0, 1.0);
  auto paper = r.make_group();
  auto recording = r.make_group<recording_flow>();
  paper.initialize(r.flow().inflow());
  recording.initialize(r.flow().inflow());
  const double dtau = 2.0 * std::numbers::pi / r.omega() / 40.0;
  for (int n = 0; n < 20; ++n) paper.advance(dtau), recording.advance(dtau);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(r.moment(recording, k), r.moment(paper, k)) << "the same flow, bit for bit";
  ASSERT_EQ(recording.exchange_policy().history.size(), recording_ring::depth);
  const auto file = std::filesystem::temp_directory_path() / "tdflutter_exchange_history.ckpt";
  io::checkpoint_writer w;
  recording.save(w);
  w.commit(file);
  auto restored = r.make_group<recording_flow>();
  io::checkpoint_reader in(file);
  restored.load(in);
  EXPECT_TRUE(in.finished());
  EXPECT_EQ(restored.exchange_policy().history, recording.exchange_policy().history) << "the history came back with the group";
  restored.advance(dtau), recording.advance(dtau);
  EXPECT_EQ(r.moment(restored, 0), r.moment(recording, 0)) << "and the run continues bit for bit";
  std::filesystem::remove(file);
}

}  // namespace

namespace {
// Combined plunge and pitch (the rigid displacement of eqs. 11–12 with a translation): the grid
// velocities and the GCL keep a uniform flow uniform.
TEST(forced_plunge, a_uniform_flow_stays_uniform_under_plunge_and_pitch) {
  auto c = cascade::flat_plate_case();
  c.grid.ni = 101;
  c.grid.nj = 14;
  const cascade::forced_motion r(cascade::cascade_flow(c), {180.0, 0.7, 1.5, 0.05, 70.0, 0.35});
  for (const bool bdf2 : {false, true}) {
    double worst = 0.0;
    const auto run = [&](auto g) {
      g.initialize(r.flow().inflow());
      const double dtau = 2.0 * std::numbers::pi / r.omega() / 40.0;
      for (int n = 0; n < 60; ++n) {
        g.advance(dtau);
        for (int k = 0; k < 2; ++k)
          for (const auto& q : g.passage(k).state()) worst = std::max(worst, (q - r.flow().inflow()).cwiseAbs().maxCoeff());
      }
    };
    if (bdf2)
      run(r.make_group<cascade::bdf2_flow>(2, /*solid_blades=*/false));
    else
      run(r.make_group(2, /*solid_blades=*/false));
    std::printf("plunge 0.05 h/b with pitch 1.5 deg (%s): max |q - q_inf| = %.3g\n", bdf2 ? "bdf2" : "euler implicit", worst);
    EXPECT_LE(worst, 1e-12);
  }
}
}  // namespace
