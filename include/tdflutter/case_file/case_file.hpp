#pragma once
/// \file case_file.hpp  A cascade analysis from a TOML case file (toml++), strictly: an unknown
///                      key, a wrong type or a value the library rejects is an error that names
///                      the file, the line and the key; and the effective configuration written
///                      back as a file that reads to the same analysis. Keys map onto
///                      study::analysis_case table for table ([flow], [geometry], [grid],
///                      [steady], [structure], [unsteady], [frequency_domain], [flutter]), plus
///                      [render] for the pictures and steady.output_directory for the folder.
///                      Part of the optional target tdflutter::case_file (needs toml++).

// First: this header's unit in tests/compile then checks it alone as well.
#include "tdflutter/case_file/toml_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "tdflutter/core/config.hpp"
#include "tdflutter/grid/section_file.hpp"
#include "tdflutter/io/atomic_file.hpp"
#include "tdflutter/study/paper.hpp"
#include "tdflutter/study/picture_settings.hpp"
#include "tdflutter/study/wheel_settings.hpp"

namespace tdflutter::case_file {

using render_settings = study::picture_settings;  ///< [render]

struct case_file {
  study::analysis_case analysis;
  std::string output_directory = "out";  ///< steady.output_directory: runs go to <it>/<subcommand>
  render_settings render;
  study::wheel_settings wheel;  ///< [wheel]: the whole row (samples/wheel)
};

/// The ranges of [render] (the analysis validates itself); throws invalid_input naming the key.
TDFLUTTER_INLINE void validate(const case_file& c)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  c.analysis.validate();
  const auto need = [](bool ok, const std::string& what) {
    if (!ok) throw invalid_input(what);
  };
  const auto& r = c.render;
  need(r.width >= 64 && r.width <= 8192 && r.height >= 64 && r.height <= 8192, "render.width, render.height must lie in [64, 8192]");
  need(r.frames_per_cycle >= 2 && r.cycles >= 1 && r.cycles <= c.analysis.unsteady.free_cycles,
       "render.frames_per_cycle >= 2 and 1 <= render.cycles <= unsteady.free_cycles");
  need(r.blades_shown >= 1 && r.blades_shown <= 64, "render.blades_shown must lie in [1, 64]");
  c.wheel.validate(c.analysis.cascade.blades);
}
#else
;
#endif

namespace detail {

/// A string key whose value must be one of `allowed`.
TDFLUTTER_INLINE void read_choice(const std::filesystem::path& file, const toml::table& t, const std::string& table,
                                  const char* key, std::string& out, std::initializer_list<std::string_view> allowed)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  read(file, t, table, key, out);
  for (const auto a : allowed)
    if (out == a) return;
  std::string list;
  for (const auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  const std::string name = table.empty() ? std::string(key) : table + "." + key;
  throw case_file_error(where(file, *t.get(key)) + ": " + name + " = '" + out + "' (allowed: " + list + ")");
}
#else
;
#endif

/// geometry.section's names, in the order of grid::airfoil_section::shape.
inline constexpr std::string_view section_names[] = {"flat_plate", "biconvex", "coordinates"};
TDFLUTTER_INLINE std::string section_name(grid::airfoil_section::shape kind)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{ return std::string(section_names[static_cast<int>(kind)]); }
#else
;
#endif

/// geometry.file: the coordinate file of a "coordinates" section, relative to the case file's
/// folder; its faults are reported with the file's own line and the case file's key.
TDFLUTTER_INLINE void read_coordinates_file(const std::filesystem::path& file, const toml::table& t,
                                            grid::airfoil_section& section)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const toml::node* n = t.get("file");
  const bool wanted = section.kind == grid::airfoil_section::shape::coordinates;
  if (n == nullptr) {
    if (wanted && !section.points)
      throw case_file_error(file.string() + ": geometry.section = 'coordinates' needs geometry.file = \"<coordinate file>\"");
    return;
  }
  if (!wanted)
    throw case_file_error(where(file, *n) + ": geometry.file is read only with geometry.section = 'coordinates' (section is '" +
                          section_name(section.kind) + "')");
  std::string name;
  read(file, t, "geometry", "file", name);
  const std::filesystem::path path = std::filesystem::path(name).is_absolute() ? std::filesystem::path(name)
                                                                                : file.parent_path() / name;
  try {
    section = grid::section_of_file(path);
  } catch (const invalid_input& e) {
    throw case_file_error(std::string(e.what()) + " (geometry.file, " + where(file, *n) + ")");
  }
}
#else
;
#endif

