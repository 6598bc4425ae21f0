#!/usr/bin/env bash
# A slave killed (KILL) or frozen (STOP) in the middle of a block: the master must exit
# non-zero within 10 s with a message naming the slave and the block.
# Usage: lost_slave.sh MPIRUN BIN_DIR KILL|STOP
set -uo pipefail
mpirun=$1
bin=$2
signal=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

WALK_SLEEP_US=300000 WALK_PIDFILE="$work/slave.pid" \
  $mpirun -np 1 "$bin/walk_master" --limit 50 : -np 2 "$bin/walk_slave" >"$work/out" 2>&1 &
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
[ "$status" -ne 0 ] || { echo "FAIL: the run exited 0"; exit 1; }
(( $(echo "$elapsed < 10" | bc) )) || { echo "FAIL: took $elapsed s"; exit 1; }
grep -Eq "mssp: slave rank [0-9]+ \(pid $victim .*(died|stopped answering for [0-9.]+ s) while running block '(advance|relax)'" "$work/out" \
  || { echo "FAIL: no message naming the slave and the block"; exit 1; }
echo "ok"
