// samples/frequency_domain — the paper's frequency-domain analysis (figs. 6, 9b, 11): Im{c_m}
// and Re{c_m} of forced pitching against the interblade phase angle σ at two reduced
// frequencies, and the reduced frequency at which Im{c_m} vanishes at the critical σ.
//
//   frequency_domain CASE.toml [--kb K1 K2] [--sigma-step DEG] [--steps-per-cycle N]
//                    [--max-cycles N] [--amplitude DEG] [--elastic-axis X] [--output DIR]
//                    [--time-scheme bdf2|euler_implicit] [--subiterations N]
//
// Steps per cycle, time scheme and sub-iterations default to the case file's [frequency_domain]
// (BDF2 with 3 sub-iterations at 200 steps per cycle in the shipped cases).
//
// Conventions as samples/forced_pitching (blade k leads blade 0 by kσ; Im{c_m} > 0 unstable).
// σ runs over 0, Δσ, … < 360 (arbitrary σ, as the paper's flat-plate study; each σ uses its NGG).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <tdflutter/cascade/frequency_domain.hpp>
#include <tdflutter/tdflutter.hpp>

#include "../common/arguments.hpp"
#include "../common/case_file.hpp"

namespace {

using namespace tdflutter;

struct options {
  std::string case_file;
  double kb[2] = {1.0, 1.5};
  double sigma_step = 30.0, amplitude_deg = 1.0, elastic_axis = -1.0;
  int steps_per_cycle = 0, max_cycles = 8, subiterations = 0;  // 0: from the case file
  std::string output, time_scheme;
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "frequency_domain: %s\nusage: frequency_domain CASE.toml [--kb K1 K2] [--sigma-step DEG] "
               "[--steps-per-cycle N>=20] [--max-cycles N>=2] [--amplitude DEG] [--elastic-axis X] [--output DIR] "
               "[--time-scheme bdf2|euler_implicit] [--subiterations N>=1]\n", why.c_str());
  std::exit(2);
}

options parse(int argc, char** argv) {
  if (argc < 2) usage("missing case file");
  options o;
  o.case_file = argv[1];
  samples::arguments args(argc, argv, 2, usage);
  while (args.next()) {
    const std::string& key = args.key();
    if (key == "--kb") { o.kb[0] = args.number(); o.kb[1] = args.number(); }
    else if (key == "--sigma-step") o.sigma_step = args.number();
    else if (key == "--steps-per-cycle") o.steps_per_cycle = static_cast<int>(args.number());
    else if (key == "--max-cycles") o.max_cycles = static_cast<int>(args.number());
    else if (key == "--amplitude") o.amplitude_deg = args.number();
    else if (key == "--elastic-axis") o.elastic_axis = args.number();
    else if (key == "--output") o.output = args.value();
    else if (key == "--time-scheme") o.time_scheme = args.value();
    else if (key == "--subiterations") o.subiterations = static_cast<int>(args.number());
    else args.unknown();
  }
  if (!(o.kb[0] > 0.0 && o.kb[1] > o.kb[0])) usage("--kb needs 0 < K1 < K2");
  if (!(o.sigma_step > 0.0 && o.sigma_step <= 180.0)) usage("--sigma-step must be in (0, 180]");
  if ((o.steps_per_cycle != 0 && o.steps_per_cycle < 20) || o.max_cycles < 2) usage("--steps-per-cycle >= 20 and --max-cycles >= 2");
  if (!o.time_scheme.empty() && o.time_scheme != "bdf2" && o.time_scheme != "euler_implicit")
    usage("--time-scheme must be bdf2 or euler_implicit, got '" + o.time_scheme + "'");
  if (o.subiterations < 0 || o.subiterations > 20) usage("--subiterations must lie in 1 … 20");
  return o;
}


/// The forced-run settings: the case file's, with the command line's overrides.
cascade::forced_settings settings_for(const samples::case_file& cf, const options& o, double ea) {
  cascade::forced_settings s;
  s.amplitude_deg = o.amplitude_deg;
  s.elastic_axis = ea;
  s.steps_per_cycle = o.steps_per_cycle > 0                          ? o.steps_per_cycle
                      : cf.frequency_domain.steps_per_cycle > 0      ? cf.frequency_domain.steps_per_cycle
                                                                     : cf.unsteady.steps_per_cycle;
  s.max_cycles = o.max_cycles;
  const std::string scheme = o.time_scheme.empty() ? cf.frequency_domain.time_scheme : o.time_scheme;
  s.time_scheme = scheme == "bdf2" ? adi::time_scheme_kind::bdf2 : adi::time_scheme_kind::euler_implicit;
  s.numerics.subiterations = o.subiterations > 0 ? o.subiterations : cf.frequency_domain.subiterations;
  return s;
}

/// Blade 0's c_m per radian at (σ, k_b), from the steady field `steady`.
cascade::aero_coefficient forced(const samples::case_file& cf, const cascade::passage_grid& passage,
                                 const cascade::forced_settings& s, double sigma, double kb,
                                 const structured_field<conserved<2>>& steady) {
  return cascade::forced_coefficient(cf.cascade, passage, s, sigma, kb, steady, ideal_gas{cf.gamma});
}

