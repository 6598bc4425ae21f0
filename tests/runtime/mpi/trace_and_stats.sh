#!/usr/bin/env bash
# MSSP_STATS and MSSP_TRACE write JSON with the promised keys; the trace has one complete
# slice per committed instance, on the row of the slave (or the master) that ran it. Usage: trace_and_stats.sh MPIRUN BIN_DIR
set -euo pipefail
mpirun=$1
bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
MSSP_PREDICT=always MSSP_STATS="$work/stats.json" MSSP_TRACE="$work/trace.json" \
  $mpirun -np 1 "$bin/walk_master" --limit 10 --cells 16 : -np 2 "$bin/walk_slave"
python3 - "$work/stats.json" "$work/trace.json" <<'PY'
import json, sys
stats = json.load(open(sys.argv[1]))
keys = ["instances_issued", "instances_committed", "instances_squashed", "value_predictions",
        "value_mispredictions", "branch_predictions", "branch_mispredictions", "bytes_sent",
        "bytes_received", "rows_between_slaves", "fields_relayed", "master_idle_seconds", "wall_seconds",
        "recoveries", "recovery_seconds"]
missing = [k for k in keys if k not in stats]
assert not missing, f"stats lack {missing}"
assert stats["recoveries"] == 0 and stats["recovery_seconds"] == 0, stats
# 10 iterations x (advance + 2 relax chunks of 8 cells) + 4 settle iterations
assert stats["instances_committed"] == 34, stats
assert stats["instances_issued"] == stats["instances_committed"] + stats["instances_squashed"], stats
assert stats["bytes_sent"] > 0 and stats["bytes_received"] > 0, stats
trace = json.load(open(sys.argv[2]))
slices = [e for e in trace["traceEvents"] if e.get("ph") == "X"]
committed = [s for s in slices if s["args"]["outcome"] == "committed"]
squashed = [s for s in slices if s["args"]["outcome"] == "squashed"]
assert len(committed) == 34, len(committed)
assert len(squashed) == stats["instances_squashed"], (len(squashed), stats["instances_squashed"])
assert all(s["dur"] >= 0 and s["tid"] in (0, 1, 2) for s in slices)
# Row 0 is the master: it runs tiny plain blocks (advance) that reach the head, never squashed.
assert all(s["name"].startswith("advance ") and s["args"]["outcome"] == "committed"
           for s in slices if s["tid"] == 0), [s["name"] for s in slices if s["tid"] == 0]
assert all(s["args"]["issued_us"] <= s["ts"] <= s["args"]["ended_us"] for s in slices)
marks = [e["name"] for e in trace["traceEvents"] if e.get("ph") == "i"]
assert sum(m.startswith("value misprediction: ") for m in marks) == stats["value_mispredictions"], marks
assert sum(m.startswith("branch misprediction at walk_sequential.h:44:3") for m in marks) == stats["branch_mispredictions"], marks
assert stats["program_runs"] == 1, stats
print("stats and trace ok:", {k: stats[k] for k in keys[:7]})
PY
# The program function called three times: MSSP_STATS is the sum of the three runs, and says so.
MSSP_STATS="$work/three.json" $mpirun -np 1 "$bin/walk_master" --limit 10 --cells 16 --runs 3 : -np 2 "$bin/walk_slave" \
  > "$work/three.out"
python3 - "$work/three.json" "$work/three.out" <<'PY'
import json, re, sys
stats = json.load(open(sys.argv[1]))
summed_by_walk = int(re.search(r"^committed (\d+)", open(sys.argv[2]).read(), re.M).group(1))
assert stats["program_runs"] == 3, stats
# each call commits what one call does (34); the walk adds up what each run_program returned
assert stats["instances_committed"] == 3 * 34 == summed_by_walk, (stats, summed_by_walk)
print("three runs summed:", stats["program_runs"], stats["instances_committed"])
PY
