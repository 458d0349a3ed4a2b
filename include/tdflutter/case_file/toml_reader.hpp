#pragma once
/// \file toml_reader.hpp  Strict reading of TOML tables (toml++): an unknown key, a wrong type or
///                        a value out of range is an error naming the file, the line and the key;
///                        `--set table.key=value` overrides; inputs toml++ 3.3 cannot parse safely
///                        are refused before parsing.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <toml++/toml.h>

#include "tdflutter/core/config.hpp"

namespace tdflutter::case_file {

/// A bad case file: what(), naming file, line and key, is meant for the user.
struct case_file_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {

TDFLUTTER_INLINE std::string where(const std::filesystem::path& file, const toml::node& n)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  // A value from the command line (--set table.key=value) has no line in the file (toml++ does
  // not keep the source of inserted nodes), so it is named as coming from --set.
  if (n.source().begin.line == 0) return file.string() + ": --set";
  return file.string() + ":" + std::to_string(n.source().begin.line);
}
#else
;
#endif

/// Applies "table.key=value" overrides to a parsed case: the value is read as TOML (numbers,
/// booleans, arrays, quoted strings) or, failing that, taken as a bare string.
TDFLUTTER_INLINE void apply_overrides(const std::filesystem::path& file, toml::table& root,
                                      const std::vector<std::string>& overrides)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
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
#else
;
#endif

/// Checks that a table holds only the allowed keys.
TDFLUTTER_INLINE void only_keys(const std::filesystem::path& file, const toml::table& t, const std::string& table,
                                const std::set<std::string>& allowed)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  for (const auto& [key, node] : t)
    if (!allowed.contains(std::string(key.str()))) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw case_file_error(where(file, node) + ": unknown key '" + (table.empty() ? "" : table + ".") +
                            std::string(key.str()) + "' (allowed: " + list + ")");
    }
}
#else
;
#endif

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

TDFLUTTER_INLINE const toml::table* sub(const std::filesystem::path& file, const toml::table& root, const char* name)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
  const toml::node* n = root.get(name);
  if (n == nullptr) return nullptr;
  if (!n->is_table()) throw case_file_error(where(file, *n) + ": '" + name + "' must be a table [" + name + "]");
  return n->as_table();
}
#else
;
#endif

/// An array of N numbers (T = double: integers allowed) or N integers (T = int).
template <class T, std::size_t N>
void read_pair(const std::filesystem::path& file, const toml::table& t, const std::string& table, const char* key,
               std::array<T, N>& out) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return;
  const auto* a = n->as_array();
  const auto bad = [&] {
    return case_file_error(where(file, *n) + ": key '" + table + "." + key + "' must be an array of " + std::to_string(N) +
                           (std::is_integral_v<T> ? " integers" : " numbers"));
  };
  if (a == nullptr || a->size() != N) throw bad();
  for (std::size_t k = 0; k < N; ++k) {
    const auto& e = *a->get(k);
    if (e.is_integer()) out[k] = static_cast<T>(*e.value<int64_t>());
    else if (e.is_floating_point() && !std::is_integral_v<T>) out[k] = static_cast<T>(*e.value<double>());
    else throw bad();
  }
}

/// Inputs toml++ 3.3 (Debian 12) handles only through internal assumptions (asserts in debug
/// builds, undefined behaviour otherwise) are refused before parsing, with the line: NUL bytes,
/// a table header that does not start with a name ("[.a]", "[" alone), non-ASCII characters
/// outside comments and one-line strings (e.g. "β = 1", or after a line-ending backslash: toml++
/// reaches __builtin_unreachable in its Unicode whitespace test), unterminated strings and
/// quotes where no key or value can start. Found by the fuzzer (tests/fuzz/regressions).
TDFLUTTER_INLINE void refuse_unparseable(std::string_view text, const std::filesystem::path& file)
#if TDFLUTTER_CASE_FILE_DEFINITIONS
{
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
#else
;
#endif
}  // namespace detail

}  // namespace tdflutter::case_file
