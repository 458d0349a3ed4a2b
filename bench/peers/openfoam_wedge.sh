#!/usr/bin/env bash
# Side-by-side peer benchmark: OpenFOAM's rhoCentralFoam (Debian's openfoam, v1912) and
# tdflutter on the same supersonic test, the 10° compression corner at M = 2.61 of
# samples/wedge (wall y = 0 turning at x = 0, inflow at x = −0.25, exit at x = 1, top y = 1),
# at the same number of unknowns: tdflutter's 161 × 81 nodes, OpenFOAM's 160 × 80 cells.
#
#   bash bench/peers/openfoam_wedge.sh [--keep DIR]
#
# Prints, from this one run on this machine:
#   1. time per cell (point) per time step: rhoCentralFoam over a fixed number of steps at a
#      fixed Δt (Courant 0.5 on the smallest cell, startup excluded), tdflutter's wedge sample
#      over a fixed number of iterations;
#   2. the time each needs to bring the shock angle within 0.5 % of the exact θ–β–M value
#      (measured the same way on both: where p crosses the mid value between the ramp plateau
#      and p₁ on the grid lines 0.3 ≤ x ≤ 0.9, least-squares line; the corner is at x = 0);
#   3. steps per forced-oscillation cycle and wall time per cycle for the flat-plate cascade
#      passage at equal cell count (see bench/peers/README.md for how OpenFOAM's is counted).
# Installs openfoam when it is missing (apt, as root). Both codes run single-threaded.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
keep=""
while (($#)); do
  case "$1" in
    --keep) keep="${2:?--keep needs a directory}"; shift 2 ;;
    *) echo "openfoam_wedge.sh: unknown option '$1' (usage: openfoam_wedge.sh [--keep DIR])" >&2; exit 2 ;;
  esac
done

# --- dependencies -------------------------------------------------------------------------
# shellcheck source=foam_common.sh
source "$here/foam_common.sh"  # foam_require, header, foam_gas_and_schemes
foam_require
wedge="$root/build/release/samples/wedge"
cascade_steps="$root/build/release/bench/peer_cascade_steps"
if [[ ! -x "$wedge" || ! -x "$cascade_steps" ]]; then
  bash "$root/scripts/build.sh" >/dev/null
fi

work=${keep:-$(mktemp -d)}
[[ -n "$keep" ]] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"
case_dir="$work/wedge"
rm -rf "$case_dir"
mkdir -p "$case_dir"/{0,constant,system}

# --- the OpenFOAM case --------------------------------------------------------------------
# Gas, schemes and solvers of OpenFOAM's rhoCentralFoam tutorials (foam_common.sh): p = T = 1
# gives ρ = γ = 1.4, c = 1 and U = M.
mach=2.61
ramp_y=$(awk 'BEGIN { a = 10 * atan2(0, -1) / 180; printf "%.12f", sin(a) / cos(a) }')
{
  header dictionary blockMeshDict
  cat <<BLOCK
convertToMeters 1;
vertices ( (-0.25 0 0) (0 0 0) (1 $ramp_y 0) (1 1 0) (0 1 0) (-0.25 1 0)
           (-0.25 0 0.1) (0 0 0.1) (1 $ramp_y 0.1) (1 1 0.1) (0 1 0.1) (-0.25 1 0.1) );
blocks ( hex (0 1 4 5 6 7 10 11) (32 80 1) simpleGrading (1 1 1)
         hex (1 2 3 4 7 8 9 10) (128 80 1) simpleGrading (1 1 1) );
edges ();
boundary (
  inlet  { type patch; faces ((0 6 11 5)); }
  outlet { type patch; faces ((2 3 9 8)); }
  top    { type patch; faces ((5 4 10 11) (4 3 9 10)); }
  bottom { type wall;  faces ((0 1 7 6) (1 2 8 7)); }
  frontAndBack { type empty; faces ((0 5 4 1) (1 4 3 2) (6 7 10 11) (7 8 9 10)); }
);
BLOCK
} >"$case_dir/system/blockMeshDict"
foam_gas_and_schemes "$case_dir"
field() {  # name class dimensions internal inlet-value wall-condition
  {
    header "$2" "$1"
    cat <<FIELD
dimensions $3;
internalField uniform $4;
boundaryField {
  inlet  { type fixedValue; value uniform $4; }
  top    { type fixedValue; value uniform $4; }
  outlet { type zeroGradient; }
  bottom { $5 }
  frontAndBack { type empty; }
}
FIELD
  } >"$case_dir/0/$1"
}
field p volScalarField "[1 -1 -2 0 0 0 0]" 1 "type zeroGradient;"
field T volScalarField "[0 0 0 1 0 0 0]" 1 "type zeroGradient;"
field U volVectorField "[0 1 -1 0 0 0 0]" "($mach 0 0)" "type slip;"

