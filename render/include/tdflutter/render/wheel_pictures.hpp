#pragma once
/// \file wheel_pictures.hpp  The plots of a whole-row response (study/wheel.hpp): the damping of
///                           every traveling wave against σ, beside the tuned group responses and
///                           the reduced-order model where they were run, and every blade's α(τ).

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "tdflutter/render/plot.hpp"
#include "tdflutter/study/wheel.hpp"
#include "tdflutter/study/wheel_files.hpp"

namespace tdflutter::render {

/// zeta_vs_sigma_v<V>.png and alpha_v<V>.png in `dir`. `tuned[n]`, `model[n]`: ζ of wave n from
/// the tuned group response and the model (NaN, or an empty vector, where not run).
inline void write_wheel_plots(const std::filesystem::path& dir, const std::string& name, const study::wheel_response_result& r,
                              const std::vector<double>& tuned = {}, const std::vector<double>& model = {}) {
  const std::string tag = study::speed_tag(r.reduced_speed), at = name + ", V* = " + std::to_string(r.reduced_speed).substr(0, 5);
  const auto given = [](const std::vector<double>& z, int n) {
    return n < static_cast<int>(z.size()) && std::isfinite(z[static_cast<std::size_t>(n)]);
  };
  plot damping(at + ": damping of every traveling wave", "sigma (deg)", "zeta");
  series sw{"wheel, one run", {}, {}, series_colour(0), line_style::markers, 3};
  series st{"tuned group responses", {}, {}, series_colour(1), line_style::markers, 2};
  series sm{"reduced-order model", {}, {}, series_colour(2), line_style::solid, 2};
  for (const auto& x : r.waves) {
    sw.x.push_back(x.sigma_deg), sw.y.push_back(x.mode.damping_ratio);
    if (given(tuned, x.index)) st.x.push_back(x.sigma_deg), st.y.push_back(tuned[static_cast<std::size_t>(x.index)]);
    if (given(model, x.index)) sm.x.push_back(x.sigma_deg), sm.y.push_back(model[static_cast<std::size_t>(x.index)]);
  }
  damping.reference_y(0.0);
  damping.add(std::move(sw));
  if (!st.x.empty()) damping.add(std::move(st));
  if (!sm.x.empty()) damping.add(std::move(sm));
  damping.save(dir / ("zeta_vs_sigma_" + tag + ".png"));
  plot blades(at + ": pitch of every blade", "tau", "alpha (deg)");
  for (std::size_t k = 0; k < r.response.alpha.size(); ++k) {
    series s{k == 0 ? "blade 0" : "", {}, {}, series_colour(static_cast<int>(k)), line_style::solid, 1};
    for (std::size_t t = 0; t < r.response.tau.size(); t += 4)
      s.x.push_back(r.response.tau[t]), s.y.push_back(r.response.alpha[k][t] * 180.0 / std::numbers::pi);
    blades.add(std::move(s));
  }
  blades.save(dir / ("alpha_" + tag + ".png"));
}

}  // namespace tdflutter::render
