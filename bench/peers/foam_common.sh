# bench/peers/foam_common.sh — what the OpenFOAM peer cases share (sourced by openfoam_*.sh):
# the dictionary header, and the gas, schemes and solvers of OpenFOAM's own rhoCentralFoam
# tutorials: R = 1/γ (molWeight 11640.3), Cp = 2.5, so p = T = 1 gives ρ = γ = 1.4, c = 1 and
# |U| = M; Kurganov–Tadmor flux with van Leer reconstruction, Euler time stepping.

# foam_require: Debian's openfoam installed when missing (scripts/setup.sh: apt as root, else
# it says how), then its environment loaded (Debian's OpenFOAM needs WM_PROJECT_DIR etc. for
# its etc/ controlDict). Needs $root, the repository.
foam_require() {
  command -v rhoCentralFoam >/dev/null && command -v blockMesh >/dev/null && command -v checkMesh >/dev/null ||
    bash "$root/scripts/setup.sh" openfoam
  set +u
  # shellcheck disable=SC1091
  source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1 || true
  set -u
}

header() { printf 'FoamFile { version 2.0; format ascii; class %s; object %s; }\n' "$1" "$2"; }

# foam_gas_and_schemes CASE_DIR: constant/thermophysicalProperties, turbulenceProperties,
# system/fvSchemes and fvSolution.
foam_gas_and_schemes() {
  local case_dir=$1
  {
    header dictionary thermophysicalProperties
    cat <<'THERMO'
thermoType { type hePsiThermo; mixture pureMixture; transport const; thermo hConst;
             equationOfState perfectGas; specie specie; energy sensibleInternalEnergy; }
mixture { specie { molWeight 11640.3; } thermodynamics { Cp 2.5; Hf 0; } transport { mu 0; Pr 1; } }
THERMO
  } >"$case_dir/constant/thermophysicalProperties"
  { header dictionary turbulenceProperties; echo "simulationType laminar;"; } >"$case_dir/constant/turbulenceProperties"
  {
    header dictionary fvSchemes
    cat <<'SCHEMES'
fluxScheme Kurganov;
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(tauMC) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; reconstruct(rho) vanLeer; reconstruct(U) vanLeerV; reconstruct(T) vanLeer; }
snGradSchemes { default corrected; }
SCHEMES
  } >"$case_dir/system/fvSchemes"
  {
    header dictionary fvSolution
    echo 'solvers { "(rho|rhoU|rhoE)" { solver diagonal; } U { solver smoothSolver; smoother GaussSeidel; nSweeps 2; tolerance 1e-09; relTol 0.01; } e { $U; tolerance 1e-10; relTol 0; } }'
  } >"$case_dir/system/fvSolution"
}

# foam_passage_tools: $mesher and $cli (bench/passage_foam_mesh, the tdflutter command line),
# built when missing. Needs $root.
foam_passage_tools() {
  mesher="$root/build/release/bench/passage_foam_mesh"
  cli="$root/build/release/samples/tdflutter"
  if [[ ! -x "$mesher" || ! -x "$cli" ]]; then
    bash "$root/scripts/build.sh" --target passage_foam_mesh tdflutter_cli >/dev/null
  fi
}

# foam_work_dir KEEP: $work is KEEP, or (KEEP empty) a temporary folder removed at exit.
foam_work_dir() {
  work=${1:-$(mktemp -d)}
  [[ -n "$1" ]] || trap 'rm -rf "$work"' EXIT
  mkdir -p "$work"
}
