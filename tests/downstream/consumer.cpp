// A downstream program built both ways (the installed package and add_subdirectory): the
// umbrella header compiles in the user's project and a relation of the library holds. It is kept
// small on purpose; the header-only solver is compiled and run by flat_plate_analysis.cpp.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <tdflutter/tdflutter.hpp>

int main() {
  using namespace tdflutter;
  // θ–β–M: a 10° wedge at Mach 2 in air turns the flow through a weak shock at β = 39.3139°.
  const double beta = analysis::oblique_shock_angle(2.0, 10.0 * std::numbers::pi / 180.0, 1.4) * 180.0 / std::numbers::pi;
  std::printf("tdflutter %d.%d.%d consumer: shock angle %.4f deg\n", version_major, version_minor, version_patch, beta);
  return std::abs(beta - 39.3139) < 1e-4 ? 0 : 1;
}
