// samples/sharp_sections — sharp biconvex cascades against shock–expansion theory.
//
//   sharp_sections [--ni N] [--nj N] [--curvature C] [--fan-free F] [--from S] [--margin S] [--output DIR] [--quick]
//
// For each Mach number, thickness and incidence of the matrix (M 2.61 and 2.0, t/c 0.03 and
// 0.05, α₀ 0° and 1°; --quick runs only the first) on the flat plate's row (stagger 28°, g/c
// 0.311): the steady flow about a sharp biconvex (leading_edge_radius = trailing_edge_radius =
// 0), its surface pressure against shock–expansion theory (analysis/shock_expansion.hpp) on the
// part of each surface ahead of the first wave from a neighbour, and the nose shocks' angles
// against θ–β–M. Writes DIR/sharp_<M>_<t>_<α>.csv (s, side, p/p₁ Euler and exact, whether the
// node is in the compared part) and DIR/summary.csv; prints the table docs/sections shows.
// The compared part runs from --from (0.05: the nose's first nodes, where the captured shock
// forms, are reported apart) to --margin (0.1) of chord before the neighbour's first wave.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <tdflutter/analysis/shock_expansion.hpp>
#include <tdflutter/io/atomic_file.hpp>
#include <tdflutter/study/files.hpp>

#include "../common/exit_status.hpp"

#if defined(TDFLUTTER_HAS_RENDER)
#include <tdflutter/render/plot.hpp>
#endif

namespace {

using namespace tdflutter;
namespace fs = std::filesystem;
constexpr double degree = std::numbers::pi / 180.0;

struct sharp_case {
  double mach, thickness, incidence_deg;
};

/// The compared part of each surface, the errors there, and the shock angles.
struct comparison {
  double lower_end = 0.0, upper_end = 0.0;  ///< s of the first neighbour wave, each surface
  double worst_error = 0.0, worst_s = 0.0;  ///< max |p/p_exact − 1| and where (s ≥ s_from)
  double nose_error = 0.0;                  ///< the same over the first nodes (s < s_from)
  double shock_lower_deg = 0.0, shock_upper_deg = 0.0, exact_lower_deg = 0.0, exact_upper_deg = 0.0;
  double free_lower_deg = 0.0, free_upper_deg = 0.0;  ///< the shock traces' own lines (see shock_angles)
  int nodes = 0;
  std::vector<double> s[2], euler[2], exact[2];  ///< lower, upper: for the plot
};

/// The first point of blade 0's surface reached by a neighbour's nose wave, as a fraction of
/// chord: the straight wave from the leading edge at (0, ±g) at `angle` (cascade frame, from
/// the axial direction) meets the chord line y = x tan θ. The wave curves away as the expansion
/// weakens it, so the straight line is the early (safe) bound.
double first_neighbour_wave(double gap, double stagger, double angle, double side) {
  const double x = side * gap / (std::tan(stagger) - std::tan(angle));
  return x / std::cos(stagger);
}

/// The nose shock's direction from the Euler field: on every ξ-line j = 2 … nj/2, walking from
/// the leading edge's η-line along each side, the first crossing of the level halfway from p₁
/// to the exact p₂, taken between 0.03 and 0.3 chord from the nose. Two least-squares
/// (principal-direction) lines through those points:
///   through_nose: the line forced through the nose;
///   free: the points' own line (through their centroid).
/// A captured shock sits a roughly constant distance δ (its smeared half-width at the half-jump
/// level) off the exact one, so the line forced through the nose turns by about δ/d towards the
/// flow — on 797 × 85 (fan setting 0.3) the points' angle seen from the nose falls from 6.7° at
/// d < 0.03 to 3.5° at d ≈ 0.2 on a lower shock whose exact angle is 2.9°. The free line's slope
/// does not see δ.
struct shock_fit {
  double through_nose_deg = 0.0, free_deg = 0.0;
};
shock_fit shock_angles(const study::steady_result& r, double p_mid_ratio, int side) {
  const auto& flow = r.flow;
  const auto& l = flow.passage().layout;
  const auto& g = flow.passage().grid;
  const analysis::flow_fields ff{flow.gas().gamma, flow.cascade().inlet_mach};  // p₁ = 1/γ
  const double x0 = g.x()(l.leading_edge, 0), y0 = g.y()(l.leading_edge, 0);
  const double p1 = 1.0 / flow.gas().gamma;
  std::vector<Eigen::Vector2d> points;
  for (int j = 2; j <= l.nj / 2; ++j) {
    for (int i = l.leading_edge; i + side >= 0 && i + side < l.ni; i += side) {
      const double pa = ff.pressure(r.steady.state(i, j)) / p1, pb = ff.pressure(r.steady.state(i + side, j)) / p1;
      if ((pa - p_mid_ratio) * (pb - p_mid_ratio) > 0.0) continue;
      const double w = (p_mid_ratio - pa) / (pb - pa);
      const Eigen::Vector2d p(g.x()(i, j) + w * (g.x()(i + side, j) - g.x()(i, j)) - x0,
                              g.y()(i, j) + w * (g.y()(i + side, j) - g.y()(i, j)) - y0);
      if (const double d = p.norm(); d >= 0.03 && d <= 0.3) points.push_back(p);
      break;
    }
  }
  const auto direction_deg = [&](const Eigen::Vector2d& centre) {
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (const auto& p : points) {
      const Eigen::Vector2d q = p - centre;
      sxx += q.x() * q.x();
      sxy += q.x() * q.y();
      syy += q.y() * q.y();
    }
    return 0.5 * std::atan2(2.0 * sxy, sxx - syy) / degree;  // principal direction
  };
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : points) centroid += p / static_cast<double>(points.size());
  return {direction_deg(Eigen::Vector2d::Zero()), points.size() > 1 ? direction_deg(centroid) : NAN};
}