# Δt at Courant 0.5 on the smallest cell: rhoCentralFoam's Kurganov–Tadmor flux with Euler time
# stepping is explicit; 0.5 is at its stability limit (the tutorials use 0.2), so this favours it.
dx=$(awk 'BEGIN { print 1.25 / 160 }')
dt=$(awk -v dx="$dx" -v m="$mach" 'BEGIN { printf "%.6e", 0.5 * dx / (m + 1) }')
control() {  # end-time write-interval
  {
    header dictionary controlDict
    cat <<CONTROL
application rhoCentralFoam; startFrom startTime; startTime 0; stopAt endTime; endTime $1;
deltaT $dt; writeControl timeStep; writeInterval $2; purgeWrite 0; writeFormat ascii;
writePrecision 10; writeCompression off; timeFormat general; timePrecision 8;
runTimeModifiable false; adjustTimeStep no;
CONTROL
  } >"$case_dir/system/controlDict"
}

cd "$case_dir"
control 1 1
blockMesh >log.blockMesh 2>&1 || { echo "openfoam_wedge.sh: blockMesh failed, see $case_dir/log.blockMesh" >&2; exit 1; }
cells=$(awk '/nCells:/ { print $2; exit }' log.blockMesh)

# --- 1. time per cell per step ------------------------------------------------------------
timing_steps=400
end=$(awk -v dt="$dt" -v n="$timing_steps" 'BEGIN { printf "%.10g", dt * n }')
control "$end" 100000
rhoCentralFoam >log.timing 2>&1 || { echo "openfoam_wedge.sh: rhoCentralFoam failed, see $case_dir/log.timing" >&2; exit 1; }
of_us=$(awk -v cells="$cells" '/^ExecutionTime/ { n++; t[n] = $3 }
  END { skip = 20; printf "%.4f", 1e6 * (t[n] - t[skip]) / (n - skip) / cells }' log.timing)
td_line=$("$wedge" --max-iterations 400 --orders 99 | head -1)
td_us=$(sed -E 's/.*s, ([0-9.]+) us per point.*/\1/' <<<"$td_line")

# --- 2. time to a shock angle within 0.5 % of exact ---------------------------------------
td_converged=$("$wedge")
beta_exact=$(awk '/shock angle/ { print $4 }' <<<"$td_converged")
td_final=$(awk '/shock angle/ { print $7 }' <<<"$td_converged")
# Shock angle of a written time: cell centres from postProcess, the mid-jump crossing on the
# x-columns of the ramp block (cells 32·80 … , 128 per row, 80 rows), least squares.
shock_angle() {
  awk -v p1=1 -v dir="$1" 'function read(file, a,   n, reading) {
      n = 0; reading = 0
      while ((getline line < file) > 0) {
        if (!reading && line ~ /^internalField/) { reading = 1; continue }
        if (reading == 1 && line ~ /^\(/) { reading = 2; continue }
        if (reading == 2) { if (line ~ /^\)/) break; a[n++] = line + 0 }
      }
      close(file)
      return n
    }
    BEGIN {
      read(dir "/p", p); read(dir "/Cx", cx); read(dir "/Cy", cy)
      off = 32 * 80; cols = 128; rows = 80; m = 0
      for (i = 0; i < cols; i++) {
        c0 = off + i
        if (cx[c0] < 0.3 || cx[c0] > 0.9) continue
        mid = 0.5 * (p[c0] + p1)
        j = 0
        while (j < rows - 1 && p[off + (j + 1) * cols + i] >= mid) j++
        a = off + j * cols + i; b = a + cols
        t = (p[a] - mid) / (p[a] - p[b])
        x = cx[a] + t * (cx[b] - cx[a]); y = cy[a] + t * (cy[b] - cy[a])
        sx += x; sy += y; sxx += x * x; sxy += x * y; m++
      }
      slope = (m * sxy - sx * sy) / (m * sxx - sx * sx)
      printf "%.4f", atan2(slope, 1) * 180 / atan2(0, -1)
    }' /dev/null
}
# Four flow-through times (1.25 / M = 0.48 each), a field every 40 steps.
convergence_steps=4000
end=$(awk -v dt="$dt" -v n="$convergence_steps" 'BEGIN { printf "%.10g", dt * n }')
control "$end" 40
rm -rf "$case_dir"/[1-9]* "$case_dir"/0.[0-9]*
rhoCentralFoam >log.convergence 2>&1 || { echo "openfoam_wedge.sh: rhoCentralFoam failed, see $case_dir/log.convergence" >&2; exit 1; }
postProcess -func writeCellCentres >log.centres 2>&1 || { echo "openfoam_wedge.sh: postProcess failed, see $case_dir/log.centres" >&2; exit 1; }
of_hit_step="" of_hit_time="" of_final=""
for t in $(foamListTimes 2>/dev/null); do
  [[ -f "$t/p" && -f "$t/Cx" ]] || continue
  angle=$(shock_angle "$t")
  step=$(awk -v t="$t" -v dt="$dt" 'BEGIN { printf "%d", t / dt + 0.5 }')
  of_final=$angle
  within=$(awk -v a="$angle" -v b="$beta_exact" 'BEGIN { print (a / b - 1 < 0.005 && a / b - 1 > -0.005) ? 1 : 0 }')
  if [[ $within == 1 && -z "$of_hit_step" ]]; then
    of_hit_step=$step
    # At the per-step cost measured above: the convergence run's own clock includes writing
    # a field every 40 steps, which a user would not do.
    of_hit_time=$(awk -v s="$step" -v us="$of_us" -v cells="$cells" 'BEGIN { printf "%.2f", s * us * cells * 1e-6 }')
  elif [[ $within == 0 ]]; then
    of_hit_step="" of_hit_time=""
  fi
