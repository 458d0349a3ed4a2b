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

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/cascade/forced_motion.hpp>

#include "../common/arguments.hpp"
#include "../common/exit_status.hpp"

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

/// Writes α and c_m of every blade after every step of the forced run (an observer).
struct history_writer {
  const cascade::forced_motion& forced;
  io::atomic_ofstream& out;
  int steps_per_cycle;
  [[nodiscard]] bool stop_requested() const { return false; }
  template <class Group>
  void on(const cascade::forced_step<Group>& e) const {
    const double tau = e.group.passage(0).tau();
    out << tau;
    for (int k = 0; k < e.group.size(); ++k) out << ',' << forced.pose(k)(tau).pitch / degree << ',' << forced.moment(e.group, k);
    out << '\n';
    if (e.step + 1 == steps_per_cycle) std::printf("  cycle %2d done\n", e.cycle + 1);
  }
};

int run(const options& o, const case_file::case_file& cf) {
  const auto& a = cf.analysis;
  const auto& c = a.cascade;
  const double ea = o.elastic_axis > 0.0 ? o.elastic_axis : a.structure.elastic_axis;
  // The set-up: one passage grid, NGG copies, each deforming with its blade's phase.
  const cascade::forced_motion forced(cascade::cascade_flow(c, a.gas()), {o.sigma_deg, o.kb, o.amplitude_deg, 0.0, 0.0, ea});
  const int grids = forced.grids_per_group();
  std::printf("%s: sigma = %.1f deg (NGG = %d), k_b = %.3f (omega = %.4f), alpha1 = %.2f deg about x'/c = %.2f, "
              "%d steps per cycle\n", c.name.c_str(), o.sigma_deg, grids, o.kb, forced.omega(), o.amplitude_deg, ea,
              o.steps_per_cycle);
  auto group = forced.make_group();
  // Start from the converged steady flow (the paper's forced motion starts from the mean flow).
  const auto steady = forced.flow().steady(a.steady.max_iterations, a.steady.orders);
  group.initialize(steady.state);
  std::printf("steady start: %.1f orders in %ld iterations\n", steady.convergence.orders_dropped(), steady.convergence.iterations);
  const std::filesystem::path out = o.output.empty() ? std::filesystem::path(cf.output_directory) / "forced" : std::filesystem::path(o.output);
  std::filesystem::create_directories(out);
  io::atomic_ofstream history(out / "cm_history.csv");
  history << "# " << c.name << "; alpha_k = alpha0 + alpha1 sin(omega tau + k sigma), nose-up positive; cm about x'/c = "
          << ea << ", nose-up positive, per 0.5 rho1 V1^2 c^2\ntau";
  for (int k = 0; k < grids; ++k) history << ",alpha_" << k << "_deg,cm_" << k;
  history << '\n';
  const auto start = std::chrono::steady_clock::now();
  const auto response =
      cascade::run_to_periodic(forced, group, o.steps_per_cycle, o.max_cycles, 0.005, history_writer{forced, history, o.steps_per_cycle});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s after %d cycles (%.1f s, %.2f s per cycle)\n", response.periodic ? "periodic" : "NOT periodic (cycle cap reached)",
              response.cycles, seconds, seconds / response.cycles);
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
  return samples::exit_status_of("forced_pitching", o.case_file, [&] { return run(o, case_file::read(o.case_file)); });
}