comparison compare(const study::steady_result& r, const sharp_case& k, double s_from, double margin, const fs::path& csv_file) {
  const auto& c = r.flow.cascade();
  const double gamma = r.flow.gas().gamma, m = c.inlet_mach, stagger = c.grid.stagger_deg * degree;
  const double incidence = k.incidence_deg * degree, phi = c.inlet_angle_deg * degree;
  // Surface angle into the flow: the half-thickness 2t s(1 − s) has slope 2t(1 − 2s).
  const auto deflection = [&](double s, bool lower) { return std::atan(2.0 * k.thickness * (1.0 - 2.0 * s)) + (lower ? incidence : -incidence); };
  const analysis::shock_expansion lower(m, deflection(0.0, true), gamma), upper(m, deflection(0.0, false), gamma);
  comparison out;
  out.exact_lower_deg = (phi - lower.shock_angle()) / degree;
  out.exact_upper_deg = (phi + upper.shock_angle()) / degree;
  // Blade +1's lower-surface shock reaches blade 0's upper surface; blade −1's upper one its lower.
  out.upper_end = first_neighbour_wave(c.grid.gap, stagger, phi - lower.shock_angle(), 1.0);
  out.lower_end = first_neighbour_wave(c.grid.gap, stagger, phi + upper.shock_angle(), -1.0);
  const auto p = study::steady_surface_pressure(r);
  io::atomic_ofstream csv(csv_file);
  csv.precision(10);
  csv << "# sharp biconvex, M1 " << m << ", t/c " << k.thickness << ", incidence " << k.incidence_deg
      << " deg: surface p/p1, Euler and shock-expansion theory; compared = 1 ahead of the first neighbour wave\n"
         "s,surface,p_euler,p_exact,compared\n";
  const double q = 0.5 * gamma * m * m;  // p/p₁ = 1 + (γM²/2) Cp
  for (std::size_t n = 0; n < p.cp.size(); ++n) {
    const double s = p.chordwise[n];
    const bool is_lower = p.lower[n];
    const double end = (is_lower ? out.lower_end : out.upper_end) - margin;  // the captured wave's width
    const double exact = (is_lower ? lower : upper).pressure_ratio(deflection(s, is_lower));
    const double euler = 1.0 + q * p.cp[n];
    const bool compared = s > 1e-9 && s < end;
    if (compared) {
      const double e = std::abs(euler / exact - 1.0);
      if (s >= s_from) {
        ++out.nodes;
        if (e > out.worst_error) {
          out.worst_error = e;
          out.worst_s = s;
        }
      } else {
        out.nose_error = std::max(out.nose_error, e);
      }
    }
    csv << s << ',' << (is_lower ? "lower" : "upper") << ',' << euler << ',' << exact << ',' << (compared ? 1 : 0) << '\n';
    const int side = is_lower ? 0 : 1;
    out.s[side].push_back(s);
    out.euler[side].push_back(euler);
    out.exact[side].push_back(exact);
  }
  csv.commit();
  const auto lower_fit = shock_angles(r, 0.5 * (1.0 + lower.nose_pressure_ratio()), -1);
  const auto upper_fit = shock_angles(r, 0.5 * (1.0 + upper.nose_pressure_ratio()), 1);
  out.shock_lower_deg = lower_fit.through_nose_deg;
  out.shock_upper_deg = upper_fit.through_nose_deg;
  out.free_lower_deg = lower_fit.free_deg;
  out.free_upper_deg = upper_fit.free_deg;
  return out;
}

