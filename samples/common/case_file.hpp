#pragma once
// samples/common/case_file.hpp — reads a cascade case from a TOML file (toml++), strictly:
// an unknown key, a wrong type or a value the library rejects is an error that names the file,
// the line and the key. (The `tdflutter` command line of the render/CLI issue takes this over.)

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include <tdflutter/cascade/interblade_phase.hpp>
#include <tdflutter/core/ideal_gas.hpp>
#include <tdflutter/io/atomic_file.hpp>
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

/// The typical section of every blade (paper eq. 4) and where it pitches.
struct structure_settings {
  double mass_ratio = 456.0;          ///< μ
  double radius_of_gyration = 0.4311;  ///< r_α
  double damping_ratio = 0.0;          ///< ζ_α
  double elastic_axis = 0.3;           ///< x'/c (flat plate 0.3; rotor and stator "near mid-chord": 0.5)
};

/// Forced motion and time stepping of the time-domain responses.
struct unsteady_settings {
  double sigma_deg = 180.0;             ///< σ of the forced start
  double amplitude_deg = 1.0;           ///< α₁ of the forced start
  double forced_reduced_frequency = 0;  ///< k_b of the forced cycles; 0: ω = ω_α (k_b = 1/V*)
  int steps_per_cycle = 400;            ///< of the forced motion; Δτ stays after release
  int forced_cycles = 3;
  int free_cycles = 10;
  int skip_cycles = 1;                  ///< free cycles left out of the damping measurement
  std::string coupling = "sequential";  ///< or "extrapolated"
};

/// The forced-motion sweep of the frequency-domain analysis.
struct frequency_domain_settings {
  double reduced_frequencies[2] = {1.0, 1.5};
  double sigma_step_deg = 30.0;
  int steps_per_cycle = 200;  ///< 0: unsteady.steps_per_cycle (the same Δτ per cycle in both domains)
  int max_cycles = 8;
  bool enabled = true;
  /// "bdf2" (second order; with subiterations >= 2 within 0.15 % of the Δτ → 0 limit at 200
  /// steps per cycle) or "euler_implicit" (the paper's first-order scheme: 2 % off at 400).
  std::string time_scheme = "bdf2";
  int subiterations = 3;  ///< Newton sub-iterations per step (interfaces exchanged after each)
};

/// The time-domain flutter analysis: two V* (the paper's), then an automatic search.
struct flutter_settings {
  double reduced_speeds[2] = {0.6, 1.0};
  bool search = true;
  double damping_tolerance = 5e-6;  ///< |ζ| that counts as neutral
  double speed_tolerance = 0.002;   ///< relative bracket width that ends the search
  int max_responses = 6;            ///< responses the search may add (bracketing included)
};

/// The animation and plots.
struct render_settings {
  int width = 1280, height = 720;
  int frames_per_cycle = 25;
  int cycles = 4;        ///< the last free cycles of the higher-V* response are animated
  int blades_shown = 6;  ///< the group is replicated with the tuned-cascade phase relation
  std::string field = "cp";  ///< cp, mach, density, entropy
  bool grid_lines = false;
  bool enabled = true;
};

struct case_file {
  std::string base = "flat_plate";  ///< which of the paper's cases the defaults came from
  tdflutter::cascade::cascade_case cascade;
  double gamma = 1.4;
  steady_settings steady;
  structure_settings structure;
  unsteady_settings unsteady;
  frequency_domain_settings frequency_domain;
  flutter_settings flutter;
  render_settings render;
};

