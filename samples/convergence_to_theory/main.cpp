// samples/convergence_to_theory — how far the Euler flat plate is from the linear theory over
// every σ, and why: the influence-coefficient sweep on nested grids at two section thicknesses,
// against the zero-thickness theory of the same cascade (issue 16).
//
//   convergence_to_theory CASE.toml [--grids 199x22,397x43,793x85] [--thickness 0.005,0.0025]
//                         [--amplitude DEG] [--set table.key=value …] [--output DIR]
//
// For each thickness and grid: the steady flow and the frequency domain by influence
// coefficients (the case's settings, α₁ = --amplitude, default 0.5°); c_m at σ = 0°, 30°, …, 330°
// at each of the sweep's k_b, and the crossing k_b at unsteady.sigma_deg. Then, against the
// theory, the largest |c_m − c_m,theory| over the 12 σ per the theory's max|c_m|:
//   - on each grid;
//   - for the Richardson value of the two finest grids, each C_k extrapolated with order 1 and 2
//     (the bracket of the orders observed; refinement ratio (ni_f − 1)/(ni_c − 1));
//   - for t → 0: 2·X(t/2) − X(t) of the Richardson values (c_m is linear in t at these t),
//     when the thicknesses are t and t/2.
// Writes DIR/convergence_to_theory.csv (every run's c_m at the 12 σ) and prints the table
// (default DIR: <steady.output_directory>/convergence_to_theory). --set changes a case key in
// every run (e.g. grid.fan_free_fraction=0.6), before the study's own grid, thickness and
// amplitude. On the paper's flat plate the
// whole study (6 sweeps, up to 793 × 85) takes about 5 minutes on 2 cores.

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/case_file/run.hpp>
#include <tdflutter/study/theory.hpp>

#include "../common/arguments.hpp"
#include "../common/exit_status.hpp"

namespace {

using namespace tdflutter;
using complex = std::complex<double>;

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "convergence_to_theory: %s\nusage: convergence_to_theory CASE.toml [--grids 199x22,397x43,793x85] "
               "[--thickness 0.005,0.0025] [--amplitude DEG] [--set table.key=value ...] [--output DIR]\n", why.c_str());
  std::exit(2);
}

struct grid_size {
  int ni = 0, nj = 0;
  [[nodiscard]] std::string name() const { return std::to_string(ni) + "x" + std::to_string(nj); }
};

struct options {
  std::vector<grid_size> grids{{199, 22}, {397, 43}, {793, 85}};
  std::vector<double> thickness{0.005, 0.0025};
  double amplitude_deg = 0.5;
  std::vector<std::string> overrides;  ///< --set, applied to every run
  std::string output;
};

std::vector<grid_size> parse_grids(const std::string& text) {
  std::vector<grid_size> g;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    grid_size s;
    char x = 0;
    std::stringstream one(item);
    if (!(one >> s.ni >> x >> s.nj) || x != 'x' || !one.eof() || s.ni < 11 || s.nj < 5)
      usage("--grids needs NIxNJ items separated by commas (ni >= 11, nj >= 5), got '" + item + "'");
    g.push_back(s);
  }
  if (g.size() < 2) usage("--grids needs at least two grids (the Richardson value needs a pair)");
  // The Richardson value takes its refinement ratio from ni: the two finest must be refined.
  const auto& fine = g[g.size() - 1];
  const auto& coarse = g[g.size() - 2];
  if (fine.ni <= coarse.ni || fine.nj <= coarse.nj)
    usage("--grids: the last grid must be finer than the one before it in both ni and nj (got " + coarse.name() + ", " +
          fine.name() + ")");
  return g;
}

options parse(int argc, char** argv) {
  options o;
  samples::arguments args(argc, argv, 2, usage);
  while (args.next()) {
    const std::string& key = args.key();
    if (key == "--grids") o.grids = parse_grids(args.value());
    else if (key == "--thickness") o.thickness = samples::parse_list(key, args.value(), usage);
    else if (key == "--amplitude") o.amplitude_deg = args.number();
    else if (key == "--set") o.overrides.emplace_back(args.value());
    else if (key == "--output") o.output = args.value();
    else args.unknown();
  }
  if (!(o.amplitude_deg > 0.0)) usage("--amplitude must be positive");
  return o;
}

/// C_k per sweep k_b: what each Euler run and the theory are reduced to here (c_m(σ) by moment()).
using coefficients = std::vector<cascade::influence_coefficients>;