TDFLUTTER_INLINE void read_flow_and_geometry(const std::filesystem::path& file, const toml::table& root, study::analysis_case& a)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  auto& k = a.cascade;
  if (const auto* t = sub(file, root, "flow")) {
    only_keys(file, *t, "flow", {"mach", "inlet_angle_deg", "gamma", "wall"});
    read(file, *t, "flow", "mach", k.inlet_mach);
    read(file, *t, "flow", "inlet_angle_deg", k.inlet_angle_deg);
    read(file, *t, "flow", "gamma", a.gamma);
    if (t->get("wall") != nullptr) {
      const auto& names = bc::wall_closure_names;
      std::string wall;
      read_choice(file, *t, "flow", "wall", wall, {names[0], names[1], names[2]});
      k.wall = static_cast<bc::wall_closure>(std::find(std::begin(names), std::end(names), wall) - std::begin(names));
    }
  }
  const auto* t = sub(file, root, "geometry");
  if (t == nullptr) return;
  only_keys(file, *t, "geometry", {"section", "file", "thickness", "camber", "leading_edge_radius", "trailing_edge_radius",
                                   "stagger_deg", "gap", "blades", "chord_inches"});
  using shape = grid::airfoil_section::shape;
  std::string section = section_name(k.section.kind);
  if (t->get("section") != nullptr)
    read_choice(file, *t, "geometry", "section", section, {section_names[0], section_names[1], section_names[2]});
  k.section.kind = static_cast<shape>(std::find(std::begin(section_names), std::end(section_names), section) - std::begin(section_names));
  read(file, *t, "geometry", "thickness", k.section.thickness);
  read(file, *t, "geometry", "camber", k.section.camber);
  read(file, *t, "geometry", "leading_edge_radius", k.section.leading_edge_radius);
  read(file, *t, "geometry", "trailing_edge_radius", k.section.trailing_edge_radius);
  read(file, *t, "geometry", "stagger_deg", k.grid.stagger_deg);
  read(file, *t, "geometry", "gap", k.grid.gap);
  read(file, *t, "geometry", "blades", k.blades);
  read(file, *t, "geometry", "chord_inches", k.chord_inches);
  if (k.section.kind == shape::flat_plate) k.section.leading_edge_radius = k.section.trailing_edge_radius = 0.5 * k.section.thickness;
  read_coordinates_file(file, *t, k.section);
}
#else
;
#endif

