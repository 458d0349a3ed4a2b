#pragma once
/// \file write.hpp  The effective configuration (file + overrides + defaults) as a case file that
///                  reads back to the same analysis: every run folder gets one (`case.toml`), so a
///                  run can be repeated exactly.

#include <array>
#include <filesystem>

#include "tdflutter/case_file/case_file.hpp"
#include "tdflutter/core/config.hpp"

namespace tdflutter::case_file {

namespace detail {
TDFLUTTER_INLINE toml::array pair(const std::array<double, 2>& v)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{ return toml::array{v[0], v[1]}; }
#else
;
#endif

/// [geometry]; a coordinates section names its file by its absolute path, so the run folder's
/// case.toml reads it from anywhere.
TDFLUTTER_INLINE toml::table geometry_table(const case_file& c)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const auto& k = c.analysis.cascade;
  using shape = grid::airfoil_section::shape;
  toml::table t{{"section", section_name(k.section.kind)},
                {"stagger_deg", k.grid.stagger_deg},
                {"gap", k.grid.gap},
                {"blades", k.blades},
                {"chord_inches", k.chord_inches}};
  if (k.section.kind == shape::coordinates) {
    t.insert("file", std::filesystem::absolute(k.section.points->source).lexically_normal().string());
  } else {
    t.insert("thickness", k.section.thickness);
    t.insert("camber", k.section.camber);
    t.insert("leading_edge_radius", k.section.leading_edge_radius);
    t.insert("trailing_edge_radius", k.section.trailing_edge_radius);
  }
  return t;
}
#else
;
#endif

TDFLUTTER_INLINE toml::table cascade_tables(const case_file& c)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const auto& a = c.analysis;
  const auto& k = a.cascade;
  toml::table t{
      {"flow", toml::table{{"mach", k.inlet_mach},
                           {"inlet_angle_deg", k.inlet_angle_deg},
                           {"gamma", a.gamma},
                           {"wall", std::string(bc::wall_closure_names[static_cast<int>(k.wall)])}}},
      {"geometry", geometry_table(c)},
      {"grid", toml::table{{"ni", k.grid.ni},
                           {"nj", k.grid.nj},
                           {"inlet_distance", k.grid.inlet_distance},
                           {"exit_distance", k.grid.exit_distance},
                           {"wake_points", k.grid.wake_points},
                           {"wall_spacing", k.grid.wall_spacing},
                           {"surface_clustering", k.grid.surface_clustering},
                           {"fan_fraction", k.grid.fan_fraction},
                           {"smoothing", k.grid.elliptic ? "elliptic" : "algebraic"}}},
      {"steady", toml::table{{"cfl", a.steady.cfl},
                             {"max_iterations", a.steady.max_iterations},
                             {"orders", a.steady.orders},
                             {"output_directory", c.output_directory}}},
  };
  // Written only when set, so the case.toml of a run without it stays as it was.
  if (k.grid.curvature_clustering > 0.0) t["grid"].as_table()->insert("curvature_clustering", k.grid.curvature_clustering);
  if (k.grid.elliptic_settings.fan_free_fraction != grid::elliptic_options{}.fan_free_fraction)
    t["grid"].as_table()->insert("fan_free_fraction", k.grid.elliptic_settings.fan_free_fraction);
  return t;
}
#else
;
#endif

TDFLUTTER_INLINE toml::array numbers(const std::vector<double>& v)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}
#else
;
#endif

TDFLUTTER_INLINE toml::table wheel_table(const study::wheel_settings& w)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  toml::table t{{"blades", w.blades},
                {"mistuning", std::string(study::mistuning_pattern_names[static_cast<std::size_t>(w.mistuning)])},
                {"mistuning_delta", w.mistuning_delta},
                {"mistuning_seed", static_cast<std::int64_t>(w.mistuning_seed)},
                {"start", std::string(study::wheel_start_names[static_cast<std::size_t>(w.start)])},
                {"start_amplitude_deg", w.start_amplitude_deg},
                {"start_seed", static_cast<std::int64_t>(w.start_seed)},
                {"start_mode", w.start_mode},
                {"free_cycles", w.free_cycles},
                {"skip_cycles", w.skip_cycles},
                {"identification", std::string(study::mode_identification_names[static_cast<std::size_t>(w.identification)])},
                {"reduced_speeds", numbers(w.reduced_speeds)}};
  if (!w.mistuning_list.empty()) t.insert("mistuning_list", numbers(w.mistuning_list));
  if (!w.influence_frequencies.empty()) t.insert("influence_frequencies", numbers(w.influence_frequencies));
  return t;
}
#else
;
#endif