/// p/p₁ along both surfaces, Euler (markers) and shock–expansion theory (lines), with the ends
/// of the compared parts marked (PNG beside the CSV; only with the render library).
void plot_surfaces([[maybe_unused]] const comparison& c, [[maybe_unused]] const std::string& title,
                   [[maybe_unused]] const fs::path& file, [[maybe_unused]] double margin) {
#if defined(TDFLUTTER_HAS_RENDER)
  render::plot p(title, "s (fraction of chord)", "p / p1");
  const char* names[2] = {"lower", "upper"};
  for (int side = 0; side < 2; ++side) {
    p.add({std::string(names[side]) + ", Euler", c.s[side], c.euler[side], render::series_colour(side), render::line_style::markers, 2});
    p.add({std::string(names[side]) + ", shock-expansion", c.s[side], c.exact[side], render::series_colour(side), render::line_style::solid, 2});
  }
  p.reference_x(c.lower_end - margin).reference_x(c.upper_end - margin);
  p.note("grey lines: ends of the compared parts (lower, upper)");
  p.save(file);
#endif
}

struct grid_choice {
  int ni = 199, nj = 22;
  double curvature = 0.0;  ///< grid.curvature_clustering
  /// grid.fan_free_fraction, the share of the leading-edge fan's layers (from the wall) that the
  /// elliptic smoothing solves; the rest keep their straight starting rays. The shocks are
  /// measured on the ξ-lines j ≤ nj/2, so more than half must be solved, or the measured traces
  /// cross the seam between solved and held layers: with the cascades' 0.3 the upper shock's
  /// trace on 797 × 85 turns by 1.2° at j ≈ 33–36 and its angle is 1.0–1.2° off (M 2.61); with 0.6,
/// 0.08–0.21°.
  double fan_free = 0.6;
};