done
td_hit=""
for n in 40 60 80 100 120 160 200 263; do
  out=$("$wedge" --max-iterations "$n" --orders 99)
  angle=$(awk '/shock angle/ { print $7 }' <<<"$out")
  if awk -v a="$angle" -v b="$beta_exact" 'BEGIN { exit !(a / b - 1 < 0.005 && a / b - 1 > -0.005) }'; then
    td_hit="$n $(sed -E 's/.*iterations \(([0-9.]+) s.*/\1/' <<<"$(head -1 <<<"$out")")"
    break
  fi
done

# --- 3. the flat-plate cascade passage: steps and wall time per forced cycle ----------------
cascade=$("$cascade_steps")

# --- report -------------------------------------------------------------------------------
echo "== 10° corner at M = $mach, single thread, this machine ($(nproc) cores), $(date -u +%F)"
printf '%-34s %12s %12s\n' "" "rhoCentralFoam" "tdflutter"
printf '%-34s %12s %12s\n' "unknowns (cells / nodes)" "$cells" "$((161 * 81))"
printf '%-34s %12s %12s\n' "us per cell per step" "$of_us" "$td_us"
printf '%-34s %12s %12s\n' "time step" "dt=$dt" "local CFL 5"
printf '%-34s %12s %12s\n' "shock angle at the end (exact $beta_exact)" "$of_final" "$td_final"
if [[ -n "$of_hit_step" ]]; then
  of_hit="$of_hit_step steps, ${of_hit_time} s"
else
  of_hit="not reached in $convergence_steps steps"
fi
printf '%-34s %18s %18s\n' "steps, s to shock angle within 0.5%" "$of_hit" "${td_hit:-not reached} s"
awk -v a="$of_us" -v b="$td_us" 'BEGIN { printf "per cell per step: tdflutter %.1f x less time\n", a / b }'
if [[ -n "$of_hit_step" && -n "$td_hit" ]]; then
  awk -v a="$of_hit_time" -v b="${td_hit#* }" 'BEGIN { printf "to the converged shock angle: tdflutter %.0f x less wall time\n", a / b }'
fi
echo
echo "== flat-plate cascade passage, one forced pitching cycle at k_b = 1 (σ = 180°, 2 passages)"
echo "$cascade"
awk -v of="$of_us" '/^tdflutter_cycle/ { td = $2; steps_of = $4; cells = $3 }
  END { of_cycle = steps_of * cells * of * 1e-6; printf "rhoCentralFoam at its measured %.4f us per cell per step: %.1f s per cycle; tdflutter %.2f s per converged cycle: %.0f x less\n", of, of_cycle, td, of_cycle / td }' <<<"$cascade"
[[ -z "$keep" ]] || echo "case kept in $case_dir"