namespace detail {

inline std::string where(const std::filesystem::path& file, const toml::node& n) {
  // A value from the command line (--set table.key=value) has no line in the file (toml++ does
  // not keep the source of inserted nodes), so it is named as coming from --set.
  if (n.source().begin.line == 0) return file.string() + ": --set";
  return file.string() + ":" + std::to_string(n.source().begin.line);
}

/// Applies "table.key=value" overrides to a parsed case: the value is read as TOML (numbers,
/// booleans, arrays, quoted strings) or, failing that, taken as a bare string.
inline void apply_overrides(const std::filesystem::path& file, toml::table& root, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw case_file_error(file.string() + ": --set '" + o + "' must look like table.key=value");
    const std::string key = o.substr(0, eq), value = o.substr(eq + 1);
    const std::string origin = "--set " + key;
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + value, origin);
    } catch (const toml::parse_error&) {
      parsed = toml::parse("v = \"" + value + "\"", origin);
    }
    toml::table* t = &root;
    std::string::size_type start = 0;
    for (auto dot = key.find('.'); dot != std::string::npos; start = dot + 1, dot = key.find('.', start)) {
      const std::string part = key.substr(start, dot - start);
      if (t->get(part) == nullptr) t->insert(part, toml::table{});
      t = t->get(part)->as_table();
      if (t == nullptr) throw case_file_error(file.string() + ": " + origin + ": '" + part + "' is not a table");
    }
    t->insert_or_assign(key.substr(start), *parsed.get("v"));
  }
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
  } else if constexpr (std::is_same_v<T, bool>) {
    v = n->value_exact<bool>();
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

template <std::size_t N>
void read_pair(const std::filesystem::path& file, const toml::table& t, const std::string& table, const char* key,
               double (&out)[N]) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return;
  const auto* a = n->as_array();
  const auto bad = [&] {
    return case_file_error(where(file, *n) + ": key '" + table + "." + key + "' must be an array of " + std::to_string(N) +
                           " numbers");
  };
  if (a == nullptr || a->size() != N) throw bad();
  for (std::size_t k = 0; k < N; ++k) {
    const auto& e = *a->get(k);
    if (e.is_integer()) out[k] = static_cast<double>(*e.value<int64_t>());
    else if (e.is_floating_point()) out[k] = *e.value<double>();
    else throw bad();
  }
}

/// The ranges of the unsteady, flutter and render settings; throws invalid_input naming the key.
inline void validate_analysis(const case_file& c) {
  using tdflutter::invalid_input;
  const auto need = [](bool ok, const std::string& what) {
    if (!ok) throw invalid_input(what);
  };
  const auto& s = c.structure;
  need(s.mass_ratio > 0.0, "structure.mass_ratio = " + std::to_string(s.mass_ratio) + " must be > 0");
  need(s.radius_of_gyration > 0.0, "structure.radius_of_gyration = " + std::to_string(s.radius_of_gyration) + " must be > 0");
  need(s.damping_ratio >= 0.0 && s.damping_ratio < 1.0, "structure.damping_ratio must lie in [0, 1)");
  need(s.elastic_axis > 0.0 && s.elastic_axis < 1.0,
       "structure.elastic_axis = " + std::to_string(s.elastic_axis) + " must lie in (0, 1) (fraction of chord)");
  const auto& u = c.unsteady;
  need(u.amplitude_deg > 0.0 && u.amplitude_deg <= 4.0,
       "unsteady.amplitude_deg = " + std::to_string(u.amplitude_deg) + " must lie in (0, 4] (cells stay positive to ~4.3 deg)");
  need(u.steps_per_cycle >= 20, "unsteady.steps_per_cycle = " + std::to_string(u.steps_per_cycle) + " must be >= 20");
  need(u.forced_cycles >= 1, "unsteady.forced_cycles must be >= 1");
  need(u.skip_cycles >= 0 && u.free_cycles >= u.skip_cycles + 2,
       "unsteady.free_cycles = " + std::to_string(u.free_cycles) + " must be >= skip_cycles + 2 = " + std::to_string(u.skip_cycles + 2));
  need(u.forced_reduced_frequency >= 0.0, "unsteady.forced_reduced_frequency must be >= 0 (0: at the pitch frequency)");
  try {
    (void)tdflutter::cascade::grids_per_group(u.sigma_deg, c.cascade.blades);  // σ must close within N
  } catch (const invalid_input& e) {
    throw invalid_input(std::string("unsteady.sigma_deg: ") + e.what());
  }
  const auto& f = c.frequency_domain;
  need(f.reduced_frequencies[0] > 0.0 && f.reduced_frequencies[1] > f.reduced_frequencies[0],
       "frequency_domain.reduced_frequencies must be [k1, k2] with 0 < k1 < k2");
  need(f.sigma_step_deg > 0.0 && f.sigma_step_deg <= 180.0, "frequency_domain.sigma_step_deg must lie in (0, 180]");
  need((f.steps_per_cycle == 0 || f.steps_per_cycle >= 20) && f.max_cycles >= 2,
       "frequency_domain.steps_per_cycle must be 0 (as unsteady) or >= 20, and max_cycles >= 2");
  need(f.subiterations >= 1 && f.subiterations <= 20,
       "frequency_domain.subiterations = " + std::to_string(f.subiterations) + " must lie in 1 … 20");
  const auto& fl = c.flutter;
  need(fl.reduced_speeds[0] > 0.0 && fl.reduced_speeds[1] > fl.reduced_speeds[0],
       "flutter.reduced_speeds must be [V1, V2] with 0 < V1 < V2");
  need(fl.damping_tolerance > 0.0 && fl.speed_tolerance > 0.0 && fl.max_responses >= 0,
       "flutter.damping_tolerance, speed_tolerance must be > 0 and max_responses >= 0");
  const auto& r = c.render;
  need(r.width >= 64 && r.width <= 8192 && r.height >= 64 && r.height <= 8192, "render.width, render.height must lie in [64, 8192]");
  need(r.frames_per_cycle >= 2 && r.cycles >= 1 && r.cycles <= u.free_cycles,
       "render.frames_per_cycle >= 2 and 1 <= render.cycles <= unsteady.free_cycles");
  need(r.blades_shown >= 1 && r.blades_shown <= 64, "render.blades_shown must lie in [1, 64]");
}

}  // namespace detail

