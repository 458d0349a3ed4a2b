// A downstream program built both ways (the installed package and add_subdirectory): the
// target's include paths and compile features reach the user's project and a relation of the
// library holds. It includes one small header on purpose: the umbrella header, the header-only
// solver and the study API are compiled from the installed package by flat_plate_analysis.cpp
// (and from the source tree by the main build's header-only check), so compiling them here
// again would only cost time (about 17 s per build).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <tdflutter/analysis/gas_dynamics.hpp>
#include <tdflutter/version.hpp>

int main() {
  using namespace tdflutter;
  // θ–β–M: a 10° wedge at Mach 2 in air turns the flow through a weak shock at β = 39.3139°.
  const double beta = analysis::oblique_shock_angle(2.0, 10.0 * std::numbers::pi / 180.0, 1.4) * 180.0 / std::numbers::pi;
  std::printf("tdflutter %d.%d.%d consumer: shock angle %.4f deg\n", version_major, version_minor, version_patch, beta);
  return std::abs(beta - 39.3139) < 1e-4 ? 0 : 1;
}
