// wheel — a whole blade row in the time domain: N free typical sections around the wheel, one
// free response from a random start, every mode's damping from it, beside the tuned group
// responses at each σ_n (--tuned-reference) and the reduced-order model from influence
// coefficients; alternate and random mistuning; a Monte Carlo of the flutter speed over
// mistuning scatter with the reduced-order model.
//
//   wheel CASE.toml [--output DIR] [--tuned-reference] [--no-reduced-order]
//                   [--alternate D1,D2,...] [--random-scatter S] [--monte-carlo SAMPLES] [--scatter S1,S2,...]
//                   [--speeds V1,V2,...]
//
// The case's [wheel] table sets N, the mistuning, the start and the speeds (docs in README,
// "Whole row"). Outputs in DIR (default <output_directory>/wheel): wheel_modes_v<V>.csv,
// alpha_v<V>.csv, mode_map_v<V>.csv, zeta_vs_sigma_v<V>.png, mistuning.csv, monte_carlo.csv,
// monte_carlo.png.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/study/instances.hpp>
#include <tdflutter/study/time_domain.hpp>
#include <tdflutter/study/wheel.hpp>
#include <tdflutter/study/wheel_files.hpp>
#if defined(TDFLUTTER_HAS_RENDER)
#include <tdflutter/render/plot.hpp>
#include <tdflutter/render/study_pictures.hpp>
#include <tdflutter/render/wheel_pictures.hpp>
#endif

#include "../common/arguments.hpp"
#include "../common/exit_status.hpp"

namespace {

using namespace tdflutter;
namespace fs = std::filesystem;
constexpr double degree = std::numbers::pi / 180.0;

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "wheel: %s\nusage: wheel CASE.toml [--output DIR] [--tuned-reference] [--no-reduced-order] "
               "[--alternate D1,D2,...] [--random-scatter S] [--monte-carlo SAMPLES] [--scatter S1,S2,...] [--speeds V1,V2,...]\n", why.c_str());
  std::exit(2);
}

struct options {
  fs::path out;
  bool tuned_reference = false;
  bool reduced_order = true;
  std::vector<double> alternate;  // Δ of the alternate-mistuning study (time domain and model)
  double random_scatter = 0.0;    // σ of one seeded random row in that study (0: none)
  int monte_carlo = 100;          // samples per scatter level (0: none)
  std::vector<double> scatter = {0.005, 0.01, 0.02, 0.04};
  std::vector<double> speeds;     // instead of wheel.reduced_speeds (empty: the case's)
};

options configure(int argc, char** argv, const std::string& folder) {
  options o;
  o.out = fs::path(folder) / "wheel";
  samples::arguments args(argc, argv, 2, usage);
  while (args.next()) {
    const std::string& key = args.key();
    if (key == "--output") o.out = args.value();
    else if (key == "--tuned-reference") o.tuned_reference = true;
    else if (key == "--no-reduced-order") o.reduced_order = false;
    else if (key == "--alternate") o.alternate = samples::parse_list(key, args.value(), usage);
    else if (key == "--random-scatter") o.random_scatter = args.number();
    else if (key == "--monte-carlo") o.monte_carlo = args.integer(0);
    else if (key == "--scatter") o.scatter = samples::parse_list(key, args.value(), usage);
    else if (key == "--speeds") o.speeds = samples::parse_list(key, args.value(), usage);
    else args.unknown();
  }
  if (!(o.random_scatter >= 0.0 && o.random_scatter < 0.2)) usage("--random-scatter must lie in [0, 0.2)");
  for (double d : o.alternate)
    if (d >= 0.2) usage("--alternate: each Delta must be < 0.2");
  return o;
}

