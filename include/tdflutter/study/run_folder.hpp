#pragma once
/// \file run_folder.hpp  An observer that keeps a run's files in one folder while the stages
///                       run: checkpoints, the response histories as each response ends, the
///                       ParaView series of one response's last cycle, a diverged response's
///                       last good state. Stop requests come from a flag (a signal handler's).
///
///   <folder>/checkpoints/sweep.csv             finished forced runs (exact doubles, with the case's identity)
///   <folder>/checkpoints/influence.csv         finished influence runs (likewise)
///   <folder>/checkpoints/response_v*.ckpt      each response's checkpoint (io/checkpoint.hpp)
///   <folder>/responses/response_v*.csv         α and c_m of every blade at every step
///   <folder>/vtk/flow.pvd, passage*_*.vts      the recorded response's last cycle
///   <folder>/diverged_v*/last_good_passage*.vts

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/study/files.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/io/time_series.hpp"
#include "tdflutter/study/events.hpp"
#include "tdflutter/study/influence_sweep.hpp"

namespace tdflutter::study {

/// Finished runs kept in a CSV (exact doubles, rewritten atomically after each run) so that a
/// restart does not redo them. The first line identifies the case and settings; a file of
/// another configuration is ignored (and overwritten). `Rows` reads and writes the records:
/// `static void read(std::istream&, std::vector<Record>&)`, `static void write(std::ostream&,
/// const std::vector<Record>&)`.
template <class Record, class Rows>
class run_checkpoint {
 public:
  run_checkpoint(std::filesystem::path file, std::string identity, bool restart)
      : file_(std::move(file)), identity_(std::move(identity)) {
    std::ifstream in(file_);
    std::string line;
    if (!restart || !in || !std::getline(in, line) || line != identity_) return;
    Rows::read(in, known_);
    reused_ = known_.size();
  }
  template <class Matches>
  [[nodiscard]] std::optional<Record> find(Matches&& matches) const {
    std::lock_guard lock(mutex_);
    for (const auto& r : known_)
      if (matches(r)) return r;
    return std::nullopt;
  }
  void add(const Record& r) {
    std::lock_guard lock(mutex_);
    known_.push_back(r);
    io::atomic_ofstream out(file_);
    out << identity_ << '\n';
    Rows::write(out, known_);
    out.commit();
  }
  [[nodiscard]] std::size_t reused() const { return reused_; }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::string identity_;
  std::vector<Record> known_;
  std::size_t reused_ = 0;
  mutable std::mutex mutex_;
};

/// Everything a forced run's result depends on (and the row format: "cl" since c_l is kept
/// too, so an older file is not misread).
[[nodiscard]] TDFLUTTER_INLINE std::string forced_run_identity(const analysis_case& c)
#if TDFLUTTER_DEFINITIONS
{
  const auto& k = c.cascade;
  const auto s = c.forced();
  char id[640];
  std::snprintf(id, sizeof id, "# %d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d %d %.17g %d %.17g %.17g %d %d %d",
                k.grid.ni, k.grid.nj, k.inlet_mach, k.inlet_angle_deg, k.grid.stagger_deg, k.grid.gap, k.section.thickness,
                k.section.camber, k.section.leading_edge_radius, k.section.trailing_edge_radius, s.amplitude_deg,
                s.elastic_axis, s.steps_per_cycle, s.max_cycles, s.tolerance, static_cast<int>(k.section.kind), c.gamma,
                k.grid.wall_spacing_used(), static_cast<int>(c.frequency_domain.time_scheme), s.numerics.subiterations,
                k.grid.elliptic ? 1 : 0);
  // A coordinates section is told apart by its points (kept out of the built-in sections'
  // identity, so their cached runs stay valid).
  std::string section;
  if (k.section.kind == grid::airfoil_section::shape::coordinates)
    section = " section " + std::to_string(k.section.points->fingerprint);
  if (k.grid.curvature_clustering > 0.0) section += " curvature " + std::to_string(k.grid.curvature_clustering);
  if (k.wall != bc::wall_closure::zeroth_order) section += " wall " + std::to_string(static_cast<int>(k.wall));
  return std::string(id) + section + " cl";
}
#else
;
#endif

/// A group run per row: σ, k_b, c_m, c_l, cycles, grids, periodic.
struct group_rows {
  static void read(std::istream& in, std::vector<cascade::aero_coefficient>& known) {
    std::string line;
    cascade::aero_coefficient a;
    double re = 0.0, im = 0.0, re_l = 0.0, im_l = 0.0;
    int periodic = 0;
    while (std::getline(in, line))
      if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%d,%d,%d", &a.sigma_deg, &a.reduced_frequency, &re, &im, &re_l,
                      &im_l, &a.cycles, &a.grids, &periodic) == 9) {
        a.cm = {re, im};
        a.cl = {re_l, im_l};
        a.periodic = periodic != 0;
        known.push_back(a);
      }
  }
  static void write(std::ostream& out, const std::vector<cascade::aero_coefficient>& known) {
    char row[256];
    for (const auto& k : known) {
      std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%d\n", k.sigma_deg, k.reduced_frequency,
                    k.cm.real(), k.cm.imag(), k.cl.real(), k.cl.imag(), k.cycles, k.grids, k.periodic ? 1 : 0);
      out << row;
    }
  }
};

