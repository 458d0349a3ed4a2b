#pragma once
/// \file study_pictures.hpp  The pictures of a flutter analysis: response plots (paper figs. 7,
///                           10, 12), damping against V*, Im{c_m} against σ (figs. 6, 9b, 11),
///                           the steady surface pressure, and the animation of one response
///                           (frames recorded while it runs, by frame_recorder).

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <numbers>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tdflutter/render/cascade_scene.hpp"
#include "tdflutter/render/frame_sink.hpp"
#include "tdflutter/render/frames.hpp"
#include "tdflutter/render/plot.hpp"
#include "tdflutter/study/files.hpp"
#include "tdflutter/study/picture_settings.hpp"

namespace tdflutter::render {

/// The scene for a field whose values span [lo, hi]; a Cp colour bar is centred on zero so the
/// sign of the load reads at a glance.
[[nodiscard]] inline scene_settings scene_settings_for(const study::picture_settings& p, double gap, const std::string& field,
                                                       double lo, double hi) {
  scene_settings ss;
  ss.width = p.width;
  ss.height = p.height;
  ss.blades_shown = p.blades_shown;
  ss.gap = gap;
  ss.grid_lines = p.grid_lines;
  ss.field_label = field == "cp" ? "Cp" : field == "mach" ? "Mach" : field;
  const double half = std::max(-lo, hi);
  ss.range = field == "cp" ? value_range{-half, half} : value_range{lo, hi};
  return ss;
}

namespace detail {
inline std::string cell(double v, const char* format) {
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

/// Blade 1 solid, blade 2 dashed, one plot per response given first (the paper's two V*).
inline void response_plots(const std::filesystem::path& dir, const study::analysis_case& c, const study::time_domain_result& t,
                           std::size_t count) {
  for (std::size_t n = 0; n < count && n < t.responses.size(); ++n) {
    const auto& r = t.responses[n];
    plot p(c.cascade.name + ": response at V* = " + cell(r.reduced_speed, "%.3f") + ", sigma = " +
               cell(c.unsteady.sigma_deg, "%.0f") + " deg",
           "tau = t a1 / c", "alpha - alpha0 (deg)");
    for (std::size_t k = 0; k < std::min<std::size_t>(2, r.alpha.size()); ++k) {
      series s{"blade " + std::to_string(k + 1), r.tau, {}, series_colour(static_cast<int>(k)),
               k == 0 ? line_style::solid : line_style::dashed, 2};
      for (const double a : r.alpha[k]) s.y.push_back(a * 180.0 / std::numbers::pi);
      p.add(std::move(s));
    }
    p.reference_x(r.release_tau);
    if (!r.fit.empty())
      p.note("forced until tau = " + cell(r.release_tau, "%.2f") + "; zeta = " + cell(r.fit[0].damping_ratio, "%+.2e") + " (" +
             (r.fit[0].damping_ratio > 0 ? "converging" : "diverging") + ")");
    p.save(dir / ("response_v" + cell(r.reduced_speed, "%.3f") + ".png"));
  }
}

inline void damping_plot(const std::filesystem::path& dir, const study::analysis_case& c, const study::flutter_result& r) {
  const auto& t = *r.time;
  if (t.points.empty()) return;
  plot p(c.cascade.name + ": damping of the free response", "V* = V1 / (b omega_alpha)", "damping ratio zeta");
  auto sorted = t.points;
  std::sort(sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.reduced_speed < b.reduced_speed; });
  series s{"responses", {}, {}, series_colour(0), line_style::solid_with_markers, 2};
  for (const auto& q : sorted) s.x.push_back(q.reduced_speed), s.y.push_back(q.damping_ratio);
  p.add(std::move(s)).reference_y(0.0);
  if (t.linear) p.add({"V*_F linear", {t.linear->reduced_speed}, {0.0}, series_colour(1), line_style::markers, 2});
  if (t.searched) p.add({"V*_F search", {t.searched->reduced_speed}, {0.0}, series_colour(2), line_style::markers, 2});
  if (r.paper) p.add({"paper V*_F", {r.paper->v_flutter}, {0.0}, series_colour(5), line_style::markers, 2});
  p.save(dir / "damping_vs_vstar.png");
}

/// Im{c_m}(σ) per k_b: the influence coefficients' continuous curve (solid), the group runs'
/// points (markers), and on flat plates the linear theory's curve (dashed).
inline void im_cm_plot(const std::filesystem::path& dir, const study::analysis_case& c, const study::frequency_domain_result& f,
                       const std::optional<study::theory_result>& theory) {
  plot p(c.cascade.name + ": Im{c_m} of forced pitching", "interblade phase angle sigma (deg)", "Im{c_m} per radian");
  for (std::size_t b = 0; theory && b < theory->influence.size(); ++b) {
    const double kb = c.frequency_domain.reduced_frequencies[b];
    series s{"theory, k_b = " + cell(kb, "%.3g"), {}, {}, series_colour(static_cast<int>(b)), line_style::dashed, 1};
    for (int sigma = 0; sigma <= 360; ++sigma) s.x.push_back(sigma), s.y.push_back(theory->moment(b, sigma).imag());
    p.add(std::move(s));
  }
  const std::string euler = theory ? "Euler " : "";
  for (int b = 0; b < 2; ++b) {
    const double kb = c.frequency_domain.reduced_frequencies[static_cast<std::size_t>(b)];
    if (f.influence) {
      const auto* run = f.influence->run_at(kb);
      series s{euler + "influence, k_b = " + cell(kb, "%.3g"), {}, {}, series_colour(b), line_style::solid, 2};
      for (int sigma = 0; sigma <= 360; ++sigma) s.x.push_back(sigma), s.y.push_back(run->moment(sigma).imag());
      p.add(std::move(s));
    }
    series s{euler + (f.influence ? "groups, k_b = " : "k_b = ") + cell(kb, "%.3g"), {}, {}, series_colour(b),
             f.influence ? line_style::markers : line_style::solid_with_markers, 2};
    for (std::size_t n = 0; n < f.coefficients.size(); ++n) {
      const auto& q = f.coefficients[n];
      if (q.reduced_frequency == kb) s.x.push_back(q.sigma_deg), s.y.push_back(q.cm.imag());
    }
    if (!s.x.empty() && s.x.front() == 0.0) s.x.push_back(360.0), s.y.push_back(s.y.front());  // σ = 360° is σ = 0°
    if (!s.x.empty()) p.add(std::move(s));
  }
  p.reference_y(0.0).x_range(0.0, 360.0);
  p.save(dir / "im_cm_vs_sigma.png");
}

/// The stability boundary k_b,F(σ) of the influence coefficients (flutter-prone below it), the
/// row's worst σ, and the group runs' and the theory's crossings where they were computed.
inline void boundary_plot(const std::filesystem::path& dir, const study::analysis_case& c, const study::frequency_domain_result& f,
                          const std::optional<study::theory_result>& theory) {
  const auto& s = *f.influence;
  plot p(c.cascade.name + ": stability boundary (flutter-prone where k_b < k_b,F)", "interblade phase angle sigma (deg)",
         "k_b,F where Im{c_m} = 0");
  series b{"influence coefficients", {}, {}, series_colour(0), line_style::solid, 2};
  for (std::size_t n = 0; n < s.boundary_kb.size(); ++n)
    if (std::isfinite(s.boundary_kb[n])) b.x.push_back(static_cast<double>(n) * s.sigma_step_deg), b.y.push_back(s.boundary_kb[n]);
  if (b.x.empty()) return;  // no σ flutters within the runs' k_b
  p.add(std::move(b));
  p.add({"worst sigma", {s.worst_sigma_deg}, {s.worst_kb}, series_colour(1), line_style::markers, 2});
  if (f.group_crossing_at_case_sigma && f.group_crossing_at_case_sigma->bracketed)
    p.add({"groups (regula falsi)", {c.unsteady.sigma_deg}, {f.group_crossing_at_case_sigma->refined}, series_colour(2),
           line_style::markers, 2});
  if (theory)
    p.add({"theory", {c.unsteady.sigma_deg, theory->row.sigma_rad * 180.0 / std::numbers::pi},
           {theory->kb_at_case_sigma, theory->row.reduced_frequency}, series_colour(3), line_style::markers, 2});
  p.x_range(0.0, 360.0);
  p.save(dir / "kb_flutter_vs_sigma.png");
}

inline void steady_cp_plot(const std::filesystem::path& dir, const study::analysis_case& c, const study::steady_result& s) {
  const auto cp = study::steady_surface_pressure(s);
  std::vector<double> xl, yl, xu, yu;
  for (std::size_t k = 0; k < cp.cp.size(); ++k) (cp.lower[k] ? xl : xu).push_back(cp.chordwise[k]), (cp.lower[k] ? yl : yu).push_back(cp.cp[k]);
  plot p(c.cascade.name + ": steady surface pressure", "distance along the chord s/c", "Cp");
  p.add({"lower surface", xl, yl, series_colour(0), line_style::solid, 2});
  p.add({"upper surface", xu, yu, series_colour(1), line_style::solid, 2});
  p.save(dir / "steady_cp.png");
}
}  // namespace detail

/// The plots of a whole analysis into `dir`; `given_responses`: how many responses were the
/// requested V* (they get a response plot each; the search's do not).
inline void write_analysis_plots(const std::filesystem::path& dir, const study::analysis_case& c, const study::flutter_result& r,
                                 std::size_t given_responses) {
  if (r.time) detail::response_plots(dir, c, *r.time, given_responses);
  if (r.time) detail::damping_plot(dir, c, r);
  if (r.frequency) detail::im_cm_plot(dir, c, *r.frequency, r.theory);
  if (r.frequency && r.frequency->influence) detail::boundary_plot(dir, c, *r.frequency, r.theory);
  detail::steady_cp_plot(dir, c, r.steady);
}

namespace detail {
/// What render_frames wrote.
struct written_frames {
  int frames = 0, width = 0, height = 0;
  std::filesystem::path video;
  std::string codec;
};

/// The frames, coloured by `field` over their robust range, as `out`/frame_NNNN.png and a video
/// `stem`.mp4 (or .avi) at `fps`. Rendering is one OSMesa context per worker thread (a frame
/// costs ~20 ms to render and ~9 ms to write as PNG, 1280 × 720, and neither depends on another
/// frame), each worker rendering and writing every `workers`-th frame; the calling thread hands
/// them to the video in order, at most two frames per worker ahead of it. The frames are those
/// of one thread, pixel for pixel.
inline written_frames render_frames(const std::filesystem::path& out, const std::string& stem, double fps,
                                    const std::vector<cascade_frame>& frames, const study::picture_settings& p, double gap,
                                    const std::string& field, const std::string& title) {
  const auto [lo, hi] = robust_range(frames);
  auto ss = scene_settings_for(p, gap, field, lo, hi);
  ss.title = title;
  frame_sink sink(out, stem, fps);
  const int n = static_cast<int>(frames.size());
  const int workers = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, std::min(4, std::max(n, 1)));
  const int ahead = 2 * workers;
  std::vector<cv::Mat> slot(static_cast<std::size_t>(ahead));
  std::vector<int> holds(static_cast<std::size_t>(ahead), -1);  // the frame in each slot
  int next_video = 0;
  bool failed = false;
  std::exception_ptr failure;
  std::mutex m;
  std::condition_variable changed;
  const auto fail = [&] {  // from a catch block: keep the first exception, wake everybody
    std::lock_guard lock(m);
    if (!failure) failure = std::current_exception();
    failed = true;
    changed.notify_all();
  };
  const auto work = [&](int first) {
    try {
      std::unique_ptr<cascade_renderer> renderer;
      {
        std::lock_guard lock(m);  // Mesa's context creation, one at a time
        renderer = std::make_unique<cascade_renderer>(ss);
      }
      for (int k = first; k < n; k += workers) {
        {
          std::unique_lock lock(m);
          changed.wait(lock, [&] { return failed || k < next_video + ahead; });
          if (failed) return;
        }
        cv::Mat frame = renderer->render(frames[static_cast<std::size_t>(k)]);
        if (sink.writes_png()) sink.write_png(frame, k);
        std::lock_guard lock(m);
        slot[static_cast<std::size_t>(k % ahead)] = std::move(frame);
        holds[static_cast<std::size_t>(k % ahead)] = k;
        changed.notify_all();
      }
    } catch (...) {
      fail();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < workers; ++t) pool.emplace_back(work, t);
  for (int k = 0; k < n; ++k) {
    cv::Mat frame;
    {
      std::unique_lock lock(m);
      changed.wait(lock, [&] { return failed || holds[static_cast<std::size_t>(k % ahead)] == k; });
      if (failed) break;
      frame = std::move(slot[static_cast<std::size_t>(k % ahead)]);
      holds[static_cast<std::size_t>(k % ahead)] = -1;
    }
    try {
      sink.write_video(frame);
    } catch (...) {
      fail();
      break;
    }
    std::lock_guard lock(m);
    ++next_video;
    changed.notify_all();
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  sink.close();
  return {sink.frames(), ss.width, ss.height, sink.video(), sink.codec()};
}
}  // namespace detail

/// The frames as PNGs and a video in dir/animation; returns a report line. `title` replaces the
/// default (case, V*, σ).
inline std::string write_animation(const std::filesystem::path& dir, const study::analysis_case& c,
                                   const study::picture_settings& p, const std::vector<cascade_frame>& frames, double v_star,
                                   const std::string& title = {}) {
  if (frames.empty()) return {};
  const std::string name = title.empty() ? c.cascade.name + ", V* = " + detail::cell(v_star, "%.3f") + ", sigma = " +
                                               detail::cell(c.unsteady.sigma_deg, "%.0f") + " deg (free response)"
                                         : title;
  const int frame_every = std::max(1, c.unsteady.steps_per_cycle / p.frames_per_cycle);
  const auto w = detail::render_frames(dir / "animation", "flutter", static_cast<double>(c.unsteady.steps_per_cycle) / frame_every,
                                       frames, p, c.cascade.grid.gap, p.field, name);
  char line[512];
  std::snprintf(line, sizeof line, "      animation: %d frames (%d x %d) in %s%s%s", w.frames, w.width, w.height,
                (dir / "animation").string().c_str(), w.video.empty() ? "" : ", video ",
                w.video.empty() ? "" : (w.video.string() + " [" + w.codec + "]").c_str());
  return line;
}

inline std::string write_animation(const std::filesystem::path& dir, const study::analysis_case& c,
                                   const study::picture_settings& p, const frame_recorder& frames, const std::string& title = {}) {
  return write_animation(dir, c, p, frames.frames(), frames.v_star(), title);
}

/// Any frames (e.g. a saved ParaView series read back) as `out`/frame_NNNN.png and a video
/// `stem`.mp4 at 12 frames a second, coloured by `field` over its robust range; returns a report line.
inline std::string write_frames(const std::filesystem::path& out, const std::string& stem, const std::vector<cascade_frame>& frames,
                                const study::picture_settings& p, double gap, const std::string& field, const std::string& title) {
  const auto w = detail::render_frames(out, stem, 12.0, frames, p, gap, field, title);
  return std::to_string(w.frames) + " frames into " + out.string() + (w.video.empty() ? std::string() : ", video " + w.video.string());
}

}  // namespace tdflutter::render
