#pragma once
// What the study tests share: the paper's flat plate on their reduced grid, and one instance of
// a fixture per test program (its steady flow and runs are computed once, on first use).

#include <tdflutter/study/paper.hpp>
#include <tdflutter/study/settings.hpp>

namespace tdflutter_tests {

/// The flat plate on 101 × 14, steady flow to 8 orders, 2 threads; `steps_per_cycle` > 0 sets
/// both domains' steps per cycle.
inline tdflutter::study::analysis_case reduced_flat_plate_case(int steps_per_cycle = 0) {
  auto c = tdflutter::study::paper_case("flat_plate");
  c.cascade.grid.ni = 101;
  c.cascade.grid.nj = 14;
  c.steady.orders = 8.0;
  c.threads = 2;
  if (steps_per_cycle > 0) c.unsteady.steps_per_cycle = c.frequency_domain.steps_per_cycle = steps_per_cycle;
  return c;
}

/// The one instance of a fixture.
template <class Fixture>
Fixture& shared() {
  static Fixture f;
  return f;
}

}  // namespace tdflutter_tests
