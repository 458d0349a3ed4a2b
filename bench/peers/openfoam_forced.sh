#!/usr/bin/env bash
# The peer on the real unsteady problem: forced pitching of the flat-plate cascade at σ = 0°
# (every blade in phase, so one passage with a plain cyclic pair), k_b = 1, α₁ = 1° about
# x'/c = 0.3, on tdflutter's own 199 × 22 passage grid. OpenFOAM: rhoCentralDyMFoam (Debian's
# openfoam, v1912) with a displacementLaplacian motion solver, the blade's points turned rigidly
# (angularOscillatingDisplacement), the inlet, outlet and cyclic points held. Prints, from this
# one run on this machine:
#   1. each code's c_m per radian (first harmonic of the last cycle: Re in phase with α, Im with
#      α̇, Im > 0 unstable) and the linear theory's;
#   2. µs per cell (node) per step and the wall time per cycle, and the cycles each needed until
#      its c_m changed by < 0.5 % per cycle.
#
#   bash bench/peers/openfoam_forced.sh [--keep DIR] [--cycles N]
#
# The blade's velocity condition is movingWallVelocity: it sets the wall's normal velocity to
# the mesh's, so no mass crosses the moving blade (U·S = the mesh flux). With `slip` (U·n = 0),
# as tried first, the moving wall carries the mesh flux through the blade and rhoCentralDyMFoam
# stopped in sqrt(T) within about 100 steps. The gas is inviscid (mu 0, rhoCentralFoam's
# inviscid branch), so the wall's tangential velocity enters no flux.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
keep=""
cycles=4
while (($#)); do
  case "$1" in
    --keep) keep="${2:?--keep needs a directory}"; shift 2 ;;
    --cycles) cycles="${2:?--cycles needs a count}"; shift 2 ;;
    *) echo "openfoam_forced.sh: unknown option '$1' (usage: openfoam_forced.sh [--keep DIR] [--cycles N])" >&2; exit 2 ;;
  esac
done
[[ "$cycles" =~ ^[1-9][0-9]*$ ]] || { echo "openfoam_forced.sh: --cycles must be a whole number >= 1, got '$cycles'" >&2; exit 2; }

# shellcheck source=foam_common.sh
source "$here/foam_common.sh"  # foam_require, header, foam_gas_and_schemes, foam_passage_tools, foam_work_dir
foam_require
foam_passage_tools  # $mesher, $cli
foam_work_dir "$keep"
flat="$root/cases/flat_plate.toml"
mach=2.61
beta=28                  # α₀ = β − θ = 0
kb=1.0
amplitude_deg=1.0
pivot=0.3                # x'/c
# k_b = ωb/V₁ with b = c/2 = 0.5 and V₁ = M₁ (the tutorial gas has c₁ = 1).
omega=$(awk -v k="$kb" -v m="$mach" 'BEGIN { printf "%.12f", k * m / 0.5 }')
period=$(awk -v w="$omega" 'BEGIN { printf "%.12f", 2 * atan2(0, -1) / w }')
ux=$(awk -v m="$mach" -v b="$beta" 'BEGIN { b *= atan2(0, -1) / 180; printf "%.12f", m * cos(b) }')
uy=$(awk -v m="$mach" -v b="$beta" 'BEGIN { b *= atan2(0, -1) / 180; printf "%.12f", m * sin(b) }')
# The pivot on the chord line s = x cos θ + y sin θ (θ = 28°, leading edge at the origin).
px=$(awk -v a="$pivot" 'BEGIN { printf "%.12f", a * cos(28 * atan2(0, -1) / 180) }')
py=$(awk -v a="$pivot" 'BEGIN { printf "%.12f", a * sin(28 * atan2(0, -1) / 180) }')
amplitude=$(awk -v a="$amplitude_deg" 'BEGIN { printf "%.12f", a * atan2(0, -1) / 180 }')

