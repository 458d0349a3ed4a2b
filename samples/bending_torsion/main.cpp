// samples/bending_torsion — bending–torsion flutter of a tuned row at one σ, beyond the paper's
// pitch-only blades: the 2×2 aerodynamic matrices [[l_h, l_α], [m_h, m_α]] from forced plunge
// and forced pitch runs at several k_b, the p-k prediction of V*_F, ω/ω_α and the flutter mode
// for every frequency ratio ω_h/ω_α asked, the pitch-only p-k beside it, the limit of a stiff
// plunge without unbalance, and the coupled time domain (Newmark on both degrees of freedom,
// c_l and c_m fed back every step, a forced start in the p-k flutter mode) searching V*_F.
//
//   bending_torsion CASE.toml [--sigma DEG] [--kb K1,K2,...] [--ratios R1,R2,...] [--time-domain R1,...|none]
//                   [--stiff R1,...] [--stiff-time-domain R|0] [--source groups|influence] [--output DIR]
//
// CASE.toml gives the flow, the grid and the section (structure.model = "pitch_plunge",
// static_unbalance, …; cases/flat_plate_bending_torsion.toml). Writes DIR/aerodynamic_matrices.csv,
// pk_flutter.csv, stiff_plunge.csv and time_domain.csv (default DIR:
// <steady.output_directory>/bending_torsion), with OpenCV also vf_vs_frequency_ratio.png.

#include <cmath>
#include <array>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/case_file/run.hpp>
#include <tdflutter/study/bending_torsion.hpp>
#include <tdflutter/study/instances.hpp>
#if defined(TDFLUTTER_HAS_RENDER)
#include <tdflutter/render/plot.hpp>
#endif

#include "../common/arguments.hpp"
#include "../common/exit_status.hpp"

namespace {

using namespace tdflutter;
constexpr double degree = std::numbers::pi / 180.0;

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "bending_torsion: %s\nusage: bending_torsion CASE.toml [--sigma DEG] [--kb K1,K2,...] [--ratios R1,...] "
               "[--time-domain R1,...|none] [--stiff R1,...] [--stiff-time-domain R|0] [--source groups|influence] [--output DIR]\n", why.c_str());
  std::exit(2);
}

std::vector<double> list_of(const std::string& flag, const std::string& text) { return samples::parse_list(flag, text, usage); }

struct options {
  double sigma_deg = -1.0;
  // From k_b = 0.1 (a slow bending mode at high V*) to 4 (a stiff plunge): the flutter k_b of
  // every ratio asked lies inside, so the p-k never extrapolates at a flutter point.
  std::vector<double> kb = {0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.7, 2.0, 2.5, 3.0, 4.0};
  std::vector<double> ratios = [] {
    std::vector<double> r;
    for (int k = 0; k <= 40; ++k) r.push_back(0.2 + 0.025 * k);  // 0.2 … 1.2
    return r;
  }();
  std::vector<double> time_domain = {0.5, 1.0};
  std::vector<double> stiff = {2.0, 4.0, 8.0};
  double stiff_time_domain = 4.0;  // 0: skip the time-domain stiff-plunge limit
  study::matrix_source source = study::matrix_source::groups;
  std::filesystem::path out;
};

options configure(int argc, char** argv, const study::analysis_case& a, const std::string& folder) {
  options o;
  o.out = std::filesystem::path(folder) / "bending_torsion";
  samples::arguments args(argc, argv, 2, usage);
  while (args.next()) {
    const std::string& key = args.key();
    if (key == "--sigma") o.sigma_deg = args.number();
    else if (key == "--kb") o.kb = list_of(key, args.value());
    else if (key == "--ratios") o.ratios = list_of(key, args.value());
    else if (key == "--time-domain") {
      const std::string v = args.value();
      o.time_domain = v == "none" ? std::vector<double>{} : list_of(key, v);
    }
    else if (key == "--stiff") o.stiff = list_of(key, args.value());
    else if (key == "--stiff-time-domain") o.stiff_time_domain = args.number();
    else if (key == "--source") {
      const std::string s = args.value();
      if (s != "groups" && s != "influence") usage("--source must be groups or influence, got '" + s + "'");
      o.source = s == "groups" ? study::matrix_source::groups : study::matrix_source::influence;
    } else if (key == "--output") o.out = args.value();
    else args.unknown();
  }
  if (o.sigma_deg < 0.0) o.sigma_deg = a.unsteady.sigma_deg;
  if (o.kb.size() < 3) usage("--kb needs at least three reduced frequencies");
  if (a.structure.model != study::structure_model::pitch_plunge)
    usage("the case's structure.model must be \"pitch_plunge\" (with frequency_ratio, static_unbalance)");
  return o;
}

