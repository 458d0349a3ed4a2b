// samples/convergence_study — how Im{c_m} of forced pitching and the k_b where it vanishes move
// with the time step and time scheme, the grid, the oscillation amplitude and the artificial
// dissipation (issue 4's convergence evidence). Nothing here feeds back into the defaults: the
// study reports, the user decides.
//
//   convergence_study CASE.toml --study time|grid|amplitude|dissipation [--sigma DEG]
//                     [--kb K1 K2] [--crossing] [--only LABEL-PART] [--output FILE.csv]
//
// Every variant: the steady flow on its grid, then forced runs at σ (default 180°) and both k_b
// until the first harmonic changes < 0.1 % per cycle (cap 12 cycles); with --crossing also the
// regula-falsi zero of Im{c_m} between K1 and K2 (|Im| < 1e-4); --only runs the variants whose
// label contains LABEL-PART (e.g. "euler_implicit steps=400"). One line per variant on stdout
// and in the CSV.
//   time:        Euler implicit (the paper's) at 200, 400, 800, 1600 steps per cycle; BDF2 with
//                2 and 3 Newton sub-iterations at 100, 200, 400, 800. The other studies run
//                BDF2 with 3 sub-iterations at 200 steps per cycle.
//   grid:        199 × 22, 199 × 43, 199 × 85 (η refined 2× and 4×, wall spacing with it), 299 × 22
//                and 299 × 43 (ξ 1.5×).
//   amplitude:   α₁ = 0.25°, 0.5°, 1°, 2°.
//   dissipation: the SLIP limiter's eigenvalue floors ×½ and ×2, its threshold ×10 and ×0.1, and
//                the matrix JST form instead of SLIP (κ₄ = 1/32, 1/64).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/cascade/frequency_domain.hpp>

#include "../common/arguments.hpp"
#include "../common/exit_status.hpp"

namespace {

using namespace tdflutter;

struct options {
  std::string case_file, study, output, only;
  double sigma = 180.0;
  double kb[2] = {1.0, 1.5};
  bool crossing = false;
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "convergence_study: %s\nusage: convergence_study CASE.toml --study time|grid|amplitude|dissipation "
               "[--sigma DEG] [--kb K1 K2] [--crossing] [--only LABEL-PART] [--output FILE.csv]\n", why.c_str());
  std::exit(2);
}

options parse(int argc, char** argv) {
  if (argc < 2) usage("missing case file");
  options o;
  o.case_file = argv[1];
  samples::arguments args(argc, argv, 2, usage);
  while (args.next()) {
    const std::string& key = args.key();
    if (key == "--study") o.study = args.value();
    else if (key == "--sigma") o.sigma = args.number();
    else if (key == "--kb") { o.kb[0] = args.number(); o.kb[1] = args.number(); }
    else if (key == "--crossing") o.crossing = true;
    else if (key == "--only") o.only = args.value();
    else if (key == "--output") o.output = args.value();
    else args.unknown();
  }
  if (o.study != "time" && o.study != "grid" && o.study != "amplitude" && o.study != "dissipation")
    usage("--study must be time, grid, amplitude or dissipation, got '" + o.study + "'");
  if (!(o.kb[0] > 0.0 && o.kb[1] > o.kb[0])) usage("--kb needs 0 < K1 < K2");
  return o;
}

/// One point of a study: what differs from the case file, and how it is run.
struct variant {
  std::string label;
  cascade::cascade_case c;
  cascade::forced_settings s;
  bool euler_implicit = false;  ///< the paper's scheme instead of BDF2 (a compile-time policy)
  bool matrix_jst = false;      ///< matrix JST dissipation instead of SLIP (a compile-time policy)
};

/// BDF2 with the matrix JST dissipation (the third flow model of the dissipation study).
using matrix_jst_flow = cascade::flow_model<flux::euler<2>, adi::beam_warming<adi::block_tridiagonal, adi::bdf2, flux::matrix_dissipation>>;

struct result {
  double im[2] = {0.0, 0.0}, re[2] = {0.0, 0.0};
  int cycles[2] = {0, 0};
  double crossing_linear = 0.0, crossing = 0.0;
  double seconds = 0.0;
};