/// An influence run per group of rows, one per C_k (files.hpp, write_influence_rows). A run cut
/// short (fewer rows than its passages) is dropped.
struct influence_rows {
  static void read(std::istream& in, std::vector<cascade::influence_coefficients>& known) {
    std::string line;
    double kb = 0.0, rm = 0.0, im = 0.0, rl = 0.0, il = 0.0;
    int k = 0, passages = 0, cycles = 0, periodic = 0;
    while (std::getline(in, line)) {
      if (std::sscanf(line.c_str(), "%lf,%d,%lf,%lf,%lf,%lf,%d,%d,%d", &kb, &k, &rm, &im, &rl, &il, &passages, &cycles,
                      &periodic) != 9)
        continue;
      if (known.empty() || known.back().reduced_frequency != kb) known.push_back({kb, {}, passages, cycles, periodic != 0});
      known.back().terms.push_back({k, {rm, im}, {rl, il}});
    }
    std::erase_if(known, [](const auto& r) { return static_cast<int>(r.terms.size()) != r.passages; });
  }
  static void write(std::ostream& out, const std::vector<cascade::influence_coefficients>& known) {
    write_influence_rows(out, known);
  }
};

using sweep_checkpoint = run_checkpoint<cascade::aero_coefficient, group_rows>;
using influence_checkpoint = run_checkpoint<cascade::influence_coefficients, influence_rows>;

/// The influence runs' identity: the forced runs' and the window (a run of another window is
/// not reused; none where no window closes — the sweep says so when, if, it runs).
[[nodiscard]] TDFLUTTER_INLINE std::string influence_run_identity(const analysis_case& c)
#if TDFLUTTER_DEFINITIONS
{
  std::string id = forced_run_identity(c);
  if (c.frequency_domain.method == frequency_domain_method::groups) return id;
  try {
    const auto w = influence_window_of(c);
    return id + " window " + std::to_string(w.below) + " " + std::to_string(w.above);
  } catch (const invalid_input&) {
    return id;
  }
}
#else
;
#endif

/// What a run folder records.
struct run_folder_options {
  bool restart = false;            ///< reuse finished forced runs and continue responses from checkpoints
  long checkpoint_every = -1;      ///< steps between response checkpoints (−1: one per forced cycle; 0: only on stop)
  double recorded_v_star = NAN;    ///< the response whose last cycle goes to vtk/ (NaN: none)
  int frames_per_cycle = 25;       ///< of the recorded response; VTK keeps every other frame of the last cycle
  int recorded_cycles = 4;         ///< cycles at the end counted for the frame spacing
  const std::atomic<bool>* stop = nullptr;  ///< a stop request (SIGINT/SIGTERM handler)
};