field() {  # case name class dimensions value wall-condition
  {
    header "$3" "$2"
    cat <<FIELD
dimensions $4;
internalField uniform $5;
boundaryField {
  inlet  { type fixedValue; value uniform $5; }
  outlet { type zeroGradient; }
  blade  { $6 }
  periodic_lower { type cyclic; }
  periodic_upper { type cyclic; }
  frontAndBack { type empty; }
}
FIELD
  } >"$1/0/$2"
}
control() {  # case application end-time functions
  {
    header dictionary controlDict
    cat <<CONTROL
application $2; startFrom startTime; startTime 0; stopAt endTime; endTime $3;
deltaT 1e-5; writeControl adjustableRunTime; writeInterval $3; purgeWrite 1; writeFormat ascii;
writePrecision 12; writeCompression off; timeFormat general; timePrecision 10;
runTimeModifiable false; adjustTimeStep yes; maxCo 0.5; maxDeltaT 1;
functions { $4 }
CONTROL
  } >"$1/system/controlDict"
}

# --- 1. The steady flow at α₀ = 0 (rhoCentralFoam to t = 3, 2 flow-throughs) -----------------
steady="$work/steady"
rm -rf "$steady"; mkdir -p "$steady"/{0,constant,system}
"$mesher" "$flat" "$steady"
foam_gas_and_schemes "$steady"
field "$steady" p volScalarField "[1 -1 -2 0 0 0 0]" 1 "type zeroGradient;"
field "$steady" T volScalarField "[0 0 0 1 0 0 0]" 1 "type zeroGradient;"
field "$steady" U volVectorField "[0 1 -1 0 0 0 0]" "($ux $uy 0)" "type slip;"
control "$steady" rhoCentralFoam 3 ""
(cd "$steady" && rhoCentralFoam >log.rhoCentralFoam 2>&1) ||
  { echo "openfoam_forced.sh: the steady rhoCentralFoam run failed, see $steady/log.rhoCentralFoam" >&2; exit 1; }
last=$(ls -d "$steady"/[0-9]* | sort -t/ -k1 -g | awk -F/ '{ print $NF }' | sort -g | tail -1)

# --- 2. Forced pitching from that flow ---------------------------------------------------------
forced="$work/forced"
rm -rf "$forced"; mkdir -p "$forced"/{0,system}
cp -r "$steady/constant" "$forced/"
cp "$steady/system/fvSchemes" "$steady/system/fvSolution" "$forced/system/"
for f in p T U; do cp "$steady/$last/$f" "$forced/0/$f"; done
# The blade: no flux through the moving wall (see the header).
sed -i -E '/^ *blade/,/^ *}/c\    blade { type movingWallVelocity; value uniform (0 0 0); }' "$forced/0/U"
grep -q movingWallVelocity "$forced/0/U" || { echo "openfoam_forced.sh: could not set the blade's U condition" >&2; exit 1; }
{
  header pointVectorField pointDisplacement
  cat <<DISPLACEMENT
dimensions [0 1 0 0 0 0 0];
internalField uniform (0 0 0);
boundaryField {
  blade { type angularOscillatingDisplacement; axis (0 0 -1); origin ($px $py 0); angle0 0;
          amplitude $amplitude; omega $omega; value uniform (0 0 0); }
  inlet  { type fixedValue; value uniform (0 0 0); }
  outlet { type fixedValue; value uniform (0 0 0); }
  periodic_lower { type cyclic; }
  periodic_upper { type cyclic; }
  frontAndBack { type empty; }
}
DISPLACEMENT
} >"$forced/0/pointDisplacement"
{
  header dictionary dynamicMeshDict
  cat <<MESH
dynamicFvMesh dynamicMotionSolverFvMesh;
motionSolverLibs ("libfvMotionSolvers.so");
solver displacementLaplacian;
displacementLaplacianCoeffs { diffusivity inverseDistance (blade); }
MESH
} >"$forced/constant/dynamicMeshDict"
# The motion solver's equation (the flow's are diagonal, explicit).
sed -i 's/^solvers {/solvers { cellDisplacement { solver GAMG; smoother GaussSeidel; tolerance 1e-8; relTol 0; }/' \
  "$forced/system/fvSolution"
# The blade's moment every step: forceCoeffs about the pivot, nose-up (axis −z) positive, per
# ½ρ₁V₁²c² with the mesh's depth 0.01 as the span (Aref = c·span).
q_functions="loads { type forceCoeffs; libs (\"libforces.so\"); writeControl timeStep; writeInterval 1;
  patches (blade); p p; U U; rho rhoInf; rhoInf 1.4; pRef 1; CofR ($px $py 0); pitchAxis (0 0 -1);
  liftDir (0 1 0); dragDir (1 0 0); magUInf $mach; lRef 1; Aref 0.01; }"