struct printer : study::observer_base {
  void on(const study::log_line& e) override { std::printf("%s\n", e.text.c_str()); }
#if defined(TDFLUTTER_HAS_RENDER)
  std::optional<render::frame_recorder> frames;  // set while the animated wheel runs
  void on(const study::response_frame& e) override {
    if (frames) frames->on(e);
  }
#endif
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// The model's mode of traveling wave n (tuned: its dominant wave).
const cascade::wheel_mode* model_mode(const std::vector<cascade::wheel_mode>& modes, int n) {
  const cascade::wheel_mode* best = nullptr;
  for (const auto& m : modes)
    if (!best || m.wave_content[static_cast<std::size_t>(n)] > best->wave_content[static_cast<std::size_t>(n)]) best = &m;
  return best;
}

/// The least stable ζ of a time-domain wheel and of the model, and their relative difference.
struct least_pair {
  double time = NAN, model = NAN;
  int time_wave = -1, model_wave = -1;
};

/// A random row's least stable model mode checked in the time domain: the wheel released in that
/// mode (study::modal_start), the damping of that mode's coordinate in the record against the
/// model's ζ, and the shape of the record's heaviest mode (the pencil over all blades) against
/// the model's (assurance 1: the same blade shape). One free response from a
/// random start holds all N modes at once, too close for its record to part (the note the run
/// prints); released in one mode, the record holds mostly that one.
template <class Model>
double modal_check(const study::analysis_case& c, study::wheel_settings m, const study::steady_result& steady, double v,
                   const cascade::wheel_mode& model, study::observer_base& log, std::ofstream& csv) {
  m.start_states = study::modal_start(model, m.start_amplitude_deg);
  m.identification = study::mode_identification::blades;
  const auto r = study::wheel_response<Model>(c, m, steady, v, log);
  if (r.modes.empty()) return NAN;
  // The shape: the pencil's heaviest mode against the model's; the damping: the modal coordinate's.
  const auto& heaviest = r.modes.front();
  const Eigen::VectorXcd shape = Eigen::Map<const Eigen::VectorXcd>(heaviest.mode.amplitude.data(),
                                                                    static_cast<Eigen::Index>(heaviest.mode.amplitude.size()));
  const double mac = cascade::detail::assurance(shape, model.shape);
  const auto q = analysis::modal_coordinate(r.response.alpha, static_cast<std::size_t>(r.response.window_start),
                                            std::span<const std::complex<double>>(model.shape.data(), static_cast<std::size_t>(model.shape.size())));
  const auto fit = analysis::fit_damped_sinusoid(q, r.response.dtau);
  const double z = fit.damping_ratio;
  std::printf("  released in the model's least stable mode: modal coordinate zeta = %+.5e, omega/omega_alpha = %.5f (shape "
              "assurance %.4f with the model's) vs %+.5e, %.5f (model): %+.2f %%\n", z, fit.frequency / r.response.pitch_frequency,
              mac, model.damping_ratio, model.frequency_ratio, 100.0 * (z - model.damping_ratio) / std::abs(model.damping_ratio));
  csv << "random_modal_start," << m.mistuning_delta << ',' << v << ',' << z << ',' << heaviest.dominant_wave << ','
      << model.damping_ratio << ',' << model.dominant_wave << ',' << (z - model.damping_ratio) / std::abs(model.damping_ratio) << '\n';
  return z;
}

/// The whole study of one case's wheel: its state (the case, the options, the steady flow, the
/// model's influence runs) and one member per part of the output.
template <class Model>
class wheel_study {
 public:
  wheel_study(const case_file::case_file& cf, const options& o)
      : cf(cf), o(o), c(cf.analysis), w(cf.wheel), n(w.blades), steady(study::steady_flow(c, log)) {
    fs::create_directories(o.out);
    std::printf("wheel: %s, N = %d blades around the row (sigma_n = 360 n/%d deg), mistuning %s, start %s (%.2f deg, seed %u), "
                "%d free cycles, %d steps per cycle, %d threads\n", c.cascade.name.c_str(), n, n,
                std::string(study::mistuning_pattern_names[static_cast<std::size_t>(w.mistuning)]).c_str(),
                std::string(study::wheel_start_names[static_cast<std::size_t>(w.start)]).c_str(), w.start_amplitude_deg, w.start_seed,
                w.free_cycles, c.unsteady.steps_per_cycle, c.thread_count());
    // The reduced-order model's aerodynamics: influence runs over the k_b the speeds need.
    if (o.reduced_order) {
      const auto t0 = std::chrono::steady_clock::now();
      influence = study::influence_runs<Model>(c, steady, study::wheel_influence_frequencies(w), log);
      std::printf("reduced-order model: %zu influence runs (k_b %.3f ... %.3f, window of %d passages) in %.1f s\n", influence.size(),
                  influence.front().reduced_frequency, influence.back().reduced_frequency, influence.front().passages, seconds_since(t0));
    }
  }

