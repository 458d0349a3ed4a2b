#!/usr/bin/env bash
# Installs the Debian packages tdflutter needs, only those that are missing: `apt-get update`
# runs once, and not at all when everything is present (repeat runs stay fast).
#   bash scripts/setup.sh               the project's packages (below)
#   bash scripts/setup.sh PACKAGE ...   just these (the benchmarks' tools: valgrind, openfoam)
set -euo pipefail

# Core: compiler, CMake (with Ninja, which keeps both cores busy through the build), Eigen. Tests and benchmarks: GoogleTest, Google Benchmark. Case files:
# toml++. The `tdflutter` command line: CLI11. Plots, frames and video: OpenCV; off-screen
# OpenGL for the animation: OSMesa. A whole row across processes (mpirun -np P tdflutter wheel)
# and its tests: OpenMPI. ccache: a second clone or a rebuilt build folder on this machine
# compiles from the cache.
packages=(g++ make ninja-build ccache cmake pkg-config libeigen3-dev libgtest-dev libbenchmark-dev libtomlplusplus-dev
          libcli11-dev libopencv-dev libosmesa6-dev libopenmpi-dev openmpi-bin)
(($# == 0)) || packages=("$@")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup: all packages present (${packages[*]})"
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  echo "setup: missing Debian packages: ${missing[*]}" >&2
  echo "setup: run as root, or install them with: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
