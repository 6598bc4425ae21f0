#!/usr/bin/env bash
# A slave killed (KILL) or frozen (STOP) in the middle of a block.
#   as-before: mpirun ends the job when a rank ends; the master must exit non-zero within 10 s
#              with a message naming the slave and the block.
#   recover:   mpirun keeps the other ranks running (runtime/src/master/recovery.h); the master
#              runs the program again on the slave left: exit 0, the undisturbed digest, and a
#              line naming the lost slave.
#   last:      the same, but the lost slave was the only one: non-zero within 10 s, naming it.
# Usage: lost_slave.sh MPIRUN BIN_DIR KILL|STOP [as-before|recover|last]
set -uo pipefail
mpirun=$1
bin=$2
signal=$3
mode=${4:-as-before}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

slaves=2
sleep_us=300000  # each block: the signal falls in one
recovery=()
if [ "$mode" != as-before ]; then
  recovery=(env OMPI_MCA_orte_enable_recovery=1 OMPI_MCA_orte_abort_on_non_zero_status=0)
fi
[ "$mode" = last ] && slaves=1
if [ "$mode" = recover ]; then
  sleep_us=20000  # the run goes on to its end
  WALK_SLEEP_US=$sleep_us "${recovery[@]}" $mpirun -np 1 "$bin/walk_master" --limit 50 : -np 2 "$bin/walk_slave" \
    >"$work/undisturbed" 2>&1 || { cat "$work/undisturbed"; echo "FAIL: the undisturbed run failed"; exit 1; }
fi

WALK_SLEEP_US=$sleep_us WALK_PIDFILE="$work/slave.pid" MSSP_STATS="$work/stats.json" \
  "${recovery[@]}" $mpirun -np 1 "$bin/walk_master" --limit 50 : -np $slaves "$bin/walk_slave" >"$work/out" 2>&1 &
job=$!
for _ in $(seq 100); do
  [ -s "$work/slave.pid" ] && break
  sleep 0.1
done
[ -s "$work/slave.pid" ] || { echo "FAIL: no slave ever ran a block"; kill "$job"; exit 1; }
victim=$(cat "$work/slave.pid")
killed_at=$(date +%s.%N)
kill -"$signal" "$victim"
wait "$job"
status=$?
elapsed=$(echo "$(date +%s.%N) - $killed_at" | bc)
cat "$work/out"
echo "exit status $status after $elapsed s"
# Killed between two of its runs, the slave is named without a block ("while idle").
lost="mssp: slave rank [0-9]+ \(pid $victim .*(died|stopped answering for [0-9.]+ s) while (running block '(advance|relax)'|idle)"
if [ "$mode" = recover ]; then
  [ "$status" -eq 0 ] || { echo "FAIL: the run exited $status"; exit 1; }
  ! grep -q "^walk: FAILED" "$work/out" || { echo "FAIL: the recovered run failed the walk's own checks"; exit 1; }
  grep -Eq "$lost.*runs again from its start on the 1 other slave$" "$work/out" \
    || { echo "FAIL: no line naming the lost slave and the recovery"; exit 1; }
  [ "$(grep '^digest' "$work/out")" = "$(grep '^digest' "$work/undisturbed")" ] \
    || { echo "FAIL: another digest than the undisturbed run's"; exit 1; }
  python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); assert s["recoveries"] == 1 and s["recovery_seconds"] > 0 and s["slaves"] == 1, s' \
    "$work/stats.json" || { echo "FAIL: MSSP_STATS does not count the recovery"; exit 1; }
  echo "ok"
  exit 0
fi
[ "$status" -ne 0 ] || { echo "FAIL: the run exited 0"; exit 1; }
(( $(echo "$elapsed < 10" | bc) )) || { echo "FAIL: took $elapsed s"; exit 1; }
grep -Eq "$lost" "$work/out" || { echo "FAIL: no message naming the slave and the block"; exit 1; }
if [ "$mode" = last ]; then
  grep -Eq "$lost.*; no slave is left to run the program on$" "$work/out" || { echo "FAIL: not said that no slave is left"; exit 1; }
fi
echo "ok"