template <class Model>
result run_variant(const variant& v, const options& o, double gamma) {
  const auto start = std::chrono::steady_clock::now();
  const cascade::cascade_flow flow(v.c, ideal_gas{gamma});
  const auto steady = flow.steady(20000, 10.0, v.s.numerics).state;
  result r;
  const auto coefficient = [&](double kb) { return cascade::forced_coefficient<Model>(flow, v.s, o.sigma, kb, steady); };
  for (int b = 0; b < 2; ++b) {
    const auto a = coefficient(o.kb[b]);
    r.im[b] = a.cm.imag(), r.re[b] = a.cm.real(), r.cycles[b] = a.cycles;
    if (!a.periodic) std::fprintf(stderr, "convergence_study: %s at k_b = %g not periodic in %d cycles\n", v.label.c_str(), o.kb[b], a.cycles);
  }
  if (o.crossing) {
    const auto x = cascade::find_crossing([&](double kb) { return coefficient(kb).cm.imag(); }, o.kb[0], r.im[0], o.kb[1], r.im[1]);
    r.crossing_linear = x.linear, r.crossing = x.bracketed ? x.refined : 0.0;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::vector<variant> variants(const options& o, const case_file::case_file& cf) {
  variant base;
  base.c = cf.analysis.cascade;
  base.s.amplitude_deg = cf.analysis.unsteady.amplitude_deg;
  base.s.elastic_axis = cf.analysis.structure.elastic_axis;
  // Outside the time study: BDF2 with 3 sub-iterations at 200 steps per cycle, within 0.15 % of
  // its Δτ → 0 limit (the time study), so what moves is the spatial discretization alone.
  base.s.steps_per_cycle = 200;
  base.s.numerics.subiterations = 3;
  base.s.max_cycles = 12;
  base.s.tolerance = 0.001;
  std::vector<variant> list;
  const auto add = [&](std::string label, const std::function<void(variant&)>& change) {
    variant v = base;
    v.label = std::move(label);
    change(v);
    list.push_back(std::move(v));
  };
  if (o.study == "time") {
    for (int n : {200, 400, 800, 1600})
      add("euler_implicit steps=" + std::to_string(n), [n](variant& v) {
        v.s.steps_per_cycle = n;
        v.euler_implicit = true;
        v.s.numerics.subiterations = 1;
      });
    for (int subiterations : {2, 3})
      for (int n : {100, 200, 400, 800})
        add("bdf2+" + std::to_string(subiterations) + "_subiterations steps=" + std::to_string(n), [=](variant& v) {
          v.s.steps_per_cycle = n;
          v.s.numerics.subiterations = subiterations;
        });
  } else if (o.study == "grid") {
    // The wall spacing scales with nj by itself (grid::c_grid_options::wall_spacing_used).
    for (const auto& [ni, nj] : {std::pair{199, 22}, {199, 43}, {199, 85}, {299, 22}, {299, 43}})
      add("grid " + std::to_string(ni) + "x" + std::to_string(nj), [=](variant& v) {
        v.c.grid.ni = ni, v.c.grid.nj = nj;
        v.c.grid.wall_spacing = 0.0;
      });
  } else if (o.study == "amplitude") {
    for (double a : {0.25, 0.5, 1.0, 2.0})
      add("amplitude_deg=" + std::to_string(a).substr(0, 4), [a](variant& v) { v.s.amplitude_deg = a; });
  } else {
    add("slip default", [](variant&) {});
    add("slip floors x0.5", [](variant& v) { v.s.numerics.dissipation.acoustic_floor = v.s.numerics.dissipation.convective_floor = 0.125; });
    add("slip floors x2", [](variant& v) { v.s.numerics.dissipation.acoustic_floor = v.s.numerics.dissipation.convective_floor = 0.5; });
    add("slip threshold x10", [](variant& v) { v.s.numerics.dissipation.limiter_threshold = 1e-3; });
    add("slip threshold x0.1", [](variant& v) { v.s.numerics.dissipation.limiter_threshold = 1e-5; });
    add("matrix jst kappa4=1/32", [](variant& v) { v.matrix_jst = true; });
    add("matrix jst kappa4=1/64", [](variant& v) {
      v.matrix_jst = true;
      v.s.numerics.dissipation.fourth = 1.0 / 64.0;
    });
  }
  return list;
}

/// One line per variant on stdout and, with --output, in the CSV.
void run_study(const options& o, const case_file::case_file& cf, std::FILE* csv) {
  const auto& a = cf.analysis;
  std::printf("%s, sigma = %g deg, k_b = %g and %g (study: %s)\n", a.cascade.name.c_str(), o.sigma, o.kb[0], o.kb[1], o.study.c_str());
  const auto all = variants(o, cf);
  if (!o.only.empty() && std::none_of(all.begin(), all.end(), [&](const variant& v) { return v.label.find(o.only) != std::string::npos; }))
    usage("--only '" + o.only + "' matches no variant of the " + o.study + " study");
  for (const auto& v : all) {
    if (!o.only.empty() && v.label.find(o.only) == std::string::npos) continue;
    const result r = v.matrix_jst       ? run_variant<matrix_jst_flow>(v, o, a.gamma)
                     : v.euler_implicit ? run_variant<cascade::paper_flow>(v, o, a.gamma)
                                        : run_variant<cascade::bdf2_flow>(v, o, a.gamma);
    std::printf("  %-28s Im{c_m} %+.5f %+.5f  Re{c_m} %+.5f %+.5f  cycles %d %d", v.label.c_str(), r.im[0], r.im[1], r.re[0],
                r.re[1], r.cycles[0], r.cycles[1]);
    if (o.crossing) std::printf("  crossing k_b %.4f (linear %.4f)", r.crossing, r.crossing_linear);
    std::printf("  %.0f s\n", r.seconds);
    std::fflush(stdout);
    if (csv) {
      std::fprintf(csv, "%s,%.7f,%.7f,%.7f,%.7f,%d,%d,%.6f,%.6f,%.1f\n", v.label.c_str(), r.im[0], r.im[1], r.re[0], r.re[1],
                   r.cycles[0], r.cycles[1], r.crossing_linear, r.crossing, r.seconds);
      std::fflush(csv);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const options o = parse(argc, argv);
  return samples::exit_status_of("convergence_study", o.case_file, [&] {
    const auto cf = case_file::read(o.case_file);
    std::FILE* csv = o.output.empty() ? nullptr : std::fopen(o.output.c_str(), "w");
    if (!o.output.empty() && csv == nullptr) throw invalid_input("cannot write '" + o.output + "'");
    if (csv)
      std::fprintf(csv, "# %s, sigma = %g deg; c_m per radian about x'/c, nose-up positive, Im > 0 unstable\n"
                        "variant,im_cm_kb1,im_cm_kb2,re_cm_kb1,re_cm_kb2,cycles_kb1,cycles_kb2,crossing_linear,crossing,seconds\n",
                   cf.analysis.cascade.name.c_str(), o.sigma);
    run_study(o, cf, csv);
    if (csv) std::fclose(csv);
    return 0;
  });
}
