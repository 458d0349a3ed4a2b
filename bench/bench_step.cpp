// Cost of one time step per grid point, for both sweep policies, on the paper's grid size and
// around it; and the flux kernel beside a hand-written loop. `bench_step count …` (at the end)
// only advances the channel, for bench/roofline.sh. Counters: "us_per_point_step" and
// "cray_ratio" = (CRAY Y-MP: 2.11e-5 s per step per point, paper p. 8) / ours.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include <tdflutter/cascade/forced_motion.hpp>
#include <tdflutter/tdflutter.hpp>
#include <tdflutter/cascade/passage_motion.hpp>

#include "channel.hpp"

namespace {

using namespace tdflutter;
using state = conserved<2>;
constexpr double cray_seconds_per_point_step = 2.11e-5;

template <class Sweep>
void unsteady_step(benchmark::State& st) {
  const int ni = static_cast<int>(st.range(0)), nj = static_cast<int>(st.range(1));
  auto solver = bench::make_channel_solver<Sweep>(ni, nj);
  for (auto _ : st) benchmark::DoNotOptimize(solver.advance(0.01));
  const double points = static_cast<double>(ni) * nj;
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(points));
  st.counters["us_per_point_step"] = benchmark::Counter(points * 1e-6, benchmark::Counter::kIsIterationInvariantRate |
                                                                           benchmark::Counter::kInvert);
  st.counters["cray_ratio"] =
      benchmark::Counter(points * cray_seconds_per_point_step, benchmark::Counter::kIsIterationInvariantRate);
}

void grid_sizes(benchmark::internal::Benchmark* b) {
  for (const auto& [ni, nj] : {std::pair{100, 11}, {199, 22}, {400, 44}, {800, 88}, {1000, 100}}) b->Args({ni, nj});
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(unsteady_step<adi::block_tridiagonal>)->Apply(grid_sizes);
BENCHMARK(unsteady_step<adi::diagonal_pentadiagonal>)->Apply(grid_sizes);

/// Where the per-point cost grows with size: grids of one node count in different shapes (long
/// ξ lines against long η lines: 3000 × 11 / 100 × 100 / 1000 × 11 near 10⁴ nodes and beyond,
/// 6000 × 11 / 100 × 700 against 800 × 88, 9000 × 11 / 100 × 1000 against 1000 × 100), so that
/// line length and field size are told apart (bench/RESULTS.md, session q).
void shape_probes(benchmark::internal::Benchmark* b) {
  for (const auto& [ni, nj] : {std::pair{800, 11}, {100, 88}, {1000, 11}, {100, 100}, {3000, 11}, {6000, 11}, {100, 700},
                               {9000, 11}, {100, 1000}})
    b->Args({ni, nj});
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK(unsteady_step<adi::block_tridiagonal>)->Name("shape_probe<block>")->Apply(shape_probes);
BENCHMARK(unsteady_step<adi::diagonal_pentadiagonal>)->Name("shape_probe<diagonal>")->Apply(shape_probes);

/// A two-blade flat-plate group at σ = 180°, 199 × 22 per blade (plus 2 ghost lines), pitching
/// at k_b = 1: one group step is both passages' full unsteady steps and the interface exchange.
void pitching_group_step(benchmark::State& st) {
  const auto forced = cascade::forced_pitching(cascade::flat_plate_case(), 180.0, 1.0, 1.0, 0.3);
  const auto& passage = forced.passage();
  const auto& inflow = forced.flow().inflow();
  const double omega = forced.omega();
  auto group = forced.make_group();
  group.initialize(inflow);
  group.set_threads(static_cast<int>(st.range(0)));
  for (auto _ : st) group.advance(2.0 * std::numbers::pi / omega / 400.0);
  const double points = 2.0 * passage.grid.size();
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(points));
  st.counters["us_per_point_step"] = benchmark::Counter(points * 1e-6, benchmark::Counter::kIsIterationInvariantRate |
                                                                           benchmark::Counter::kInvert);
  st.counters["cray_ratio"] =
      benchmark::Counter(points * cray_seconds_per_point_step, benchmark::Counter::kIsIterationInvariantRate);
}
// Argument: threads across the two passages (1: single thread; 2: one per passage).
BENCHMARK(pitching_group_step)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The templated flux kernel over a line of states ...
void flux_kernel(benchmark::State& st) {
  const flux::euler<2> f{ideal_gas{1.4}};
  const std::size_t n = 4096;
  std::vector<state> q(n, to_conserved(inlet_state(2.61, 0.5, f.gas), f.gas)), out(n);
  std::vector<tdflutter::face<2>> faces(n, tdflutter::face<2>{Eigen::Vector2d(0.01, -0.002), 0.001});
  for (auto _ : st) {
    for (std::size_t k = 0; k < n; ++k) out[k] = f.flux(q[k], faces[k]);
    benchmark::DoNotOptimize(out.data());
  }
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(n));
}
BENCHMARK(flux_kernel);

/// ... beside the same arithmetic written out by hand on raw arrays.
void flux_raw_loop(benchmark::State& st) {
  const std::size_t n = 4096;
  const double g1 = 0.4;
  const state q0 = to_conserved(inlet_state(2.61, 0.5, ideal_gas{1.4}), ideal_gas{1.4});
  std::vector<double> q(4 * n), out(4 * n), kx(n, 0.01), ky(n, -0.002), kt(n, 0.001);
  for (std::size_t k = 0; k < n; ++k)
    for (int c = 0; c < 4; ++c) q[4 * k + c] = q0[c];
  for (auto _ : st) {
    for (std::size_t k = 0; k < n; ++k) {
      const double* s = &q[4 * k];
      double* r = &out[4 * k];
      const double p = g1 * (s[3] - 0.5 * (s[1] * s[1] + s[2] * s[2]) / s[0]);
      const double u = kt[k] + (kx[k] * s[1] + ky[k] * s[2]) / s[0];
      r[0] = s[0] * u;
      r[1] = s[1] * u + kx[k] * p;
      r[2] = s[2] * u + ky[k] * p;
      r[3] = (s[3] + p) * u - kt[k] * p;
    }
    benchmark::DoNotOptimize(out.data());
  }
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(n));
}
BENCHMARK(flux_raw_loop);

/// `bench_step count block|diagonal NI NJ STEPS`: the channel of unsteady_step advanced STEPS
/// steps and nothing else, for counting under valgrind (bench/roofline.sh runs it with two step
/// counts; the difference is the cost of the extra steps alone, without the set-up). The counted
/// step is the timed one's code: one unit compiles the channel's solvers for both.
int count_steps(int argc, char** argv) {
  const auto usage = [] {
    std::fprintf(stderr, "usage: bench_step count block|diagonal NI NJ STEPS (NI, NJ >= 5, STEPS >= 0)\n");
    return 2;
  };
  if (argc != 5) return usage();
  const std::string scheme = argv[1];
  const int ni = std::atoi(argv[2]), nj = std::atoi(argv[3]), steps = std::atoi(argv[4]);
  if (ni < 5 || nj < 5 || steps < 0 || (scheme != "block" && scheme != "diagonal")) return usage();
  const auto run = [&](auto solver) {
    double change = 0.0;
    for (int n = 0; n < steps; ++n) change += solver.advance(0.01);
    std::printf("%s %d x %d, %d steps: sum of step changes %.6e\n", scheme.c_str(), ni, nj, steps, change);
  };
  if (scheme == "block") run(bench::make_channel_solver<adi::block_tridiagonal>(ni, nj));
  else run(bench::make_channel_solver<adi::diagonal_pentadiagonal>(ni, nj));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "count") return count_steps(argc - 1, argv + 1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
