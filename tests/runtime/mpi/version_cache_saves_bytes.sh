#!/usr/bin/env bash
# The version cache sends less than sending every input every time, for the same result: the
# walk's relax chunks read back the cells they wrote a round earlier on the same slave. The
# cache is measured with written rows coming back to the master (MSSP_RESIDENCE=master): rows
# kept on a slave are never resent, cache or not. Kept there (the default), the result is the same.
# Usage: version_cache_saves_bytes.sh MPIRUN BIN_DIR
set -euo pipefail
mpirun=$1
bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for cache in on off; do
  MSSP_RESIDENCE=master MSSP_CACHE=$cache MSSP_SPECULATION=off MSSP_STATS="$work/$cache.json" \
    $mpirun -np 1 "$bin/walk_master" --limit 20 --cells 400 : -np 2 "$bin/walk_slave" >"$work/$cache.out"
done
MSSP_SPECULATION=off MSSP_STATS="$work/owner.json" \
  $mpirun -np 1 "$bin/walk_master" --limit 20 --cells 400 : -np 2 "$bin/walk_slave" >"$work/owner.out"
cmp "$work/on.out" "$work/off.out"
cmp "$work/on.out" "$work/owner.out"
python3 - "$work" <<'PY'
import json, sys
on, off = (json.load(open(f"{sys.argv[1]}/{c}.json")) for c in ("on", "off"))
print("bytes sent with the cache", on["bytes_sent"], "without", off["bytes_sent"])
assert on["instances_committed"] == off["instances_committed"]
# Without the cache each of the 50 chunks gets its 8 cells (64 bytes) every round, on top of
# its ~100 bytes of header, locals and bias; with it, only a chunk that moved to the other
# slave does. How many move depends on the load: 0.52 of the bytes on an idle machine, up to
# 0.70 seen beside a full ctest -j2; a cache that saved nothing would give 1.
assert on["bytes_sent"] < 0.8 * off["bytes_sent"], (on["bytes_sent"], off["bytes_sent"])
owner = json.load(open(f"{sys.argv[1]}/owner.json"))
print("bytes received with rows kept on the slaves", owner["bytes_received"], "coming back", on["bytes_received"])
PY
