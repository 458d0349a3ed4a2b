#!/usr/bin/env bash
# bench/roofline.sh — what one step of the deforming channel (bench_step's unsteady_step) does
# per grid point, counted by instrumentation: valgrind's cachegrind runs `bench_step count` with
# two step counts, and the difference is the cost of the extra steps alone (no set-up). Printed per point
# per step: instructions, data references, and cache lines filled into L1 (from L2), into L2 (from
# L3) and into L3 (from memory) — cachegrind models one first level and one last level, so it runs
# once with the last level as this core's L2 and once as the L3. The bytes moved are the line
# fills × 64 (write-backs of dirty lines come on top, at most the written share).
#
#   bash bench/roofline.sh [build/release] [block|diagonal]     (installs valgrind when missing, as root)
# Cache geometry (Zen 3 EPYC: L1d 32 KiB 8-way, L2 512 KiB 8-way, L3 32 MiB 16-way) can be
# changed with D1=, L2=, L3= in the environment, in cachegrind's size,ways,line form.
set -euo pipefail
build=${1:-build/release}
scheme=${2:-block}
program="$build/bench/bench_step"
[[ -x "$program" ]] || { echo "roofline.sh: no $program (build the bench_step target first)" >&2; exit 2; }
command -v valgrind >/dev/null || bash "$(dirname "$0")/../scripts/setup.sh" valgrind
D1=${D1:-32768,8,64}
L2=${L2:-524288,8,64}
L3=${L3:-33554432,16,64}

# count LL STEPS NI NJ -> "instructions data_refs d1_misses ll_misses" (data misses only)
count() {
  local out
  out=$(valgrind --tool=cachegrind --cache-sim=yes --D1="$D1" --LL="$1" --cachegrind-out-file=/dev/null \
        "$program" count "$scheme" "$3" "$4" "$2" 2>&1)
  local i d m1 ml
  i=$(sed -n 's/.*I *refs: *\([0-9,]*\).*/\1/p' <<<"$out" | tr -d ,)
  d=$(sed -n 's/.*D *refs: *\([0-9,]*\).*/\1/p' <<<"$out" | tr -d ,)
  m1=$(sed -n 's/.*D1 *misses: *\([0-9,]*\).*/\1/p' <<<"$out" | tr -d ,)
  ml=$(sed -n 's/.*LLd misses: *\([0-9,]*\).*/\1/p' <<<"$out" | tr -d ,)
  echo "$i $d $m1 $ml"
}

# valgrind 3.19 does not decode AVX-512: a native build on such a CPU stops at its first vector
# instruction. Count a build for AVX2 + FMA then (its counts are of that code, not of what the
# native build runs).
if ! probe=$(valgrind --tool=none "$program" count "$scheme" 31 5 1 2>&1); then
  if grep -q "Unrecognised instruction" <<<"$probe"; then
    echo "roofline.sh: valgrind cannot run $program (an instruction it does not know: AVX-512 in a native build on" \
         "this CPU). Count an AVX2 build: cmake -S . -B build/x86-64-v3 -G Ninja -DCMAKE_BUILD_TYPE=Release" \
         "-DTDFLUTTER_MARCH=x86-64-v3 && cmake --build build/x86-64-v3 --target bench_step && bash bench/roofline.sh build/x86-64-v3" >&2
  else
    echo "roofline.sh: $program failed under valgrind:" >&2
    tail -5 <<<"$probe" >&2
  fi
  exit 1
fi

printf "%s scheme, per grid point per step (cachegrind: D1 %s, L2 %s, L3 %s)\n" "$scheme" "$D1" "$L2" "$L3"
printf "%-10s %13s %10s %14s %14s %14s\n" grid instructions "data refs" "B from L2" "B from L3" "B from memory"
for size in "100 11 20" "199 22 10" "400 44 4" "800 88 2" "1000 100 2"; do
  read -r ni nj n <<<"$size"
  read -r i1 d1 a1 b1 <<<"$(count "$L2" "$n" "$ni" "$nj")"
  read -r i2 d2 a2 b2 <<<"$(count "$L2" $((2 * n)) "$ni" "$nj")"
  read -r _ _ _ c1 <<<"$(count "$L3" "$n" "$ni" "$nj")"
  read -r _ _ _ c2 <<<"$(count "$L3" $((2 * n)) "$ni" "$nj")"
  awk -v g="${ni}x${nj}" -v p=$((ni * nj)) -v n="$n" -v i=$((i2 - i1)) -v d=$((d2 - d1)) -v a=$((a2 - a1)) \
      -v b=$((b2 - b1)) -v c=$((c2 - c1)) \
      'BEGIN { s = p * n; printf "%-10s %13.0f %10.0f %14.0f %14.0f %14.0f\n", g, i / s, d / s, 64 * a / s, 64 * b / s, 64 * c / s }'
done
