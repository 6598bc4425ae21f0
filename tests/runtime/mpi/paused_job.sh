#!/usr/bin/env bash
# The whole job stopped (SIGSTOP of mpirun and every rank, as Ctrl-Z or a batch system's
# suspend does) for 3 s, far longer than MSSP_SLAVE_TIMEOUT=1, then continued: no slave is
# blamed and the output is that of an undisturbed run.
# Usage: paused_job.sh MPIRUN MASTER SLAVE [ARGS...]: a translated example, or the walk program
# (whose squash counts, which depend on timing, are not compared).
set -uo pipefail
# shellcheck source=/dev/null
source "$(dirname "$0")/paused_jobs.sh"
mpirun=$1
master=$2
slave=$3
shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { $mpirun -np 1 "$master" "$@" : -np 2 "$slave"; }

started=$(date +%s.%N)
run "$@" >"$work/expected" 2>"$work/err" || fail "the undisturbed run failed: $(cat "$work/err")"
undisturbed=$(echo "$(date +%s.%N) - $started" | bc)
echo "undisturbed run: $undisturbed s"

MSSP_SLAVE_TIMEOUT=1 run "$@" >"$work/out" 2>"$work/err" &
job=$!
# Stop it in its middle: half the undisturbed time in, but at least 0.5 s (the ranks have started).
sleep "$(echo "x = $undisturbed / 2; if (x < 0.5) x = 0.5; x" | bc -l)"
job_pids="$job $(descendants "$job")"
kill -STOP $job_pids || fail "the job ended before it could be stopped"
echo "stopped $(echo $job_pids | wc -w) processes for 3 s"
sleep 3
kill -CONT $job_pids
ends_undisturbed "$job" "$work"
