#!/usr/bin/env bash
# Configures (once) and builds the release preset into build/release.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
[[ -f build/release/CMakeCache.txt ]] || cmake --preset release >/dev/null
cmake --build build/release -j "$jobs" "$@"
