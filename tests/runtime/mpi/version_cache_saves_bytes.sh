#!/usr/bin/env bash
# The version cache sends less than sending every input every time, for the same result: the
# walk's relax chunks read back the cells they wrote a round earlier on the same slave.
# Usage: version_cache_saves_bytes.sh MPIRUN BIN_DIR
set -euo pipefail
mpirun=$1
bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for cache in on off; do
  MSSP_CACHE=$cache MSSP_SPECULATION=off MSSP_STATS="$work/$cache.json" \
    $mpirun -np 1 "$bin/walk_master" --limit 20 --cells 400 : -np 2 "$bin/walk_slave" >"$work/$cache.out"
done
cmp "$work/on.out" "$work/off.out"
python3 - "$work" <<'PY'
import json, sys
on, off = (json.load(open(f"{sys.argv[1]}/{c}.json")) for c in ("on", "off"))
print("bytes sent with the cache", on["bytes_sent"], "without", off["bytes_sent"])
assert on["instances_committed"] == off["instances_committed"]
# Without the cache each of the 50 chunks gets its 8 cells (64 bytes) every round, on top of
# its ~100 bytes of header, locals and bias; with it, only a chunk that moved to the other
# slave does.
assert on["bytes_sent"] < 0.7 * off["bytes_sent"], (on["bytes_sent"], off["bytes_sent"])
PY
