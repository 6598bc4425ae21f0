#!/usr/bin/env bash
# A setting refused is one line for the job, not one per rank plus Open MPI's banner: with the
# bad value on every rank, all that is printed is the master's line; with it on one slave only,
# the master names that slave, once. Exit status 2 either way.
# Usage: bad_setting_once.sh MPIRUN BIN_DIR
set -uo pipefail
mpirun=$1
bin=$2
fail() { echo "FAIL: $*"; exit 1; }
expected="MSSP_SLAVE_TIMEOUT='abc': expected a finite positive number of seconds"

out=$(MSSP_SLAVE_TIMEOUT=abc $mpirun -np 1 "$bin/walk_master" : -np 3 "$bin/walk_slave" 2>&1)
status=$?
echo "$out"
[ "$status" -eq 2 ] || fail "every rank's setting refused: exit status $status, not 2"
[ "$out" = "mssp: $expected" ] || fail "every rank's setting refused: not the one line 'mssp: $expected'"

out=$($mpirun -np 1 "$bin/walk_master" : -np 1 "$bin/walk_slave" : -np 1 env MSSP_SLAVE_TIMEOUT=abc "$bin/walk_slave" 2>&1)
status=$?
echo "$out"
[ "$status" -eq 2 ] || fail "one slave's setting refused: exit status $status, not 2"
[ "$(grep -c '^mssp: ' <<<"$out")" -eq 1 ] || fail "one slave's setting refused: not one line of the runtime's"
grep -qx "mssp: slave rank 2: $expected" <<<"$out" || fail "one slave's setting refused: no line naming slave rank 2"
echo "ok"