/// Reads a case; keys not given keep the defaults of `base` (one of the paper's cases, chosen by
/// the file's `base = "flat_plate" | "sstf_rotor" | "sstf_stator"`, default flat_plate).
inline case_file case_from_table(const std::filesystem::path& file, toml::table root, const std::vector<std::string>& overrides);

namespace detail {
/// Inputs toml++ 3.3 (Debian 12) handles only through internal assumptions (asserts in debug
/// builds, undefined behaviour otherwise) are refused before parsing, with the line: NUL bytes,
/// a table header that does not start with a name ("[.a]", "[" alone), non-ASCII characters
/// outside comments and one-line strings (e.g. "β = 1", or after a line-ending backslash: toml++
/// reaches __builtin_unreachable in its Unicode whitespace test), unterminated strings and
/// quotes where no key or value can start. Found by the fuzzer (tests/fuzz/regressions).
inline void refuse_unparseable(std::string_view text, const std::filesystem::path& file) {
  const auto fail = [&](int line, const std::string& why) {
    throw case_file_error(file.string() + ":" + std::to_string(line) + ": " + why);
  };
  int line = 1, brackets = 0;
  bool line_start = true, in_header = false;
  char prev = '\n';  // the last character that is not a space (a newline at the start of a line)
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char ch = text[k];
    if (ch == '\0') fail(line, "a NUL byte (not a text file?)");
    if (ch == '\n') {
      if (in_header) fail(line, "a table header must start with a name");
      ++line, line_start = true, prev = '\n';
      continue;
    }
    if (in_header && ch != ' ' && ch != '\t' && ch != '[' && ch != '"' && ch != '\'') {
      const bool bare = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
      if (!bare) fail(line, std::string("a table header must start with a name, not '") + ch + "'");
    }
    if (ch == '#') {  // a comment: anything up to the end of the line
      while (k + 1 < text.size() && text[k + 1] != '\n') {
        if (text[++k] == '\0') fail(line, "a NUL byte (not a text file?)");
      }
      continue;
    }
    if ((ch == '"' || ch == '\'') && prev != '\n' && prev != '=' && prev != '[' && prev != ',' && prev != '{' && prev != '.') {
      fail(line, std::string("a quote after '") + prev + "' (strings are keys or values)");
    }
    if (ch == '"' || ch == '\'') {  // a string (basic, literal, or multi-line): skip to its end
      const bool triple = text.substr(k, 3) == std::string(3, ch);
      const std::string_view close = triple ? std::string_view(ch == '"' ? "\"\"\"" : "\'\'\'") : std::string_view(&text[k], 1);
      std::size_t m = k + (triple ? 3 : 1);
      for (; m < text.size(); ++m) {
        if (text[m] == '\0') fail(line, "a NUL byte (not a text file?)");
        if (triple && static_cast<unsigned char>(text[m]) >= 0x80)
          fail(line, "a non-ASCII character in a multi-line string (allowed in comments and one-line strings)");
        if (text[m] == '\n') {
          if (!triple) fail(line, "an unterminated string");
          ++line;
        }
        if (ch == '"' && text[m] == '\\') {  // an escape: its character must be ASCII
          if (m + 1 < text.size() && static_cast<unsigned char>(text[m + 1]) >= 0x80)
            fail(line, "a backslash before a non-ASCII character (not a TOML escape)");
          if (m + 1 < text.size() && text[m + 1] == '\n') ++line;
          ++m;
          continue;
        }
        if (text.substr(m, close.size()) == close) break;
      }
      if (m >= text.size()) fail(line, "an unterminated string");
      k = m + close.size() - 1;
      line_start = in_header = false;
      prev = ch;
      continue;
    }
    if (static_cast<unsigned char>(ch) >= 0x80) fail(line, "a non-ASCII character outside a comment or a string");
    if (ch == ' ' || ch == '\t' || ch == '\r') continue;
    if (line_start && ch == '[') {
      in_header = true, line_start = false, brackets = 1, prev = ch;
      continue;
    }
    if (in_header && ch == '[') {  // [[array of tables]], never deeper
      if (++brackets > 2) fail(line, "a table header has at most two '['");
      prev = ch;
      continue;
    }
    line_start = in_header = false;
    prev = ch;
  }
  if (in_header) fail(line, "a table header must start with a name");
}
}  // namespace detail