TDFLUTTER_INLINE void read_grid_and_steady(const std::filesystem::path& file, const toml::table& root, case_file& c)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  auto& g = c.analysis.cascade.grid;
  if (const auto* t = sub(file, root, "grid")) {
    only_keys(file, *t, "grid", {"ni", "nj", "inlet_distance", "exit_distance", "wake_points", "wall_spacing",
                                 "surface_clustering", "curvature_clustering", "fan_fraction", "fan_free_fraction",
                                 "smoothing"});
    read(file, *t, "grid", "ni", g.ni);
    read(file, *t, "grid", "nj", g.nj);
    read(file, *t, "grid", "inlet_distance", g.inlet_distance);
    read(file, *t, "grid", "exit_distance", g.exit_distance);
    read(file, *t, "grid", "wake_points", g.wake_points);
    read(file, *t, "grid", "wall_spacing", g.wall_spacing);
    read(file, *t, "grid", "surface_clustering", g.surface_clustering);
    read(file, *t, "grid", "curvature_clustering", g.curvature_clustering);
    read(file, *t, "grid", "fan_fraction", g.fan_fraction);
    // The share of the leading-edge fan's layers (next to the wall) the elliptic smoother
    // solves; the rest keep the algebraic rays (grid/elliptic_smoothing.hpp). A drooped
    // (cambered) nose needs more of them solved: cases/cambered_rotor.toml.
    read(file, *t, "grid", "fan_free_fraction", g.elliptic_settings.fan_free_fraction);
    if (const auto* f = t->get("fan_free_fraction"); f != nullptr && !(g.elliptic_settings.fan_free_fraction >= 0.0 &&
                                                                        g.elliptic_settings.fan_free_fraction < 1.0))
      throw case_file_error(where(file, *f) + ": grid.fan_free_fraction = " + std::to_string(g.elliptic_settings.fan_free_fraction) +
                            " must be in [0, 1)");
    std::string smoothing = g.elliptic ? "elliptic" : "algebraic";
    if (t->get("smoothing") != nullptr) read_choice(file, *t, "grid", "smoothing", smoothing, {"algebraic", "elliptic"});
    g.elliptic = smoothing == "elliptic";
  }
  if (const auto* t = sub(file, root, "steady")) {
    only_keys(file, *t, "steady", {"cfl", "max_iterations", "orders", "output_directory"});
    auto& s = c.analysis.steady;
    read(file, *t, "steady", "cfl", s.cfl);
    read(file, *t, "steady", "max_iterations", s.max_iterations);
    read(file, *t, "steady", "orders", s.orders);
    read(file, *t, "steady", "output_directory", c.output_directory);
  }
}
#else
;
#endif

/// table.time_scheme, when present: "bdf2" or "euler_implicit".
TDFLUTTER_INLINE void read_time_scheme(const std::filesystem::path& file, const toml::table& t, const char* table,
                                       adi::time_scheme_kind& scheme)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  if (t.get("time_scheme") == nullptr) return;
  std::string name;
  read_choice(file, t, table, "time_scheme", name, {"bdf2", "euler_implicit"});
  scheme = name == "bdf2" ? adi::time_scheme_kind::bdf2 : adi::time_scheme_kind::euler_implicit;
}
#else
;
#endif

