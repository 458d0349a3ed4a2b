// samples/frequency_domain — the paper's frequency-domain analysis (figs. 6, 9b, 11) as one
// stage of the study API. By influence coefficients (the default): one forced run per k_b with
// only the reference blade pitching gives c_m at every σ, the critical σ (largest Im{c_m} at the
// lower k_b), the stability boundary k_b,F(σ) and the row's worst σ. By groups (the paper's):
// forced pitching at every σ of the sweep and two k_b, the critical σ among them, and the k_b
// where Im{c_m} = 0 there, by linear interpolation and then regula falsi on further runs.
//
//   frequency_domain CASE.toml [--method influence|groups|both] [--kb K1 K2] [--sigma-step DEG] [--steps-per-cycle N>=20]
//                    [--time-scheme bdf2|euler_implicit] [--output DIR]
//
// Writes DIR/frequency_domain.csv (influence: also influence_coefficients.csv and
// stability_boundary.csv), and on flat plates the linear theory's DIR/theory.csv (default
// DIR: <steady.output_directory>/frequency_domain).

#include <cstdio>
#include <filesystem>
#include <string>

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/case_file/run.hpp>
#include <tdflutter/study/files.hpp>

#include "../common/arguments.hpp"
#include "../common/exit_status.hpp"

namespace {

using namespace tdflutter;

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "frequency_domain: %s\nusage: frequency_domain CASE.toml [--method influence|groups|both] [--kb K1 K2] [--sigma-step DEG] "
               "[--steps-per-cycle N>=20] [--time-scheme bdf2|euler_implicit] [--output DIR]\n", why.c_str());
  std::exit(2);
}

/// The case file's frequency-domain settings with the command line's changes; the output folder.
std::filesystem::path configure(int argc, char** argv, study::analysis_case& a, const std::string& folder) {
  auto& f = a.frequency_domain;
  std::filesystem::path out = std::filesystem::path(folder) / "frequency_domain";
  samples::arguments args(argc, argv, 2, usage);
  while (args.next()) {
    const std::string& key = args.key();
    if (key == "--kb") f.reduced_frequencies = {args.number(), args.number()};
    else if (key == "--sigma-step") f.sigma_step_deg = args.number();
    else if (key == "--method") {
      const std::string m = args.value();
      const auto method = study::frequency_domain_method_named(m);
      if (!method) usage("--method must be influence, groups or both, got '" + m + "'");
      f.method = *method;
    }
    else if (key == "--steps-per-cycle") f.steps_per_cycle = args.integer(20);
    else if (key == "--time-scheme") {
      const std::string s = args.value();
      if (s != "bdf2" && s != "euler_implicit") usage("--time-scheme must be bdf2 or euler_implicit, got '" + s + "'");
      f.time_scheme = s == "bdf2" ? adi::time_scheme_kind::bdf2 : adi::time_scheme_kind::euler_implicit;
    } else if (key == "--output") out = args.value();
    else args.unknown();
  }
  a.validate();  // the changed values are checked like the file's
  return out;
}

/// Prints the stages' report and every forced run as it finishes.
struct printer : study::observer_base {
  void on(const study::log_line& e) override { std::printf("%s\n", e.text.c_str()); }
  void on(const study::forced_run_done& e) override {
    const auto& p = e.coefficient;
    std::printf("  k_b = %.3f  sigma = %6.1f  (NGG %2d, %d cycles%s)  Im{c_m} = %+.5f  Re{c_m} = %+.5f\n", p.reduced_frequency,
                p.sigma_deg, p.grids, p.cycles, p.periodic ? "" : ", NOT periodic", p.cm.imag(), p.cm.real());
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) usage("missing case file");
  return samples::exit_status_of("frequency_domain", argv[1], [&] {
    auto cf = case_file::read(argv[1]);
    const auto out = configure(argc, argv, cf.analysis, cf.output_directory);
    printer p;
    const auto steady = study::steady_flow(cf.analysis, static_cast<study::observer_base&>(p));
    const auto f = case_file::run_frequency_domain(cf.analysis, steady, p);
    std::filesystem::create_directories(out);
    study::write_frequency_domain_csv(out / "frequency_domain.csv", cf.analysis, f);
    std::printf("wrote %s\n", (out / "frequency_domain.csv").string().c_str());
    if (f.influence) {
      study::write_influence_csv(out, cf.analysis, *f.influence);
      std::printf("wrote %s, %s\n", (out / "influence_coefficients.csv").string().c_str(),
                  (out / "stability_boundary.csv").string().c_str());
    }
    if (study::theory_not_applicable(cf.analysis).empty()) {  // flat plates: the linear theory beside it
      const auto t = study::linear_theory(cf.analysis, p);
      const auto& kb = cf.analysis.frequency_domain.reduced_frequencies;
      study::write_theory_csv(out / "theory.csv", t, {kb.begin(), kb.end()});
      std::printf("wrote %s\n", (out / "theory.csv").string().c_str());
    }
    return 0;
  });
}