int run(const options& o, const samples::case_file& cf) {
  const auto& c = cf.cascade;
  const double ea = o.elastic_axis > 0.0 ? o.elastic_axis
                                         : (c.section.kind == grid::airfoil_section::shape::flat_plate ? 0.3 : 0.5);
  // The steady flow once; every forced run starts from it in every passage.
  const cascade::forced_pitching base(c, 0.0, o.kb[0], o.amplitude_deg, ea, ideal_gas{cf.gamma});
  auto g0 = base.make_group(1);
  g0.initialize(base.inflow());
  const auto conv = g0.converge(cf.steady.max_iterations, cf.steady.orders);
  const auto steady = g0.passage(0).state();
  const auto settings = settings_for(cf, o, ea);
  std::printf("%s: steady flow %.1f orders in %ld iterations; elastic axis x'/c = %.2f, %d steps per cycle (%s, %d "
              "sub-iterations), alpha1 = %.2f deg\n",
              c.name.c_str(), conv.orders_dropped(), conv.iterations, ea, settings.steps_per_cycle,
              settings.time_scheme == adi::time_scheme_kind::bdf2 ? "BDF2" : "Euler implicit", settings.numerics.subiterations,
              o.amplitude_deg);

  const std::filesystem::path out = o.output.empty() ? std::filesystem::path(cf.steady.output_directory) / "frequency_domain"
                                                     : std::filesystem::path(o.output);
  std::filesystem::create_directories(out);
  tdflutter::io::atomic_ofstream csv(out / "sweep.csv");
  csv << "# " << c.name << "; c_m per radian of pitch about x'/c = " << ea
      << ", nose-up positive; Im > 0 unstable; blade k leads blade 0 by k sigma\nkb,sigma_deg,re_cm,im_cm,grids,cycles,periodic\n";
  const auto start = std::chrono::steady_clock::now();
  std::vector<cascade::aero_coefficient> sweep[2];
  for (int b = 0; b < 2; ++b)
    for (double sigma = 0.0; sigma < 360.0 - 1e-9; sigma += o.sigma_step) {
      const auto p = forced(cf, base.passage(), settings, sigma, o.kb[b], steady);
      sweep[b].push_back(p);
      csv << p.reduced_frequency << ',' << p.sigma_deg << ',' << p.cm.real() << ',' << p.cm.imag() << ',' << p.grids << ',' << p.cycles << ','
          << p.periodic << '\n';
      std::printf("  k_b = %.3f  sigma = %6.1f  (NGG %2d, %d cycles%s)  Im{c_m} = %+.5f  Re{c_m} = %+.5f\n", p.reduced_frequency, p.sigma_deg,
                  p.grids, p.cycles, p.periodic ? "" : ", NOT periodic", p.cm.imag(), p.cm.real());
    }
  // Critical σ: largest Im{c_m} at the lower reduced frequency.
  const cascade::aero_coefficient* critical = &sweep[0][0];
  for (const auto& p : sweep[0]) if (p.cm.imag() > critical->cm.imag()) critical = &p;
  const double sigma_c = critical->sigma_deg;
  double im_lo = critical->cm.imag(), im_hi = 0.0;
  for (const auto& p : sweep[1]) if (p.sigma_deg == sigma_c) im_hi = p.cm.imag();
  std::printf("critical sigma = %.1f deg: Im{c_m} = %+.5f at k_b = %.3f, %+.5f at k_b = %.3f\n", sigma_c, im_lo, o.kb[0], im_hi,
              o.kb[1]);
  if (im_lo > 0.0 && im_hi < 0.0) {
    // The paper: linear interpolation between the two k_b. Then regula falsi on forced runs.
    const double linear = o.kb[0] + (o.kb[1] - o.kb[0]) * im_lo / (im_lo - im_hi);
    std::printf("zero crossing by linear interpolation (the paper's method): k_b = %.4f\n", linear);
    double a = o.kb[0], fa = im_lo, bb = o.kb[1], fb = im_hi, k = linear;
    for (int it = 0; it < 8; ++it) {
      const double fk = forced(cf, base.passage(), settings, sigma_c, k, steady).cm.imag();
      std::printf("  regula falsi %d: k_b = %.5f  Im{c_m} = %+.6f\n", it, k, fk);
      csv << k << ',' << sigma_c << ",," << fk << ",,,\n";
      if (std::abs(fk) < 1e-4) break;
      if ((fk > 0.0) == (fa > 0.0)) { a = k; fa = fk; } else { bb = k; fb = fk; }
      k = a + (bb - a) * fa / (fa - fb);
    }
    std::printf("zero crossing of Im{c_m} at sigma = %.1f deg: k_b = %.4f\n", sigma_c, k);
  } else {
    std::printf("Im{c_m} does not change sign between the two k_b at the critical sigma: no crossing bracketed\n");
  }
  csv.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("sweep wall time %.1f s; wrote %s\n", seconds, (out / "sweep.csv").string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const options o = parse(argc, argv);
  const samples::case_file cf = samples::read_case_file_or_exit("frequency_domain", o.case_file);
  try {
    return run(o, cf);
  } catch (const invalid_input& e) {
    std::fprintf(stderr, "frequency_domain: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frequency_domain: %s\n", e.what());
    return 1;
  }
}