  /// The wheel as the case has it at V*: its waves beside the tuned group responses and the model.
  void case_wheel(double v) {
    const auto t0 = std::chrono::steady_clock::now();
    auto pictures = cf.render;  // the row unrolled: every blade of the wheel
    pictures.blades_shown = n;
    pictures.cycles = std::min(pictures.cycles, w.free_cycles);
    const bool animated = cf.render.enabled && v == w.reduced_speeds.back();
#if defined(TDFLUTTER_HAS_RENDER)
    if (animated) p.frames.emplace(pictures, v, c.gamma, c.cascade.inlet_mach);
#endif
    const auto r = study::wheel_response<Model>(c, w, steady, v, log);
    const double wheel_seconds = seconds_since(t0);
#if defined(TDFLUTTER_HAS_RENDER)
    if (animated) {
      const std::string title = c.cascade.name + ", wheel of " + std::to_string(n) + " blades, V* = " + std::to_string(v).substr(0, 5) +
                                " (free response from a random start)";
      std::printf("%s\n", render::write_animation(o.out, c, pictures, *p.frames, title).c_str());
      p.frames.reset();
    }
#else
    (void)animated;
#endif
    char tag[32];
    std::snprintf(tag, sizeof tag, "v%.4f", v);
    study::write_wheel_histories(o.out / (std::string("alpha_") + tag + ".csv"), r);
    study::write_wheel_mode_map(o.out / (std::string("mode_map_") + tag + ".csv"), r);
    if (r.response.diverged) std::printf("V* = %.4f: the wheel diverged: %s\n", v, r.response.divergence.c_str());
    if (r.modes.empty()) {
      std::printf("V* = %.4f: too short a free response to analyse\n", v);
      return;
    }
    // Tuned group responses at every σ_n, in parallel (each on one thread).
    std::vector<double> tuned(static_cast<std::size_t>(n), NAN), tuned_seconds(static_cast<std::size_t>(n), 0.0);
    double tuned_wall = 0.0;
    if (o.tuned_reference) {
      const auto t1 = std::chrono::steady_clock::now();
      study::parallel_for(n, c.thread_count(), [&](int m) {
        auto cm = c;
        cm.unsteady.sigma_deg = 360.0 * m / n;
        cm.unsteady.free_cycles = w.free_cycles;
        const auto t = std::chrono::steady_clock::now();
        const auto x = study::response<Model>(cm, steady, v, 1, log);
        tuned_seconds[static_cast<std::size_t>(m)] = seconds_since(t);
        if (!x.fit.empty()) tuned[static_cast<std::size_t>(m)] = x.wave_fit.damping_ratio;
      });
      tuned_wall = seconds_since(t1);
    }
    print_waves(v, r, tuned, tuned_seconds, tuned_wall, wheel_seconds, tag);
  }

  /// Mistuning: alternate ±Δ (and one seeded random row) in the time domain and the model.
  void mistuning() {
  std::vector<study::wheel_settings> rows;
  for (double d : o.alternate) {
    auto m = w;
    m.mistuning = study::mistuning_pattern::alternate;
    m.mistuning_delta = d;
    rows.push_back(m);
  }
  if (o.random_scatter > 0.0) {
    auto m = w;
    m.mistuning = study::mistuning_pattern::random;
    m.mistuning_delta = o.random_scatter;
    rows.push_back(m);
  }
    if (rows.empty()) return;
    std::ofstream csv(o.out / "mistuning.csv");
    csv << "# least stable mode of the mistuned wheel: time domain (the coupled modes of a random start; random_modal_start: "
           "released in the model's least stable mode, its modal coordinate) against the reduced-order model; "
           "V*_F: time domain linear between the speeds, model by bisection\npattern,delta,v_star,zeta_time,dominant_wave_time,"
           "zeta_model,dominant_wave_model,relative_difference\n";
    for (const auto& m : rows) mistuned_row(m, csv);
  }

