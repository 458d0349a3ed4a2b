#pragma once
// samples/common/flutter_analysis.hpp — the paper's whole aeroelastic analysis for one case, in
// stages the `flutter` sample and the `tdflutter` command line share:
//   1. the steady flow (surface Cp),
//   2. the frequency domain: Im/Re{c_m} of forced pitching against σ at two k_b, the critical σ
//      and the k_b where Im{c_m} = 0 there (linear interpolation, as the paper, then regula falsi),
//   3. the time domain: responses at the case's V* from forced cycles at σ, release, free cycles;
//      damping by log decrement and by a damped-sinusoid fit; V*_F by the paper's linear
//      interpolation and by an automatic (Illinois regula falsi) search; k_b,F (eq. 5),
//   4. a summary (JSON and a table beside the paper's numbers), CSV histories, PNG plots, an
//      animation of the fluttering cascade (PNG frames + video) and a ParaView .pvd series.
// Independent forced runs and the first responses run on worker threads; results do not depend
// on the thread count (each run is sequential and deterministic).

#include <algorithm>
#include <csignal>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <tdflutter/analysis/flutter.hpp>
#include <tdflutter/cascade/frequency_domain.hpp>
#include <tdflutter/cascade/time_response.hpp>
#include <tdflutter/io/atomic_file.hpp>
#include <tdflutter/io/grid_files.hpp>
#include <tdflutter/io/time_series.hpp>

#include "case_file.hpp"
#include "exit_status.hpp"
#include "progress.hpp"

#ifdef TDFLUTTER_HAS_RENDER
#include <tdflutter/render/cascade_scene.hpp>
#include <tdflutter/render/frame_sink.hpp>
#include <tdflutter/render/plot.hpp>
#endif

namespace samples::flutter_analysis {

using namespace tdflutter;
namespace fs = std::filesystem;
inline constexpr double degree = std::numbers::pi / 180.0;

struct options {
  std::string case_file, output;
  int steps_per_cycle = 0, free_cycles = 0, ni = 0, nj = 0, threads = 0;
  double sigma_step = 0.0;
  bool frequency_domain = true, search = true, render = true;
  bool time_domain = true;             ///< false: stages 1, 2 and 4 only (the sweep)
  std::vector<double> reduced_speeds;  ///< overrides flutter.reduced_speeds (1 or more V*)
  std::vector<std::string> overrides;  ///< "table.key=value" applied to the case file
  long checkpoint_every = -1;          ///< steps between response checkpoints (−1: one per forced cycle; 0: only on stop)
  bool restart = false;                ///< continue responses from their checkpoints in the output folder
};

/// Set by SIGINT/SIGTERM: running responses write their checkpoint and stop.
inline std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}
extern "C" inline void request_stop(int) { stop_requested() = true; }

/// The paper's numbers for its three cases (text of "Results and Discussion").
struct paper_reference {
  double v_flutter = 0.0, frequency_ratio = 0.0, kb_time = 0.0, kb_frequency = 0.0;
  bool known = false;
};
inline paper_reference paper_for(const std::string& base) {
  if (base == "flat_plate") return {0.762, 0.995, 1.311, 1.4, true};
  if (base == "sstf_rotor") return {2.915, 0.877, 0.301, 0.29, true};
  if (base == "sstf_stator") return {2.30, 0.902, 0.392, 0.389, true};
  return {};
}

/// Runs tasks 0 … n−1 on `threads` workers; the first exception is rethrown after all finished.
inline void parallel_for(int n, int threads, const std::function<void(int)>& task) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex m;
  const auto worker = [&] {
    for (int k; (k = next++) < n;) try {
        task(k);
      } catch (...) {
        std::lock_guard lock(m);
        if (!failure) failure = std::current_exception();
      }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, n); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Nodal fields of a state for output.
struct flow_fields {
  double gamma, mach;
  [[nodiscard]] double pressure(const conserved<2>& q) const {
    return (gamma - 1.0) * (q[3] - 0.5 * (q[1] * q[1] + q[2] * q[2]) / q[0]);
  }
  [[nodiscard]] double cp(const conserved<2>& q) const { return (pressure(q) - 1.0 / gamma) / (0.5 * mach * mach); }
  [[nodiscard]] double local_mach(const conserved<2>& q) const {
    const double speed = std::hypot(q[1], q[2]) / q[0];
    return speed / std::sqrt(gamma * pressure(q) / q[0]);
  }
  [[nodiscard]] double entropy(const conserved<2>& q) const {  // s/c_v relative to the inlet
    return std::log(gamma * pressure(q) / std::pow(q[0], gamma));
  }
  [[nodiscard]] double value(const std::string& field, const conserved<2>& q) const {
    if (field == "mach") return local_mach(q);
    if (field == "density") return q[0];
    if (field == "entropy") return entropy(q);
    return cp(q);
  }
};

#ifdef TDFLUTTER_HAS_RENDER
using frame_list = std::vector<render::cascade_frame>;
#else
struct frame_list {};
#endif

/// One response, its CSV, and (optionally) frames of its last cycles.
struct response_run {
  cascade::time_response r;
  double seconds = 0.0;
};

/// The forced runs of the frequency domain as the case file sets them.
#ifdef TDFLUTTER_HAS_RENDER
/// The 1st and 99th percentiles of a field over all frames: the colour range, so that a few
/// extreme nodes (the stagnation point, a shock's overshoot) do not wash out the rest.
inline std::pair<double, double> robust_range(const std::vector<render::cascade_frame>& frames) {
  std::vector<double> all;
  for (const auto& f : frames)
    for (const auto& q : f.passages) all.insert(all.end(), q.value.data(), q.value.data() + q.value.size());
  if (all.empty()) return {0.0, 1.0};
  std::sort(all.begin(), all.end());
  return {all[all.size() / 100], all[all.size() - 1 - all.size() / 100]};
}

