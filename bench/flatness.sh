#!/usr/bin/env bash
# bench/flatness.sh — issue 21's "per-point cost within ±15 % from 100 × 11 to 1000 × 100",
# measured so that one run's luck does not decide it. bench_step's unsteady_step (both schemes,
# five grids) runs under several sizes of the environment, ROUNDS times each, and every binary
# given runs interleaved with the others; printed are the mean, the least and the largest µs per
# point per step of each grid, and each scheme's grids against the mean of its five means.
#
# Why the environment: the size of the environment moves the initial stack, and on this VM
# (AVX-512 EPYC, 2026-12-24) that alone moved the 1000 × 100 block step by 7 % (0.0654 to
# 0.0703 µs, the same binary under six names one to six characters long, three runs each; most
# likely the stack's spills aliasing the fields' addresses modulo 4 kB). The large grids also
# follow the host's memory traffic: the same binary gave 0.066 and 0.073 an hour apart. Paddings
# of 0 … 3.5 kB spread the stack over the 4 kB such aliasing depends on (bench/RESULTS.md).
#
#   bash bench/flatness.sh [ROUNDS] [bench_step binaries …]   (default: 2, build/release/bench/bench_step)
set -euo pipefail
rounds=${1:-2}
shift || true
binaries=("$@")
[[ ${#binaries[@]} -gt 0 ]] || binaries=(build/release/bench/bench_step)
for b in "${binaries[@]}"; do
  [[ -x "$b" ]] || { echo "flatness.sh: no $b (build the bench_step target first)" >&2; exit 2; }
done
paddings=(0 512 1024 1536 2048 2560 3072 3584)
runs=$(mktemp)
trap 'rm -f "$runs"' EXIT
for ((r = 0; r < rounds; ++r)); do
  for pad in "${paddings[@]}"; do
    filler=$(head -c "$pad" /dev/zero | tr '\0' x)
    for b in "${binaries[@]}"; do
      env TDFLUTTER_BENCH_PADDING="$filler" "$b" --benchmark_filter='^unsteady_step' --benchmark_min_time=0.3 2>/dev/null |
        sed -n 's/^unsteady_step<adi::\([a-z_]*\)>\/\([0-9]*\)\/\([0-9]*\) .*us_per_point_step=\([0-9.e-]*\).*/\1 \2x\3 \4/p' |
        sed "s#^#$b #" >>"$runs"
    done
  done
done
echo "µs per point per step: mean (least … largest) of ${rounds} rounds × ${#paddings[@]} environment sizes"
awk '
  { key = $1 SUBSEP $2 SUBSEP $3; sum[key] += $4; n[key]++
    if (!(key in lo) || $4 < lo[key]) lo[key] = $4
    if (!(key in hi) || $4 > hi[key]) hi[key] = $4
    if (!($1 SUBSEP $2 in seen)) { seen[$1 SUBSEP $2] = 1; order[++count] = $1 SUBSEP $2 } }
  END {
    split("100x11 199x22 400x44 800x88 1000x100", grids, " ")
    for (c = 1; c <= count; ++c) {
      split(order[c], bs, SUBSEP)
      line = sprintf("%s, %s:", bs[2], bs[1]); total = 0
      for (g = 1; g <= 5; ++g) {
        key = bs[1] SUBSEP bs[2] SUBSEP grids[g]; mean[g] = sum[key] / n[key]; total += mean[g]
        line = line sprintf("\n    %-9s %.4f (%.4f … %.4f)", grids[g], mean[g], lo[key], hi[key])
      }
      centre = total / 5; low = 1e9; high = -1e9
      for (g = 1; g <= 5; ++g) { d = 100 * (mean[g] / centre - 1); if (d < low) low = d; if (d > high) high = d }
      printf "%s\n    against the mean %.4f: %+.1f %% … %+.1f %%: %s\n", line, centre, low, high,
             (low >= -15 && high <= 15) ? "within ±15 %" : "NOT within ±15 %"
    }
  }' "$runs"
