#!/usr/bin/env bash
# The whole job stopped for longer than the handshake's limit (60 s of the master's running
# time) while the master waits for a slave's hello, then continued: the job is healthy and must
# end as an undisturbed one. The late slave (rogue_slave late-hello) starts MPI and says hello
# only once it is told to, after the pause. It takes PAUSE seconds (default 65): scripts/test-faults
# runs it, CI does not.
# Usage: paused_handshake.sh MPIRUN BIN_DIR [PAUSE]
set -uo pipefail
# shellcheck source=/dev/null
source "$(dirname "$0")/../runtime/mpi/paused_jobs.sh"
mpirun=$1
bin=$2
pause=${3:-65}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

$mpirun -np 1 "$bin/walk_master" --limit 5 : -np 2 "$bin/walk_slave" >"$work/expected" 2>"$work/err" \
  || fail "the undisturbed run failed: $(cat "$work/err")"

$mpirun -np 1 "$bin/walk_master" --limit 5 : -np 1 "$bin/walk_slave" : -np 1 "$bin/rogue_slave" late-hello "$work/go" \
  >"$work/out" 2>"$work/err" &
job=$!
# The walk slave has said hello when its heartbeat thread (named by the runtime) exists.
greeted() {
  local pid
  for pid in $(descendants "$job"); do
    [ "$(cat /proc/"$pid"/comm 2>/dev/null)" = walk_slave ] && grep -qx mssp-heartbeat /proc/"$pid"/task/*/comm 2>/dev/null &&
      return 0
  done
  return 1
}
for _ in $(seq 600); do
  greeted && break
  sleep 0.1
done
greeted || fail "the walk slave never said hello"
job_pids="$job $(descendants "$job")"
kill -STOP $job_pids || fail "the job ended before it could be stopped"
echo "stopped $(echo $job_pids | wc -w) processes for $pause s during the handshake"
sleep "$pause"
kill -CONT $job_pids
touch "$work/go"
ends_undisturbed "$job" "$work"
