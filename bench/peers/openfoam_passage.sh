#!/usr/bin/env bash
# The peer on the real problem: OpenFOAM's rhoCentralFoam (Debian's openfoam, v1912) and
# tdflutter, steady, on the flat-plate cascade's own passage grid (199 × 22 nodes, one passage,
# cyclic periodic lines translated by the gap, the wake cut closed), M₁ = 2.61 at α₀ = 1°
# (β = 29°). Prints, from this one run on this machine:
#   1. µs per cell (node) per step of each code;
#   2. the blade-surface Cp of both on the same grid (face centres against tdflutter's nodes,
#      interpolated along the chord), the largest difference over 0.05 ≤ s/c ≤ 0.95;
#   3. the wall time each needs to bring its Cp within 0.5 % (of the Cp range) of its own
#      converged Cp, and tdflutter's to its 10-order residual drop (rhoCentralFoam, explicit,
#      reports no residual; its convergence is judged by Cp alone).
#
#   bash bench/peers/openfoam_passage.sh [--keep DIR] [--end-time T]
# Installs openfoam when it is missing (apt, as root). Both codes single-threaded.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
keep=""
end_time=4
while (($#)); do
  case "$1" in
    --keep) keep="${2:?--keep needs a directory}"; shift 2 ;;
    --end-time) end_time="${2:?--end-time needs a value}"; shift 2 ;;
    *) echo "openfoam_passage.sh: unknown option '$1' (usage: openfoam_passage.sh [--keep DIR] [--end-time T])" >&2; exit 2 ;;
  esac
done

# shellcheck source=foam_common.sh
source "$here/foam_common.sh"  # foam_require, header, foam_gas_and_schemes, foam_passage_tools, foam_work_dir
foam_require
foam_passage_tools  # $mesher, $cli
foam_work_dir "$keep"
case_dir="$work/passage"
rm -rf "$case_dir"
mkdir -p "$case_dir"/{0,constant,system}
flat="$root/cases/flat_plate.toml"
incidence=(--set flow.inlet_angle_deg=29.0)
"$mesher" "$flat" "$case_dir" "${incidence[@]}"

# Gas, schemes and solvers of the rhoCentralFoam tutorials (foam_common.sh).
mach=2.61
foam_gas_and_schemes "$case_dir"
ux=$(awk -v m="$mach" 'BEGIN { b = 29 * atan2(0, -1) / 180; printf "%.12f", m * cos(b) }')
uy=$(awk -v m="$mach" 'BEGIN { b = 29 * atan2(0, -1) / 180; printf "%.12f", m * sin(b) }')
field() {  # name class dimensions value wall-condition
  {
    header "$2" "$1"
    cat <<FIELD
dimensions $3;
internalField uniform $4;
boundaryField {
  inlet  { type fixedValue; value uniform $4; }
  outlet { type zeroGradient; }
  blade  { $5 }
  periodic_lower { type cyclic; }
  periodic_upper { type cyclic; }
  frontAndBack { type empty; }
}
FIELD
  } >"$case_dir/0/$1"
}
field p volScalarField "[1 -1 -2 0 0 0 0]" 1 "type zeroGradient;"
field T volScalarField "[0 0 0 1 0 0 0]" 1 "type zeroGradient;"
field U volVectorField "[0 1 -1 0 0 0 0]" "($ux $uy 0)" "type slip;"
# Courant 0.5 (rhoCentralFoam's explicit limit; its tutorials use 0.2), the blade's pressure
# every 0.05 time units (one flow-through of the 3-chord passage is ≈ 1.3).
{
  header dictionary controlDict
  cat <<CONTROL
application rhoCentralFoam; startFrom startTime; startTime 0; stopAt endTime; endTime $end_time;
deltaT 1e-5; writeControl adjustableRunTime; writeInterval 0.05; purgeWrite 2; writeFormat ascii;
writePrecision 10; writeCompression off; timeFormat general; timePrecision 8;
runTimeModifiable false; adjustTimeStep yes; maxCo 0.5; maxDeltaT 1;
functions {
  bladePressure { type surfaces; libs ("libsampling.so"); writeControl writeTime; surfaceFormat raw;
                  fields (p); interpolationScheme cellPoint;
                  surfaces ( blade { type patch; patches (blade); interpolate false; } ); }
}
CONTROL
} >"$case_dir/system/controlDict"