TDFLUTTER_INLINE void read_structure_and_unsteady(const std::filesystem::path& file, const toml::table& root,
                                                  study::analysis_case& a)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  if (const auto* t = sub(file, root, "structure")) {
    only_keys(file, *t, "structure", {"model", "mass_ratio", "radius_of_gyration", "damping_ratio", "elastic_axis",
                                      "frequency_ratio", "static_unbalance", "plunge_damping"});
    if (t->get("model") != nullptr) {
      std::string model;
      const auto& names = study::structure_model_names;
      read_choice(file, *t, "structure", "model", model, {names[0], names[1]});
      a.structure.model = *study::structure_model_named(model);
    }
    read(file, *t, "structure", "mass_ratio", a.structure.mass_ratio);
    read(file, *t, "structure", "radius_of_gyration", a.structure.radius_of_gyration);
    read(file, *t, "structure", "damping_ratio", a.structure.damping_ratio);
    read(file, *t, "structure", "elastic_axis", a.structure.elastic_axis);
    read(file, *t, "structure", "frequency_ratio", a.structure.frequency_ratio);
    read(file, *t, "structure", "static_unbalance", a.structure.static_unbalance);
    read(file, *t, "structure", "plunge_damping", a.structure.plunge_damping);
    // The one structural check that needs two keys: name the line of the unbalance.
    const auto& st = a.structure;
    if (const auto* x = t->get("static_unbalance");
        x != nullptr && st.model == study::structure_model::pitch_plunge && !(st.static_unbalance * st.static_unbalance <
                                                                               st.radius_of_gyration * st.radius_of_gyration))
      throw case_file_error(where(file, *x) + ": structure.static_unbalance = " + std::to_string(st.static_unbalance) +
                            " needs x_alpha^2 < r_alpha^2 = " + std::to_string(st.radius_of_gyration * st.radius_of_gyration) +
                            " (structure.radius_of_gyration = " + std::to_string(st.radius_of_gyration) +
                            "): otherwise the section's mass matrix is not positive definite, not a physical section");
  }
  const auto* t = sub(file, root, "unsteady");
  if (t == nullptr) return;
  only_keys(file, *t, "unsteady", {"sigma_deg", "amplitude_deg", "plunge_amplitude", "plunge_phase_deg",
                                   "forced_reduced_frequency", "steps_per_cycle",
                                   "forced_cycles", "free_cycles", "skip_cycles", "coupling", "time_scheme",
                                   "subiterations"});
  auto& u = a.unsteady;
  read(file, *t, "unsteady", "sigma_deg", u.sigma_deg);
  read(file, *t, "unsteady", "amplitude_deg", u.amplitude_deg);
  read(file, *t, "unsteady", "plunge_amplitude", u.plunge_amplitude);
  read(file, *t, "unsteady", "plunge_phase_deg", u.plunge_phase_deg);
  read(file, *t, "unsteady", "forced_reduced_frequency", u.forced_reduced_frequency);
  read(file, *t, "unsteady", "steps_per_cycle", u.steps_per_cycle);
  read(file, *t, "unsteady", "forced_cycles", u.forced_cycles);
  read(file, *t, "unsteady", "free_cycles", u.free_cycles);
  read(file, *t, "unsteady", "skip_cycles", u.skip_cycles);
  if (t->get("coupling") != nullptr) {
    std::string coupling;
    read_choice(file, *t, "unsteady", "coupling", coupling, {"sequential", "extrapolated"});
    u.coupling = coupling == "extrapolated" ? cascade::load_coupling::extrapolated : cascade::load_coupling::sequential;
  }
  read(file, *t, "unsteady", "subiterations", u.subiterations);
  read_time_scheme(file, *t, "unsteady", u.time_scheme);
}
#else
;
#endif

TDFLUTTER_INLINE void read_frequency_domain_and_flutter(const std::filesystem::path& file, const toml::table& root,
                                                        study::analysis_case& a)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  if (const auto* t = sub(file, root, "frequency_domain")) {
    only_keys(file, *t, "frequency_domain",
              {"method", "window", "reduced_frequencies", "sigma_step_deg", "steps_per_cycle", "max_cycles", "enabled",
               "time_scheme", "subiterations", "error_estimate"});
    auto& f = a.frequency_domain;
    if (t->get("method") != nullptr) {
      std::string method;
      const auto& names = study::frequency_domain_method_names;
      read_choice(file, *t, "frequency_domain", "method", method, {names[0], names[1], names[2]});
      f.method = *study::frequency_domain_method_named(method);
    }
    read_pair(file, *t, "frequency_domain", "window", f.window);
    read_pair(file, *t, "frequency_domain", "reduced_frequencies", f.reduced_frequencies);
    read(file, *t, "frequency_domain", "sigma_step_deg", f.sigma_step_deg);
    read(file, *t, "frequency_domain", "steps_per_cycle", f.steps_per_cycle);
    read(file, *t, "frequency_domain", "max_cycles", f.max_cycles);
    read(file, *t, "frequency_domain", "enabled", f.enabled);
    read(file, *t, "frequency_domain", "subiterations", f.subiterations);
    read(file, *t, "frequency_domain", "error_estimate", f.error_estimate);
    read_time_scheme(file, *t, "frequency_domain", f.time_scheme);
  }
  if (const auto* t = sub(file, root, "flutter")) {
    only_keys(file, *t, "flutter", {"reduced_speeds", "search", "damping_tolerance", "speed_tolerance", "max_responses"});
    auto& f = a.flutter;
    read_pair(file, *t, "flutter", "reduced_speeds", f.reduced_speeds);
    read(file, *t, "flutter", "search", f.search);
    read(file, *t, "flutter", "damping_tolerance", f.damping_tolerance);
    read(file, *t, "flutter", "speed_tolerance", f.speed_tolerance);
    read(file, *t, "flutter", "max_responses", f.max_responses);
  }
}
#else
;
#endif