inline case_file read_case_text(std::string_view text, const std::filesystem::path& name,
                                const std::vector<std::string>& overrides = {});

inline case_file read_case_file(const std::filesystem::path& file, const std::vector<std::string>& overrides = {}) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw case_file_error(file.string() + ": cannot open the case file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return read_case_text(text, file, overrides);
}

/// The same from text in memory (`name` stands for the file in messages): what the fuzzer drives.
inline case_file read_case_text(std::string_view text, const std::filesystem::path& name,
                                const std::vector<std::string>& overrides) {
  detail::refuse_unparseable(text, name);
  toml::table root;
  try {
    root = toml::parse(text, name.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << name.string() << ":" << e.source().begin.line << ": " << e.description();
    throw case_file_error(m.str());
  }
  return case_from_table(name, std::move(root), overrides);
}

inline case_file case_from_table(const std::filesystem::path& file, toml::table root, const std::vector<std::string>& overrides) {
  using namespace detail;
  apply_overrides(file, root, overrides);
  only_keys(file, root, "", {"name", "base", "flow", "geometry", "grid", "steady", "structure", "unsteady",
                             "frequency_domain", "flutter", "render"});
  std::string base = "flat_plate";
  read(file, root, "", "base", base);
  case_file c;
  c.base = base;
  if (base == "flat_plate") c.cascade = tdflutter::cascade::flat_plate_case();
  else if (base == "sstf_rotor") c.cascade = tdflutter::cascade::sstf_rotor_case();
  else if (base == "sstf_stator") c.cascade = tdflutter::cascade::sstf_stator_case();
  else throw case_file_error(where(file, *root.get("base")) + ": base = '" + base + "' (allowed: flat_plate, sstf_rotor, sstf_stator)");
  // The paper's structural and analysis parameters per case (its text and figs. 6-12).
  if (base != "flat_plate") c.structure.elastic_axis = 0.5;
  if (base == "sstf_rotor") {
    c.frequency_domain.reduced_frequencies[0] = 0.25, c.frequency_domain.reduced_frequencies[1] = 0.5;
    c.flutter.reduced_speeds[0] = 2.8, c.flutter.reduced_speeds[1] = 3.0;
  } else if (base == "sstf_stator") {
    c.frequency_domain.reduced_frequencies[0] = 0.3, c.frequency_domain.reduced_frequencies[1] = 0.4;
    c.flutter.reduced_speeds[0] = 2.0, c.flutter.reduced_speeds[1] = 2.5;
  }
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
                                 "surface_clustering", "fan_fraction", "smoothing"});
    read(file, *t, "grid", "ni", k.grid.ni);
    read(file, *t, "grid", "nj", k.grid.nj);
    read(file, *t, "grid", "inlet_distance", k.grid.inlet_distance);
    read(file, *t, "grid", "exit_distance", k.grid.exit_distance);
    read(file, *t, "grid", "wake_points", k.grid.wake_points);
    read(file, *t, "grid", "wall_spacing", k.grid.wall_spacing);
    read(file, *t, "grid", "surface_clustering", k.grid.surface_clustering);
    read(file, *t, "grid", "fan_fraction", k.grid.fan_fraction);
    std::string smoothing = k.grid.elliptic ? "elliptic" : "algebraic";
    read(file, *t, "grid", "smoothing", smoothing);
    if (smoothing != "algebraic" && smoothing != "elliptic")
      throw case_file_error(where(file, *t->get("smoothing")) + ": grid.smoothing = '" + smoothing +
                            "' (allowed: algebraic, elliptic)");
    k.grid.elliptic = smoothing == "elliptic";
  }
  if (const auto* t = sub(file, root, "steady")) {
    only_keys(file, *t, "steady", {"cfl", "max_iterations", "orders", "output_directory"});
    read(file, *t, "steady", "cfl", c.steady.cfl);
    read(file, *t, "steady", "max_iterations", c.steady.max_iterations);
    read(file, *t, "steady", "orders", c.steady.orders);
    read(file, *t, "steady", "output_directory", c.steady.output_directory);
  }
  if (const auto* t = sub(file, root, "structure")) {
    only_keys(file, *t, "structure", {"mass_ratio", "radius_of_gyration", "damping_ratio", "elastic_axis"});
    read(file, *t, "structure", "mass_ratio", c.structure.mass_ratio);
    read(file, *t, "structure", "radius_of_gyration", c.structure.radius_of_gyration);
    read(file, *t, "structure", "damping_ratio", c.structure.damping_ratio);
    read(file, *t, "structure", "elastic_axis", c.structure.elastic_axis);
  }
  if (const auto* t = sub(file, root, "unsteady")) {
    only_keys(file, *t, "unsteady", {"sigma_deg", "amplitude_deg", "forced_reduced_frequency", "steps_per_cycle",
                                     "forced_cycles", "free_cycles", "skip_cycles", "coupling"});
    auto& u = c.unsteady;
    read(file, *t, "unsteady", "sigma_deg", u.sigma_deg);
    read(file, *t, "unsteady", "amplitude_deg", u.amplitude_deg);
    read(file, *t, "unsteady", "forced_reduced_frequency", u.forced_reduced_frequency);
    read(file, *t, "unsteady", "steps_per_cycle", u.steps_per_cycle);
    read(file, *t, "unsteady", "forced_cycles", u.forced_cycles);
    read(file, *t, "unsteady", "free_cycles", u.free_cycles);
    read(file, *t, "unsteady", "skip_cycles", u.skip_cycles);
    read(file, *t, "unsteady", "coupling", u.coupling);
    if (u.coupling != "sequential" && u.coupling != "extrapolated")
      throw case_file_error(where(file, *t->get("coupling")) + ": unsteady.coupling = '" + u.coupling +
                            "' (allowed: sequential, extrapolated)");
  }
  if (const auto* t = sub(file, root, "frequency_domain")) {
    only_keys(file, *t, "frequency_domain",
              {"reduced_frequencies", "sigma_step_deg", "steps_per_cycle", "max_cycles", "enabled", "time_scheme", "subiterations"});
    auto& f = c.frequency_domain;
    read_pair(file, *t, "frequency_domain", "reduced_frequencies", f.reduced_frequencies);
    read(file, *t, "frequency_domain", "sigma_step_deg", f.sigma_step_deg);
    read(file, *t, "frequency_domain", "steps_per_cycle", f.steps_per_cycle);
    read(file, *t, "frequency_domain", "max_cycles", f.max_cycles);
    read(file, *t, "frequency_domain", "enabled", f.enabled);
    read(file, *t, "frequency_domain", "time_scheme", f.time_scheme);
    read(file, *t, "frequency_domain", "subiterations", f.subiterations);
    if (f.time_scheme != "bdf2" && f.time_scheme != "euler_implicit")
      throw case_file_error(where(file, *t->get("time_scheme")) + ": frequency_domain.time_scheme = '" + f.time_scheme +
                            "' (allowed: bdf2, euler_implicit)");
  }
  if (const auto* t = sub(file, root, "flutter")) {
    only_keys(file, *t, "flutter", {"reduced_speeds", "search", "damping_tolerance", "speed_tolerance", "max_responses"});
    auto& f = c.flutter;
    read_pair(file, *t, "flutter", "reduced_speeds", f.reduced_speeds);
    read(file, *t, "flutter", "search", f.search);
    read(file, *t, "flutter", "damping_tolerance", f.damping_tolerance);
    read(file, *t, "flutter", "speed_tolerance", f.speed_tolerance);
    read(file, *t, "flutter", "max_responses", f.max_responses);
  }
  if (const auto* t = sub(file, root, "render")) {
    only_keys(file, *t, "render", {"width", "height", "frames_per_cycle", "cycles", "blades_shown", "field", "grid_lines", "enabled"});
    auto& r = c.render;
    read(file, *t, "render", "width", r.width);
    read(file, *t, "render", "height", r.height);
    read(file, *t, "render", "frames_per_cycle", r.frames_per_cycle);
    read(file, *t, "render", "cycles", r.cycles);
    read(file, *t, "render", "blades_shown", r.blades_shown);
    read(file, *t, "render", "field", r.field);
    read(file, *t, "render", "grid_lines", r.grid_lines);
    read(file, *t, "render", "enabled", r.enabled);
    if (r.field != "cp" && r.field != "mach" && r.field != "density" && r.field != "entropy")
      throw case_file_error(where(file, *t->get("field")) + ": render.field = '" + r.field +
                            "' (allowed: cp, mach, density, entropy)");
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
    validate_analysis(c);
  } catch (const tdflutter::invalid_input& e) {
    throw case_file_error(file.string() + ": " + e.what());
  }
  return c;
}

