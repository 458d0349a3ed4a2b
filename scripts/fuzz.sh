#!/usr/bin/env bash
# Fuzzes the case-file reader (or, with `section`, the coordinate-file reader) with libFuzzer (clang, ASan + UBSan) for a bounded time, seeded
# with the project's case files. Built with NDEBUG like the shipped programs: toml++'s internal
# asserts (which fire on some malformed headers and arrays and are no-ops in GCC release
# builds, where they merely precede a proper parse error) are off, while UBSan still catches
# real undefined behaviour such as toml++ reaching __builtin_unreachable. Crashes land in build/fuzz/crashes; copy each into
# tests/fuzz/regressions (ctest replays that folder) and fix the reader.
#   bash scripts/fuzz.sh [SECONDS] [case|section]   (default 60 s, the case-file reader)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
target=${2:-case}
command -v clang++ >/dev/null || { echo "fuzz: needs clang++ (apt-get install clang)" >&2; exit 1; }
mkdir -p build/fuzz/crashes
if [[ $target == section ]]; then
  mkdir -p build/fuzz/section_corpus
  cp cases/sections/*.dat tests/sections/*.* tests/sections/bad/*.dat build/fuzz/section_corpus/
  corpus=build/fuzz/section_corpus source=tests/fuzz/fuzz_section_file.cpp dict=()
else
  mkdir -p build/fuzz/corpus
  cp cases/*.toml tests/cases/*.toml build/fuzz/corpus/
  corpus=build/fuzz/corpus source=tests/fuzz/fuzz_case_file.cpp dict=(-dict=tests/fuzz/toml.dict)
fi
clang++ -std=c++20 -O1 -g -DNDEBUG -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -Iinclude -I/usr/include/eigen3 "$source" -o build/fuzz/fuzz_$target
./build/fuzz/fuzz_$target "$corpus" -max_total_time="$seconds" -artifact_prefix=build/fuzz/crashes/ \
  "${dict[@]}" -print_final_stats=1 2>&1 | tail -n 25