/// The theory's C₋₁, C₀, C₊₁ in the Euler runs' form.
[[nodiscard]] cascade::influence_coefficients as_coefficients(const theory::influence& i) {
  cascade::influence_coefficients c;
  c.reduced_frequency = i.reduced_frequency;
  for (int k = -1; k <= 1; ++k) c.terms.push_back({k, i.of(k).moment, i.of(k).lift});
  return c;
}

struct euler_run {
  double thickness = 0.0;
  grid_size grid;
  coefficients c;
  double crossing_kb = NAN;  ///< Im{c_m} = 0 at unsteady.sigma_deg
};

euler_run run_one(const char* file, const options& o, double t, grid_size g) {
  std::vector<std::string> set = o.overrides;
  for (auto key : {"grid.ni=" + std::to_string(g.ni), "grid.nj=" + std::to_string(g.nj), "geometry.thickness=" + std::to_string(t),
                   "unsteady.amplitude_deg=" + std::to_string(o.amplitude_deg), std::string("frequency_domain.method=\"influence\"")})
    set.push_back(std::move(key));
  auto cf = case_file::read(file, set);
  study::observer_base quiet;
  const auto steady = study::steady_flow(cf.analysis, quiet);
  const auto f = case_file::run_frequency_domain(cf.analysis, steady, quiet);
  euler_run r{t, g, {}, f.compared().refined};
  for (const double kb : cf.analysis.frequency_domain.reduced_frequencies) {
    const auto* run = f.influence->run_at(kb);
    if (!run) throw std::runtime_error("no influence run at the sweep's k_b = " + std::to_string(kb));
    r.c.push_back(*run);
  }
  std::printf("  t/c = %.4f, %s: c_m(%g deg, k_b = %g) = %+.4f %+.4fi, crossing k_b = %.5f (%.1f s)\n", t, g.name().c_str(),
              cf.analysis.unsteady.sigma_deg, cf.analysis.frequency_domain.reduced_frequencies[0],
              r.c[0].moment(cf.analysis.unsteady.sigma_deg).real(), r.c[0].moment(cf.analysis.unsteady.sigma_deg).imag(),
              r.crossing_kb, steady.seconds + f.seconds);
  std::fflush(stdout);
  return r;
}

/// a + w·(a − b), coefficient by coefficient (the Richardson and thickness extrapolations).
[[nodiscard]] coefficients extrapolate(const coefficients& a, const coefficients& b, double w) {
  coefficients r = a;
  for (std::size_t i = 0; i < r.size(); ++i)
    for (auto& t : r[i].terms) {
      t.cm += w * (t.cm - b[i].of(t.k).cm);
      t.cl += w * (t.cl - b[i].of(t.k).cl);
    }
  return r;
}

/// The largest |c_m − c_m,theory| over the 12 σ per the theory's max|c_m|, at k_b number i.
[[nodiscard]] std::string gap(const coefficients& euler, const coefficients& theory, std::size_t i) {
  double largest = 0.0, worst = 0.0, worst_sigma = 0.0;
  for (int s = 0; s < 360; s += 30) largest = std::max(largest, std::abs(theory[i].moment(s)));
  for (int s = 0; s < 360; s += 30) {
    const double d = std::abs(euler[i].moment(s) - theory[i].moment(s));
    if (d > worst) worst = d, worst_sigma = s;
  }
  char text[64];
  std::snprintf(text, sizeof text, "%5.2f %% (%3.0f deg)", 100.0 * worst / largest, worst_sigma);
  return text;
}

struct table_printer {
  const coefficients& theory;
  double theory_kb;
  const std::vector<double>& kb;
  void header() const {
    std::printf("\n| thickness | grid | crossing k_b (theory %.5f) |", theory_kb);
    for (const double k : kb) std::printf(" max |dc_m| / max |c_m,th|, k_b = %g |", k);
    std::printf("\n|---|---|---|");
    for (std::size_t i = 0; i < kb.size(); ++i) std::printf("---|");
    std::printf("\n");
  }
  void row(const std::string& t, const std::string& what, const coefficients& c, double crossing) const {
    std::printf("| %s | %s | %.5f (%+.2f %%) |", t.c_str(), what.c_str(), crossing, 100.0 * (crossing / theory_kb - 1.0));
    for (std::size_t i = 0; i < kb.size(); ++i) std::printf(" %s |", gap(c, theory, i).c_str());
    std::printf("\n");
  }
};

