#!/usr/bin/env bash
# The main job: set up, build, run the main sample. Until the flutter analysis lands this is
# the supersonic wedge: a 10° compression ramp and a 10° expansion corner at M = 2.61,
# compared with the exact oblique-shock and Prandtl–Meyer relations.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh --target wedge
./build/release/samples/wedge --mach 2.61 --deflection 10
./build/release/samples/wedge --mach 2.61 --deflection -10