struct printer : study::observer_base {
  void on(const study::log_line& e) override { std::printf("%s\n", e.text.c_str()); }
};

/// One frequency ratio's p-k answer: the first crossing of each branch (the mode that started at
/// the lower and at the higher natural frequency) and the flutter point, the lower of the two.
struct pk_row {
  double ratio = 0.0;
  std::array<double, 2> branch_v{NAN, NAN};  // V*_F of the lower, upper branch
  int critical = -1;                          // which branch flutters first
  double v_star = NAN, frequency_ratio = NAN, kb = NAN, xi_over_alpha = NAN, phase_deg = NAN;
  double plunge_energy = NAN;  // the plunge's share of the mode's kinetic energy, ξ²/(ξ² + r_α²α²)
  bool inside = false;         // the flutter k_b lies inside the table's runs
  double lowest_speed = NAN;   // of the sweep
  bool unstable_at_start = false;  // a branch flutters below the sweep: first() may not be the lowest
};

pk_row pk_row_of(double ratio, const analysis::pk_sweep_result<2>& s, const cascade::aerodynamic_table& t, double r_alpha) {
  pk_row r;
  r.ratio = ratio;
  for (const auto& f : s.flutter)
    if (std::isnan(r.branch_v[static_cast<std::size_t>(f.mode)])) r.branch_v[static_cast<std::size_t>(f.mode)] = f.reduced_speed;
  r.lowest_speed = s.speeds.front();
  r.unstable_at_start = !s.unstable_at_start.empty();
  if (const auto* f = s.first()) {
    r.critical = f->mode;
    r.v_star = f->reduced_speed;
    r.frequency_ratio = f->frequency_ratio;
    r.kb = f->reduced_frequency;
    r.xi_over_alpha = std::abs(f->shape[0]);
    r.phase_deg = std::arg(f->shape[0]) / degree;
    r.plunge_energy = r.xi_over_alpha * r.xi_over_alpha / (r.xi_over_alpha * r.xi_over_alpha + r_alpha * r_alpha);
    r.inside = t.covers(f->reduced_frequency);
  }
  return r;
}

/// What the p-k and time-domain parts share: the case, the options, the steady flow, the table;
/// and what they found.
class bending_torsion_run {
 public:
  bending_torsion_run(const study::analysis_case& base, const options& o, printer& p, const study::steady_result& steady,
                      const cascade::aerodynamic_table& table)
      : base(base), o(o), p(p), steady(steady), table(table) {}

 private:
  const study::analysis_case& base;
  const options& o;
  printer& p;
  const study::steady_result& steady;
  const cascade::aerodynamic_table& table;
  double pitch_v = NAN;  ///< the pitch-only p-k V*_F
  std::vector<pk_row> rows;
  struct td_row {
    double ratio, pk, time;
    int responses;
  };
  std::vector<td_row> td;
  double stiff_v = NAN, pitch_only_v = NAN;