/// The scene of the case file's render table for a field whose values span [lo, hi]; a Cp
/// colour bar is centred on zero so the sign of the load reads at a glance.
inline render::scene_settings scene_settings_for(const samples::case_file& cf, const std::string& field, double lo,
                                                 double hi) {
  render::scene_settings ss;
  ss.width = cf.render.width;
  ss.height = cf.render.height;
  ss.blades_shown = cf.render.blades_shown;
  ss.gap = cf.cascade.grid.gap;
  ss.grid_lines = cf.render.grid_lines;
  ss.field_label = field == "cp" ? "Cp" : field == "mach" ? "Mach" : field;
  const double half = std::max(-lo, hi);
  ss.range = field == "cp" ? render::value_range{-half, half} : render::value_range{lo, hi};
  return ss;
}
#endif

inline cascade::forced_settings forced_settings_for(const samples::case_file& cf) {
  cascade::forced_settings s;
  s.amplitude_deg = cf.unsteady.amplitude_deg;
  s.elastic_axis = cf.structure.elastic_axis;
  s.steps_per_cycle = cf.frequency_domain.steps_per_cycle > 0 ? cf.frequency_domain.steps_per_cycle : cf.unsteady.steps_per_cycle;
  s.max_cycles = cf.frequency_domain.max_cycles;
  s.time_scheme = cf.frequency_domain.time_scheme == "bdf2" ? adi::time_scheme_kind::bdf2 : adi::time_scheme_kind::euler_implicit;
  s.numerics.subiterations = cf.frequency_domain.subiterations;
  return s;
}

inline cascade::aeroelastic_settings settings_for(const samples::case_file& cf, double v_star) {
  cascade::aeroelastic_settings s;
  s.section.mass_ratio = cf.structure.mass_ratio;
  s.section.radius_of_gyration = cf.structure.radius_of_gyration;
  s.section.damping_ratio = cf.structure.damping_ratio;
  s.section.reduced_speed = v_star;
  s.sigma_deg = cf.unsteady.sigma_deg;
  s.forced_reduced_frequency = cf.unsteady.forced_reduced_frequency;
  s.amplitude_deg = cf.unsteady.amplitude_deg;
  s.elastic_axis = cf.structure.elastic_axis;
  s.steps_per_cycle = cf.unsteady.steps_per_cycle;
  s.forced_cycles = cf.unsteady.forced_cycles;
  s.coupling = cf.unsteady.coupling == "extrapolated" ? cascade::load_coupling::extrapolated : cascade::load_coupling::sequential;
  return s;
}

inline response_run run_response(const samples::case_file& cf, const options& o, const fs::path& out, double v_star,
                                 const structured_field<conserved<2>>& steady, frame_list* frames,
                                 std::vector<io::series_entry>* vtk_entries, int group_threads = 1) {
  const fs::path vtk_dir = out / "vtk";
  auto s = settings_for(cf, v_star);
  char tag[32];
  std::snprintf(tag, sizeof tag, "v%.4f", v_star);
  cascade::response_checkpointing ck;
  ck.file = out / "checkpoints" / (std::string("response_") + tag + ".ckpt");
  ck.every_steps = o.checkpoint_every >= 0 ? o.checkpoint_every : s.steps_per_cycle;
  ck.restart = o.restart;
  ck.stop = &stop_requested();
  ck.diverged_directory = out / (std::string("diverged_") + tag);
  fs::create_directories(ck.file.parent_path());
  s.threads = group_threads;
  const int free_steps = cf.unsteady.free_cycles * s.steps_per_cycle;
  const long total = static_cast<long>(s.forced_cycles) * s.steps_per_cycle + free_steps;
  char label[64];
  std::snprintf(label, sizeof label, "response V* = %.4f", v_star);
  samples::progress bar(label, total);
  long step = 0;
  const int frame_every = std::max(1, s.steps_per_cycle / cf.render.frames_per_cycle);
  const long first_frame = total - static_cast<long>(cf.render.cycles) * s.steps_per_cycle;
  const flow_fields ff{cf.gamma, cf.cascade.inlet_mach};
  const auto t0 = std::chrono::steady_clock::now();
  response_run run;
  run.r = cascade::run_time_response(
      cf.cascade, s, cf.unsteady.free_cycles, steady,
      [&](const cascade::aeroelastic_cascade<>& a) {
        bar.update(++step);
        if (step < first_frame || (step - first_frame) % frame_every != 0) return;
        const auto& l = a.group().layout();
        if (frames != nullptr) {
#ifdef TDFLUTTER_HAS_RENDER
          render::cascade_frame f;
          f.tau = a.tau();
          f.cycle = static_cast<int>((a.tau() - a.release_tau()) / (a.dtau() * s.steps_per_cycle)) + 1;
          for (int k = 0; k < a.size(); ++k) {
            const auto& p = a.group().passage(k);
            render::passage_snapshot snap;
            snap.x = p.grid().x().leftCols(l.nj);
            snap.y = p.grid().y().leftCols(l.nj);
            snap.value.resize(l.ni, l.nj);
            for (int j = 0; j < l.nj; ++j)
              for (int i = 0; i < l.ni; ++i) snap.value(i, j) = ff.value(cf.render.field, p.state()(i, j));
            snap.trailing_edge_lower = l.trailing_edge_lower;
            snap.trailing_edge_upper = l.trailing_edge_upper;
            snap.alpha_deg = a.alpha(k) / degree;
            f.passages.push_back(std::move(snap));
          }
          frames->push_back(std::move(f));
#endif
        }
        // ParaView series: the last cycle, every other frame (ASCII .vts are ~0.5 MB per passage).
        const long last_cycle = total - s.steps_per_cycle;
        if (vtk_entries != nullptr && step >= last_cycle && ((step - first_frame) / frame_every) % 2 == 0) {
          const int n = static_cast<int>(vtk_entries->size()) / a.size();
          for (int k = 0; k < a.size(); ++k) {
            const auto& p = a.group().passage(k);
            const grid::curvilinear_grid g(p.grid().x().leftCols(l.nj), p.grid().y().leftCols(l.nj));
            char name[64];
            std::snprintf(name, sizeof name, "passage%d_%04d.vts", k, n);
            const auto& q = p.state();
            io::write_vts(vtk_dir / name, g,
                          {{"Cp", [&](int i, int j) { return ff.cp(q(i, j)); }},
                           {"Mach", [&](int i, int j) { return ff.local_mach(q(i, j)); }},
                           {"density", [&](int i, int j) { return q(i, j)[0]; }},
                           {"entropy", [&](int i, int j) { return ff.entropy(q(i, j)); }}});
            vtk_entries->push_back({a.tau(), k, name});
          }
        }
      },
      cf.unsteady.skip_cycles, ideal_gas{cf.gamma}, ck);
  run.seconds = seconds_since(t0);
  if (run.r.restarted_at >= 0) std::printf("      (V* = %.4f continued from its checkpoint at step %ld)\n", v_star, run.r.restarted_at);
  return run;
}