/// Each run, the Richardson value of each thickness' two finest grids (orders 1 and 2), and t → 0.
void report(const std::vector<euler_run>& runs, const options& o, const coefficients& theory, double theory_kb,
            const std::vector<double>& kb) {
  const table_printer table{theory, theory_kb, kb};
  table.header();
  std::map<std::pair<double, int>, std::pair<coefficients, double>> richardson;  // (t, order) → C_k, crossing
  const std::size_t n = o.grids.size();
  for (std::size_t t = 0; t < o.thickness.size(); ++t) {
    const auto* first = &runs[t * n];
    char thickness[16];
    std::snprintf(thickness, sizeof thickness, "%.2f %%", 100.0 * o.thickness[t]);
    for (std::size_t g = 0; g < n; ++g) table.row(thickness, first[g].grid.name(), first[g].c, first[g].crossing_kb);
    const auto& fine = first[n - 1];
    const auto& coarse = first[n - 2];
    const double ratio = (fine.grid.ni - 1.0) / (coarse.grid.ni - 1.0);
    for (const int order : {1, 2}) {
      const double w = 1.0 / (std::pow(ratio, order) - 1.0);
      auto& r = richardson[{o.thickness[t], order}];
      r = {extrapolate(fine.c, coarse.c, w), fine.crossing_kb + w * (fine.crossing_kb - coarse.crossing_kb)};
      table.row(thickness, "Richardson, order " + std::to_string(order), r.first, r.second);
    }
  }
  // t → 0 when the thicknesses are t and t/2: linear in t.
  if (o.thickness.size() == 2 && std::abs(o.thickness[1] - 0.5 * o.thickness[0]) < 1e-12)
    for (const int order : {1, 2}) {
      const auto& [thin, thin_kb] = richardson[{o.thickness[1], order}];
      const auto& [thick, thick_kb] = richardson[{o.thickness[0], order}];
      table.row("-> 0", "Richardson, order " + std::to_string(order), extrapolate(thin, thick, 1.0), 2.0 * thin_kb - thick_kb);
    }
}

void write_csv(const std::filesystem::path& file, const std::vector<euler_run>& runs, const coefficients& theory,
               const std::vector<double>& kb) {
  std::ofstream out(file);
  out << "# c_m per radian (e^{+i omega t}, Im > 0 unstable) from the influence coefficients; thickness 0 = the linear theory\n"
         "thickness,grid,kb,sigma_deg,re_cm,im_cm\n";
  out.precision(10);
  auto rows = [&](double t, const std::string& g, const coefficients& c) {
    for (std::size_t i = 0; i < kb.size(); ++i)
      for (int s = 0; s < 360; s += 30) out << t << ',' << g << ',' << kb[i] << ',' << s << ',' << c[i].moment(s).real() << ','
                                            << c[i].moment(s).imag() << '\n';
  };
  rows(0.0, "theory", theory);
  for (const auto& r : runs) rows(r.thickness, r.grid.name(), r.c);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) usage("missing case file");
  return samples::exit_status_of("convergence_to_theory", argv[1], [&] {
    const auto o = parse(argc, argv);
    const auto cf = case_file::read(argv[1], o.overrides);
    if (const auto why = study::theory_not_applicable(cf.analysis); !why.empty()) throw invalid_input(why);
    const auto th = study::linear_theory(cf.analysis);
    const auto& kb = cf.analysis.frequency_domain.reduced_frequencies;
    coefficients theory;
    for (const auto& i : th.influence) theory.push_back(as_coefficients(i));
    std::printf("%s: linear theory, crossing k_b = %.5f at sigma = %g deg\n", argv[1], th.kb_at_case_sigma,
                cf.analysis.unsteady.sigma_deg);
    std::vector<euler_run> runs;
    for (const double t : o.thickness)
      for (const auto g : o.grids) runs.push_back(run_one(argv[1], o, t, g));
    const std::filesystem::path dir =
        o.output.empty() ? std::filesystem::path(cf.output_directory) / "convergence_to_theory" : std::filesystem::path(o.output);
    std::filesystem::create_directories(dir);
    write_csv(dir / "convergence_to_theory.csv", runs, theory, {kb.begin(), kb.end()});
    report(runs, o, theory, th.kb_at_case_sigma, {kb.begin(), kb.end()});
    std::printf("wrote %s\n", (dir / "convergence_to_theory.csv").string().c_str());
    return 0;
  });
}
