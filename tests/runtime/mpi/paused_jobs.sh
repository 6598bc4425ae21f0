# Sourced by the tests that stop a whole job and continue it (paused_job.sh,
# tests/faults/paused_handshake.sh).
fail() { echo "FAIL: $*"; exit 1; }
# The output without the walk program's squash counts, which depend on timing.
kept() { grep -v '^committed .* squashed ' "$1"; }
# descendants PID: every process below PID (mpirun's daemons and ranks), one a line.
descendants() {
  local pid
  for pid in $(ps -o pid= --ppid "$1"); do
    echo "$pid"
    descendants "$pid"
  done
}
# ends_undisturbed JOB WORK: waits for the job, which prints to WORK/out and WORK/err, and
# fails unless it exits 0 with the output of WORK/expected.
ends_undisturbed() {
  wait "$1"
  local status=$?
  cat "$2/err"
  [ "$status" -eq 0 ] || fail "the paused job exited $status"
  kept "$2/out" | cmp -s - <(kept "$2/expected") || fail "other output: $(diff "$2/expected" "$2/out")"
  echo "ok"
}