  /// The Monte Carlo of the flutter speed over random scatter, with the model.
  void monte_carlo() {
    if (!o.reduced_order || o.monte_carlo <= 0) return;
    const auto t0 = std::chrono::steady_clock::now();
    const auto [lo, hi] = std::minmax_element(w.reduced_speeds.begin(), w.reduced_speeds.end());
    auto tuned_row = w;
    tuned_row.mistuning = study::mistuning_pattern::none;
    const double v_tuned = model_flutter_speed(tuned_row);
    std::ofstream csv(o.out / "monte_carlo.csv");
    csv << "# reduced-order flutter speed of random rows (normal scatter of omega_alpha, mean removed, seeds 1 ... samples); "
           "tuned V*_F = " << v_tuned << "\nscatter,seed,v_star_flutter\n";
#if defined(TDFLUTTER_HAS_RENDER)
    render::plot plot(c.cascade.name + ": flutter speed of randomly mistuned rows (N = " + std::to_string(n) + ")", "V*_F",
                      "cumulative probability");
#endif
    int count = 0;
    for (std::size_t s = 0; s < o.scatter.size(); ++s) {
      auto m = w;
      m.mistuning = study::mistuning_pattern::random;
      m.mistuning_delta = o.scatter[s];
      std::vector<double> v;
      for (int seed = 1; seed <= o.monte_carlo; ++seed) {
        m.mistuning_seed = static_cast<std::uint32_t>(seed);
        v.push_back(model_flutter_speed(m));
        csv << o.scatter[s] << ',' << seed << ',' << v.back() << '\n';
        ++count;
      }
      std::vector<double> sorted;
      for (double x : v)
        if (std::isfinite(x)) sorted.push_back(x);
      std::sort(sorted.begin(), sorted.end());
      if (sorted.empty()) continue;
      double mean = 0.0;
      for (double x : sorted) mean += x;
      mean /= static_cast<double>(sorted.size());
      std::printf("Monte Carlo, scatter %.3f: V*_F mean %.4f (tuned %.4f, %+.2f %%), 5 %% %.4f, 95 %% %.4f, min %.4f, max %.4f "
                  "(%zu of %d rows flutter inside [%.2f, %.2f])\n", o.scatter[s], mean, v_tuned, 100.0 * (mean / v_tuned - 1.0),
                  sorted[sorted.size() / 20], sorted[sorted.size() * 19 / 20], sorted.front(), sorted.back(), sorted.size(),
                  o.monte_carlo, *lo, *hi);
#if defined(TDFLUTTER_HAS_RENDER)
      render::series cdf{"scatter " + std::to_string(o.scatter[s]).substr(0, 5), {}, {}, render::series_colour(static_cast<int>(s)),
                         render::line_style::solid, 2};
      for (std::size_t k = 0; k < sorted.size(); ++k)
        cdf.x.push_back(sorted[k]), cdf.y.push_back((static_cast<double>(k) + 0.5) / static_cast<double>(sorted.size()));
      plot.add(std::move(cdf));
#endif
  }
#if defined(TDFLUTTER_HAS_RENDER)
  plot.add({"tuned", {v_tuned, v_tuned}, {0.0, 1.0}, render::series_colour(7), render::line_style::dashed, 1});
  plot.save(o.out / "monte_carlo.png");
#endif
  std::printf("Monte Carlo: %d rows in %.2f s (%.1f ms per flutter speed)\n", count, seconds_since(t0),
              1e3 * seconds_since(t0) / std::max(1, count));
  }

