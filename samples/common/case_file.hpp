#pragma once
// samples/common/case_file.hpp — reads a cascade case from a TOML file (toml++), strictly:
// an unknown key, a wrong type or a value the library rejects is an error that names the file,
// the line and the key. (The `tdflutter` command line of the render/CLI issue takes this over.)

#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <toml++/toml.h>

#include <tdflutter/cascade/paper_cases.hpp>

namespace samples {

/// A bad case file: what(), naming file, line and key, is meant for the user.
struct case_file_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What a steady run needs beyond the cascade itself.
struct steady_settings {
  double cfl = 5.0;
  long max_iterations = 20000;
  double orders = 10.0;
  std::string output_directory = "out";
};

struct case_file {
  tdflutter::cascade::cascade_case cascade;
  double gamma = 1.4;
  steady_settings steady;
};

namespace detail {

inline std::string where(const std::filesystem::path& file, const toml::node& n) {
  return file.string() + ":" + std::to_string(n.source().begin.line);
}

/// Checks that a table holds only the allowed keys.
inline void only_keys(const std::filesystem::path& file, const toml::table& t, const std::string& table,
                      const std::set<std::string>& allowed) {
  for (const auto& [key, node] : t)
    if (!allowed.contains(std::string(key.str()))) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw case_file_error(where(file, node) + ": unknown key '" + (table.empty() ? "" : table + ".") +
                            std::string(key.str()) + "' (allowed: " + list + ")");
    }
}

template <class T>
void read(const std::filesystem::path& file, const toml::table& t, const std::string& table, const char* key, T& out) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return;  // keep the default
  std::optional<T> v;
  if constexpr (std::is_same_v<T, double>) {
    if (n->is_integer()) v = static_cast<double>(*n->value<int64_t>()); else v = n->value<double>();
  } else if constexpr (std::is_integral_v<T>) {
    if (n->is_integer()) v = static_cast<T>(*n->value<int64_t>());
  } else {
    v = n->value<T>();
  }
  if (!v) throw case_file_error(where(file, *n) + ": key '" + table + "." + key + "' has the wrong type");
  out = *v;
}

inline const toml::table* sub(const std::filesystem::path& file, const toml::table& root, const char* name) {
  const toml::node* n = root.get(name);
  if (n == nullptr) return nullptr;
  if (!n->is_table()) throw case_file_error(where(file, *n) + ": '" + name + "' must be a table [" + name + "]");
  return n->as_table();
}

}  // namespace detail

/// Reads a case; keys not given keep the defaults of `base` (one of the paper's cases, chosen by
/// the file's `base = "flat_plate" | "sstf_rotor" | "sstf_stator"`, default flat_plate).
inline case_file read_case_file(const std::filesystem::path& file) {
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << file.string() << ":" << e.source().begin.line << ": " << e.description();
    throw case_file_error(m.str());
  }
  using namespace detail;
  only_keys(file, root, "", {"name", "base", "flow", "geometry", "grid", "steady"});
  std::string base = "flat_plate";
  read(file, root, "", "base", base);
  case_file c;
  if (base == "flat_plate") c.cascade = tdflutter::cascade::flat_plate_case();
  else if (base == "sstf_rotor") c.cascade = tdflutter::cascade::sstf_rotor_case();
  else if (base == "sstf_stator") c.cascade = tdflutter::cascade::sstf_stator_case();
  else throw case_file_error(where(file, *root.get("base")) + ": base = '" + base + "' (allowed: flat_plate, sstf_rotor, sstf_stator)");
  read(file, root, "", "name", c.cascade.name);
  auto& k = c.cascade;
  if (const auto* t = sub(file, root, "flow")) {
    only_keys(file, *t, "flow", {"mach", "inlet_angle_deg", "gamma"});
    read(file, *t, "flow", "mach", k.inlet_mach);
    read(file, *t, "flow", "inlet_angle_deg", k.inlet_angle_deg);
    read(file, *t, "flow", "gamma", c.gamma);
  }
  if (const auto* t = sub(file, root, "geometry")) {
    only_keys(file, *t, "geometry", {"section", "thickness", "camber", "leading_edge_radius", "trailing_edge_radius",
                                     "stagger_deg", "gap", "blades", "chord_inches"});
    std::string section = k.section.kind == tdflutter::grid::airfoil_section::shape::flat_plate ? "flat_plate" : "biconvex";
    read(file, *t, "geometry", "section", section);
    if (section == "flat_plate") k.section.kind = tdflutter::grid::airfoil_section::shape::flat_plate;
    else if (section == "biconvex") k.section.kind = tdflutter::grid::airfoil_section::shape::biconvex;
    else throw case_file_error(where(file, *t->get("section")) + ": geometry.section = '" + section + "' (allowed: flat_plate, biconvex)");
    read(file, *t, "geometry", "thickness", k.section.thickness);
    read(file, *t, "geometry", "camber", k.section.camber);
    read(file, *t, "geometry", "leading_edge_radius", k.section.leading_edge_radius);
    read(file, *t, "geometry", "trailing_edge_radius", k.section.trailing_edge_radius);
    read(file, *t, "geometry", "stagger_deg", k.grid.stagger_deg);
    read(file, *t, "geometry", "gap", k.grid.gap);
    read(file, *t, "geometry", "blades", k.blades);
    read(file, *t, "geometry", "chord_inches", k.chord_inches);
    if (k.section.kind == tdflutter::grid::airfoil_section::shape::flat_plate)
      k.section.leading_edge_radius = k.section.trailing_edge_radius = 0.5 * k.section.thickness;
  }
  if (const auto* t = sub(file, root, "grid")) {
    only_keys(file, *t, "grid", {"ni", "nj", "inlet_distance", "exit_distance", "wake_points", "wall_spacing",
                                 "surface_clustering", "fan_fraction"});
    read(file, *t, "grid", "ni", k.grid.ni);
    read(file, *t, "grid", "nj", k.grid.nj);
    read(file, *t, "grid", "inlet_distance", k.grid.inlet_distance);
    read(file, *t, "grid", "exit_distance", k.grid.exit_distance);
    read(file, *t, "grid", "wake_points", k.grid.wake_points);
    read(file, *t, "grid", "wall_spacing", k.grid.wall_spacing);
    read(file, *t, "grid", "surface_clustering", k.grid.surface_clustering);
    read(file, *t, "grid", "fan_fraction", k.grid.fan_fraction);
  }
  if (const auto* t = sub(file, root, "steady")) {
    only_keys(file, *t, "steady", {"cfl", "max_iterations", "orders", "output_directory"});
    read(file, *t, "steady", "cfl", c.steady.cfl);
    read(file, *t, "steady", "max_iterations", c.steady.max_iterations);
    read(file, *t, "steady", "orders", c.steady.orders);
    read(file, *t, "steady", "output_directory", c.steady.output_directory);
  }
  // Ranges the library checks, reported against this file.
  try {
    if (!(k.inlet_mach > 1.0)) throw tdflutter::invalid_input("flow.mach = " + std::to_string(k.inlet_mach) + " must be > 1");
    tdflutter::ideal_gas{c.gamma}.validate();
    k.section.validate();
    k.grid.validate();
    if (k.blades < 1) throw tdflutter::invalid_input("geometry.blades must be >= 1");
    if (!(c.steady.cfl > 0.0 && c.steady.max_iterations > 0 && c.steady.orders > 0.0))
      throw tdflutter::invalid_input("steady.cfl, steady.max_iterations and steady.orders must be > 0");
  } catch (const tdflutter::invalid_input& e) {
    throw case_file_error(file.string() + ": " + e.what());
  }
  return c;
}

}  // namespace samples