TDFLUTTER_INLINE toml::table analysis_tables(const case_file& c)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const auto& a = c.analysis;
  const auto& u = a.unsteady;
  const auto& f = a.frequency_domain;
  toml::table structure{{"mass_ratio", a.structure.mass_ratio},
                        {"radius_of_gyration", a.structure.radius_of_gyration},
                        {"damping_ratio", a.structure.damping_ratio},
                        {"elastic_axis", a.structure.elastic_axis}};
  toml::table unsteady{{"sigma_deg", u.sigma_deg},
                       {"amplitude_deg", u.amplitude_deg},
                       {"forced_reduced_frequency", u.forced_reduced_frequency},
                       {"steps_per_cycle", u.steps_per_cycle},
                       {"forced_cycles", u.forced_cycles},
                       {"free_cycles", u.free_cycles},
                       {"skip_cycles", u.skip_cycles},
                       {"coupling", u.coupling == cascade::load_coupling::extrapolated ? "extrapolated" : "sequential"},
                       {"time_scheme", u.time_scheme == adi::time_scheme_kind::bdf2 ? "bdf2" : "euler_implicit"},
                       {"subiterations", u.subiterations}};
  if (a.structure.model == study::structure_model::pitch_plunge) {  // a pitch case's file stays as it was
    structure.insert("model", std::string(study::name_of(a.structure.model)));
    structure.insert("frequency_ratio", a.structure.frequency_ratio);
    structure.insert("static_unbalance", a.structure.static_unbalance);
    structure.insert("plunge_damping", a.structure.plunge_damping);
    unsteady.insert("plunge_amplitude", u.plunge_amplitude);
    unsteady.insert("plunge_phase_deg", u.plunge_phase_deg);
  }
  return toml::table{
      {"structure", std::move(structure)},
      {"unsteady", std::move(unsteady)},
      {"frequency_domain", toml::table{{"method", std::string(study::name_of(f.method))},
                                       {"window", toml::array{f.window[0], f.window[1]}},
                                       {"reduced_frequencies", pair(f.reduced_frequencies)},
                                       {"sigma_step_deg", f.sigma_step_deg},
                                       {"steps_per_cycle", f.steps_per_cycle},
                                       {"max_cycles", f.max_cycles},
                                       {"enabled", f.enabled},
                                       {"time_scheme", f.time_scheme == adi::time_scheme_kind::bdf2 ? "bdf2" : "euler_implicit"},
                                       {"subiterations", f.subiterations},
                                       {"error_estimate", f.error_estimate}}},
      {"flutter", toml::table{{"reduced_speeds", pair(a.flutter.reduced_speeds)},
                              {"search", a.flutter.search},
                              {"damping_tolerance", a.flutter.damping_tolerance},
                              {"speed_tolerance", a.flutter.speed_tolerance},
                              {"max_responses", a.flutter.max_responses}}},
      {"wheel", wheel_table(c.wheel)},
      {"render", toml::table{{"width", c.render.width},
                             {"height", c.render.height},
                             {"frames_per_cycle", c.render.frames_per_cycle},
                             {"cycles", c.render.cycles},
                             {"blades_shown", c.render.blades_shown},
                             {"field", c.render.field},
                             {"grid_lines", c.render.grid_lines},
                             {"enabled", c.render.enabled}}},
  };
}
#else
;
#endif
}  // namespace detail

/// The case as TOML text.
[[nodiscard]] TDFLUTTER_INLINE toml::table to_table(const case_file& c)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  toml::table t{{"name", c.analysis.cascade.name}, {"base", c.analysis.base}};
  for (auto&& [key, value] : detail::cascade_tables(c)) t.insert(key, value);
  for (auto&& [key, value] : detail::analysis_tables(c)) t.insert(key, value);
  return t;
}
#else
;
#endif

TDFLUTTER_INLINE void write(const case_file& c, const std::filesystem::path& path)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  io::atomic_ofstream out(path);
  out << "# The effective configuration of this run (case file, --set overrides and defaults).\n" << to_table(c) << '\n';
  out.commit();
}
#else
;
#endif

}  // namespace tdflutter::case_file