cd "$case_dir"
checkMesh >log.checkMesh 2>&1 || { echo "openfoam_passage.sh: checkMesh failed, see $case_dir/log.checkMesh" >&2; exit 1; }
grep -q "Mesh OK" log.checkMesh || { echo "openfoam_passage.sh: checkMesh found errors, see $case_dir/log.checkMesh" >&2; exit 1; }
cells=$(awk '/^ *cells:/ { print $2; exit }' log.checkMesh)
rhoCentralFoam >log.rhoCentralFoam 2>&1 || { echo "openfoam_passage.sh: rhoCentralFoam failed, see $case_dir/log.rhoCentralFoam" >&2; exit 1; }
steps=$(grep -c '^ExecutionTime' log.rhoCentralFoam)
of_us=$(awk -v cells="$cells" '/^ExecutionTime/ { n++; t[n] = $3 }
  END { skip = 20; printf "%.4f", 1e6 * (t[n] - t[skip]) / (n - skip) / cells }' log.rhoCentralFoam)
# Wall time of each written time: the ExecutionTime printed after the step that reached it.
awk '/^Time = / { time = $3 } /^ExecutionTime/ { print time, $3 }' log.rhoCentralFoam >"$work/of_clock.txt"

# --- tdflutter on the same grid: converged, and the time to each iteration count ----------
steady_seconds() { awk -F'"steady_seconds": ' '{ split($2, a, ","); print a[1] }' "$1/timings.json"; }
# A run folder's surface Cp (x, y, cp, surface) as "s cp side" (side 0 lower, 1 upper), by s per side.
td_surface() {
  awk -F, 'NR > 2 { t = 28 * atan2(0, -1) / 180; printf "%.9f %.9f %d\n", $1 * cos(t) + $2 * sin(t), $3, ($4 == "upper") }' \
    "$1/steady_cp.csv" | sort -k3,3n -k1,1g
}
"$cli" steady "$flat" "${incidence[@]}" --threads 1 --no-render -o "$work/td" >"$work/td.log"
td_line=$(grep "steady flow" "$work/td.log")
td_total=$(steady_seconds "$work/td")
td_iterations=$(sed -E 's/.* in ([0-9]+) iterations.*/\1/' <<<"$td_line")

# Cp = (p − p1)/(½ ρ1 |U1|²), ρ1 = γ p1/T1 = 1.4 in the tutorial gas.
q1=$(awk -v m="$mach" 'BEGIN { printf "%.12f", 0.5 * 1.4 * m * m }')
# Largest |Cp_a − Cp_b| over 0.05 ≤ s ≤ 0.95 on each surface, b interpolated to a's points.
# Files: s cp side(0 lower, 1 upper) per line.
compare() {
  awk 'NR == FNR { s[$3, nb[$3]] = $1; c[$3, nb[$3]++] = $2; next }
       { side = $3; if ($1 < 0.05 || $1 > 0.95) next
         for (k = 1; k < nb[side]; k++) {
           a = s[side, k - 1]; b = s[side, k]
           if ((a - $1) * (b - $1) <= 0 && a != b) {
             v = c[side, k - 1] + ($1 - a) / (b - a) * (c[side, k] - c[side, k - 1])
             d = $2 - v; if (d < 0) d = -d; if (d > worst) worst = d; break
           }
         }
       }
       END { printf "%.5f", worst }' "$2" "$1"
}
# tdflutter's surface: its CSV (x, y, cp, surface) -> s cp side, sorted by s per side.
td_surface "$work/td" >"$work/td_cp.txt"
# OpenFOAM's: face centres of the blade patch; the side from the sign of the normal offset.
of_cp() {  # raw file -> s cp side
  awk -v q1="$q1" '!/^#/ && NF >= 4 { t = 28 * atan2(0, -1) / 180
      s = $1 * cos(t) + $2 * sin(t); n = -$1 * sin(t) + $2 * cos(t)
      printf "%.9f %.9f %d\n", s, ($4 - 1) / q1, (n > 0) }' "$1" | sort -k3,3n -k1,1g
}
last_dir=$(ls -d postProcessing/bladePressure/*/ | sort -t/ -k3 -g | tail -1)
of_cp "$last_dir/p_blade.raw" >"$work/of_cp_final.txt"
range=$(awk 'NR == 1 || $2 < lo { lo = $2 } NR == 1 || $2 > hi { hi = $2 } END { printf "%.6f", hi - lo }' "$work/of_cp_final.txt")
difference=$(compare "$work/of_cp_final.txt" "$work/td_cp.txt")
# OpenFOAM: the first written time after which every later Cp stays within 0.5 % of the range.
of_reach=""
for d in $(ls -d postProcessing/bladePressure/*/ | sort -t/ -k3 -g); do
  of_cp "$d/p_blade.raw" >"$work/of_cp_now.txt"
  worst=$(compare "$work/of_cp_now.txt" "$work/of_cp_final.txt")
  if awk -v w="$worst" -v r="$range" 'BEGIN { exit !(w <= 0.005 * r) }'; then
    [[ -n "$of_reach" ]] || of_reach=$(basename "$d")
  else
    of_reach=""
  fi