inline void write_response_csv(const fs::path& file, const cascade::time_response& r, const std::string& name) {
  io::atomic_ofstream out(file);
  out.precision(10);
  out << "# " << name << ", V* = " << r.reduced_speed << "; alpha_k in degrees from alpha0 (nose-up +), cm_k about the elastic "
      << "axis per 0.5 rho1 V1^2 c^2; forced until tau = " << r.release_tau << "\ntau,released";
  for (std::size_t k = 0; k < r.alpha.size(); ++k) out << ",alpha_" << k + 1 << "_deg,cm_" << k + 1;
  out << '\n';
  for (std::size_t n = 0; n < r.tau.size(); ++n) {
    out << r.tau[n] << ',' << (static_cast<long>(n) >= r.first_free_step ? 1 : 0);
    for (std::size_t k = 0; k < r.alpha.size(); ++k) out << ',' << r.alpha[k][n] / degree << ',' << r.moment[k][n];
    out << '\n';
  }
  out.commit();
}

/// Finished forced runs of the sweep, kept in checkpoints/sweep.csv (exact doubles, rewritten
/// atomically after each run) so that --restart does not redo them. The first line identifies
/// the case and settings; a cache of another configuration is ignored (and overwritten).
class sweep_cache {
 public:
  sweep_cache(fs::path file, const samples::case_file& cf, const cascade::forced_settings& s, bool restart)
      : file_(std::move(file)) {
    const auto& c = cf.cascade;
    char id[600];
    std::snprintf(id, sizeof id, "# %d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d %d %.17g %d %.17g %.17g %d %d %d",
                  c.grid.ni, c.grid.nj, c.inlet_mach, c.inlet_angle_deg, c.grid.stagger_deg, c.grid.gap, c.section.thickness,
                  c.section.camber, c.section.leading_edge_radius, c.section.trailing_edge_radius, s.amplitude_deg,
                  s.elastic_axis, s.steps_per_cycle, s.max_cycles, s.tolerance, static_cast<int>(c.section.kind), cf.gamma,
                  c.grid.wall_spacing, static_cast<int>(s.time_scheme), s.numerics.subiterations, c.grid.elliptic ? 1 : 0);
    identity_ = id;
    std::ifstream in(file_);
    std::string line;
    if (!restart || !in || !std::getline(in, line) || line != identity_) return;
    cascade::aero_coefficient a;
    double re = 0.0, im = 0.0;
    int periodic = 0;
    while (std::getline(in, line))
      if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%d,%d,%d", &a.sigma_deg, &a.reduced_frequency, &re, &im, &a.cycles,
                      &a.grids, &periodic) == 7) {
        a.cm = {re, im};
        a.periodic = periodic != 0;
        known_.push_back(a);
      }
    reused_ = known_.size();
  }
  [[nodiscard]] std::optional<cascade::aero_coefficient> find(double sigma, double kb) const {
    std::lock_guard lock(mutex_);
    for (const auto& a : known_)
      if (a.sigma_deg == sigma && a.reduced_frequency == kb) return a;
    return std::nullopt;
  }
  void add(const cascade::aero_coefficient& a) {
    std::lock_guard lock(mutex_);
    known_.push_back(a);
    io::atomic_ofstream out(file_);
    out << identity_ << '\n';
    char row[256];
    for (const auto& k : known_) {
      std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g,%d,%d,%d\n", k.sigma_deg, k.reduced_frequency, k.cm.real(),
                    k.cm.imag(), k.cycles, k.grids, k.periodic ? 1 : 0);
      out << row;
    }
    out.commit();
  }
  [[nodiscard]] std::size_t reused() const { return reused_; }

 private:
  fs::path file_;
  std::string identity_;
  std::vector<cascade::aero_coefficient> known_;
  std::size_t reused_ = 0;
  mutable std::mutex mutex_;
};

inline std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.8g", v);
  return b;
}

