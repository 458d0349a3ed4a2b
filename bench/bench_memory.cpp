// bench/bench_memory.cpp — bytes per grid point of a running unsteady group (issue: <= 500).
#include <tdflutter/cascade/aeroelastic_cascade.hpp>
#include <cstdio>
#include <fstream>
using namespace tdflutter;
static long rss_kb() { std::ifstream f("/proc/self/status"); std::string k; long v = 0; while (f >> k) { if (k == "VmRSS:") { f >> v; break; } } return v; }
// Resident memory of a running two-blade flat-plate aeroelastic group (199 x 22 + 2 ghost lines
// per blade): the growth of VmRSS from before constructing it to after 50 coupled steps.
int main() {
  auto c = cascade::flat_plate_case();
  cascade::aeroelastic_settings s; s.section.reduced_speed = 0.8; s.steps_per_cycle = 400;
  const cascade::cascade_flow flow(c);
  auto steady = flow.steady(200, 3.0).state;
  const long before = rss_kb();
  auto* a = new cascade::aeroelastic_cascade<>(flow, s);
  a->initialize(steady);
  for (int n = 0; n < 50; ++n) a->step();
  const long after = rss_kb();
  const double points = 2.0 * 199 * 24;
  std::printf("RSS %ld -> %ld kB: %.0f bytes per grid point (2 blades x 199 x 24 incl. ghost lines)\n", before, after, (after - before) * 1024.0 / points);
}