# A hair past the last cycle, so that it is complete (the harmonics below use full cycles only).
end_time=$(awk -v p="$period" -v n="$cycles" 'BEGIN { printf "%.10f", (n + 0.002) * p }')
control "$forced" rhoCentralDyMFoam "$end_time" "$q_functions"
(cd "$forced" && checkMesh >log.checkMesh 2>&1 && rhoCentralDyMFoam >log.rhoCentralDyMFoam 2>&1) ||
  { echo "openfoam_forced.sh: rhoCentralDyMFoam failed, see $forced/log.rhoCentralDyMFoam" >&2; exit 1; }

# First harmonic of c_m over each full cycle n: c_m/α₁ = mean + Re sin ωt + Im cos ωt
# (docs/conventions.md), by the trapezoidal rule on the solver's own (uneven) steps.
coefficients=$(ls "$forced"/postProcessing/loads/0/*.dat | head -1)
harmonics() {  # file column-of-time column-of-cm  → "cycle re im" per full cycle
  awk -v w="$omega" -v p="$period" -v a="$amplitude" -v tc="$2" -v cc="$3" '
    !/^#/ && NF >= cc { t = $tc; c = $cc; n = int(t / p)
      if (have && n == int(tp / p)) { dt = t - tp; s[n] += dt * (c * sin(w * t) + cp * sin(w * tp)) / 2
                                      k[n] += dt * (c * cos(w * t) + cp * cos(w * tp)) / 2; last = n }
      tp = t; cp = c; have = 1 }
    END { for (m = 0; m < last; ++m) printf "%d %.6f %.6f\n", m + 1, 2 * s[m] / p / a, 2 * k[m] / p / a }' "$1"
}
# The pitching moment's column by its header (v1912: Time Cd Cs Cl CmRoll CmPitch …).
cm_column=$(awk '/^# *Time/ { for (n = 2; n <= NF; ++n) if ($n == "CmPitch" || $n == "Cm") { print n - 1; exit } }' "$coefficients")
[[ -n "$cm_column" ]] || { echo "openfoam_forced.sh: no CmPitch column in $coefficients" >&2; exit 1; }
of_cycles=$(harmonics "$coefficients" 1 "$cm_column")
steps=$(grep -c '^ExecutionTime' "$forced/log.rhoCentralDyMFoam")
cells=$(awk '/^ *cells:/ { print $2; exit }' "$forced/log.checkMesh")
of_seconds=$(awk '/^ExecutionTime/ { t = $3 } END { print t }' "$forced/log.rhoCentralDyMFoam")

# --- 3. tdflutter: the same forced run (one passage at σ = 0) ----------------------------------
# (NGG = 1: one passage, one thread; the cycles until periodic are the run's own test, < 0.1 %)
td_start=$(date +%s.%N)
"$cli" forced "$flat" --sigma 0 --kb "$kb" -o "$work/td" >"$work/td.log" 2>&1
td_seconds=$(awk -v a="$td_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
theory=$("$cli" theory "$flat" -o "$work/theory" 2>/dev/null |
  awk '/^k_b = 1:/ { on = 1 } on && $1 == "0.0" { print "c_m = " $2 " " $3 "i"; exit }' || true)

printf "flat-plate passage forced at sigma = 0, k_b = %s, alpha1 = %s deg, %s cells, one thread each\n" "$kb" "$amplitude_deg" "$cells"
printf "  rhoCentralDyMFoam: %s steps to t = %s (%s cycles), %s s; %s us per cell per step\n" "$steps" "$end_time" "$cycles" "$of_seconds" \
  "$(awk -v s="$of_seconds" -v n="$steps" -v c="$cells" 'BEGIN { printf "%.4f", 1e6 * s / n / c }')"
printf "  its c_m per radian, cycle by cycle (re im):\n%s\n" "$of_cycles"
printf "  tdflutter (%s s wall, the process with its grid and steady start):\n%s\n" "$td_seconds" "$(cat "$work/td.log")"
[[ -z "$theory" ]] || printf "  linear theory: %s\n" "$theory"