inline int run(const options& o, samples::case_file cf) {
  // Command-line overrides of case keys.
  if (o.steps_per_cycle > 0) cf.unsteady.steps_per_cycle = o.steps_per_cycle;
  if (o.free_cycles > 0) cf.unsteady.free_cycles = o.free_cycles;
  if (o.sigma_step > 0.0) cf.frequency_domain.sigma_step_deg = o.sigma_step;
  if (o.ni > 0) cf.cascade.grid.ni = o.ni;
  if (o.nj > 0) cf.cascade.grid.nj = o.nj;
  if (!o.frequency_domain) cf.frequency_domain.enabled = false;
  if (!o.search) cf.flutter.search = false;
  if (!o.render) cf.render.enabled = false;
  cf.render.cycles = std::min(cf.render.cycles, cf.unsteady.free_cycles);
  samples::detail::validate_analysis(cf);
  cf.cascade.grid.validate();  // --ni/--nj, before any output exists
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto& c = cf.cascade;
  const auto wall = std::chrono::steady_clock::now();
  const fs::path out = o.output.empty() ? fs::path(cf.steady.output_directory) / "flutter" : fs::path(o.output);
  fs::create_directories(out);
  samples::write_case_file(cf, out / "case.toml");  // the effective configuration: reruns exactly
  const paper_reference paper = paper_for(cf.base);
  std::printf("%s: M1 = %.3f, beta = %.2f deg, stagger %.2f deg, g/c = %.3f, grid %d x %d; mu = %.1f, r_alpha = %.4f, "
              "zeta = %.3f, elastic axis x'/c = %.2f; sigma = %.1f deg, %d steps per cycle, %d threads\n",
              c.name.c_str(), c.inlet_mach, c.inlet_angle_deg, c.grid.stagger_deg, c.grid.gap, c.grid.ni, c.grid.nj,
              cf.structure.mass_ratio, cf.structure.radius_of_gyration, cf.structure.damping_ratio, cf.structure.elastic_axis,
              cf.unsteady.sigma_deg, cf.unsteady.steps_per_cycle, threads);

  // 1. The steady flow.
  const cascade::forced_pitching base(c, 0.0, cf.frequency_domain.reduced_frequencies[0], cf.unsteady.amplitude_deg,
                                      cf.structure.elastic_axis, ideal_gas{cf.gamma});
  steady_convergence conv;
  const auto steady = base.steady_flow(cf.steady.max_iterations, cf.steady.orders, &conv);
  std::printf("[1/4] steady flow: %.1f orders in %ld iterations\n", conv.orders_dropped(), conv.iterations);
  const flow_fields ff{cf.gamma, c.inlet_mach};
  const auto& layout = base.passage().layout;
  std::vector<double> cp_x_lower, cp_lower, cp_x_upper, cp_upper;
  {
    io::atomic_ofstream csv(out / "steady_cp.csv");
    csv.precision(12);
    csv << "# surface Cp = (p - p1)/(0.5 rho1 V1^2) of the steady flow; s: lower/upper surface\nx,y,cp,surface\n";
    const auto& g = base.passage().grid;
    for (int i = layout.trailing_edge_lower; i <= layout.trailing_edge_upper; ++i) {
      const bool lower = i < layout.leading_edge;
      const double cp = ff.cp(steady(i, 0));
      csv << g.x()(i, 0) << ',' << g.y()(i, 0) << ',' << cp << ',' << (lower ? "lower" : "upper") << '\n';
      // Chordwise position along the staggered chord, for the plot.
      const double theta = c.grid.stagger_deg * degree;
      const double s = g.x()(i, 0) * std::cos(theta) + g.y()(i, 0) * std::sin(theta);
      (lower ? cp_x_lower : cp_x_upper).push_back(s);
      (lower ? cp_lower : cp_upper).push_back(cp);
    }
    csv.commit();
  }

  {
    const auto& g = base.passage().grid;
    const grid::curvilinear_grid cg(g.x().leftCols(layout.nj), g.y().leftCols(layout.nj));
    io::write_vts(out / "steady_flow.vts", cg,
                  {{"Cp", [&](int i, int j) { return ff.cp(steady(i, j)); }},
                   {"Mach", [&](int i, int j) { return ff.local_mach(steady(i, j)); }},
                   {"density", [&](int i, int j) { return steady(i, j)[0]; }},
                   {"entropy", [&](int i, int j) { return ff.entropy(steady(i, j)); }}});
  }

  // 2. The frequency domain.
  std::vector<cascade::aero_coefficient> sweep;
  cascade::reduced_frequency_crossing crossing;
  std::optional<cascade::reduced_frequency_crossing> time_sigma_crossing;  ///< at unsteady.sigma_deg when not critical
  double critical_sigma = cf.unsteady.sigma_deg;
  const cascade::forced_settings fs_settings = forced_settings_for(cf);
  if (cf.frequency_domain.enabled) {
    const auto t0 = std::chrono::steady_clock::now();
    struct task {
      double sigma, kb;
    };
    std::vector<task> tasks;
    for (int b = 0; b < 2; ++b)
      for (double sigma = 0.0; sigma < 360.0 - 1e-9; sigma += cf.frequency_domain.sigma_step_deg)
        tasks.push_back({sigma, cf.frequency_domain.reduced_frequencies[b]});
    sweep.resize(tasks.size());
    fs::create_directories(out / "checkpoints");
    sweep_cache cache(out / "checkpoints" / "sweep.csv", cf, fs_settings, o.restart);
    // One forced run, or its result from an interrupted earlier run; a stop request is honoured
    // between runs (the finished ones are in the cache).
    const auto coefficient = [&](double sigma, double kb) {
      if (const auto known = cache.find(sigma, kb)) return *known;
      if (stop_requested()) throw run_interrupted("stopped during the frequency-domain sweep; finished forced runs kept in " +
                                                  (out / "checkpoints" / "sweep.csv").string());
      const auto p = cascade::forced_coefficient(c, base.passage(), fs_settings, sigma, kb, steady, ideal_gas{cf.gamma});
      cache.add(p);
      return p;
    };
    samples::progress bar("frequency-domain sweep", static_cast<long>(tasks.size()));
    std::atomic<long> done{0};
    parallel_for(static_cast<int>(tasks.size()), threads, [&](int k) {
      const auto& t = tasks[static_cast<std::size_t>(k)];
      sweep[static_cast<std::size_t>(k)] = coefficient(t.sigma, t.kb);
      bar.update(++done);
    });
    bar.finish();
    if (cache.reused() > 0) std::printf("      (%zu forced runs taken from the interrupted run's checkpoints/sweep.csv)\n", cache.reused());
    const double kb0 = cf.frequency_domain.reduced_frequencies[0], kb1 = cf.frequency_domain.reduced_frequencies[1];
    const cascade::aero_coefficient* critical = nullptr;
    for (const auto& p : sweep)
      if (p.reduced_frequency == kb0 && (critical == nullptr || p.cm.imag() > critical->cm.imag())) critical = &p;
    critical_sigma = critical->sigma_deg;
    const double im_lo = critical->cm.imag();  // (sweep grows below: no pointers into it after this)
    double im_hi = 0.0;
    for (const auto& p : sweep)
      if (p.reduced_frequency == kb1 && p.sigma_deg == critical_sigma) im_hi = p.cm.imag();
    const auto im_at = [&](double sigma, double kb) {
      const auto p = coefficient(sigma, kb);
      sweep.push_back(p);
      return p.cm.imag();
    };
    // The zero of Im{c_m} at the critical σ (the paper's) and, when different, at the time
    // domain's σ (the like-for-like comparison). A crossing beyond the two k_b is bracketed
    // by raising (or lowering) k_b by 1.5× at most four times, reported as such.
    const auto crossing_at = [&](double sigma, double lo_kb, double im_low, double hi_kb, double im_high) {
      for (int widen = 0; widen < 4 && !(im_low > 0.0 && im_high < 0.0); ++widen) {
        if (im_high > 0.0) {
          lo_kb = hi_kb, im_low = im_high;
          hi_kb *= 1.5;
          im_high = im_at(sigma, hi_kb);
        } else {
          hi_kb = lo_kb, im_high = im_low;
          lo_kb /= 1.5;
          im_low = im_at(sigma, lo_kb);
        }
        std::printf("      sigma = %.1f deg: k_b widened to [%.4f, %.4f] (Im{c_m} %+.4f, %+.4f)\n", sigma, lo_kb, hi_kb, im_low,
                    im_high);
      }
      return cascade::find_crossing([&](double kb) { return im_at(sigma, kb); }, lo_kb, im_low, hi_kb, im_high);
    };
    crossing = crossing_at(critical_sigma, kb0, im_lo, kb1, im_hi);
    std::printf("[2/4] frequency domain (%d steps per cycle): critical sigma = %.1f deg, Im{c_m} = %+.4f at k_b = %.3f, "
                "%+.4f at k_b = %.3f\n", fs_settings.steps_per_cycle, critical_sigma, im_lo, kb0, im_hi, kb1);
    const auto print_crossing = [&](const cascade::reduced_frequency_crossing& x, double sigma) {
      if (x.bracketed)
        std::printf("      sigma = %.1f deg: Im{c_m} = 0 at k_b = %.4f (linear, the paper's method), %.4f (regula falsi, %d runs); "
                    "paper %.3f\n", sigma, x.linear, x.refined, x.runs, paper.kb_frequency);
      else
        std::printf("      sigma = %.1f deg: no sign change of Im{c_m} found: no crossing\n", sigma);
    };
    print_crossing(crossing, critical_sigma);
    if (std::abs(critical_sigma - cf.unsteady.sigma_deg) > 1e-9) {
      double lo_at = NAN, hi_at = NAN;
      for (const auto& p : sweep)
        if (std::abs(p.sigma_deg - cf.unsteady.sigma_deg) < 1e-9) {
          if (p.reduced_frequency == kb0) lo_at = p.cm.imag();
          if (p.reduced_frequency == kb1) hi_at = p.cm.imag();
        }
      if (std::isnan(lo_at)) lo_at = im_at(cf.unsteady.sigma_deg, kb0);
      if (std::isnan(hi_at)) hi_at = im_at(cf.unsteady.sigma_deg, kb1);
      time_sigma_crossing = crossing_at(cf.unsteady.sigma_deg, kb0, lo_at, kb1, hi_at);
      print_crossing(*time_sigma_crossing, cf.unsteady.sigma_deg);
    }
    io::atomic_ofstream csv(out / "frequency_domain.csv");
    csv << "# c_m per radian of pitch about x'/c = " << cf.structure.elastic_axis
        << " (nose-up +); Im > 0 unstable; blade k leads blade 0 by k sigma\nkb,sigma_deg,re_cm,im_cm,grids,cycles,periodic\n";
    csv.precision(17);  // exact doubles
    for (const auto& p : sweep)
      csv << p.reduced_frequency << ',' << p.sigma_deg << ',' << p.cm.real() << ',' << p.cm.imag() << ',' << p.grids << ','
          << p.cycles << ',' << p.periodic << '\n';
    csv.commit();
    std::printf("      %zu forced runs, %.1f s\n", sweep.size(), seconds_since(t0));
  }

  // 3. The time domain: the case's V* in parallel (frames and VTK from the highest one).
  const fs::path responses_dir = out / "responses", vtk_dir = out / "vtk";
  frame_list frames;
  std::vector<io::series_entry> vtk_entries;
  std::vector<double> speeds = o.reduced_speeds;
  if (speeds.empty()) speeds = {cf.flutter.reduced_speeds[0], cf.flutter.reduced_speeds[1]};
  std::sort(speeds.begin(), speeds.end());
  std::vector<response_run> runs(o.time_domain ? speeds.size() : 0);
  std::vector<analysis::response_point> points;
  std::optional<analysis::flutter_point> linear, searched;
  const auto t_time = std::chrono::steady_clock::now();
  if (o.time_domain) {
    fs::create_directories(responses_dir);
    fs::create_directories(vtk_dir);
    parallel_for(static_cast<int>(speeds.size()), threads, [&](int k) {
      const bool animated = k + 1 == static_cast<int>(speeds.size());
      runs[static_cast<std::size_t>(k)] = run_response(cf, o, out, speeds[static_cast<std::size_t>(k)], steady,
                                                       animated && cf.render.enabled ? &frames : nullptr,
                                                       animated ? &vtk_entries : nullptr,
                                                       std::max(1, threads / static_cast<int>(speeds.size())));
    });
    io::write_pvd(vtk_dir / "flow.pvd", vtk_entries);
  }
  const auto report = [&](const response_run& rr) {
    char name[64];
    std::snprintf(name, sizeof name, "response_v%.4f.csv", rr.r.reduced_speed);
    write_response_csv(responses_dir / name, rr.r, c.name);
    if (rr.r.diverged) {
      // The rule for a diverged response: it counts as unstable at this V* only if the blade's
      // pitch had grown to at least twice the forced amplitude (physical growth) and two free
      // cycles could be analysed; any other failure is numerical and stops the analysis.
      double largest = 0.0;
      for (const auto& a : rr.r.alpha)
        for (std::size_t n = static_cast<std::size_t>(rr.r.first_free_step); n < a.size(); ++n)
          largest = std::max(largest, std::abs(a[n]) / degree);
      std::printf("      V* = %.4f diverged: %s\n", rr.r.reduced_speed, rr.r.divergence.c_str());
      if (rr.r.fit.empty() || largest < 2.0 * cf.unsteady.amplitude_deg)
        throw divergence_error("the response at V* = " + std::to_string(rr.r.reduced_speed) +
                               " failed without physical growth (max |alpha| = " + std::to_string(largest) +
                               " deg): " + rr.r.divergence);
      std::printf("      counted as unstable (max |alpha| grew to %.2f deg); damping from the fit before divergence\n",
                  largest);
    }
    for (std::size_t k = 0; k < rr.r.fit.size(); ++k)
      std::printf("      V* = %.4f blade %zu: zeta = %+.4e (fit), %+.4e (log decrement); omega/omega_alpha = %.4f; "
                  "mean %+.4f deg%s (%.1f s)\n",
                  rr.r.reduced_speed, k + 1, rr.r.fit[k].damping_ratio, rr.r.log_decrement[k].damping_ratio,
                  rr.r.fit[k].frequency / rr.r.pitch_frequency, rr.r.fit[k].mean / degree,
                  k == 0 ? (rr.r.fit[k].damping_ratio > 0 ? "  converging" : "  diverging") : "", rr.seconds);
    points.push_back(rr.r.point());
  };
  int added = 0;
  const auto respond = [&](double v) {
    ++added;
    auto rr = run_response(cf, o, out, v, steady, nullptr, nullptr, threads);  // one run: threads across its passages
    report(rr);
    return rr.r.point();
  };
  if (o.time_domain) {
    std::printf("[3/4] time domain (%d forced + %d free cycles, %d steps per cycle, Delta tau = %.5f):\n",
                cf.unsteady.forced_cycles, cf.unsteady.free_cycles, cf.unsteady.steps_per_cycle, runs[0].r.dtau);
    for (const auto& rr : runs) report(rr);
    // The paper's method: linear interpolation of ζ between the two speeds that bracket ζ = 0.
    for (std::size_t k = 1; k < points.size() && !linear; ++k)
      if ((points[k - 1].damping_ratio > 0.0) != (points[k].damping_ratio > 0.0)) {
        linear = analysis::interpolate_flutter(points[k - 1], points[k]);
        std::printf("      paper's method (linear between V* = %.3f and %.3f): V*_F = %.4f, omega/omega_alpha = %.4f, "
                    "k_b = %.4f\n", points[k - 1].reduced_speed, points[k].reduced_speed, linear->reduced_speed,
                    linear->frequency_ratio, linear->reduced_frequency);
      }
    if (!linear && points.size() > 1)
      std::printf("      the V* given do not bracket zero damping (all %s)\n", points[0].damping_ratio > 0 ? "converge" : "diverge");
  }
  if (o.time_domain && cf.flutter.search && points.size() >= 2) {
    // Bracket first when the V* do not: step V* away by 25 % until the damping changes sign.
    analysis::response_point lo = points.front(), hi = points.back();
    if (linear) {
      for (std::size_t k = 1; k < points.size(); ++k)
        if ((points[k - 1].damping_ratio > 0.0) != (points[k].damping_ratio > 0.0)) {
          lo = points[k - 1];
          hi = points[k];
          break;
        }
    }
    while ((lo.damping_ratio > 0.0) == (hi.damping_ratio > 0.0) && added < cf.flutter.max_responses) {
      if (hi.damping_ratio > 0.0) {
        lo = hi;
        hi = respond(hi.reduced_speed * 1.25);
      } else {
        hi = lo;
        lo = respond(lo.reduced_speed / 1.25);
      }
    }
    if ((lo.damping_ratio > 0.0) != (hi.damping_ratio > 0.0) && added < cf.flutter.max_responses) {
      searched = analysis::search_flutter(respond, lo, hi, cf.flutter.damping_tolerance, cf.flutter.speed_tolerance,
                                          cf.flutter.max_responses - added);
      std::printf("      automatic search (%d responses in all): V*_F = %.4f, omega/omega_alpha = %.4f, k_b = %.4f\n",
                  static_cast<int>(points.size()), searched->reduced_speed, searched->frequency_ratio,
                  searched->reduced_frequency);
    } else {
      std::printf("      automatic search: no bracket within %d responses\n", cf.flutter.max_responses);
    }
  }
  const double time_domain_seconds = seconds_since(t_time);

  // 4. Summary, plots, animation. The table compares like with like: the frequency-domain
  // k_b,F at the time domain's σ.
  const cascade::reduced_frequency_crossing& compared = time_sigma_crossing ? *time_sigma_crossing : crossing;
  io::atomic_ofstream json(out / "summary.json");
  json << "{\n  \"case\": \"" << c.name << "\",\n  \"grid\": [" << c.grid.ni << ", " << c.grid.nj << "],\n  \"sigma_deg\": "
       << cf.unsteady.sigma_deg << ",\n  \"steps_per_cycle\": " << cf.unsteady.steps_per_cycle << ",\n  \"responses\": [";
  for (std::size_t k = 0; k < points.size(); ++k)
    json << (k ? ", " : "") << "{\"v_star\": " << json_number(points[k].reduced_speed)
         << ", \"damping_ratio\": " << json_number(points[k].damping_ratio)
         << ", \"frequency_ratio\": " << json_number(points[k].frequency_ratio) << "}";
  const auto flutter_json = [&](const std::optional<analysis::flutter_point>& f) {
    if (!f) return std::string("null");
    return "{\"v_star\": " + json_number(f->reduced_speed) + ", \"frequency_ratio\": " + json_number(f->frequency_ratio) +
           ", \"reduced_frequency\": " + json_number(f->reduced_frequency) + "}";
  };
  json << "],\n  \"flutter_linear\": " << flutter_json(linear) << ",\n  \"flutter_search\": " << flutter_json(searched)
       << ",\n  \"frequency_domain\": {\"critical_sigma_deg\": " << json_number(critical_sigma)
       << ", \"kb_linear\": " << json_number(crossing.bracketed ? crossing.linear : NAN)
       << ", \"kb_refined\": " << json_number(crossing.bracketed ? crossing.refined : NAN)
       << ", \"time_domain_sigma_deg\": " << json_number(cf.unsteady.sigma_deg)
       << ", \"kb_refined_at_time_domain_sigma\": " << json_number(compared.bracketed ? compared.refined : NAN)
       << "},\n  \"paper\": {\"v_star\": "
       << json_number(paper.v_flutter) << ", \"frequency_ratio\": " << json_number(paper.frequency_ratio)
       << ", \"kb_time\": " << json_number(paper.kb_time) << ", \"kb_frequency\": " << json_number(paper.kb_frequency)
       << "},\n  \"wall_seconds\": " << json_number(seconds_since(wall)) << "\n}\n";
  json.commit();

  std::ostringstream table;
  const auto cell = [](std::optional<double> v, const char* format) {
    char b[32];
    if (!v || !std::isfinite(*v)) return std::string("-");
    std::snprintf(b, sizeof b, format, *v);
    return std::string(b);
  };
  const auto field = [](const std::optional<analysis::flutter_point>& f, int which) -> std::optional<double> {
    if (!f) return std::nullopt;
    return which == 0 ? f->reduced_speed : which == 1 ? f->frequency_ratio : f->reduced_frequency;
  };
  table << "| " << c.name << " (" << c.grid.ni << " x " << c.grid.nj << ", sigma = " << cf.unsteady.sigma_deg
        << " deg) | V*_F | omega/omega_alpha | k_b,F (time) | k_b,F (frequency) |\n|---|---|---|---|---|\n";
  table << "| paper | " << cell(paper.known ? std::optional(paper.v_flutter) : std::nullopt, "%.3f") << " | "
        << cell(paper.known ? std::optional(paper.frequency_ratio) : std::nullopt, "%.3f") << " | "
        << cell(paper.known ? std::optional(paper.kb_time) : std::nullopt, "%.3f") << " | "
        << cell(paper.known ? std::optional(paper.kb_frequency) : std::nullopt, "%.3f") << " |\n";
  table << "| ours, linear (paper's method) | " << cell(field(linear, 0), "%.4f") << " | " << cell(field(linear, 1), "%.4f")
        << " | " << cell(field(linear, 2), "%.4f") << " | "
        << cell(compared.bracketed ? std::optional(compared.linear) : std::nullopt, "%.4f") << " |\n";
  table << "| ours, search / regula falsi | " << cell(field(searched, 0), "%.4f") << " | " << cell(field(searched, 1), "%.4f")
        << " | " << cell(field(searched, 2), "%.4f") << " | "
        << cell(compared.bracketed ? std::optional(compared.refined) : std::nullopt, "%.4f") << " |\n";
  {
    io::atomic_ofstream txt(out / "summary.md");
    txt << table.str();
    txt.commit();
  }
  std::printf("[4/4] flutter summary:\n%s", table.str().c_str());

#ifdef TDFLUTTER_HAS_RENDER
  if (cf.render.enabled) {
    const auto t0 = std::chrono::steady_clock::now();
    // Response plots (paper figs. 7, 10, 12): blade 1 solid, blade 2 dashed, two V*.
    for (const auto& run : runs) {
      const auto& r = run.r;
      render::plot p(c.name + ": response at V* = " + cell(r.reduced_speed, "%.3f") + ", sigma = " +
                         cell(cf.unsteady.sigma_deg, "%.0f") + " deg",
                     "tau = t a1 / c", "alpha - alpha0 (deg)");
      for (std::size_t k = 0; k < std::min<std::size_t>(2, r.alpha.size()); ++k) {
        render::series s{"blade " + std::to_string(k + 1), r.tau, {}, render::series_colour(static_cast<int>(k)),
                         k == 0 ? render::line_style::solid : render::line_style::dashed, 2};
        for (const double a : r.alpha[k]) s.y.push_back(a / degree);
        p.add(std::move(s));
      }
      p.reference_x(r.release_tau);
      p.note("forced until tau = " + cell(r.release_tau, "%.2f") + "; zeta = " + cell(r.fit[0].damping_ratio, "%+.2e") +
             " (" + (r.fit[0].damping_ratio > 0 ? "converging" : "diverging") + ")");
      p.save(out / ("response_v" + cell(r.reduced_speed, "%.3f") + ".png"));
    }
    // Damping against V*, with the flutter point(s).
    if (!points.empty()) {
      render::plot p(c.name + ": damping of the free response", "V* = V1 / (b omega_alpha)", "damping ratio zeta");
      std::vector<analysis::response_point> sorted = points;
      std::sort(sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.reduced_speed < b.reduced_speed; });
      render::series s{"responses", {}, {}, render::series_colour(0), render::line_style::solid_with_markers, 2};
      for (const auto& q : sorted) s.x.push_back(q.reduced_speed), s.y.push_back(q.damping_ratio);
      p.add(std::move(s)).reference_y(0.0);
      if (linear) p.add({"V*_F linear", {linear->reduced_speed}, {0.0}, render::series_colour(1), render::line_style::markers, 2});
      if (searched) p.add({"V*_F search", {searched->reduced_speed}, {0.0}, render::series_colour(2), render::line_style::markers, 2});
      if (paper.known) p.add({"paper V*_F", {paper.v_flutter}, {0.0}, render::series_colour(5), render::line_style::markers, 2});
      p.save(out / "damping_vs_vstar.png");
    }
    // Im{c_m} against σ at the two k_b (figs. 6, 9b, 11).
    if (!sweep.empty()) {
      render::plot p(c.name + ": Im{c_m} of forced pitching", "interblade phase angle sigma (deg)", "Im{c_m} per radian");
      for (int b = 0; b < 2; ++b) {
        const double kb = cf.frequency_domain.reduced_frequencies[b];
        render::series s{"k_b = " + cell(kb, "%.3g"), {}, {}, render::series_colour(b), render::line_style::solid_with_markers, 2};
        for (const auto& q : sweep)
          if (q.reduced_frequency == kb) s.x.push_back(q.sigma_deg), s.y.push_back(q.cm.imag());
        if (!s.x.empty() && s.x.front() == 0.0) s.x.push_back(360.0), s.y.push_back(s.y.front());  // σ = 360° is σ = 0°
        p.add(std::move(s));
      }
      p.reference_y(0.0).x_range(0.0, 360.0);
      p.save(out / "im_cm_vs_sigma.png");
    }
    {
      render::plot p(c.name + ": steady surface pressure", "distance along the chord s/c", "Cp");
      p.add({"lower surface", cp_x_lower, cp_lower, render::series_colour(0), render::line_style::solid, 2});
      p.add({"upper surface", cp_x_upper, cp_upper, render::series_colour(1), render::line_style::solid, 2});
      p.save(out / "steady_cp.png");
    }
    // The animation: contours on the deforming grids, the group replicated to blades_shown.
    if (!frames.empty()) {
      const auto [lo, hi] = robust_range(frames);
      auto ss = scene_settings_for(cf, cf.render.field, lo, hi);
      ss.title = c.name + ", V* = " + cell(speeds.back(), "%.3f") + ", sigma = " +
                 cell(cf.unsteady.sigma_deg, "%.0f") + " deg (free response)";
      render::cascade_renderer renderer(ss);
      const int frame_every = std::max(1, cf.unsteady.steps_per_cycle / cf.render.frames_per_cycle);
      render::frame_sink sink(out / "animation", "flutter", static_cast<double>(cf.unsteady.steps_per_cycle) / frame_every);
      samples::progress bar("rendering frames", static_cast<long>(frames.size()));
      for (std::size_t n = 0; n < frames.size(); ++n) {
        sink.write(renderer.render(frames[n]));
        bar.update(static_cast<long>(n + 1));
      }
      bar.finish();
      sink.close();
      std::printf("      animation: %d frames (%d x %d) in %s%s%s (%.1f s to render)\n", sink.frames(), ss.width, ss.height,
                  (out / "animation").string().c_str(), sink.video().empty() ? "" : ", video ",
                  sink.video().empty() ? "" : (sink.video().string() + " [" + sink.codec() + "]").c_str(), seconds_since(t0));
    }
  }
#else
  if (cf.render.enabled) std::printf("      (plots and animation need the render target: libopencv-dev, libosmesa6-dev)\n");
#endif
  std::printf("time domain %.1f s; total wall time %.1f s; wrote %s\n", time_domain_seconds, seconds_since(wall),
              out.string().c_str());
  return 0;
}

/// Reads o.case_file and runs; bad input → message and 2, interrupted → 130, a failed run → 1.
inline int main_with(const options& o, const char* program = "flutter") {
  return exit_status_of(program, o.case_file, [&] {
    const auto cf = samples::read_case_file(o.case_file, o.overrides);
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    return run(o, cf);
  });
}

}  // namespace samples::flutter_analysis
