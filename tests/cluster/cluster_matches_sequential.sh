#!/usr/bin/env bash
# The generated cluster solver gives the sequential solver's answer (deferred form, same
# scene, seed and options): within 1e-12 relative per patch, and the same bits for 1, 2, 3
# and 5 slaves, for the combined program, with speculation off, with the version cache off
# (the stored lines are scratch rows that stay on the slaves: they must not be resent) and
# with the per-patch partial sums merged on the slaves rather than on the master (the same
# tree of adds, so the same bits), and with the fields every slave reads relayed down a tree
# of slaves.
# Usage: cluster_matches_sequential.sh BIN_DIR SCENE [solver options...]
set -euo pipefail
bin=$1 scene=$2; shift 2
here="$(cd "$(dirname "$0")" && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
options=(--scene "$scene" --unshot deferred "$@")
export OMPI_MCA_btl=self,vader,tcp OMPI_MCA_btl_vader_single_copy_mechanism=none
mpirun=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpirun+=(--allow-run-as-root)
compare() { python3 "$here/compare_radiosity.py" "$@"; }

"$bin/multipath" "${options[@]}" --out-csv "$work/sequential.csv" 2>/dev/null
"${mpirun[@]}" -np 1 "$bin/multipath_master" "${options[@]}" --out-csv "$work/k1.csv" : -np 1 "$bin/multipath_slave" 2>/dev/null
echo -n "sequential against 1 slave: "; compare "$work/sequential.csv" "$work/k1.csv" --relative 1e-12
for k in 2 3 5; do
  MSSP_PREDICT=always "${mpirun[@]}" -np 1 "$bin/multipath_master" "${options[@]}" --out-csv "$work/k$k.csv" \
    : -np "$k" "$bin/multipath_slave" 2>/dev/null
  echo -n "$k slaves (every prediction forced) against 1: "; compare "$work/k1.csv" "$work/k$k.csv" --identical
done
"${mpirun[@]}" -np 3 "$bin/multipath_cluster" "${options[@]}" --out-csv "$work/combined.csv" 2>/dev/null
echo -n "combined program, 2 slaves: "; compare "$work/k1.csv" "$work/combined.csv" --identical
MSSP_SPECULATION=off "${mpirun[@]}" -np 1 "$bin/multipath_master" "${options[@]}" --out-csv "$work/off.csv" \
  : -np 2 "$bin/multipath_slave" 2>/dev/null
echo -n "speculation off: "; compare "$work/k1.csv" "$work/off.csv" --identical
MSSP_CACHE=off "${mpirun[@]}" -np 1 "$bin/multipath_master" "${options[@]}" --out-csv "$work/nocache.csv" \
  : -np 2 "$bin/multipath_slave" 2>/dev/null
echo -n "version cache off: "; compare "$work/k1.csv" "$work/nocache.csv" --identical
for k in 1 3; do
  MSSP_MERGES=slaves MSSP_PREDICT=always "${mpirun[@]}" -np 1 "$bin/multipath_master" \
    "${options[@]}" --out-csv "$work/merged$k.csv" : -np "$k" "$bin/multipath_slave" 2>/dev/null
  echo -n "partials merged on $k slaves: "; compare "$work/k1.csv" "$work/merged$k.csv" --identical
done
# Five slaves, the shares relayed down a broadcast tree (the master sends each version to two)
# with every prediction forced: the relays serve what the run that brought it left them.
MSSP_BROADCAST=tree MSSP_PREDICT=always MSSP_STATS="$work/tree.json" "${mpirun[@]}" -np 1 "$bin/multipath_master" \
  "${options[@]}" --out-csv "$work/tree.csv" : -np 5 "$bin/multipath_slave" 2>/dev/null
echo -n "whole fields down a tree of 5 slaves: "; compare "$work/k1.csv" "$work/tree.csv" --identical
python3 -c 'import json, sys
relayed = json.load(open(sys.argv[1]))["fields_relayed"]
assert relayed > 0, "no field went down the tree"
print(relayed, "relayed slave to slave")' "$work/tree.json"
