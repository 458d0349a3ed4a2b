// A downstream program: the paper's flat-plate flutter analysis on a reduced grid through the
// installed library's study API, its summary.json into argv[1]. The suite compares that file
// byte for byte with the command line's for the same case (tests/cases/small_flat_plate.toml).
// It includes the umbrella header, as a user would: so the whole installed library compiles.
#include <cstdio>
#include <tdflutter/tdflutter.hpp>

int main(int argc, char** argv) {
  using namespace tdflutter;
  if (argc != 2) return 2;
  // The paper's flat plate (cascade, structure, k_b and V*), on a grid and time step for tests.
  auto flat_plate = study::paper_case("flat_plate");
  flat_plate.cascade.grid.ni = 101;
  flat_plate.cascade.grid.nj = 14;
  flat_plate.steady.orders = 8.0;
  flat_plate.frequency_domain.steps_per_cycle = 40;
  flat_plate.frequency_domain.sigma_step_deg = 90.0;
  flat_plate.unsteady.steps_per_cycle = 60;
  flat_plate.unsteady.free_cycles = 5;
  // The stages: the steady flow, the frequency domain (BDF2), the time domain (the paper's
  // Euler implicit coupling) with the search for zero damping; reports go to stdout.
  struct printer {
    bool stop_requested() const { return false; }
    void on(const study::log_line& line) const { std::puts(line.text.c_str()); }
  };
  const auto result = study::flutter_analysis<cascade::bdf2_flow>(flat_plate, printer{});
  // The writers: summary.json and the other result files.
  study::write_analysis_files(argv[1], flat_plate, result);
  std::printf("%s", study::summary_table(flat_plate, result).c_str());
  return result.time && result.time->searched ? 0 : 1;
}