 public:
  /// The p-k method for every frequency ratio, and the pitch-only section beside it.
  void pk_sweeps() {
    // Each over the V* at which the runs' k_b cover its modes (no extrapolation in k_b).
    const auto pitch = study::pk_pitch(base, table, study::covered_speeds(structure::pitch_section(base.pitch_plunge(1.0).p), table));
    pitch_v = pitch.first() ? pitch.first()->reduced_speed : NAN;
    std::printf("p-k, pitch only: V*_F = %.4f, omega/omega_alpha = %.4f, k_b,F = %.4f\n", pitch_v,
                pitch.first() ? pitch.first()->frequency_ratio : NAN, pitch.first() ? pitch.first()->reduced_frequency : NAN);
    for (const double ratio : o.ratios) {
      auto c = base;
      c.structure.frequency_ratio = ratio;
      const auto speeds = study::covered_speeds(c.pitch_plunge(1.0), table);
      rows.push_back(pk_row_of(ratio, study::pk_bending_torsion(c, table, speeds), table, c.structure.radius_of_gyration));
      const auto& r = rows.back();
      std::printf("p-k, omega_h/omega_alpha = %.2f, x_alpha = %.3f: V*_F = %.4f (%s branch; lower %.4f, upper %.4f), "
                  "omega/omega_alpha = %.4f, k_b,F = %.4f, |h/b|/|alpha| = %.3f at %+.1f deg, plunge energy %.0f %%%s\n", ratio,
                  c.structure.static_unbalance, r.v_star, r.critical == 0 ? "lower" : "upper", r.branch_v[0], r.branch_v[1],
                  r.frequency_ratio, r.kb, r.xi_over_alpha, r.phase_deg, 100.0 * r.plunge_energy,
                  r.inside ? "" : "  (k_b,F outside the runs: extrapolated)");
      if (r.unstable_at_start)
        std::printf("  WARNING: a branch is unstable already at V* = %.4f, the lowest the runs' k_b cover: its flutter speed lies "
                    "below; add higher k_b (--kb)\n", r.lowest_speed);
    }
  }

  void write_pk_csv() const {
    std::ofstream csv(o.out / "pk_flutter.csv");
    csv << "# p-k method, " << base.cascade.name << ", sigma = " << o.sigma_deg << " deg, mu = " << base.structure.mass_ratio
        << ", r_alpha = " << base.structure.radius_of_gyration << ", x_alpha = " << base.structure.static_unbalance
        << ", elastic axis x/c = " << base.structure.elastic_axis << "; pitch only: V*_F = " << pitch_v << "\n"
        << "# branch: the mode that started at the lower / upper natural frequency; plunge_energy: xi^2/(xi^2 + r_alpha^2 alpha^2)\n"
        << "omega_h_over_omega_alpha,v_star_flutter,omega_over_omega_alpha,k_b,branch,v_star_lower_branch,v_star_upper_branch,"
           "abs_h_over_b_per_alpha,phase_deg,plunge_energy,inside_runs\n";
    for (const auto& r : rows)
      csv << r.ratio << ',' << r.v_star << ',' << r.frequency_ratio << ',' << r.kb << ',' << (r.critical == 0 ? "lower" : "upper") << ','
          << r.branch_v[0] << ',' << r.branch_v[1] << ',' << r.xi_over_alpha << ',' << r.phase_deg << ',' << r.plunge_energy << ','
          << r.inside << '\n';
  }

  /// x_α → 0 with the plunge stiffening: the torsion mode's V*_F → the pitch-only one.
  void stiff_plunge() const {
    std::vector<std::pair<double, double>> stiff;
    for (const double ratio : o.stiff) {
      auto c = base;
      c.structure.frequency_ratio = ratio;
      c.structure.static_unbalance = 0.0;
      // Only the torsion mode need be inside the runs: the stiff plunge's k_b lies far above them.
      const auto s = study::pk_bending_torsion(c, table, study::covered_speeds(c.pitch_plunge(1.0), table, false));
      double v = NAN;
      for (const auto& f : s.flutter)  // the torsion mode: the one that started at ω_α (index 0 for ω_h > ω_α)
        if (f.mode == 0 && std::isnan(v)) v = f.reduced_speed;
      stiff.emplace_back(ratio, v);
      std::printf("p-k, x_alpha = 0, omega_h/omega_alpha = %.1f: torsion V*_F = %.6f, %+.4f %% from pitch only\n", ratio, v,
                  100.0 * (v / pitch_v - 1.0));
    }
    std::ofstream csv(o.out / "stiff_plunge.csv");
    csv << "# x_alpha = 0, the plunge stiffened: the torsion mode's V*_F against the pitch-only p-k V*_F = " << pitch_v << "\n"
        << "omega_h_over_omega_alpha,v_star_flutter,relative_to_pitch_only\n";
    for (const auto& [ratio, v] : stiff) csv << ratio << ',' << v << ',' << v / pitch_v - 1.0 << '\n';
  }

