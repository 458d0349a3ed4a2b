#pragma once
/// \file time_domain.hpp  Stage 3: aeroelastic responses after forced cycles at the case's σ
///                        (paper figs. 7, 10, 12), their damping, the paper's linear flutter
///                        interpolation, and an automatic search for V*_F.

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/cascade/time_response.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "tdflutter/analysis/flutter.hpp"
#include "tdflutter/core/config.hpp"
#include "tdflutter/study/parallel.hpp"
#include "tdflutter/study/report.hpp"
#include "tdflutter/study/settings.hpp"
#include "tdflutter/study/steady.hpp"

namespace tdflutter::study {

struct time_domain_result {
  std::vector<cascade::time_response> responses;  ///< in the order run: the given V* (ascending), then the search's
  std::vector<double> seconds;                    ///< per response
  std::vector<analysis::response_point> points;   ///< blade 0's (V*, ζ, ω/ω_α) of each response
  std::optional<analysis::flutter_point> linear;  ///< the paper's method, between the first bracketing pair
  std::optional<analysis::flutter_point> searched;
  double total_seconds = 0.0;
};

namespace detail {
/// What a stage's observer sees of a coupled cascade after every step: progress (`label`) and a
/// response_frame of every passage (its grid, flow and blade pose), through plain events.
template <class Cascade, class Observer>
struct response_events {
  Observer& o;
  double v_star;
  const char* label;
  std::vector<passage_view> views;