/// The effective configuration (file + overrides + defaults) as a case file that reads back to
/// the same case: every run folder gets one (`case.toml`), so a run can be repeated exactly.
inline void write_case_file(const case_file& c, const std::filesystem::path& path) {
  const auto& k = c.cascade;
  const auto pair = [](const double (&v)[2]) { return toml::array{v[0], v[1]}; };
  toml::table t{
      {"name", k.name},
      {"base", c.base},
      {"flow", toml::table{{"mach", k.inlet_mach}, {"inlet_angle_deg", k.inlet_angle_deg}, {"gamma", c.gamma}}},
      {"geometry",
       toml::table{{"section", k.section.kind == tdflutter::grid::airfoil_section::shape::flat_plate ? "flat_plate" : "biconvex"},
                   {"thickness", k.section.thickness},
                   {"camber", k.section.camber},
                   {"leading_edge_radius", k.section.leading_edge_radius},
                   {"trailing_edge_radius", k.section.trailing_edge_radius},
                   {"stagger_deg", k.grid.stagger_deg},
                   {"gap", k.grid.gap},
                   {"blades", k.blades},
                   {"chord_inches", k.chord_inches}}},
      {"grid", toml::table{{"ni", k.grid.ni},
                           {"nj", k.grid.nj},
                           {"inlet_distance", k.grid.inlet_distance},
                           {"exit_distance", k.grid.exit_distance},
                           {"wake_points", k.grid.wake_points},
                           {"wall_spacing", k.grid.wall_spacing},
                           {"surface_clustering", k.grid.surface_clustering},
                           {"fan_fraction", k.grid.fan_fraction},
                           {"smoothing", k.grid.elliptic ? "elliptic" : "algebraic"}}},
      {"steady", toml::table{{"cfl", c.steady.cfl},
                             {"max_iterations", c.steady.max_iterations},
                             {"orders", c.steady.orders},
                             {"output_directory", c.steady.output_directory}}},
      {"structure", toml::table{{"mass_ratio", c.structure.mass_ratio},
                                {"radius_of_gyration", c.structure.radius_of_gyration},
                                {"damping_ratio", c.structure.damping_ratio},
                                {"elastic_axis", c.structure.elastic_axis}}},
      {"unsteady", toml::table{{"sigma_deg", c.unsteady.sigma_deg},
                               {"amplitude_deg", c.unsteady.amplitude_deg},
                               {"forced_reduced_frequency", c.unsteady.forced_reduced_frequency},
                               {"steps_per_cycle", c.unsteady.steps_per_cycle},
                               {"forced_cycles", c.unsteady.forced_cycles},
                               {"free_cycles", c.unsteady.free_cycles},
                               {"skip_cycles", c.unsteady.skip_cycles},
                               {"coupling", c.unsteady.coupling}}},
      {"frequency_domain", toml::table{{"reduced_frequencies", pair(c.frequency_domain.reduced_frequencies)},
                                       {"sigma_step_deg", c.frequency_domain.sigma_step_deg},
                                       {"steps_per_cycle", c.frequency_domain.steps_per_cycle},
                                       {"max_cycles", c.frequency_domain.max_cycles},
                                       {"enabled", c.frequency_domain.enabled},
                                       {"time_scheme", c.frequency_domain.time_scheme},
                                       {"subiterations", c.frequency_domain.subiterations}}},
      {"flutter", toml::table{{"reduced_speeds", pair(c.flutter.reduced_speeds)},
                              {"search", c.flutter.search},
                              {"damping_tolerance", c.flutter.damping_tolerance},
                              {"speed_tolerance", c.flutter.speed_tolerance},
                              {"max_responses", c.flutter.max_responses}}},
      {"render", toml::table{{"width", c.render.width},
                             {"height", c.render.height},
                             {"frames_per_cycle", c.render.frames_per_cycle},
                             {"cycles", c.render.cycles},
                             {"blades_shown", c.render.blades_shown},
                             {"field", c.render.field},
                             {"grid_lines", c.render.grid_lines},
                             {"enabled", c.render.enabled}}},
  };
  tdflutter::io::atomic_ofstream out(path);
  out << "# The effective configuration of this run (case file, --set overrides and defaults).\n" << t << '\n';
  out.commit();
}

/// For the single-purpose samples: the case file, or the reader's message (file:line: key) on
/// stderr after "program: " and exit status 2.
inline case_file read_case_file_or_exit(const char* program, const std::filesystem::path& file) {
  try {
    return read_case_file(file);
  } catch (const case_file_error& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    std::exit(2);
  }
}

}  // namespace samples
