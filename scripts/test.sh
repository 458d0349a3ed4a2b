#!/usr/bin/env bash
# Set up, build everything, run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build/release -j "$(nproc 2>/dev/null || echo 2)" --output-on-failure
