#!/usr/bin/env bash
# MSSP_STATS and MSSP_TRACE paths: one that cannot be written is refused before any work (one
# line naming the variable, exit status 2, no output); a write that fails at the end gives one
# line and exit status 4, but the program's own output is complete, the other file is written
# and the file that was there before is left as it was, with no temporary beside it.
# Usage: stats_and_trace_paths.sh MPIRUN BIN_DIR
set -uo pipefail
mpirun=$1
bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

walk() {  # walk [VAR=VALUE...] [-- ARGS...]: the walk program with those settings and arguments;
          # output in $work/out, $work/err
  local settings=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do settings+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  env "${settings[@]}" $mpirun -np 1 "$bin/walk_master" --limit 10 --cells 16 "$@" : -np 2 "$bin/walk_slave" \
    >"$work/out" 2>"$work/err"
}

walk || fail "the undisturbed run failed: $(cat "$work/err")"
grep '^digest ' "$work/out" >"$work/expected"  # (the squash counts depend on timing)

refused() {  # refused WHAT VAR=VALUE...: the run is refused before any work, with a line saying WHAT
  local what=$1
  shift
  walk "$@"
  local status=$?
  [ "$status" -eq 2 ] || fail "$*: exit status $status, not 2"
  [ ! -s "$work/out" ] || fail "$*: the program ran: $(cat "$work/out")"
  [ "$(grep -c '^mssp: ' "$work/err")" -eq 1 ] || fail "$*: not one mssp line: $(cat "$work/err")"
  grep -q "^mssp: .*$what" "$work/err" || fail "$*: the line does not say '$what': $(cat "$work/err")"
  echo "refused: $(grep '^mssp: ' "$work/err")"
}
mkdir "$work/folder"
touch "$work/plain"
refused "MSSP_STATS='$work/missing/stats.json': cannot write it: its folder $work/missing does not exist" \
  MSSP_STATS="$work/missing/stats.json"
refused "MSSP_TRACE='$work/folder': cannot write it: it is a folder" MSSP_TRACE="$work/folder"
refused "MSSP_TRACE='/dev/null': cannot write it: it is not a regular file" MSSP_TRACE=/dev/null
refused "MSSP_STATS='$work/plain/stats.json': cannot write it: $work/plain is not a folder" \
  MSSP_STATS="$work/plain/stats.json"
refused "MSSP_STATS and MSSP_TRACE name the same file" MSSP_STATS="$work/same.json" MSSP_TRACE="$work/./same.json"
ln -s "$work/nowhere/file" "$work/dangling"
refused "it is a symbolic link to a file that does not exist" MSSP_TRACE="$work/dangling"
# A file the program's own command line names (an output of its, an input): the statistics
# replaced the program's run summary, with exit status 0.
refused "MSSP_STATS='$work/run.json' is a file the program's command line names too ('--out-json=$work/./run.json')" \
  MSSP_STATS="$work/run.json" -- --out-json="$work/./run.json"
refused "MSSP_TRACE='$work/plain' is a file the program's command line names too ('$work/plain')" \
  MSSP_TRACE="$work/plain" -- "$work/plain"

# Through a symbolic link: its target gets the file, the link stays.
echo "old" >"$work/folder/linked.json"
ln -s "$work/folder/linked.json" "$work/link.json"
walk MSSP_STATS="$work/link.json" || fail "stats through a link: $(cat "$work/err")"
[ -L "$work/link.json" ] && python3 -c "import json, sys; json.load(open(sys.argv[1]))" "$work/folder/linked.json" \
  || fail "the stats did not go through the link to its target"

# A write that fails at the end: the master may write at most 8 KB a file (the trace is larger,
# the statistics smaller). Shared memory is left out: its segments are files the limit would stop.
echo "the old trace" >"$work/folder/trace.json"
OMPI_MCA_btl=self,tcp MSSP_STATS="$work/folder/stats.json" MSSP_TRACE="$work/folder/trace.json" \
  $mpirun -np 1 bash -c "ulimit -f 8; exec '$bin/walk_master' --limit 10 --cells 16" : -np 2 "$bin/walk_slave" \
  >"$work/out" 2>"$work/err"
status=$?
cat "$work/err"
[ "$status" -eq 4 ] || fail "a failed trace write: exit status $status, not 4"
grep -q '^committed ' "$work/out" && grep '^digest ' "$work/out" | cmp -s - "$work/expected" \
  || fail "the program's output changed: $(cat "$work/out")"
[ "$(grep -c '^mssp: ' "$work/err")" -eq 1 ] || fail "not one mssp line"
grep -q "^mssp: cannot write the trace (MSSP_TRACE) to '$work/folder/trace.json': File too large$" "$work/err" \
  || fail "no line saying the trace could not be written"
[ "$(cat "$work/folder/trace.json")" = "the old trace" ] || fail "the old trace was replaced"
python3 -c "import json, sys; assert json.load(open(sys.argv[1]))['instances_committed'] == 34" \
  "$work/folder/stats.json" || fail "the statistics were not written"
leftovers=$(ls -A "$work/folder" | grep -v -x -e trace.json -e stats.json -e linked.json)
[ -z "$leftovers" ] || fail "temporaries left behind: $leftovers"
echo "ok"