  /// The coupled time domain at the ratios asked: a forced start in the p-k flutter mode, then
  /// the search between ±8 % of the p-k V*_F, starting at it.
  void time_domain() {
    for (const double ratio : o.time_domain) {
      auto c = base;
      c.structure.frequency_ratio = ratio;
      const auto s = study::pk_bending_torsion(c, table, study::covered_speeds(c.pitch_plunge(1.0), table));
      if (!s.first()) {
        std::printf("time domain, omega_h/omega_alpha = %.2f: the p-k finds no flutter where the runs cover the modes; skipped\n", ratio);
        continue;
      }
      const auto& f = *s.first();
      c.unsteady.plunge_amplitude = std::abs(f.shape[0]) * c.unsteady.amplitude_deg * degree;
      c.unsteady.plunge_phase_deg = std::arg(f.shape[0]) / degree;
      c.unsteady.forced_reduced_frequency = f.reduced_frequency;
      c.flutter.search = true;
      c.validate();
      std::printf("time domain, omega_h/omega_alpha = %.2f: forced start in the p-k mode (h1/b = %.4f at %+.1f deg, k_b = %.4f)\n",
                  ratio, c.unsteady.plunge_amplitude, c.unsteady.plunge_phase_deg, f.reduced_frequency);
      const auto t = case_file::run_time_domain(c, steady, p, {0.92 * f.reduced_speed, 1.08 * f.reduced_speed}, f.reduced_speed);
      const double v = t.searched ? t.searched->reduced_speed : (t.linear ? t.linear->reduced_speed : NAN);
      td.push_back({ratio, f.reduced_speed, v, static_cast<int>(t.responses.size())});
      std::printf("time domain, omega_h/omega_alpha = %.2f: V*_F = %.4f against the p-k %.4f (%+.2f %%), %d responses\n", ratio, v,
                  f.reduced_speed, 100.0 * (v / f.reduced_speed - 1.0), static_cast<int>(t.responses.size()));
    }
  }

  /// And the stiff-plunge limit in the time domain: x_α = 0 and ω_h/ω_α = stiff_time_domain
  /// against the paper's pitch section, both searched from the pitch-only p-k V*_F.
  void stiff_time_domain() {
    if (o.stiff_time_domain > 0.0 && std::isfinite(pitch_v)) {
      const auto search = [&](const study::analysis_case& c, const char* what) {
        std::printf("time domain, %s:\n", what);
        const auto t = case_file::run_time_domain(c, steady, p, {0.92 * pitch_v, 1.08 * pitch_v}, pitch_v);
        return t.searched ? t.searched->reduced_speed : (t.linear ? t.linear->reduced_speed : NAN);
      };
      auto stiff_case = base;
      stiff_case.structure.static_unbalance = 0.0;
      stiff_case.structure.frequency_ratio = o.stiff_time_domain;
      stiff_case.unsteady.plunge_amplitude = 0.0;
      auto pitch_case = stiff_case;
      pitch_case.structure.model = study::structure_model::pitch;
      stiff_v = search(stiff_case, "x_alpha = 0 with a stiff plunge");
      pitch_only_v = search(pitch_case, "the pitch section (eq. 4)");
      std::printf("time domain, x_alpha = 0, omega_h/omega_alpha = %.1f: V*_F = %.5f against the pitch section's %.5f (%+.3f %%)\n",
                  o.stiff_time_domain, stiff_v, pitch_only_v, 100.0 * (stiff_v / pitch_only_v - 1.0));
    }
  }

