#!/usr/bin/env bash
# Kills a response run for real (SIGKILL, no chance to clean up) at a given step after its
# first checkpoint, restarts it with --restart, and requires the response history to be
# byte-identical to an uninterrupted run's. Then the same with SIGTERM (a clean stop that
# writes a checkpoint and exits 130). The signal is raised by the run itself at a step count
# (--test-signal-at-step), so the test does not depend on how fast the machine is.
#   kill_and_restart.sh TDFLUTTER CASE WORKDIR
set -euo pipefail
program=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
small_grid=(--set grid.ni=101 --set grid.nj=14)
args=(respond "$case_file" --v-star 0.8 --no-render --threads 1 --checkpoint-every 20
      "${small_grid[@]}" --set unsteady.steps_per_cycle=60
      --set unsteady.forced_cycles=1 --set unsteady.free_cycles=5)
csv=responses/response_v0.8000.csv

"$program" "${args[@]}" -o "$work/reference" > "$work/reference.log"

for signal in KILL TERM; do
  run="$work/killed_$signal"
  status=0
  # Step 157: three checkpoints written (every 20 steps), 17 steps past the last one.
  "$program" "${args[@]}" -o "$run" --test-signal "$signal" --test-signal-at-step 157 > "$run.log" 2>&1 || status=$?
  echo "SIG$signal: exit status $status"
  if [[ -f "$run/$csv" ]]; then
    echo "the run finished although it was signalled" >&2
    exit 1
  fi
  [[ $signal == KILL && $status -ne 137 ]] && { echo "SIGKILL should end the run with status 137" >&2; cat "$run.log"; exit 1; }
  [[ $signal == TERM && $status -ne 130 ]] && { echo "SIGTERM should stop with status 130" >&2; cat "$run.log"; exit 1; }
  "$program" "${args[@]}" -o "$run" --restart > "$run.restart.log"
  grep -h "continued from its checkpoint at step" "$run.restart.log"
  cmp "$work/reference/$csv" "$run/$csv"
  echo "SIG$signal: restarted run identical to the uninterrupted one"
done
# The sweep, by influence runs and by groups: SIGTERM after three runs keeps the finished ones;
# --restart reuses them and the frequency-domain table, the summary and every C_k are byte-identical
# to an uninterrupted sweep's.
for method in influence groups; do
  # (40 steps per cycle and one sub-iteration: the restart must be exact whatever the accuracy.)
  sweep=(sweep "$case_file" --no-render --no-error-estimate --threads 1 "${small_grid[@]}"
         --set frequency_domain.steps_per_cycle=40 --set frequency_domain.subiterations=1 --set frequency_domain.sigma_step_deg=90
         --set "frequency_domain.method=\"$method\"")
  "$program" "${sweep[@]}" -o "$work/sweep_reference_$method" > "$work/sweep_reference_$method.log"
  run="$work/sweep_stopped_$method"
  status=0
  "$program" "${sweep[@]}" -o "$run" --test-signal TERM --test-signal-after-forced-runs 3 > "$run.log" 2>&1 || status=$?
  echo "sweep ($method) SIGTERM: exit status $status"
  [[ $status -eq 130 ]] || { echo "the sweep should stop with status 130" >&2; cat "$run.log"; exit 1; }
  "$program" "${sweep[@]}" -o "$run" --restart > "$run.restart.log"
  grep -h "taken from the interrupted run" "$run.restart.log"
  cmp "$work/sweep_reference_$method/frequency_domain.csv" "$run/frequency_domain.csv"
  # The root runs too (they start from earlier runs' flows, which a restart must run again).
  cmp "$work/sweep_reference_$method/summary.json" "$run/summary.json"
  [[ $method != influence ]] || cmp "$work/sweep_reference_$method/influence_coefficients.csv" "$run/influence_coefficients.csv"
  echo "sweep ($method) SIGTERM: restarted sweep identical to the uninterrupted one"
done

# No temporary file is left where outputs are complete.
if find "$work" -name '*.tmp*' | grep -q .; then
  echo "temporary files left:" >&2; find "$work" -name '*.tmp*' >&2; exit 1
fi
