#pragma once
/// \file files.hpp  Writers of the study results: CSV, JSON, Markdown and VTK files, each
///                  written atomically (io/atomic_file.hpp). No computation happens here.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/flutter_analysis.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "tdflutter/analysis/flow_fields.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/io/atomic_file.hpp"
#include "tdflutter/io/grid_files.hpp"

namespace tdflutter::study {

/// The steady surface pressure, node by node from the lower trailing edge round to the upper.
struct surface_pressure {
  std::vector<double> x, y;
  std::vector<double> chordwise;  ///< s = x cos θ + y sin θ, along the staggered chord
  std::vector<double> cp;
  std::vector<bool> lower;
};

/// Inline in both views of core/config.hpp: the render module, compiled in the declaration view, calls it.
[[nodiscard]] inline surface_pressure steady_surface_pressure(const steady_result& s) {
  const auto& flow = s.flow;
  const auto& l = flow.passage().layout;
  const auto& g = flow.passage().grid;
  const analysis::flow_fields ff{flow.gas().gamma, flow.cascade().inlet_mach};
  const double theta = flow.cascade().grid.stagger_deg * std::numbers::pi / 180.0;
  surface_pressure p;
  for (int i = l.trailing_edge_lower; i <= l.trailing_edge_upper; ++i) {
    p.x.push_back(g.x()(i, 0));
    p.y.push_back(g.y()(i, 0));
    p.chordwise.push_back(g.x()(i, 0) * std::cos(theta) + g.y()(i, 0) * std::sin(theta));
    p.cp.push_back(ff.cp(s.steady.state(i, 0)));
    p.lower.push_back(i < l.leading_edge);
  }
  return p;
}

TDFLUTTER_INLINE void write_steady_cp_csv(const std::filesystem::path& file, const surface_pressure& p)
#if TDFLUTTER_DEFINITIONS
{
  io::atomic_ofstream csv(file);
  csv.precision(12);
  csv << "# surface Cp = (p - p1)/(0.5 rho1 V1^2) of the steady flow; s: lower/upper surface\nx,y,cp,surface\n";
  for (std::size_t k = 0; k < p.cp.size(); ++k)
    csv << p.x[k] << ',' << p.y[k] << ',' << p.cp[k] << ',' << (p.lower[k] ? "lower" : "upper") << '\n';
  csv.commit();
}
#else
;
#endif

/// A passage's C-grid part (ghost lines left out) with Cp, Mach, density and entropy.
TDFLUTTER_INLINE void write_flow_vts(const std::filesystem::path& file, const Eigen::ArrayXXd& x, const Eigen::ArrayXXd& y,
                                     const structured_field<conserved<2>>& q, int nj, const analysis::flow_fields& ff)
#if TDFLUTTER_DEFINITIONS
{
  const grid::curvilinear_grid g(x.leftCols(nj), y.leftCols(nj));
  io::write_vts(file, g,
                {{"Cp", [&](int i, int j) { return ff.cp(q(i, j)); }},
                 {"Mach", [&](int i, int j) { return ff.local_mach(q(i, j)); }},
                 {"density", [&](int i, int j) { return q(i, j)[0]; }},
                 {"entropy", [&](int i, int j) { return ff.entropy(q(i, j)); }}});
}
#else
;
#endif

TDFLUTTER_INLINE void write_steady_vts(const std::filesystem::path& file, const steady_result& s)
#if TDFLUTTER_DEFINITIONS
{
  const auto& p = s.flow.passage();
  write_flow_vts(file, p.grid.x(), p.grid.y(), s.steady.state, p.layout.nj,
                 {s.flow.gas().gamma, s.flow.cascade().inlet_mach});
}
#else
;
#endif

/// frequency_domain.csv: c_m and c_l per radian at (k_b, σ), from the influence runs at every
/// 1° at the sweep's k_b and from every group run, a column naming which.
TDFLUTTER_INLINE void write_frequency_domain_csv(const std::filesystem::path& file, const analysis_case& c,
                                                 const frequency_domain_result& f)
#if TDFLUTTER_DEFINITIONS
{
  io::atomic_ofstream csv(file);
  csv << "# c_m per radian of pitch about x'/c = " << c.structure.elastic_axis
      << " (nose-up +), c_l normal to the mean chord; Im > 0 unstable; blade k leads blade 0 by k sigma; method: influence "
         "(sum_k C_k exp(i k sigma), grids = passages of the window) or groups (one run of NGG grids)\n"
         "kb,sigma_deg,re_cm,im_cm,re_cl,im_cl,method,grids,cycles,periodic\n";
  csv.precision(17);  // exact doubles
  if (f.influence)
    for (const double kb : c.frequency_domain.reduced_frequencies) {
      const auto* run = f.influence->run_at(kb);
      for (int s = 0; s < 360; ++s) {
        const auto [cm, cl] = run->at(s);
        csv << kb << ',' << s << ',' << cm.real() << ',' << cm.imag() << ',' << cl.real() << ',' << cl.imag() << ",influence,"
            << run->passages << ',' << run->cycles << ',' << run->periodic << '\n';
      }
    }
  for (const auto& p : f.coefficients)
    csv << p.reduced_frequency << ',' << p.sigma_deg << ',' << p.cm.real() << ',' << p.cm.imag() << ',' << p.cl.real() << ','
        << p.cl.imag() << ",groups," << p.grids << ',' << p.cycles << ',' << p.periodic << '\n';
  csv.commit();
}
#else
;
#endif

/// One row per C_k of every run (k ascending per run), exact doubles: k_b, k, C_k of c_m and
/// c_l, passages, cycles, periodic. influence_coefficients.csv's rows and the run folder's
/// checkpoint (run_folder.hpp) are these.
TDFLUTTER_INLINE void write_influence_rows(std::ostream& out, const std::vector<cascade::influence_coefficients>& runs)
#if TDFLUTTER_DEFINITIONS
{
  char row[320];
  for (const auto& run : runs)
    for (const auto& t : run.terms) {
      std::snprintf(row, sizeof row, "%.17g,%d,%.17g,%.17g,%.17g,%.17g,%d,%d,%d\n", run.reduced_frequency, t.k, t.cm.real(),
                    t.cm.imag(), t.cl.real(), t.cl.imag(), run.passages, run.cycles, run.periodic ? 1 : 0);
      out << row;
    }
}
#else
;
#endif

/// influence_coefficients.csv: every C_k of every influence run, and stability_boundary.csv:
/// k_b,F(σ) on the σ grid.
TDFLUTTER_INLINE void write_influence_csv(const std::filesystem::path& directory, const analysis_case& c,
                                          const influence_sweep_result& s)
#if TDFLUTTER_DEFINITIONS
{
  {
    io::atomic_ofstream csv(directory / "influence_coefficients.csv");
    csv << "# C_k: blade 0's c_m (about x'/c = " << c.structure.elastic_axis
        << ", nose-up +) and c_l (normal to the mean chord) per radian of blade k's pitch, relative to that pitch; "
           "c(sigma) = sum_k C_k exp(i k sigma); window of " << s.window.passages() << " passages"
        << (s.root_window.passages() < s.window.passages() ? " (root runs: " + std::to_string(s.root_window.passages()) +
                                                              ", the outermost blades left out)" : std::string())
        << "\n"
        << "kb,k,re_cm,im_cm,re_cl,im_cl,passages,cycles,periodic\n";
    write_influence_rows(csv, s.runs);
    csv.commit();
  }
  io::atomic_ofstream csv(directory / "stability_boundary.csv");
  csv << "# k_b where Im{c_m}(sigma) = 0 (C_k interpolated in k_b through the influence runs); flutter-prone where "
         "k_b < kb_flutter; empty: no sign change within the runs' k_b\nsigma_deg,kb_flutter\n";
  csv.precision(12);
  for (std::size_t n = 0; n < s.boundary_kb.size(); ++n) {
    csv << static_cast<double>(n) * s.sigma_step_deg << ',';
    if (std::isfinite(s.boundary_kb[n])) csv << s.boundary_kb[n];
    csv << '\n';
  }
  csv.commit();
}
#else
;
#endif

/// "response_v0.8473.csv": the file name of the response at V*.
[[nodiscard]] TDFLUTTER_INLINE std::string response_file_name(double v_star)
#if TDFLUTTER_DEFINITIONS
{
  char name[64];
  std::snprintf(name, sizeof name, "response_v%.4f.csv", v_star);
  return name;
}
#else
;
#endif

/// α (degrees) and c_m of every blade at every step; with plunge also h/b and c_l.
TDFLUTTER_INLINE void write_response_csv(const std::filesystem::path& file, const cascade::time_response& r,
                                         const std::string& name)
#if TDFLUTTER_DEFINITIONS
{
  constexpr double degree = std::numbers::pi / 180.0;
  io::atomic_ofstream out(file);
  out.precision(10);
  out << "# " << name << ", V* = " << r.reduced_speed << "; alpha_k in degrees from alpha0 (nose-up +), cm_k about the elastic "
      << "axis per 0.5 rho1 V1^2 c^2; forced until tau = " << r.release_tau << "\ntau,released";
  const bool plunge = r.dofs > 1;
  for (std::size_t k = 0; k < r.alpha.size(); ++k) {
    out << ",alpha_" << k + 1 << "_deg,cm_" << k + 1;
    if (plunge) out << ",h_" << k + 1 << "_over_b,cl_" << k + 1;
  }
  out << '\n';
  for (std::size_t n = 0; n < r.tau.size(); ++n) {
    out << r.tau[n] << ',' << (static_cast<long>(n) >= r.first_free_step ? 1 : 0);
    for (std::size_t k = 0; k < r.alpha.size(); ++k) {
      out << ',' << r.alpha[k][n] / degree << ',' << r.moment[k][n];
      if (plunge) out << ',' << r.plunge[k][n] << ',' << r.lift[k][n];
    }
    out << '\n';
  }
  out.commit();
}
#else
;
#endif

/// The last completed level of a diverged response, one .vts per passage (density, pressure,
/// u, v, ghost lines included), into `directory`; returns what to add to the divergence message.
TDFLUTTER_INLINE std::string write_last_good_state(const std::filesystem::path& directory, const cascade::time_response& r)
#if TDFLUTTER_DEFINITIONS
{
  if (r.last_good.empty()) return {};
  std::filesystem::create_directories(directory);
  for (std::size_t k = 0; k < r.last_good.size(); ++k) {
    const auto& p = r.last_good[k];
    const grid::curvilinear_grid g(p.x, p.y);
    const auto& q = p.state;
    const analysis::flow_fields ff{p.gamma, 1.0};
    io::write_vts(directory / ("last_good_passage" + std::to_string(k) + ".vts"), g,
                  {{"density", [&](int i, int j) { return q(i, j)[0]; }},
                   {"pressure", [&](int i, int j) { return ff.pressure(q(i, j)); }},
                   {"u", [&](int i, int j) { return q(i, j)[1] / q(i, j)[0]; }},
                   {"v", [&](int i, int j) { return q(i, j)[2] / q(i, j)[0]; }}});
  }
  return "last good state (step " + std::to_string(r.last_good_step) + ", tau = " + std::to_string(r.tau.back()) + ") in " +
         directory.string();
}
#else
;
#endif

namespace detail {
/// A coefficient rounded to 1e-10: the far blades' C_k (~1e-10 and below) are round-off of the
/// O(1) loads, and their digits change with how the compiler contracts the same arithmetic;
/// 1e-10 is still far below what the periodicity tolerance resolves.
TDFLUTTER_INLINE double above_noise(double v)
#if TDFLUTTER_DEFINITIONS
{ return std::round(v * 1e10) / 1e10 + 0.0; }
#else
;
#endif

TDFLUTTER_INLINE std::string json_number(double v)
#if TDFLUTTER_DEFINITIONS
{
  if (!std::isfinite(v)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.8g", v);
  return b;
}
#else
;
#endif
TDFLUTTER_INLINE std::string json_flutter(const std::optional<analysis::flutter_point>& f)
#if TDFLUTTER_DEFINITIONS
{
  if (!f) return "null";
  return "{\"v_star\": " + json_number(f->reduced_speed) + ", \"frequency_ratio\": " + json_number(f->frequency_ratio) +
         ", \"reduced_frequency\": " + json_number(f->reduced_frequency) + "}";
}
#else
;
#endif
}  // namespace detail

namespace detail {
/// The linear theory's crossings and its c_m at the sweep's σ (null where it does not apply).
TDFLUTTER_INLINE std::string json_theory(const analysis_case& c, const std::optional<theory_result>& t)
#if TDFLUTTER_DEFINITIONS
{
  if (!t) return "null";
  std::ostringstream j;
  j << "{\"least_stable_sigma_deg\": " << json_number(t->least_stable_sigma_deg)
    << ", \"kb_at_least_stable\": " << json_number(t->kb_at_least_stable)
    << ", \"kb_at_time_domain_sigma\": " << json_number(t->kb_at_case_sigma)
    << ", \"row_kb\": " << json_number(t->row.reduced_frequency)
    << ", \"row_sigma_deg\": " << json_number(t->row.sigma_rad * 180.0 / std::numbers::pi) << ", \"cm\": [";
  const auto& kbs = c.frequency_domain.reduced_frequencies;
  bool first = true;
  for (std::size_t n = 0; n < t->influence.size(); ++n)
    for (double s = 0.0; s < 360.0 - 1e-9; s += c.frequency_domain.sigma_step_deg) {
      const auto cm = t->moment(n, s);
      j << (first ? "" : ", ") << "{\"kb\": " << json_number(kbs[n]) << ", \"sigma_deg\": " << json_number(s)
        << ", \"re\": " << json_number(cm.real()) << ", \"im\": " << json_number(cm.imag()) << "}";
      first = false;
    }
  j << "]}";
  return j.str();
}
#else
;
#endif
}  // namespace detail

namespace detail {
TDFLUTTER_INLINE std::string json_bar(const error_bar& b)
#if TDFLUTTER_DEFINITIONS
{
  return "{\"value\": " + json_number(b.value) + ", \"coarse\": " + json_number(b.coarse) + ", \"richardson\": " +
         json_number(b.richardson) + ", \"gci\": " + json_number(b.grid_index) + ", \"time_part\": " + json_number(b.time_part) +
         ", \"band\": " + json_number(b.band()) + "}";
}
#else
;
#endif
/// The error bars (null when not estimated), with the V*_F band of the search's flutter point.
TDFLUTTER_INLINE std::string json_errors(const flutter_result& r)
#if TDFLUTTER_DEFINITIONS
{
  if (!r.errors) return "null";
  const auto& e = *r.errors;
  std::ostringstream j;
  j << "{\"coarse_grid\": [" << e.coarse_ni << ", " << e.coarse_nj << "], \"grid_ratio\": " << json_number(e.grid_ratio)
    << ", \"assumed_order\": " << json_number(e.assumed_order) << ", \"sigma_deg\": " << json_number(e.sigma_deg)
    << ", \"kb_crossing\": " << json_bar(e.crossing) << ", \"re_cm\": " << json_bar(e.re_cm)
    << ", \"im_cm\": " << json_bar(e.im_cm);
  const auto& f = r.time ? (r.time->searched ? r.time->searched : r.time->linear) : std::nullopt;
  j << ", \"v_star_band\": " << json_number(f ? flutter_speed_band(e, f->reduced_speed, f->reduced_frequency) : NAN) << "}";
  return j.str();
}
#else
;
#endif
}  // namespace detail

namespace detail {
/// The influence answers inside summary.json's "frequency_domain" (nothing for the group method).
TDFLUTTER_INLINE std::string json_influence(const flutter_result& r)
#if TDFLUTTER_DEFINITIONS
{
  if (!r.frequency) return {};
  const auto& f = *r.frequency;
  std::ostringstream j;
  j << ", \"method\": \"" << name_of(f.method) << "\"";
  if (f.group_crossing_at_case_sigma)
    j << ", \"groups_kb_refined_at_time_domain_sigma\": "
      << json_number(f.group_crossing_at_case_sigma->bracketed ? f.group_crossing_at_case_sigma->refined : NAN);
  if (!f.influence) return j.str();
  const auto& s = *f.influence;
  j << ", \"window\": [" << s.window.below << ", " << s.window.above << "], \"root_window\": [" << s.root_window.below << ", "
    << s.root_window.above << "], \"worst_sigma_deg\": " << json_number(s.worst_sigma_deg)
    << ", \"kb_at_worst_sigma\": " << json_number(s.worst_kb) << ", \"interpolation_error\": {\"cm\": "
    << json_number(s.interpolation_error_cm) << ", \"kb\": " << json_number(s.interpolation_error_kb)
    << "}, \"influence_coefficients\": [";
  bool first = true;
  for (const auto& run : s.runs)
    for (const auto& t : run.terms) {
      j << (first ? "" : ", ") << "{\"kb\": " << json_number(run.reduced_frequency) << ", \"k\": " << t.k
        << ", \"re_cm\": " << json_number(above_noise(t.cm.real())) << ", \"im_cm\": " << json_number(above_noise(t.cm.imag()))
        << ", \"re_cl\": " << json_number(above_noise(t.cl.real())) << ", \"im_cl\": " << json_number(above_noise(t.cl.imag()))
        << "}";
      first = false;
    }
  j << "]";
  return j.str();
}
#else
;
#endif
}  // namespace detail

/// summary.json: the responses, both flutter points, the frequency domain's crossings and the
/// paper's numbers. Deterministic (no timings: those go to timings.json), so two runs of the
/// same case compare byte for byte.
TDFLUTTER_INLINE std::string summary_json(const analysis_case& c, const flutter_result& r)
#if TDFLUTTER_DEFINITIONS
{
  using detail::json_number;
  std::ostringstream json;
  const auto& k = c.cascade;
  json << "{\n  \"case\": \"" << k.name << "\",\n  \"grid\": [" << k.grid.ni << ", " << k.grid.nj << "],\n  \"sigma_deg\": "
       << c.unsteady.sigma_deg << ",\n  \"steps_per_cycle\": " << c.unsteady.steps_per_cycle << ",\n  \"responses\": [";
  const std::vector<analysis::response_point> none;
  const auto& points = r.time ? r.time->points : none;
  for (std::size_t n = 0; n < points.size(); ++n)
    json << (n ? ", " : "") << "{\"v_star\": " << json_number(points[n].reduced_speed)
         << ", \"damping_ratio\": " << json_number(points[n].damping_ratio)
         << ", \"frequency_ratio\": " << json_number(points[n].frequency_ratio) << "}";
  json << "],\n  \"flutter_linear\": " << detail::json_flutter(r.time ? r.time->linear : std::nullopt)
       << ",\n  \"flutter_search\": " << detail::json_flutter(r.time ? r.time->searched : std::nullopt);
  const double sigma = r.frequency ? r.frequency->critical_sigma_deg : c.unsteady.sigma_deg;
  const auto bracketed = [&](const cascade::reduced_frequency_crossing& x, bool refined) {
    return r.frequency && x.bracketed ? (refined ? x.refined : x.linear) : NAN;
  };
  const cascade::reduced_frequency_crossing empty;
  const auto& crossing = r.frequency ? r.frequency->crossing : empty;
  const auto& compared = r.frequency ? r.frequency->compared() : empty;
  json << ",\n  \"frequency_domain\": {\"critical_sigma_deg\": " << json_number(sigma)
       << ", \"kb_linear\": " << json_number(bracketed(crossing, false))
       << ", \"kb_refined\": " << json_number(bracketed(crossing, true))
       << ", \"time_domain_sigma_deg\": " << json_number(c.unsteady.sigma_deg)
       << ", \"kb_refined_at_time_domain_sigma\": " << json_number(bracketed(compared, true))
       << detail::json_influence(r) << "},\n  \"theory\": "
       << detail::json_theory(c, r.theory) << ",\n  \"error_estimate\": " << detail::json_errors(r)
       << ",\n  \"paper\": {";
  const auto& p = r.paper;
  json << "\"v_star\": " << json_number(p ? p->v_flutter : 0.0) << ", \"frequency_ratio\": " << json_number(p ? p->frequency_ratio : 0.0)
       << ", \"kb_time\": " << json_number(p ? p->kb_time : 0.0) << ", \"kb_frequency\": " << json_number(p ? p->kb_frequency : 0.0)
       << "}\n}\n";
  return json.str();
}
#else
;
#endif

/// theory.csv: the linear theory's c_m over σ at 1° at each k_b of the sweep, with its influence
/// coefficients C_k in the header.
TDFLUTTER_INLINE void write_theory_csv(const std::filesystem::path& file, const theory_result& t, const std::vector<double>& kbs)
#if TDFLUTTER_DEFINITIONS
{
  io::atomic_ofstream csv(file);
  csv.precision(12);
  csv << "# linear theory of flat plates (M = " << t.cascade.mach << ", stagger " << t.cascade.stagger_deg
      << " deg, g/c = " << t.cascade.gap << "): c_m per radian of pitch about x'/c = " << t.pivot
      << "; c_m(sigma) = sum_k C_k exp(i k sigma)\n";
  for (std::size_t n = 0; n < t.influence.size(); ++n)
    for (int k = -1; k <= 1; ++k)
      csv << "# k_b = " << kbs[n] << ": C_" << k << " = " << t.influence[n].of(k).moment.real() << " + "
          << t.influence[n].of(k).moment.imag() << " i (c_m), " << t.influence[n].of(k).lift.real() << " + "
          << t.influence[n].of(k).lift.imag() << " i (c_l)\n";
  csv << "kb,sigma_deg,re_cm,im_cm\n";
  for (std::size_t n = 0; n < t.influence.size(); ++n)
    for (int s = 0; s <= 360; ++s) {
      const auto cm = t.moment(n, s);
      csv << kbs[n] << ',' << s << ',' << cm.real() << ',' << cm.imag() << '\n';
    }
  csv.commit();
}
#else
;
#endif

/// The influence answers under the flutter table: the critical and the worst σ with their k_b,F,
/// and C_k at the sweep's k_b.
TDFLUTTER_INLINE std::string influence_table(const analysis_case& c, const frequency_domain_result& f)
#if TDFLUTTER_DEFINITIONS
{
  const auto& s = *f.influence;
  const auto [kb0, kb1] = c.frequency_domain.reduced_frequencies;
  std::ostringstream t;
  char line[640];
  std::snprintf(line, sizeof line,
                "\nInfluence coefficients (%s, window [%d below, %d above]): critical sigma = %.2f deg "
                "(largest Im{c_m} at k_b = %g), k_b,F = %.4f there; k_b,F = %.4f at sigma = %.0f deg; the row's worst sigma "
                "= %.2f deg, k_b,F = %.4f. Interpolation in k_b (one run left out): C_k within %.1e, k_b,F(sigma) within %.1e.\n\n",
                s.runs_description().c_str(), s.window.below, s.window.above, f.critical_sigma_deg, kb0,
                f.crossing.refined, f.compared().refined, c.unsteady.sigma_deg, s.worst_sigma_deg, s.worst_kb,
                s.interpolation_error_cm, s.interpolation_error_kb);
  t << line << "| k | C_k (c_m), k_b = " << kb0 << " | C_k (c_m), k_b = " << kb1 << " | C_k (c_l), k_b = " << kb0
    << " | C_k (c_l), k_b = " << kb1 << " |\n|---|---|---|---|---|\n";
  const auto complex_cell = [](std::complex<double> v) {
    char b[48];
    std::snprintf(b, sizeof b, "%+.3e %+.3e i", v.real(), v.imag());
    return std::string(b);
  };
  const auto *a = s.run_at(kb0), *b = s.run_at(kb1);
  for (std::size_t n = 0; n < a->terms.size(); ++n)
    t << "| " << a->terms[n].k << " | " << complex_cell(a->terms[n].cm) << " | " << complex_cell(b->terms[n].cm) << " | "
      << complex_cell(a->terms[n].cl) << " | " << complex_cell(b->terms[n].cl) << " |\n";
  if (f.group_crossing_at_case_sigma && f.group_crossing_at_case_sigma->bracketed) {
    std::snprintf(line, sizeof line, "\nGroup runs beside it: k_b,F = %.4f at sigma = %.0f deg (regula falsi), influence %+.3f %%.\n",
                  f.group_crossing_at_case_sigma->refined, c.unsteady.sigma_deg,
                  100.0 * (f.compared().refined / f.group_crossing_at_case_sigma->refined - 1.0));
    t << line;
  }
  return t.str();
}
#else
;
#endif

/// The flutter table beside the paper's (summary.md and the command line's last lines).
TDFLUTTER_INLINE std::string summary_table(const analysis_case& c, const flutter_result& r)
#if TDFLUTTER_DEFINITIONS
{
  const auto cell = [](std::optional<double> v, const char* format) {
    char b[32];
    if (!v || !std::isfinite(*v)) return std::string("-");
    std::snprintf(b, sizeof b, format, *v);
    return std::string(b);
  };
  const auto field = [&](const std::optional<analysis::flutter_point>& f, int which) -> std::optional<double> {
    if (!f) return std::nullopt;
    return which == 0 ? f->reduced_speed : which == 1 ? f->frequency_ratio : f->reduced_frequency;
  };
  const auto& p = r.paper;
  const std::optional<analysis::flutter_point> linear = r.time ? r.time->linear : std::nullopt;
  const std::optional<analysis::flutter_point> searched = r.time ? r.time->searched : std::nullopt;
  const cascade::reduced_frequency_crossing empty;
  const auto& compared = r.frequency ? r.frequency->compared() : empty;
  const auto crossing = [&](bool refined) -> std::optional<double> {
    if (!compared.bracketed) return std::nullopt;
    return refined ? compared.refined : compared.linear;
  };
  const auto paper = [&](double v) { return p ? std::optional(v) : std::nullopt; };
  std::ostringstream t;
  t << "| " << c.cascade.name << " (" << c.cascade.grid.ni << " x " << c.cascade.grid.nj << ", sigma = " << c.unsteady.sigma_deg
    << " deg) | V*_F | omega/omega_alpha | k_b,F (time) | k_b,F (frequency) |\n|---|---|---|---|---|\n";
  t << "| paper | " << cell(paper(p ? p->v_flutter : 0.0), "%.3f") << " | " << cell(paper(p ? p->frequency_ratio : 0.0), "%.3f")
    << " | " << cell(paper(p ? p->kb_time : 0.0), "%.3f") << " | " << cell(paper(p ? p->kb_frequency : 0.0), "%.3f") << " |\n";
  t << "| ours, linear (paper's method) | " << cell(field(linear, 0), "%.4f") << " | " << cell(field(linear, 1), "%.4f") << " | "
    << cell(field(linear, 2), "%.4f") << " | " << cell(crossing(false), "%.4f") << " |\n";
  const bool by_influence = r.frequency && r.frequency->influence;
  t << (by_influence ? "| ours, search / C_k root | " : "| ours, search / regula falsi | ") << cell(field(searched, 0), "%.4f") << " | " << cell(field(searched, 1), "%.4f")
    << " | " << cell(field(searched, 2), "%.4f") << " | " << cell(crossing(true), "%.4f") << " |\n";
  if (r.theory)
    t << "| linear theory (flat plates) | - | - | - | " << cell(r.theory->kb_at_case_sigma, "%.4f") << " |\n";
  if (r.frequency && r.frequency->influence) t << influence_table(c, *r.frequency);
  if (r.errors) {
    const auto& e = *r.errors;
    char line[768];
    std::snprintf(line, sizeof line,
                  "\nError bars at sigma = %.0f deg (grid %d x %d against %d x %d, r = %.2f, first order assumed, GCI with "
                  "F_s = 3; and the time step): k_b,F (frequency) = %.4f +- %.4f (Richardson %.4f); Im{c_m}(k_b = %g) = "
                  "%+.4f +- %.4f (Richardson %+.4f); Re{c_m} = %+.4f +- %.4f (Richardson %+.4f)",
                  e.sigma_deg, c.cascade.grid.ni, c.cascade.grid.nj, e.coarse_ni, e.coarse_nj, e.grid_ratio, e.crossing.value,
                  e.crossing.band(), e.crossing.richardson, c.frequency_domain.reduced_frequencies[0], e.im_cm.value,
                  e.im_cm.band(), e.im_cm.richardson, e.re_cm.value, e.re_cm.band(), e.re_cm.richardson);
    t << line;
    if (searched || linear) {
      const auto& f = searched ? *searched : *linear;
      std::snprintf(line, sizeof line, "; V*_F = %.4f +- %.4f (the k_b,F band and the time domain's k_b,F against the frequency domain's)",
                    f.reduced_speed, flutter_speed_band(e, f.reduced_speed, f.reduced_frequency));
      t << line;
    }
    if (r.theory) {
      std::snprintf(line, sizeof line, "; the linear theory's k_b,F = %.4f is %s the band", r.theory->kb_at_case_sigma,
                    std::abs(r.theory->kb_at_case_sigma - e.crossing.value) <= e.crossing.band() ? "inside" : "outside");
      t << line;
    }
    t << "\n";
  }
  return t.str();
}
#else
;
#endif

/// One line naming the case, its grid, its structure and its time step.
[[nodiscard]] TDFLUTTER_INLINE std::string case_summary_line(const analysis_case& c)
#if TDFLUTTER_DEFINITIONS
{
  const auto& k = c.cascade;
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: M1 = %.3f, beta = %.2f deg, stagger %.2f deg, g/c = %.3f, grid %d x %d; mu = %.1f, r_alpha = %.4f, "
                "zeta = %.3f, elastic axis x'/c = %.2f; sigma = %.1f deg, %d steps per cycle, %d threads",
                k.name.c_str(), k.inlet_mach, k.inlet_angle_deg, k.grid.stagger_deg, k.grid.gap, k.grid.ni, k.grid.nj,
                c.structure.mass_ratio, c.structure.radius_of_gyration, c.structure.damping_ratio, c.structure.elastic_axis,
                c.unsteady.sigma_deg, c.unsteady.steps_per_cycle, c.thread_count());
  return line;
}
#else
;
#endif

/// summary.json, summary.md, frequency_domain.csv, theory.csv (flat plates), steady_cp.csv, steady_flow.vts and
/// timings.json of a whole analysis, into `directory` (the response CSVs are written as each
/// response finishes, by study::run_folder).
TDFLUTTER_INLINE void write_analysis_files(const std::filesystem::path& directory, const analysis_case& c,
                                           const flutter_result& r)
#if TDFLUTTER_DEFINITIONS
{
  std::filesystem::create_directories(directory);
  write_steady_cp_csv(directory / "steady_cp.csv", steady_surface_pressure(r.steady));
  write_steady_vts(directory / "steady_flow.vts", r.steady);
  if (r.frequency) write_frequency_domain_csv(directory / "frequency_domain.csv", c, *r.frequency);
  if (r.frequency && r.frequency->influence) write_influence_csv(directory, c, *r.frequency->influence);
  if (r.theory)
    write_theory_csv(directory / "theory.csv", *r.theory,
                     {c.frequency_domain.reduced_frequencies.begin(), c.frequency_domain.reduced_frequencies.end()});
  {
    io::atomic_ofstream json(directory / "summary.json");
    json << summary_json(c, r);
    json.commit();
  }
  {
    io::atomic_ofstream md(directory / "summary.md");
    md << summary_table(c, r);
    md.commit();
  }
  io::atomic_ofstream t(directory / "timings.json");
  t << "{\"steady_seconds\": " << detail::json_number(r.steady.seconds)
    << ", \"frequency_domain_seconds\": " << detail::json_number(r.frequency ? r.frequency->seconds : 0.0)
    << ", \"time_domain_seconds\": " << detail::json_number(r.time ? r.time->total_seconds : 0.0)
    << ", \"analysis_seconds\": " << detail::json_number(r.seconds) << "}\n";
  t.commit();
}
#else
;
#endif

}  // namespace tdflutter::study