  void write_time_domain_csv() const {
    std::ofstream csv(o.out / "time_domain.csv");
    csv << "# coupled time domain (Newmark, c_l and c_m every step, forced start in the p-k mode) against the p-k method\n"
        << "omega_h_over_omega_alpha,v_star_pk,v_star_time_domain,relative_difference,responses\n";
    for (const auto& r : td) csv << r.ratio << ',' << r.pk << ',' << r.time << ',' << r.time / r.pk - 1.0 << ',' << r.responses << '\n';
    if (std::isfinite(stiff_v))
      csv << "# x_alpha = 0, omega_h/omega_alpha = " << o.stiff_time_domain << ": time-domain V*_F " << stiff_v
          << " against the pitch section's " << pitch_only_v << " (" << stiff_v / pitch_only_v - 1.0 << ")\n";
  }

#if defined(TDFLUTTER_HAS_RENDER)
  void plot_flutter_speeds() const {
    render::plot plot(base.cascade.name + ", sigma = " + std::to_string(static_cast<int>(o.sigma_deg)) +
                          " deg: flutter speed by p-k and time domain", "omega_h / omega_alpha", "V*_F");
    render::series lower{"p-k, lower branch", {}, {}, render::series_colour(0), render::line_style::solid_with_markers, 2};
    render::series upper{"p-k, upper branch", {}, {}, render::series_colour(1), render::line_style::solid_with_markers, 2};
    for (const auto& r : rows) {
      if (std::isfinite(r.branch_v[0])) lower.x.push_back(r.ratio), lower.y.push_back(r.branch_v[0]);
      if (std::isfinite(r.branch_v[1])) upper.x.push_back(r.ratio), upper.y.push_back(r.branch_v[1]);
    }
    if (!lower.x.empty()) plot.add(std::move(lower));
    if (!upper.x.empty()) plot.add(std::move(upper));
    plot.add({"pitch only", {o.ratios.front(), o.ratios.back()}, {pitch_v, pitch_v}, render::series_colour(2), render::line_style::dashed, 2});
    render::series time{"time domain", {}, {}, render::series_colour(3), render::line_style::markers, 3};
    for (const auto& r : td) time.x.push_back(r.ratio), time.y.push_back(r.time);
    if (!time.x.empty()) plot.add(std::move(time));
    plot.save(o.out / "vf_vs_frequency_ratio.png");
  }
#endif
};

void write_matrices_csv(const options& o, const study::analysis_case& base, const study::aerodynamic_matrices_result& matrices) {
  std::ofstream csv(o.out / "aerodynamic_matrices.csv");
  csv << "# " << base.cascade.name << ", sigma = " << o.sigma_deg << " deg; rows c_n (normal to the mean chord, per 1/2 rho V^2 c) "
      << "and c_m (nose-up about x/c = " << base.structure.elastic_axis << "), per unit h/b (down) and per radian (nose-up), "
      << "e^{+i omega tau}; leave_one_out: max |A - A(without this run)| / max |A|\n"
      << "k_b,re_l_h,im_l_h,re_l_a,im_l_a,re_m_h,im_m_h,re_m_a,im_m_a,cycles,periodic,leave_one_out\n";
  for (std::size_t n = 0; n < matrices.runs.size(); ++n) {
    const auto& a = matrices.runs[n];
    csv << a.reduced_frequency;
    for (const auto& v : {a.loads(0, 0), a.loads(0, 1), a.loads(1, 0), a.loads(1, 1)}) csv << ',' << v.real() << ',' << v.imag();
    csv << ',' << a.cycles << ',' << a.periodic << ',' << matrices.interpolation_errors[n] << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) usage("missing case file");
  return samples::exit_status_of("bending_torsion", argv[1], [&] {
    auto cf = case_file::read(argv[1]);
    const auto& base = cf.analysis;
    const auto o = configure(argc, argv, base, cf.output_directory);
    std::filesystem::create_directories(o.out);
    printer p;
    const auto steady = study::steady_flow(base, static_cast<study::observer_base&>(p));
    study::observer_base& log = p;
    const auto matrices = base.frequency_domain.time_scheme == adi::time_scheme_kind::bdf2
                              ? study::aerodynamic_matrices<cascade::bdf2_flow>(base, steady, o.sigma_deg, o.kb, o.source, log)
                              : study::aerodynamic_matrices<cascade::paper_flow>(base, steady, o.sigma_deg, o.kb, o.source, log);
    const auto table = matrices.table();
    write_matrices_csv(o, base, matrices);
    bending_torsion_run run(base, o, p, steady, table);
    run.pk_sweeps();
    run.write_pk_csv();
    run.stiff_plunge();
    run.time_domain();
    run.stiff_time_domain();
    run.write_time_domain_csv();
#if defined(TDFLUTTER_HAS_RENDER)
    run.plot_flutter_speeds();
#endif
    std::printf("wrote %s: aerodynamic_matrices.csv, pk_flutter.csv, stiff_plunge.csv, time_domain.csv\n", o.out.string().c_str());
    return 0;
  });
}