class run_folder : public observer_base {
 public:
  run_folder(std::filesystem::path folder, const analysis_case& c, run_folder_options o)
      : folder_(std::move(folder)), case_(c), options_(o),
        sweep_(folder_ / "checkpoints" / "sweep.csv", forced_run_identity(c), o.restart),
        influence_(folder_ / "checkpoints" / "influence.csv", influence_run_identity(c), o.restart) {
    std::filesystem::create_directories(folder_ / "checkpoints");
    std::filesystem::create_directories(folder_ / "responses");
  }

  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
  [[nodiscard]] const sweep_checkpoint& sweep() const { return sweep_; }
  [[nodiscard]] const influence_checkpoint& influence() const { return influence_; }

  [[nodiscard]] bool stop_requested() const override { return options_.stop != nullptr && options_.stop->load(); }
  std::optional<cascade::aero_coefficient> recall(double sigma, double kb) override {
    return sweep_.find([&](const auto& a) { return a.sigma_deg == sigma && a.reduced_frequency == kb; });
  }
  void on(const forced_run_done& e) override { sweep_.add(e.coefficient); }
  std::optional<cascade::influence_coefficients> recall_influence(double kb) override {
    return influence_.find([&](const auto& r) { return r.reduced_frequency == kb; });
  }
  void on(const influence_run_done& e) override { influence_.add(e.coefficients); }

  cascade::response_checkpointing response_checkpoint(double v_star) override {
    cascade::response_checkpointing ck;
    char tag[32];
    std::snprintf(tag, sizeof tag, "v%.4f", v_star);
    ck.file = folder_ / "checkpoints" / (std::string("response_") + tag + ".ckpt");
    ck.every_steps = options_.checkpoint_every >= 0 ? options_.checkpoint_every : case_.unsteady.steps_per_cycle;
    ck.restart = options_.restart;
    return ck;
  }

  void on(const response_frame& e) override {
    if (e.v_star != options_.recorded_v_star) return;
    const long frame_every = std::max(1, e.steps_per_cycle / options_.frames_per_cycle);
    const long first_frame = e.total - static_cast<long>(std::min(options_.recorded_cycles, case_.unsteady.free_cycles)) *
                                           e.steps_per_cycle;
    const long last_cycle = e.total - e.steps_per_cycle;
    if (e.step < first_frame || (e.step - first_frame) % frame_every != 0) return;
    if (e.step < last_cycle || ((e.step - first_frame) / frame_every) % 2 != 0) return;
    // ParaView series: the last cycle, every other frame (ASCII .vts are ~0.5 MB per passage).
    std::lock_guard lock(mutex_);
    const auto dir = folder_ / "vtk";
    std::filesystem::create_directories(dir);
    const int n = static_cast<int>(series_.size()) / static_cast<int>(e.passages.size());
    const analysis::flow_fields ff{case_.gamma, case_.cascade.inlet_mach};
    for (std::size_t k = 0; k < e.passages.size(); ++k) {
      const auto& p = e.passages[k];
      char name[64];
      std::snprintf(name, sizeof name, "passage%zu_%04d.vts", k, n);
      write_flow_vts(dir / name, p.x, p.y, p.state, e.layout.nj, ff);
      series_.push_back({e.tau, static_cast<int>(k), name});
    }
  }

  void on(const response_done& e) override {
    const auto& r = e.response;
    write_response_csv(folder_ / "responses" / response_file_name(r.reduced_speed), r, case_.cascade.name);
    if (r.diverged) {
      char tag[32];
      std::snprintf(tag, sizeof tag, "diverged_v%.4f", r.reduced_speed);
      const std::string where = write_last_good_state(folder_ / tag, r);
      std::lock_guard lock(mutex_);
      divergences_.push_back(where);
    }
    if (r.reduced_speed == options_.recorded_v_star) {
      std::lock_guard lock(mutex_);
      io::write_pvd(folder_ / "vtk" / "flow.pvd", series_);
    }
  }

 private:
  std::filesystem::path folder_;
  analysis_case case_;
  run_folder_options options_;
  sweep_checkpoint sweep_;
  influence_checkpoint influence_;
  std::mutex mutex_;
  std::vector<io::series_entry> series_;
  std::vector<std::string> divergences_;
};

}  // namespace tdflutter::study
