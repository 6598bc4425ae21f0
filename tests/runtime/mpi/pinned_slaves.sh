#!/usr/bin/env bash
# When a job's ranks outnumber the node's cores, slave rank r runs on core r - 1 (modulo the
# cores) and the master floats (process/process_world.cpp, pin_to_core); MSSP_PIN=off, or a
# job bound by its launcher or user (here: taskset), keeps the affinity it was given.
# Usage: pinned_slaves.sh MPIRUN BIN
set -uo pipefail
# shellcheck source=/dev/null
source "$(dirname "$0")/paused_jobs.sh"
mpirun=$1
bin=$2
cores=$(nproc --all)
[ "$cores" -le 16 ] || { echo "skipped: $cores cores (the test runs one slave per core, plus one)"; exit 77; }
slaves=$cores  # with the master, one rank more than cores
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# affinities COMMAND...: runs the walk program under COMMAND mpirun ..., and prints, once every
# slave is up, "rank cores" for each of them (their Cpus_allowed_list).
affinities() {
  WALK_SLEEP_US=40000 "$@" $mpirun -np 1 "$bin/walk_master" --limit 10 : -np "$slaves" "$bin/walk_slave" \
    >"$work/out" 2>&1 &
  local job=$! pid pids=""
  for _ in $(seq 100); do
    # A slave has said hello once its heartbeat thread is named (slave/slave_loop.cpp).
    pids=$(for pid in $(descendants "$job"); do
      grep -qx mssp-heartbeat /proc/"$pid"/task/*/comm 2>/dev/null && echo "$pid"
    done)
    [ "$(echo "$pids" | grep -c .)" -eq "$slaves" ] && break
    sleep 0.1
  done
  for pid in $pids; do
    echo "$(tr '\0' '\n' </proc/"$pid"/environ | sed -n 's/^OMPI_COMM_WORLD_RANK=//p')" \
         "$(sed -n 's/^Cpus_allowed_list:\s*//p' /proc/"$pid"/status)"
  done | sort -n
  wait "$job" || fail "the job failed: $(cat "$work/out")"
}

all="0-$((cores - 1))"
[ "$cores" -eq 1 ] && all=0
expected=$(for ((r = 1; r <= slaves; r++)); do echo "$r $(((r - 1) % cores))"; done)
got=$(affinities env)
echo "pinned: $got" | tr '\n' ' '; echo
[ "$got" = "$expected" ] || fail "expected slave rank r on core r - 1: $(echo "$expected" | tr '\n' ' ')"

got=$(affinities env MSSP_PIN=off)
[ "$got" = "$(for ((r = 1; r <= slaves; r++)); do echo "$r $all"; done)" ] ||
  fail "MSSP_PIN=off: the slaves should keep every core: $(echo "$got" | tr '\n' ' ')"

if [ "$cores" -gt 1 ]; then
  got=$(affinities taskset -c 0)
  [ "$got" = "$(for ((r = 1; r <= slaves; r++)); do echo "$r 0"; done)" ] ||
    fail "a job bound to core 0 should stay there: $(echo "$got" | tr '\n' ' ')"
fi
echo "ok"