done
of_reach_clock=$(awk -v t="${of_reach:-inf}" '$1 + 0 >= t + 0 { print $2; exit }' "$work/of_clock.txt")
of_total=$(tail -1 "$work/of_clock.txt" | awk '{ print $2 }')
# tdflutter: the fewest iterations (in steps of 10) whose Cp is within 0.5 % of the range of its converged Cp.
td_range=$(awk 'NR == 1 || $2 < lo { lo = $2 } NR == 1 || $2 > hi { hi = $2 } END { printf "%.6f", hi - lo }' "$work/td_cp.txt")
td_reach=""; td_reach_seconds=""
for n in $(seq 10 10 "$td_iterations"); do
  [[ -z "$td_reach" ]] || break
  "$cli" steady "$flat" "${incidence[@]}" --threads 1 --no-render --set steady.max_iterations="$n" --set steady.orders=99 \
    -o "$work/td_$n" >/dev/null 2>&1 || true
  [[ -f "$work/td_$n/steady_cp.csv" ]] || continue
  td_surface "$work/td_$n" >"$work/td_cp_now.txt"
  worst=$(compare "$work/td_cp_now.txt" "$work/td_cp.txt")
  if awk -v w="$worst" -v r="$td_range" 'BEGIN { exit !(w <= 0.005 * r) }'; then
    td_reach=$n
    td_reach_seconds=$(steady_seconds "$work/td_$n")
  fi
done
# Per iteration: 1010 iterations against 10 (the grid and set-up, 0.25–0.37 s here, cancel; the
# converged run's 263 iterations are too few for that difference to be steady).
"$cli" steady "$flat" "${incidence[@]}" --threads 1 --no-render --set steady.max_iterations=1010 --set steady.orders=99 \
  -o "$work/td_1010" >/dev/null 2>&1
t10=$(steady_seconds "$work/td_10")
t1010=$(steady_seconds "$work/td_1010")
per_iteration=$(awk -v a="$t1010" -v b="$t10" 'BEGIN { printf "%.6e", (a - b) / 1000 }')
td_us=$(awk -v t="$per_iteration" 'BEGIN { printf "%.4f", 1e6 * t / (199 * 22) }')
td_setup=$(awk -v b="$t10" -v t="$per_iteration" 'BEGIN { printf "%.3f", b - 10 * t }')
td_reach_iterations_seconds=$(awk -v n="${td_reach:-0}" -v t="$per_iteration" 'BEGIN { printf "%.3f", n * t }')

printf "flat-plate passage, M1 = %s, alpha0 = 1 deg, %s cells (OpenFOAM) / 199 x 22 nodes (tdflutter), one thread each\n" "$mach" "$cells"
printf "  rhoCentralFoam: %s steps to t = %s, %s s; %s us per cell per step (first 20 steps left out)\n" "$steps" "$end_time" "$of_total" "$of_us"
printf "  tdflutter: %s, %s s (grid and set-up %s s); %s us per node per iteration\n" "${td_line#*: }" "$td_total" "$td_setup" "$td_us"
printf "  blade Cp, OpenFOAM against tdflutter, 0.05 <= s/c <= 0.95: max |difference| %s (Cp range %s)\n" "$difference" "$range"
printf "  to Cp within 0.5 %% of its Cp range of its own converged Cp: rhoCentralFoam t = %s (%s s); tdflutter %s iterations (%s s of iterations, %s s with the grid)\n" \
  "${of_reach:-not reached}" "${of_reach_clock:--}" "${td_reach:-not reached}" "$td_reach_iterations_seconds" "${td_reach_seconds:--}"
