// The time-step loop allocates nothing: a counting global operator new sees no calls.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <numbers>

#include <tdflutter/tdflutter.hpp>

namespace {
std::atomic<long> allocations{0};
}

// Every replaceable allocation function counts and forwards to malloc/aligned_alloc; the
// matching deletes free (GCC cannot see that pairing, hence its -Wmismatched-new-delete).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a) {
  ++allocations;
  const std::size_t alignment = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(alignment, (n + alignment - 1) / alignment * alignment)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

using namespace tdflutter;
using state = conserved<2>;

struct wobble {
  Eigen::Vector2d operator()(double x0, double y0, double tau) const {
    const double b = std::sin(std::numbers::pi * x0) * std::sin(std::numbers::pi * y0);
    return {x0 + 0.02 * b * std::sin(tau), y0 - 0.02 * b * std::sin(tau)};
  }
};

template <class Scheme>
long allocations_in_steps() {
  const ideal_gas gas{1.4};
  const state inflow = to_conserved(inlet_state(2.0, 0.1, gas), gas);
  bc::bc_set conditions{bc::supersonic_inflow<state>(inflow, {{bc::side::i_min}}), bc::supersonic_outflow({{bc::side::i_max}}),
                        bc::slip_wall({{bc::side::j_min}, {bc::side::j_max}})};
  using moving = motion::prescribed<wobble>;
  euler_solver<flux::euler<2>, Scheme, decltype(conditions), moving> solver(
      grid::rectangle(21, 11, 0.0, 1.0, 0.0, 1.0), flux::euler<2>{gas}, conditions, {}, moving{wobble{}});
  solver.initialize(inflow);
  solver.advance(0.01);  // the first step may not allocate either, but warm-up is not what we test
  const long before = allocations.load();
  for (int n = 0; n < 20; ++n) solver.advance(0.01);
  for (int n = 0; n < 5; ++n) solver.iterate();
  return allocations.load() - before;
}

TEST(time_step_loop, allocates_nothing_with_the_block_sweep) {
  using scheme = adi::beam_warming<adi::block_tridiagonal, adi::bdf2>;
  EXPECT_EQ(allocations_in_steps<scheme>(), 0);
}

TEST(time_step_loop, allocates_nothing_with_the_diagonal_sweep) {
  EXPECT_EQ(allocations_in_steps<adi::beam_warming<adi::diagonal_pentadiagonal>>(), 0);
}

TEST(time_step_loop, the_counter_does_count) {
  const long before = allocations.load();
  std::vector<double> grown;
  for (int k = 0; k < 100; ++k) grown.push_back(k);  // several reallocations
  EXPECT_GE(allocations.load() - before, 2);
  EXPECT_EQ(grown.back(), 99.0);
}

}  // namespace
