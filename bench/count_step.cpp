// bench/count_step.cpp — the deforming channel of bench_step advanced a given number of steps,
// for counting under valgrind (bench/roofline.sh): run with two step counts, and the difference
// is the cost of the extra steps alone, without the set-up.
//
//   count_step block|diagonal NI NJ STEPS
#include <cstdio>
#include <cstdlib>
#include <string>

#include "channel.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: count_step block|diagonal NI NJ STEPS\n");
    return 2;
  }
  const std::string scheme = argv[1];
  const int ni = std::atoi(argv[2]), nj = std::atoi(argv[3]), steps = std::atoi(argv[4]);
  if (ni < 5 || nj < 5 || steps < 0 || (scheme != "block" && scheme != "diagonal")) {
    std::fprintf(stderr, "count_step: bad arguments (scheme block|diagonal, NI, NJ >= 5, STEPS >= 0)\n");
    return 2;
  }
  const auto run = [&](auto solver) {
    double change = 0.0;
    for (int n = 0; n < steps; ++n) change += solver.advance(0.01);
    std::printf("%s %d x %d, %d steps: sum of step changes %.6e\n", scheme.c_str(), ni, nj, steps, change);
  };
  if (scheme == "block")
    run(bench::make_channel_solver<tdflutter::adi::block_tridiagonal>(ni, nj));
  else
    run(bench::make_channel_solver<tdflutter::adi::diagonal_pentadiagonal>(ni, nj));
}
