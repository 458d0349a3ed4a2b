#!/usr/bin/env bash
# The main job: set up, build, and run the flat-plate flutter analysis of NASA TM-105625
# (frequency-domain sweep, time responses at V* = 0.6 and 1.0, automatic flutter search, plots,
# animation, ParaView series) into out/flat_plate/flutter. Extra arguments go to
# `tdflutter flutter`, e.g. `bash scripts/run.sh --no-frequency-domain` or `--restart`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh --target tdflutter_cli
./build/release/samples/tdflutter flutter cases/flat_plate.toml "$@"
