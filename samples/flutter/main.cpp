// samples/flutter — the paper's whole flutter analysis of one cascade through the library's
// study API, in the order of NASA TM-105625's "Procedure for aeroelastic analysis".
//
//   flutter [CASE.toml] [OUTPUT_DIR]     (default: cases/flat_plate.toml, out/flat_plate/sample)
//
// The command line (`tdflutter flutter`) does the same with checkpoints, plots and animation.
#include <cstdio>
#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/study/files.hpp>

int main(int argc, char** argv) {
  using namespace tdflutter;
  // The case: the paper's cascade, structure and analysis settings, as the file sets them.
  const auto file = case_file::read(argc > 1 ? argv[1] : "cases/flat_plate.toml");
  const auto& analysis = file.analysis;
  const std::filesystem::path out = argc > 2 ? argv[2] : file.output_directory + "/sample";
  // An observer: the stages report lines of their progress; print them. (Any type with
  // stop_requested() and on(event) will do; study::observer_base is the one they come compiled for.)
  struct printer : study::observer_base {
    void on(const study::log_line& line) override { std::puts(line.text.c_str()); }
  } print;
  study::observer_base& observer = print;
  // Stages 1–3: the steady flow; the frequency domain (forced pitching at every σ and two k_b,
  // BDF2 in time); the time domain (responses at two V*, the paper's Euler implicit coupling,
  // then the search for zero damping).
  const auto result = study::flutter_analysis<cascade::bdf2_flow>(analysis, observer);
  // Writers: summary.json, summary.md, frequency_domain.csv, steady_cp.csv, steady_flow.vts.
  study::write_analysis_files(out, analysis, result);
  std::printf("%s\nwrote %s\n", study::summary_table(analysis, result).c_str(), out.string().c_str());
}