  response_events(Observer& observer, const Cascade& a, double v, const char* what) : o(observer), v_star(v), label(what) {
    for (int k = 0; k < a.group().size(); ++k) {  // this process's passages
      const auto& p = a.group().passage(k);
      views.push_back({p.grid().x(), p.grid().y(), p.state(), a.pose(a.first_passage() + k)});
    }
  }
  [[nodiscard]] bool stop_requested() const { return o.stop_requested(); }
  void on(const cascade::response_step<Cascade>& e) {
    const auto& a = e.cascade;
    notify(o, progress{label, e.step, e.total});
    for (std::size_t k = 0; k < views.size(); ++k) views[k].pose = a.pose(a.first_passage() + static_cast<int>(k));
    notify(o, response_frame{v_star, e.step, e.total, a.tau(), a.release_tau(), a.dtau(), a.settings().steps_per_cycle,
                             a.group().layout(), views});
  }
};

/// One response of the structure `section` (its V* in settings) on every blade.
template <class Model, class Structure, class Observer>
cascade::time_response response_of(const analysis_case& c, const steady_result& steady, const cascade::aeroelastic_settings& s,
                                   Structure section, Observer& observer) {
  const double v_star = s.section.reduced_speed;
  using cascade_type = cascade::aeroelastic_cascade<Structure, structure::newmark<>, Model>;
  cascade_type a(steady.flow, s, std::move(section));
  a.initialize(steady.steady.state);
  const long total = static_cast<long>(s.forced_cycles + c.unsteady.free_cycles) * s.steps_per_cycle;
  notify(observer, response_started{v_star, total});
  return cascade::run_time_response(a, c.unsteady.free_cycles, response_events<cascade_type, Observer>(observer, a, v_star, "response"),
                                    c.unsteady.skip_cycles, response_checkpoint(observer, v_star));
}
}  // namespace detail

/// One response at V* from the steady flow, with the flow model `Model` and the case's structure
/// (structure.model: the paper's pitch section, or pitch and plunge); the observer sees
/// response_started, response_frame after every step, response_done, and may checkpoint it.
template <class Model, class Observer = null_observer>
cascade::time_response response(const analysis_case& c, const steady_result& steady, double v_star, int group_threads,
                                Observer&& observer = {}) {
  auto s = c.response(v_star);
  s.threads = group_threads;
  s.section.mach = c.cascade.inlet_mach;
  if (c.structure.model == structure_model::pitch_plunge)
    return detail::response_of<Model>(c, steady, s, c.pitch_plunge(v_star), observer);
  return detail::response_of<Model>(c, steady, s, structure::pitch_section(s.section), observer);
}

namespace detail {
/// The report of one response, and the rule for a diverged one: it counts as unstable at this V*
/// only if the blade's pitch (or, with plunge, its plunge) had grown to at least twice the forced
/// amplitude (physical growth) and two free cycles could be analysed; any other failure is
/// numerical and stops the analysis.
template <class Observer>
void report_response(Observer& o, const analysis_case& c, const cascade::time_response& r, double seconds) {
  constexpr double degree = std::numbers::pi / 180.0;
  if (r.diverged) {
    double largest = 0.0, largest_plunge = 0.0;
    const auto free = static_cast<std::size_t>(r.first_free_step);
    for (const auto& a : r.alpha)
      for (std::size_t n = free; n < a.size(); ++n) largest = std::max(largest, std::abs(a[n]) / degree);
    for (const auto& h : r.plunge)
      for (std::size_t n = free; n < h.size(); ++n) largest_plunge = std::max(largest_plunge, std::abs(h[n]));
    const bool grew = (c.unsteady.amplitude_deg > 0.0 && largest >= 2.0 * c.unsteady.amplitude_deg) ||
                      (c.unsteady.plunge_amplitude > 0.0 && largest_plunge >= 2.0 * c.unsteady.plunge_amplitude);
    report(o, "      V* = %.4f diverged: %s", r.reduced_speed, r.divergence.c_str());
    if (r.fit.empty() || !grew)
      throw divergence_error("the response at V* = " + std::to_string(r.reduced_speed) +
                             " failed without physical growth (max |alpha| = " + std::to_string(largest) +
                             " deg): " + r.divergence);
    report(o, "      counted as unstable (max |alpha| grew to %.2f deg); damping from the fit before divergence", largest);
  }
  for (const auto& m : r.modes)
    report(o, "      V* = %.4f coupled mode (alpha, h/b): zeta = %+.4e, omega/omega_alpha = %.4f, |h/b|/|alpha| = %.3f%s",
           r.reduced_speed, m.damping_ratio, m.frequency / r.pitch_frequency,
           m.amplitude.size() > 1 && std::abs(m.amplitude[0]) > 0.0 ? std::abs(m.amplitude[1]) / std::abs(m.amplitude[0]) : 0.0,
           m.damping_ratio > 0 ? "  converging" : "  diverging");
  for (std::size_t k = 0; k < r.fit.size(); ++k)
    report(o, "      V* = %.4f blade %zu: zeta = %+.4e (fit), %+.4e (log decrement); omega/omega_alpha = %.4f; mean %+.4f deg",
           r.reduced_speed, k + 1, r.fit[k].damping_ratio, r.log_decrement[k].damping_ratio,
           r.fit[k].frequency / r.pitch_frequency, r.fit[k].mean / degree);
  if (!r.fit.empty())
    report(o, "      V* = %.4f tuned wave (sigma = %g deg): zeta = %+.4e (fit), %+.4e (log decrement); omega/omega_alpha = "
           "%.4f%s (%.1f s)", r.reduced_speed, c.unsteady.sigma_deg, r.wave_fit.damping_ratio, r.wave_log_decrement.damping_ratio,
           r.wave_fit.frequency / r.pitch_frequency, r.wave_fit.damping_ratio > 0 ? "  converging" : "  diverging", seconds);
}

/// Whether analysis::flutter_search's first response is the prediction whatever the given
/// responses show: two given V* with the prediction strictly between them (inside their bracket,
/// or the first try when they do not bracket). Only a neutral given response, which ends the
/// search at once, leaves it unused.
TDFLUTTER_INLINE bool prediction_runs_first(const analysis_case& c, const std::vector<double>& sorted_speeds,
                                            double predicted_v_star)
#if TDFLUTTER_DEFINITIONS
{
  return c.flutter.search && c.flutter.max_responses > 0 && sorted_speeds.size() == 2 && std::isfinite(predicted_v_star) &&
         predicted_v_star > sorted_speeds[0] && predicted_v_star < sorted_speeds[1];
}
#else
;
#endif

/// A response run ahead of the search that will ask for it, and its wall time.
struct timed_response {
  cascade::time_response response;
  double seconds = 0.0;
};

/// The responses at the given `speeds` side by side into r; returns the search's first one, run
/// beside them where it is sure to be asked for (prediction_runs_first): on two cores three
/// one-thread runs take less wall time than two, then one on both cores, whose two passages wait
/// for each other at every step.
template <class Model, class Observer>
std::optional<timed_response> given_responses(const analysis_case& c, const steady_result& steady, Observer& observer,
                                              const std::vector<double>& speeds, double predicted_v_star, time_domain_result& r) {
  const int threads = c.thread_count();
  const auto n = speeds.size();
  r.responses.resize(n);
  r.seconds.resize(n);
  const bool ahead = threads >= 2 && prediction_runs_first(c, speeds, predicted_v_star);
  const int runs = static_cast<int>(n) + (ahead ? 1 : 0);
  std::optional<timed_response> predicted;
  parallel_for(runs, ahead ? runs : threads, [&](int k) {
    const stopwatch run;
    const int group_threads = std::max(1, threads / runs);
    if (k == static_cast<int>(n)) {
      auto response_at_prediction = response<Model>(c, steady, predicted_v_star, group_threads, observer);
      predicted = timed_response{std::move(response_at_prediction), run.seconds()};
      return;
    }
    const auto b = static_cast<std::size_t>(k);
    r.responses[b] = response<Model>(c, steady, speeds[b], group_threads, observer);
    r.seconds[b] = run.seconds();
    notify(observer, response_done{r.responses[b], r.seconds[b]});
  });
  return predicted;
}

/// The paper's method: linear interpolation of ζ between the first two speeds of r.points that
/// bracket ζ = 0, into r.linear; the upper one's index (0: none bracket).
template <class Observer>
std::size_t paper_interpolation(Observer& observer, time_domain_result& r) {
  const auto& points = r.points;
  std::size_t bracket = 0;
  for (std::size_t k = 1; k < points.size() && !r.linear; ++k)
    if ((points[k - 1].damping_ratio > 0.0) != (points[k].damping_ratio > 0.0)) {
      r.linear = analysis::interpolate_flutter(points[k - 1], points[k]);
      bracket = k;
      report(observer, "      paper's method (linear between V* = %.3f and %.3f): V*_F = %.4f, omega/omega_alpha = %.4f, "
             "k_b = %.4f", points[k - 1].reduced_speed, points[k].reduced_speed, r.linear->reduced_speed,
             r.linear->frequency_ratio, r.linear->reduced_frequency);
    }
  if (!r.linear && points.size() > 1)
    report(observer, "      the V* given do not bracket zero damping (all %s)", points[0].damping_ratio > 0 ? "converge" : "diverge");
  return bracket;
}
}  // namespace detail

/// Responses at `speeds` (default: flutter.reduced_speeds) in parallel, then, with
/// flutter.search, at most flutter.max_responses more by analysis::flutter_search, which takes
/// `predicted_v_star` (the frequency domain's k_b,F at the case's σ as V* = 1/(k_b,F ω/ω_α)) as
/// its first response where it helps: bracketing from it, regula falsi, a response with
/// |ζ| ≤ flutter.damping_tolerance as the flutter point. Each given
/// response runs on max(1, threads / number of runs) threads across its passages, the search's
/// on all; where the search is sure to start from the prediction (detail::prediction_runs_first)
/// and threads ≥ 2, that response runs beside the given ones, one more run at once. The results
/// are those of one run after the other, bit for bit.
template <class Model, class Observer = null_observer>
time_domain_result time_domain(const analysis_case& c, const steady_result& steady, Observer&& observer = {},
                               std::vector<double> speeds = {}, double predicted_v_star = NAN) {
  static_assert(run_observer<std::remove_cvref_t<Observer>>, "time_domain: Observer must model tdflutter::run_observer");
  const stopwatch clock;
  notify(observer, stage_started{"time_domain"});
  if (speeds.empty()) speeds = {c.flutter.reduced_speeds[0], c.flutter.reduced_speeds[1]};
  std::sort(speeds.begin(), speeds.end());
  const int threads = c.thread_count();
  time_domain_result r;
  const auto n = speeds.size();
  auto predicted = detail::given_responses<Model>(c, steady, observer, speeds, predicted_v_star, r);
  report(observer, "[3/4] time domain (%d forced + %d free cycles, %d steps per cycle, Delta tau = %.5f):",
         c.unsteady.forced_cycles, c.unsteady.free_cycles, c.unsteady.steps_per_cycle, r.responses[0].dtau);
  for (std::size_t k = 0; k < n; ++k) {
    detail::report_response(observer, c, r.responses[k], r.seconds[k]);
    r.points.push_back(r.responses[k].point());
  }
  detail::paper_interpolation(observer, r);
  auto& points = r.points;
  if (c.flutter.search && points.size() >= 2) {
    const auto respond = [&](double v) {
      // flutter_search asks for the prediction itself first, so the log can say where it starts.
      if (v == predicted_v_star) report(observer, "      search starts from the frequency domain's prediction V* = %.4f", v);
      if (predicted && v == predicted_v_star) {  // run beside the given ones
        r.responses.push_back(std::move(predicted->response));
        r.seconds.push_back(predicted->seconds);
        predicted.reset();
      } else {
        const stopwatch run;
        r.responses.push_back(response<Model>(c, steady, v, threads, observer));  // one run: threads across its passages
        r.seconds.push_back(run.seconds());
      }
      notify(observer, response_done{r.responses.back(), r.seconds.back()});
      detail::report_response(observer, c, r.responses.back(), r.seconds.back());
      points.push_back(r.responses.back().point());
      return points.back();
    };
    const std::vector<analysis::response_point> given(points.begin(), points.end());
    const auto s = analysis::flutter_search(respond, given, predicted_v_star, c.flutter.damping_tolerance, c.flutter.speed_tolerance,
                                            c.flutter.max_responses);
    r.searched = s.point;
    const int all = static_cast<int>(points.size());
    using analysis::search_ending;
    if (s.ending == search_ending::no_bracket) {
      report(observer, "      automatic search: no bracket within %d responses (all %s, V* = %.4f to %.4f)", c.flutter.max_responses,
             s.low.damping_ratio > 0.0 ? "converge" : "diverge", std::min(s.low.reduced_speed, given.front().reduced_speed),
             std::max(s.high.reduced_speed, given.back().reduced_speed));
    } else if (s.ending == search_ending::responses_used_up) {
      report(observer, "      automatic search: its %d responses used up (flutter.max_responses), zeta = 0 between V* = %.4f and %.4f: "
             "V*_F = %.4f interpolated there, omega/omega_alpha = %.4f, k_b = %.4f", c.flutter.max_responses, s.low.reduced_speed,
             s.high.reduced_speed, s.point->reduced_speed, s.point->frequency_ratio, s.point->reduced_frequency);
    } else {
      report(observer, "      automatic search (%d responses in all)%s: V*_F = %.4f, omega/omega_alpha = %.4f, k_b = %.4f", all,
             s.ending == search_ending::neutral_response ? ", a neutral response (|zeta| <= flutter.damping_tolerance)" : "",
             s.point->reduced_speed, s.point->frequency_ratio, s.point->reduced_frequency);
    }
  }
  r.total_seconds = clock.seconds();
  notify(observer, stage_finished{"time_domain", r.total_seconds});
  return r;
}

}  // namespace tdflutter::study
