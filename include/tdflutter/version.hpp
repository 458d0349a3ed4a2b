#pragma once
/// \file version.hpp  Library version (kept in step with CMakeLists.txt's project(VERSION)).

#define TDFLUTTER_VERSION_MAJOR 0
#define TDFLUTTER_VERSION_MINOR 1
#define TDFLUTTER_VERSION_PATCH 0

namespace tdflutter {
inline constexpr int version_major = TDFLUTTER_VERSION_MAJOR;
inline constexpr int version_minor = TDFLUTTER_VERSION_MINOR;
inline constexpr int version_patch = TDFLUTTER_VERSION_PATCH;
}  // namespace tdflutter
