#pragma once
/// \file plugin.hpp  The pictures of a run through a module loaded only when pictures are drawn.
///
/// OpenCV's image and video writers (with GDAL, HDF5, FFmpeg, GStreamer behind them) and OSMesa
/// (with LLVM) are about 250 shared libraries; a program linked to them spends ~0.2–0.4 s in the
/// dynamic loader before main, whether it draws or not. A program that only sometimes draws
/// links none of them: it records frames (frames.hpp, no OpenCV) and, when it has something to
/// draw, loads libtdflutter_render.so (samples/tdflutter/render_plugin.cpp, linked to
/// tdflutter::render) with dlopen and calls the functions of its `plugin` table. Programs that
/// always draw can keep including study_pictures.hpp and linking tdflutter::render directly.
///
/// The table passes library types by reference, so the module must come from the same build as
/// the program: `abi` carries a version and the sizes of those types, and a module whose stamp
/// differs is refused with the path and both stamps named.

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tdflutter/render/frames.hpp"
#include "tdflutter/study/flutter_analysis.hpp"
#include "tdflutter/study/picture_settings.hpp"
#include "tdflutter/study/wheel.hpp"

namespace tdflutter::render {

/// Identifies the build a module comes from: the table's version and the sizes of what it takes.
struct plugin_abi {
  int version = 1;
  std::size_t sizes[6] = {sizeof(study::analysis_case),         sizeof(study::flutter_result),
                          sizeof(study::wheel_response_result), sizeof(study::picture_settings),
                          sizeof(cascade_frame),                sizeof(std::filesystem::path)};
  [[nodiscard]] bool operator==(const plugin_abi&) const = default;
  [[nodiscard]] std::string text() const {
    std::string s = "v" + std::to_string(version);
    for (const auto n : sizes) s += "/" + std::to_string(n);
    return s;
  }
};

/// What the module draws (study_pictures.hpp and wheel_pictures.hpp behind each entry).
struct plugin {
  plugin_abi abi;
  /// write_analysis_plots: responses, damping against V*, Im{c_m}(σ), k_b,F(σ), steady Cp.
  void (*analysis_plots)(const std::filesystem::path& dir, const study::analysis_case&, const study::flutter_result&,
                         std::size_t given_responses);
  /// write_animation: the frames as PNGs and a video in dir/animation; returns the report line.
  std::string (*animation)(const std::filesystem::path& dir, const study::analysis_case&, const study::picture_settings&,
                           const std::vector<cascade_frame>&, double v_star, const std::string& title);
  /// write_wheel_plots: ζ of every traveling wave and α of every blade.
  void (*wheel_plots)(const std::filesystem::path& dir, const std::string& name, const study::wheel_response_result&);
  /// write_frames: any frames (a saved series) as PNGs and a video in `out`; returns the report line.
  std::string (*frames)(const std::filesystem::path& out, const std::string& stem, const std::vector<cascade_frame>&,
                        const study::picture_settings&, double gap, const std::string& field, const std::string& title);
};

/// The module's one exported symbol: extern "C" const tdflutter::render::plugin* <this name>().
inline constexpr const char* plugin_entry = "tdflutter_render_plugin";
inline constexpr const char* plugin_file = "libtdflutter_render.so";

/// The loaded module, or why there is none (`table == nullptr`, `error` says what was tried).
struct loaded_plugin {
  const plugin* table = nullptr;
  std::string error;
  std::filesystem::path path;
};

namespace detail {
inline std::filesystem::path executable_directory() {
  char buffer[PATH_MAX];
  const auto n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return {};
  return std::filesystem::path(std::string(buffer, static_cast<std::size_t>(n))).parent_path();
}

inline loaded_plugin open_plugin(const std::vector<std::filesystem::path>& candidates) {
  loaded_plugin r;
  std::string tried;
  for (const auto& path : candidates) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path.string();
      continue;
    }
    // RTLD_LOCAL: the module's OpenCV and OSMesa symbols stay its own.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      r.error = "could not load " + path.string() + ": " + ::dlerror();
      return r;
    }
    using entry_t = const plugin* (*)();
    const auto entry = reinterpret_cast<entry_t>(::dlsym(handle, plugin_entry));
    if (entry == nullptr) {
      r.error = path.string() + " has no symbol " + plugin_entry + " (not a tdflutter render module)";
      return r;
    }
    const plugin* table = entry();
    if (!(table->abi == plugin_abi{})) {
      r.error = path.string() + " comes from another build (its stamp " + table->abi.text() + ", this program's " +
                plugin_abi{}.text() + "): rebuild both, or point TDFLUTTER_RENDER_PLUGIN at the matching module";
      return r;
    }
    r.table = table;  // never unloaded: the process may hold its pictures' handles to the end
    r.path = path;
    return r;
  }
  r.error = "no render module " + std::string(plugin_file) + " (looked for " + tried +
            "; build the tdflutter_render_plugin target, or set TDFLUTTER_RENDER_PLUGIN to its path)";
  return r;
}
}  // namespace detail

/// Loads the module once per process: $TDFLUTTER_RENDER_PLUGIN if set (then only that file),
/// else next to the executable (the build tree), else `installed_relative` from the
/// executable's directory (the install tree, e.g. "../lib/tdflutter").
inline const loaded_plugin& load_plugin(const std::string& installed_relative = {}) {
  static const loaded_plugin loaded = [&] {
    if (const char* forced = std::getenv("TDFLUTTER_RENDER_PLUGIN"); forced != nullptr && *forced != '\0') {
      auto r = detail::open_plugin({forced});
      if (r.table == nullptr && !std::filesystem::exists(forced))
        r.error = "TDFLUTTER_RENDER_PLUGIN=" + std::string(forced) + " does not exist";
      return r;
    }
    const auto here = detail::executable_directory();
    std::vector<std::filesystem::path> candidates{here / plugin_file};
    if (!installed_relative.empty()) candidates.push_back((here / installed_relative / plugin_file).lexically_normal());
    return detail::open_plugin(candidates);
  }();
  return loaded;
}

}  // namespace tdflutter::render
