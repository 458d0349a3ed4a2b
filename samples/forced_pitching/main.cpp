// samples/forced_pitching — the blades of a cascade pitch harmonically at one interblade phase
// angle σ and reduced frequency k_b; the moment settles to a periodic history whose first
// harmonic per radian is the frequency-domain aerodynamic coefficient (paper, "Procedure for
// aeroelastic analysis"). Im{c_m} > 0 means the flow feeds the pitching motion (unstable).
//
//   forced_pitching CASE.toml --sigma DEG --kb K [--amplitude DEG] [--steps-per-cycle N]
//                   [--max-cycles N] [--elastic-axis X] [--output DIR]
//
// Conventions: blade k's motion is α_k = α₀ + α₁ sin(ωτ + kσ) (blade k leads blade 0 by kσ),
// α nose-up positive, ω = 2 k_b M₁ in τ = t a₁/c; c_m about the elastic axis per ½ρ₁V₁²c²,
// nose-up positive; c_m/α₁ ≈ Re sin(ωτ + kσ) + Im cos(ωτ + kσ) over the last cycle.

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <tdflutter/cascade/forced_pitching.hpp>
#include <tdflutter/tdflutter.hpp>

#include "../common/arguments.hpp"

#include "../common/case_file.hpp"

namespace {

using namespace tdflutter;
constexpr double degree = std::numbers::pi / 180.0;

struct options {
  std::string case_file;
  double sigma_deg = 180.0, kb = 1.0, amplitude_deg = 1.0, elastic_axis = -1.0;
  int steps_per_cycle = 400, max_cycles = 12;
  std::string output;
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "forced_pitching: %s\nusage: forced_pitching CASE.toml --sigma DEG --kb K [--amplitude DEG] "
               "[--steps-per-cycle N>=20] [--max-cycles N>=2] [--elastic-axis X in (0,1)] [--output DIR]\n", why.c_str());
  std::exit(2);
}


options parse(int argc, char** argv) {
  if (argc < 2) usage("missing case file");
  options o;
  o.case_file = argv[1];
  samples::arguments args(argc, argv, 2, usage);
  while (args.next()) {
    const std::string& key = args.key();
    if (key == "--sigma") o.sigma_deg = args.number();
    else if (key == "--kb") o.kb = args.number();
    else if (key == "--amplitude") o.amplitude_deg = args.number();
    else if (key == "--steps-per-cycle") o.steps_per_cycle = static_cast<int>(args.number());
    else if (key == "--max-cycles") o.max_cycles = static_cast<int>(args.number());
    else if (key == "--elastic-axis") o.elastic_axis = args.number();
    else if (key == "--output") o.output = args.value();
    else args.unknown();
  }
  if (!(o.kb > 0.0)) usage("--kb must be > 0");
  if (!(o.amplitude_deg > 0.0 && o.amplitude_deg <= 5.0)) usage("--amplitude must be in (0, 5] degrees");
  if (o.steps_per_cycle < 20) usage("--steps-per-cycle must be >= 20");
  if (o.max_cycles < 2) usage("--max-cycles must be >= 2");
  if (o.elastic_axis != -1.0 && !(o.elastic_axis > 0.0 && o.elastic_axis < 1.0)) usage("--elastic-axis must be in (0, 1)");
  return o;
}

int run(const options& o, const samples::case_file& cf) {
  const auto& c = cf.cascade;
  const ideal_gas gas{cf.gamma};
  const double ea = o.elastic_axis > 0.0 ? o.elastic_axis
                                         : (c.section.kind == grid::airfoil_section::shape::flat_plate ? 0.3 : 0.5);
  // The set-up: one passage grid, NGG copies, each deforming with its blade's phase.
  const cascade::forced_pitching forced(c, o.sigma_deg, o.kb, o.amplitude_deg, ea, gas);
  const int grids = forced.grids_per_group();
  const double omega = forced.omega();
  std::printf("%s: sigma = %.1f deg (NGG = %d), k_b = %.3f (omega = %.4f), alpha1 = %.2f deg about x'/c = %.2f, "
              "%d steps per cycle\n", c.name.c_str(), o.sigma_deg, grids, o.kb, omega, o.amplitude_deg, ea, o.steps_per_cycle);

  auto group = forced.make_group();
  const auto pitch = [&](int k) { return forced.pitch(k); };

  // Start from the converged steady flow (the paper's forced motion starts from the mean flow).
  steady_convergence steady;
  group.initialize(forced.steady_flow(cf.steady.max_iterations, cf.steady.orders, &steady));
  std::printf("steady start: %.1f orders in %ld iterations\n", steady.orders_dropped(), steady.iterations);

  const std::filesystem::path out =
      o.output.empty() ? std::filesystem::path(cf.steady.output_directory) / "forced" : std::filesystem::path(o.output);
  std::filesystem::create_directories(out);
  tdflutter::io::atomic_ofstream history(out / "cm_history.csv");
  history << "# " << c.name << "; alpha_k = alpha0 + alpha1 sin(omega tau + k sigma), nose-up positive; cm about x'/c = "
          << ea << ", nose-up positive, per 0.5 rho1 V1^2 c^2\ntau";
  for (int k = 0; k < grids; ++k) history << ",alpha_" << k << "_deg,cm_" << k;
  history << '\n';

  const auto start = std::chrono::steady_clock::now();
  const auto response = cascade::run_to_periodic(forced, group, o.steps_per_cycle, o.max_cycles, 0.005,
                                                 [&](const cascade::forced_group& g, int step, int cycle) {
    const double tau = g.passage(0).tau();
    history << tau;
    for (int k = 0; k < grids; ++k) history << ',' << pitch(k)(tau) / degree << ',' << forced.moment(g, k);
    history << '\n';
    if (step + 1 == o.steps_per_cycle) std::printf("  cycle %2d done\n", cycle + 1);
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s after %d cycles (%.1f s, %.2f s per cycle)\n",
              response.periodic ? "periodic" : "NOT periodic (cycle cap reached)", response.cycles, seconds,
              seconds / response.cycles);
  for (int k = 0; k < grids; ++k) {
    const auto& m = response.moment[static_cast<std::size_t>(k)];
    std::printf("blade %d: Re{c_m} = %+.5f, Im{c_m} = %+.5f per radian%s\n", k, m.real(), m.imag(), m.imag() > 0 ? "  (unstable)" : "");
  }
  history.commit();
  std::printf("wrote %s\n", (out / "cm_history.csv").string().c_str());
  return response.periodic ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  const options o = parse(argc, argv);
  const samples::case_file cf = samples::read_case_file_or_exit("forced_pitching", o.case_file);
  try {
    return run(o, cf);
  } catch (const invalid_input& e) {
    std::fprintf(stderr, "forced_pitching: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "forced_pitching: %s\n", e.what());
    return 1;
  }
}
