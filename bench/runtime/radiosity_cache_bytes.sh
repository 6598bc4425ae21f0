#!/usr/bin/env bash
# Bytes the master sends per block instance of the translated radiosity solver, with the
# version cache and without it (MSSP_CACHE=off); both runs must give the same radiosities.
# Usage: radiosity_cache_bytes.sh MASTER SLAVE [SLAVES] [SOLVER OPTIONS...]
#   e.g. radiosity_cache_bytes.sh build/bin/multipath_master build/bin/multipath_slave 2 \
#          --scene office --lines 1e6 --unshot deferred
set -euo pipefail
master=$1
slave=$2
slaves=${3:-2}
shift $(($# < 3 ? $# : 3))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
for cache in on off; do
  MSSP_CACHE=$cache MSSP_STATS="$work/$cache.json" \
    mpirun --allow-run-as-root --oversubscribe -np 1 "$master" "$@" --out-csv "$work/$cache.csv" : \
    -np "$slaves" "$slave" >/dev/null
done
cmp -s "$work/on.csv" "$work/off.csv" || { echo "FAIL: the radiosities differ with and without the cache"; exit 1; }
python3 - "$work" <<'PY'
import json, sys
for cache in ("on", "off"):
    s = json.load(open(f"{sys.argv[1]}/{cache}.json"))
    print(f"| version cache {cache} | {s['instances_issued']} | {s['bytes_sent'] / s['instances_issued']:.0f} |"
          f" {s['bytes_sent'] / 1e6:.1f} MB | {s['bytes_received'] / 1e6:.1f} MB | {s['wall_seconds']:.2f} s |")
PY