TDFLUTTER_INLINE void read_render(const std::filesystem::path& file, const toml::table& root, render_settings& r)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const auto* t = sub(file, root, "render");
  if (t == nullptr) return;
  only_keys(file, *t, "render", {"width", "height", "frames_per_cycle", "cycles", "blades_shown", "field", "grid_lines", "enabled"});
  read(file, *t, "render", "width", r.width);
  read(file, *t, "render", "height", r.height);
  read(file, *t, "render", "frames_per_cycle", r.frames_per_cycle);
  read(file, *t, "render", "cycles", r.cycles);
  read(file, *t, "render", "blades_shown", r.blades_shown);
  if (t->get("field") != nullptr) read_choice(file, *t, "render", "field", r.field, {"cp", "mach", "density", "entropy"});
  read(file, *t, "render", "grid_lines", r.grid_lines);
  read(file, *t, "render", "enabled", r.enabled);
}
#else
;
#endif

/// An array of numbers of any length (integers allowed).
TDFLUTTER_INLINE void read_list(const std::filesystem::path& file, const toml::table& t, const std::string& table,
                                const char* key, std::vector<double>& out)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const toml::node* n = t.get(key);
  if (n == nullptr) return;
  const auto* a = n->as_array();
  if (a == nullptr) throw case_file_error(where(file, *n) + ": key '" + table + "." + key + "' must be an array of numbers");
  out.clear();
  for (std::size_t k = 0; k < a->size(); ++k) {
    const auto& e = *a->get(k);
    if (e.is_integer()) out.push_back(static_cast<double>(*e.value<int64_t>()));
    else if (e.is_floating_point()) out.push_back(*e.value<double>());
    else
      throw case_file_error(where(file, e) + ": key '" + table + "." + key + "': entry " + std::to_string(k) +
                            " is not a number");
  }
}
#else
;
#endif

/// A name key of the wheel: one of `names`, mapped to its enum.
template <class Enum, std::size_t N>
void read_named(const std::filesystem::path& file, const toml::table& t, const char* key, const std::array<std::string_view, N>& names,
                Enum& out) {
  if (t.get(key) == nullptr) return;
  std::string name;
  read(file, t, "wheel", key, name);
  if (const auto e = study::enum_named<Enum>(names, name)) {
    out = *e;
    return;
  }
  std::string list;
  for (const auto a : names) list += (list.empty() ? "" : ", ") + std::string(a);
  throw case_file_error(where(file, *t.get(key)) + ": wheel." + key + " = '" + name + "' (allowed: " + list + ")");
}