int run(const grid_choice& grid, double s_from, double margin, bool quick, const fs::path& out) {
  const int ni = grid.ni, nj = grid.nj;
  fs::create_directories(out);
  io::atomic_ofstream summary(out / "summary.csv");
  summary << "mach,thickness,incidence_deg,ni,nj,lower_end,upper_end,s_from,worst_error,worst_s,nose_error,shock_lower_deg,"
             "exact_lower_deg,shock_upper_deg,exact_upper_deg,orders,margin,free_lower_deg,free_upper_deg\n";
  std::printf("sharp biconvex, stagger 28 deg, g/c 0.311, grid %d x %d (curvature clustering %.2f, fan layers solved %.2f); "
              "|p/p_exact - 1| for s >= %.3f "
              "ahead of the neighbours' waves\n"
              "   M     t/c   alpha0 | compared s (lower, upper) | worst error (at s) | s < %.3f | shock lower: Euler/exact | upper"
              " | shock traces' own lines, lower / upper\n",
              ni, nj, grid.curvature, grid.fan_free, s_from, s_from);
  std::vector<sharp_case> matrix;
  for (const double mach : {2.61, 2.0})
    for (const double t : {0.03, 0.05})
      for (const double incidence : {0.0, 1.0}) matrix.push_back({mach, t, incidence});
  if (quick) matrix.resize(1);
  for (const auto& k : matrix) {
    study::analysis_case a;
    a.cascade.name = "sharp biconvex";
    a.cascade.section = grid::airfoil_section::biconvex(k.thickness, 0.0, 0.0, 0.0);
    a.cascade.inlet_mach = k.mach;
    a.cascade.inlet_angle_deg = a.cascade.grid.stagger_deg + k.incidence_deg;
    a.cascade.grid.ni = ni;
    a.cascade.grid.nj = nj;
    a.cascade.grid.curvature_clustering = grid.curvature;
    a.cascade.grid.elliptic_settings.fan_free_fraction = grid.fan_free;
    a.steady.orders = 10.0;
    const auto r = study::steady_flow(a);
    char name[64];
    std::snprintf(name, sizeof name, "sharp_%.2f_%.2f_%.0f.csv", k.mach, k.thickness, k.incidence_deg);
    const auto c = compare(r, k, s_from, margin, out / name);
    char title[160];
    std::snprintf(title, sizeof title, "sharp biconvex t/c %.2f, M1 %.2f, incidence %.0f deg, %d x %d", k.thickness, k.mach,
                  k.incidence_deg, ni, nj);
    plot_surfaces(c, title, (out / name).replace_extension(".png"), margin);
    std::printf("%6.2f %6.2f %6.1f   | [0, %.3f), [0, %.3f)        | %.4f (%.3f)     | %.4f    | %7.3f / %7.3f         | %7.3f / %7.3f"
                " | %7.3f / %7.3f\n",
                k.mach, k.thickness, k.incidence_deg, c.lower_end - margin, c.upper_end - margin, c.worst_error, c.worst_s,
                c.nose_error, c.shock_lower_deg, c.exact_lower_deg, c.shock_upper_deg, c.exact_upper_deg, c.free_lower_deg,
                c.free_upper_deg);
    summary << k.mach << ',' << k.thickness << ',' << k.incidence_deg << ',' << ni << ',' << nj << ',' << c.lower_end << ','
            << c.upper_end << ',' << s_from << ',' << c.worst_error << ',' << c.worst_s << ',' << c.nose_error << ','
            << c.shock_lower_deg << ',' << c.exact_lower_deg << ',' << c.shock_upper_deg << ',' << c.exact_upper_deg << ','
            << r.steady.convergence.orders_dropped() << ',' << margin << ',' << c.free_lower_deg << ',' << c.free_upper_deg << '\n';
  }
  summary.commit();
  std::printf("wrote %s\n", (out / "summary.csv").string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sharp_sections: sharp biconvex cascades against shock-expansion theory"};
  grid_choice grid;
  double s_from = 0.05, margin = 0.1;
  bool quick = false;
  std::string output = "out/sharp_sections";
  app.add_option("--ni", grid.ni, "grid nodes along the blade and wakes")->check(CLI::Range(31, 4001));
  app.add_option("--nj", grid.nj, "grid nodes from the wall out")->check(CLI::Range(5, 1001));
  app.add_option("--from", s_from, "compare from this fraction of chord (the nose's first nodes apart)")->check(CLI::Range(0.0, 0.5));
  app.add_option("--curvature", grid.curvature, "grid.curvature_clustering: share of the surface nodes placed by turning")
      ->check(CLI::Range(0.0, 0.95));
  app.add_option("--fan-free", grid.fan_free, "grid.fan_free_fraction: share of the fan's layers next to the wall that the smoothing solves "
                 "(default 0.6: every measured line inside the solved layers)")
      ->check(CLI::Range(0.0, 0.95));
  app.add_option("--margin", margin, "stop this fraction of chord before the neighbours' first wave (its captured width)")
      ->check(CLI::Range(0.0, 0.5));
  app.add_flag("--quick", quick, "only the first case of the matrix");
  app.add_option("--output", output, "output folder");
  CLI11_PARSE(app, argc, argv);
  return samples::exit_status_of("sharp_sections", "", [&] { return run(grid, s_from, margin, quick, output); });
}
