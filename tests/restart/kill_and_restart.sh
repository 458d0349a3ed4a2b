#!/usr/bin/env bash
# Kills a response run for real (SIGKILL, no chance to clean up) at a random moment after its
# first checkpoint, restarts it with --restart, and requires the response history to be
# byte-identical to an uninterrupted run's. Then the same with SIGTERM (a clean stop that
# writes a checkpoint and exits 130).
#   kill_and_restart.sh TDFLUTTER CASE WORKDIR
set -euo pipefail
program=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
# 31 cycles: the signal comes up to 0.7 s after the first checkpoint and must find the run still
# going (7 cycles stopped being enough once the step became twice as fast).
args=(respond "$case_file" --v-star 0.8 --no-render --threads 1 --checkpoint-every 20
      --set grid.ni=151 --set grid.nj=18 --set unsteady.steps_per_cycle=60
      --set unsteady.forced_cycles=1 --set unsteady.free_cycles=30)
csv=responses/response_v0.8000.csv

"$program" "${args[@]}" -o "$work/reference" > "$work/reference.log"

wait_for_checkpoint() {  # the run's first checkpoint, or fail after 60 s
  for _ in $(seq 600); do
    [[ -f "$1/checkpoints/response_v0.8000.ckpt" ]] && return 0
    sleep 0.1
  done
  echo "no checkpoint appeared in $1" >&2
  return 1
}

for signal in KILL TERM; do
  run="$work/killed_$signal"
  "$program" "${args[@]}" -o "$run" > "$run.log" 2>&1 &
  pid=$!
  wait_for_checkpoint "$run"
  sleep "0.$((RANDOM % 8))"
  kill -s "$signal" "$pid" 2>/dev/null || true
  status=0
  wait "$pid" || status=$?
  echo "SIG$signal: exit status $status"
  if [[ -f "$run/$csv" ]]; then
    echo "the run finished before the signal arrived; the test needs a longer run" >&2
    exit 1
  fi
  [[ $signal == TERM && $status -ne 130 ]] && { echo "SIGTERM should stop with status 130" >&2; cat "$run.log"; exit 1; }
  "$program" "${args[@]}" -o "$run" --restart > "$run.restart.log"
  grep -h "continued from its checkpoint at step" "$run.restart.log"
  cmp "$work/reference/$csv" "$run/$csv"
  echo "SIG$signal: restarted run identical to the uninterrupted one"
done
# The sweep: SIGTERM between forced runs keeps the finished ones; --restart reuses them and
# the frequency-domain table is byte-identical to an uninterrupted sweep's.
sweep=(sweep "$case_file" --no-render --threads 1 --set grid.ni=101 --set grid.nj=14
       --set unsteady.steps_per_cycle=40 --set frequency_domain.sigma_step_deg=90)
"$program" "${sweep[@]}" -o "$work/sweep_reference" > "$work/sweep_reference.log"
run="$work/sweep_stopped"
"$program" "${sweep[@]}" -o "$run" > "$run.log" 2>&1 &
pid=$!
for _ in $(seq 600); do [[ -f "$run/checkpoints/sweep.csv" ]] && break; sleep 0.1; done
kill -s TERM "$pid" 2>/dev/null || true
status=0
wait "$pid" || status=$?
echo "sweep SIGTERM: exit status $status"
[[ $status -eq 130 ]] || { echo "the sweep should stop with status 130" >&2; cat "$run.log"; exit 1; }
"$program" "${sweep[@]}" -o "$run" --restart > "$run.restart.log"
grep -h "taken from the interrupted run" "$run.restart.log"
cmp "$work/sweep_reference/frequency_domain.csv" "$run/frequency_domain.csv"
echo "sweep SIGTERM: restarted sweep identical to the uninterrupted one"

# No temporary file is left where outputs are complete.
if find "$work" -name '*.tmp*' | grep -q .; then
  echo "temporary files left:" >&2; find "$work" -name '*.tmp*' >&2; exit 1
fi