TDFLUTTER_INLINE void read_wheel(const std::filesystem::path& file, const toml::table& root, study::wheel_settings& w)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const auto* t = sub(file, root, "wheel");
  if (t == nullptr) return;
  only_keys(file, *t, "wheel", {"blades", "mistuning", "mistuning_delta", "mistuning_list", "mistuning_seed", "start",
                                "start_amplitude_deg", "start_seed", "start_mode", "free_cycles", "skip_cycles",
                                "identification", "reduced_speeds", "influence_frequencies"});
  read(file, *t, "wheel", "blades", w.blades);
  read_named(file, *t, "mistuning", study::mistuning_pattern_names, w.mistuning);
  read(file, *t, "wheel", "mistuning_delta", w.mistuning_delta);
  read_list(file, *t, "wheel", "mistuning_list", w.mistuning_list);
  read(file, *t, "wheel", "mistuning_seed", w.mistuning_seed);
  read_named(file, *t, "start", study::wheel_start_names, w.start);
  read(file, *t, "wheel", "start_amplitude_deg", w.start_amplitude_deg);
  read(file, *t, "wheel", "start_seed", w.start_seed);
  read(file, *t, "wheel", "start_mode", w.start_mode);
  read(file, *t, "wheel", "free_cycles", w.free_cycles);
  read(file, *t, "wheel", "skip_cycles", w.skip_cycles);
  read_named(file, *t, "identification", study::mode_identification_names, w.identification);
  read_list(file, *t, "wheel", "reduced_speeds", w.reduced_speeds);
  read_list(file, *t, "wheel", "influence_frequencies", w.influence_frequencies);
  // The one wheel check that needs the file's line: a list that does not match the blades.
  if (const auto* l = t->get("mistuning_list");
      l != nullptr && w.mistuning == study::mistuning_pattern::list && static_cast<int>(w.mistuning_list.size()) != w.blades)
    throw case_file_error(where(file, *l) + ": wheel.mistuning_list has " + std::to_string(w.mistuning_list.size()) +
                          " entries, wheel.blades = " + std::to_string(w.blades) + " (one Delta omega/omega per blade)");
}
#else
;
#endif

}  // namespace detail

/// A case from a parsed table; keys not given keep the defaults of `base` (one of the paper's
/// cases, study::paper_case, chosen by the file's `base = "flat_plate" | "sstf_rotor" |
/// "sstf_stator"`, default flat_plate). `overrides` ("table.key=value") apply first.
TDFLUTTER_INLINE case_file from_table(const std::filesystem::path& file, toml::table root,
                                      const std::vector<std::string>& overrides = {})
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  using namespace detail;
  apply_overrides(file, root, overrides);
  only_keys(file, root, "", {"name", "base", "flow", "geometry", "grid", "steady", "structure", "unsteady",
                             "frequency_domain", "flutter", "render", "wheel"});
  std::string base = "flat_plate";
  if (root.get("base") != nullptr) read_choice(file, root, "", "base", base, {"flat_plate", "sstf_rotor", "sstf_stator"});
  case_file c;
  c.analysis = study::paper_case(base);
  read(file, root, "", "name", c.analysis.cascade.name);
  read_flow_and_geometry(file, root, c.analysis);
  read_grid_and_steady(file, root, c);
  read_structure_and_unsteady(file, root, c.analysis);
  read_frequency_domain_and_flutter(file, root, c.analysis);
  read_render(file, root, c.render);
  read_wheel(file, root, c.wheel);
  try {  // ranges the library checks, reported against this file
    validate(c);
  } catch (const invalid_input& e) {
    throw case_file_error(file.string() + ": " + e.what());
  }
  return c;
}
#else
;
#endif

/// The same from text in memory (`name` stands for the file in messages): what the fuzzer drives.
TDFLUTTER_INLINE case_file read_text(std::string_view text, const std::filesystem::path& name,
                                     const std::vector<std::string>& overrides = {})
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  detail::refuse_unparseable(text, name);
  toml::table root;
  try {
    root = toml::parse(text, name.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << name.string() << ":" << e.source().begin.line << ": " << e.description();
    throw case_file_error(m.str());
  }
  return from_table(name, std::move(root), overrides);
}
#else
;
#endif

TDFLUTTER_INLINE case_file read(const std::filesystem::path& file, const std::vector<std::string>& overrides = {})
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  std::ifstream in(file, std::ios::binary);
  if (!in) throw case_file_error(file.string() + ": cannot open the case file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return read_text(text, file, overrides);
}
#else
;
#endif

}  // namespace tdflutter::case_file
