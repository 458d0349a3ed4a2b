// bench/bench_roofline.cpp — this core's two roofs: the floating-point peak (independent FMA
// chains on the widest vectors -march=native gives) and the bandwidth of each level of the memory
// hierarchy (STREAM's copy and triad, one thread, arrays sized for L1, L2, L3 and main memory).
// bench/RESULTS.md, "Roofline", sets the solver's counted flops and bytes against them.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

namespace {

#if defined(__AVX512F__)
constexpr int vector_bytes = 64;
#elif defined(__AVX__)
constexpr int vector_bytes = 32;
#else
constexpr int vector_bytes = 16;
#endif
using lanes = double __attribute__((vector_size(vector_bytes)));
constexpr int lane_count = vector_bytes / 8;

/// 12 independent chains of a = a·b + c: enough to cover the FMA latency (4 cycles) on two pipes.
void peak_fma(benchmark::State& st) {
  constexpr int chains = 12, repeats = 1000;
  lanes a[chains], b, c;
  for (int k = 0; k < chains; ++k) a[k] = lanes{} + 1.0 + 1e-3 * k;
  b = lanes{} + 0.999999;
  c = lanes{} + 1e-6;
  for (auto _ : st) {
    for (int r = 0; r < repeats; ++r)
      for (int k = 0; k < chains; ++k) a[k] = a[k] * b + c;
    for (int k = 0; k < chains; ++k) benchmark::DoNotOptimize(a[k]);
  }
  const double flops = 2.0 * lane_count * chains * repeats;
  st.counters["Gflop_per_s"] = benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  st.counters["lanes"] = lane_count;
}
BENCHMARK(peak_fma);

/// STREAM triad a = b + s·c over n doubles per array: 24 bytes per element counted (the write
/// allocate of a, 8 bytes more on this hardware, is not, as in STREAM).
void stream_triad(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  for (auto _ : st) {
    double* __restrict pa = a.data();
    const double* __restrict pb = b.data();
    const double* __restrict pc = c.data();
    for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
    benchmark::DoNotOptimize(pa);
    benchmark::ClobberMemory();
  }
  st.counters["GB_per_s"] = benchmark::Counter(24.0 * static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  st.counters["MiB_total"] = 24.0 * static_cast<double>(n) / (1 << 20);
}

/// STREAM copy a = b: 16 bytes per element counted.
void stream_copy(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  std::vector<double> a(n, 0.0), b(n, 1.0);
  for (auto _ : st) {
    double* __restrict pa = a.data();
    const double* __restrict pb = b.data();
    for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i];
    benchmark::DoNotOptimize(pa);
    benchmark::ClobberMemory();
  }
  st.counters["GB_per_s"] = benchmark::Counter(16.0 * static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  st.counters["MiB_total"] = 16.0 * static_cast<double>(n) / (1 << 20);
}

/// Elements per array: 3 arrays in 24 KiB (L1d), 384 KiB (L2), 12 MiB (L3), 192 MiB (memory).
void levels(benchmark::internal::Benchmark* b) {
  for (const long n : {1L << 10, 1L << 14, 1L << 19, 1L << 23}) b->Arg(n);
}
BENCHMARK(stream_triad)->Apply(levels);
BENCHMARK(stream_copy)->Apply(levels);

}  // namespace

BENCHMARK_MAIN();