 private:
  std::vector<cascade::wheel_mode> model_at(const study::wheel_settings& ws, double v) const {
    return study::wheel_reduced_order(c, ws, influence, v);
  }
  [[nodiscard]] double model_flutter_speed(const study::wheel_settings& ws) const {
    const auto at_kb = [&](double kb) { return cascade::interpolate_in_frequency(influence, kb); };
    const auto [lo, hi] = std::minmax_element(w.reduced_speeds.begin(), w.reduced_speeds.end());
    return cascade::reduced_order_flutter_speed(study::wheel_row(c, ws, 1.0), at_kb, *lo, *hi);
  }

  void print_waves(double v, const study::wheel_response_result& r, const std::vector<double>& tuned,
                   const std::vector<double>& tuned_seconds, double tuned_wall, double wheel_seconds, const char* tag) const {
    const auto model = o.reduced_order ? model_at(w, v) : std::vector<cascade::wheel_mode>{};
    std::printf("V* = %.4f: wheel response %.1f s (%d passages, %ld steps)%s\n", v, wheel_seconds, n,
                static_cast<long>(r.response.tau.size()) - 1,
                o.tuned_reference ? (", tuned group responses " + std::to_string(tuned_wall) + " s wall").c_str() : "");
    std::printf("  n  sigma   zeta (wheel, DFT)  omega/omega_a   zeta (tuned group)  diff      zeta (model)  diff\n");
    std::ofstream csv(o.out / (std::string("wheel_modes_") + tag + ".csv"));
    csv << "# " << c.cascade.name << ", V* = " << v << ", N = " << n << "; traveling waves of the wheel's free response (spatial DFT, "
        << "complex matrix pencil), the tuned group response at sigma_n (forced start, blade 0's fit) and the reduced-order model "
        << "(influence coefficients, p-k per mode)\nn,sigma_deg,zeta_wheel,omega_over_omega_alpha_wheel,zeta_tuned,zeta_model,"
           "omega_over_omega_alpha_model,tuned_seconds\n";
    for (const auto& x : r.waves) {
      const auto* m = o.reduced_order ? model_mode(model, x.index) : nullptr;
      const double zt = tuned[static_cast<std::size_t>(x.index)], zm = m ? m->damping_ratio : NAN;
      const double z = x.mode.damping_ratio;
      std::printf("  %2d %6.1f   %+.5e       %.5f        %+.5e        %+6.2f %%   %+.5e  %+6.2f %%\n", x.index, x.sigma_deg, z,
                  x.mode.frequency / r.response.pitch_frequency, zt, 100.0 * (z - zt) / std::abs(zt), zm,
                  100.0 * (z - zm) / std::abs(zm));
      csv << x.index << ',' << x.sigma_deg << ',' << z << ',' << x.mode.frequency / r.response.pitch_frequency << ',' << zt << ',' << zm
          << ',' << (m ? m->frequency_ratio : NAN) << ',' << tuned_seconds[static_cast<std::size_t>(x.index)] << '\n';
  }
  for (const auto& warning : study::wheel_mode_warnings(r, n)) std::printf("  %s\n", warning.c_str());
  const auto& least = r.least_stable();
  std::printf("  least stable coupled mode (pencil of all blades): zeta = %+.5e, omega/omega_alpha = %.5f, dominant wave n = %d "
              "(%.0f %%)\n", least.mode.damping_ratio, least.mode.frequency / r.response.pitch_frequency, least.dominant_wave,
              100.0 * least.wave_content[static_cast<std::size_t>(least.dominant_wave)]);
  if (o.reduced_order)
    std::printf("  least stable model mode: zeta = %+.5e, omega/omega_alpha = %.5f, dominant wave n = %d (%.0f %%)\n",
                model.front().damping_ratio, model.front().frequency_ratio, model.front().dominant_wave,
                100.0 * model.front().wave_content[static_cast<std::size_t>(model.front().dominant_wave)]);
#if defined(TDFLUTTER_HAS_RENDER)
  std::vector<double> model_zeta;
  for (const auto& x : r.waves) {
    const auto* m = o.reduced_order ? model_mode(model, x.index) : nullptr;
    model_zeta.push_back(m ? m->damping_ratio : NAN);
  }
  render::write_wheel_plots(o.out, c.cascade.name, r, tuned, model_zeta);
#endif
  }

