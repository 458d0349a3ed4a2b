#!/usr/bin/env bash
# Configures (once) and builds the release preset into build/release (Ninja).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
# A build folder of another generator (older versions used Makefiles) is configured anew.
if [[ -f build/release/CMakeCache.txt ]] && ! grep -q "^CMAKE_GENERATOR:INTERNAL=Ninja$" build/release/CMakeCache.txt; then
  rm -rf build/release
fi
[[ -f build/release/CMakeCache.txt ]] || cmake --preset release >/dev/null
cmake --build build/release -j "$jobs" "$@"