  /// One mistuned row over the speeds: the least stable mode in both domains, and V*_F.
  void mistuned_row(const study::wheel_settings& m, std::ofstream& csv) {
    const char* kind = m.mistuning == study::mistuning_pattern::alternate ? "alternate" : "random";
    std::vector<std::pair<double, double>> zeta_v;
    for (const double v : w.reduced_speeds) {
      const auto r = study::wheel_response<Model>(c, m, steady, v, log);
      if (r.modes.empty()) continue;
      const auto& t = r.least_stable();
      least_pair lp{t.mode.damping_ratio, NAN, t.dominant_wave, -1};
      const auto model = o.reduced_order ? model_at(m, v) : std::vector<cascade::wheel_mode>{};
      if (o.reduced_order) {
        lp.model = model.front().damping_ratio;
        lp.model_wave = model.front().dominant_wave;
      }
      const auto warnings = study::wheel_mode_warnings(r, n);
      std::printf("%s mistuning %.3f, V* = %.4f: least stable zeta = %+.5e (time domain, wave %d) vs %+.5e (model, wave %d): "
                  "%+.2f %%%s\n", kind, m.mistuning_delta, v, lp.time, lp.time_wave, lp.model, lp.model_wave,
                  100.0 * (lp.time - lp.model) / std::abs(lp.model),
                  warnings.empty() ? "" : (" [" + warnings.back() + "]").c_str());
      csv << kind << ',' << m.mistuning_delta << ',' << v << ',' << lp.time << ',' << lp.time_wave << ',' << lp.model << ','
          << lp.model_wave << ',' << (lp.time - lp.model) / std::abs(lp.model) << '\n';
      // A random row's time-domain flutter speed from its release in the model's least stable
      // mode: the random start's record does not part its modes (the note above).
      const double released = m.mistuning == study::mistuning_pattern::random && o.reduced_order
                                  ? modal_check<Model>(c, m, steady, v, model.front(), log, csv)
                                  : NAN;
      zeta_v.emplace_back(v, std::isnan(released) ? lp.time : released);
  }
  double v_time = NAN;
  for (std::size_t k = 1; k < zeta_v.size(); ++k)
    if ((zeta_v[k - 1].second > 0.0) != (zeta_v[k].second > 0.0)) {
      const auto [v0, z0] = zeta_v[k - 1];
      const auto [v1, z1] = zeta_v[k];
      v_time = v0 + (v1 - v0) * z0 / (z0 - z1);
    }
  const double v_model = o.reduced_order ? model_flutter_speed(m) : NAN;
  std::printf("%s mistuning %.3f: V*_F = %.4f (time domain%s, linear between the speeds) vs %.4f (model)\n", kind,
              m.mistuning_delta, v_time, m.mistuning == study::mistuning_pattern::random && o.reduced_order
                                             ? " released in the model's least stable mode" : "", v_model);
  csv << "# " << kind << ' ' << m.mistuning_delta << ": V*_F time domain " << v_time << ", model " << v_model << '\n';
  }

  const case_file::case_file& cf;
  const options& o;
  const study::analysis_case& c;
  const study::wheel_settings& w;
  const int n;
  printer p;
  study::observer_base& log = p;
  study::steady_result steady;
  std::vector<cascade::influence_coefficients> influence;
};

template <class Model>
int run(const case_file::case_file& cf, const options& o) {
  wheel_study<Model> s(cf, o);
  for (const double v : cf.wheel.reduced_speeds) s.case_wheel(v);
  s.mistuning();
  s.monte_carlo();
  std::printf("wrote %s\n", o.out.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (argc < 2) usage("missing case file");
  return samples::exit_status_of("wheel", argv[1], [&] {
    auto cf = case_file::read(argv[1]);
    const auto o = configure(argc, argv, cf.output_directory);
    if (!o.speeds.empty()) cf.wheel.reduced_speeds = o.speeds;
    if (cf.analysis.unsteady.time_scheme == adi::time_scheme_kind::bdf2) return run<cascade::bdf2_flow>(cf, o);
    return run<cascade::paper_flow>(cf, o);
  });
}
