#!/usr/bin/env bash
# The cluster solver on simulated clusters (SimGrid SMPI) gives the sequential solver's answer:
# within 1e-12 relative per patch with 1 slave on the modern platform, the same bits with 4 and
# 16 slaves (and 128, where the shares go down a tree of relays that must say when their rows
# are out: blocked in MPI_Probe they never did, and the run never ended), on the paper's cluster,
# and with speculation off; and the simulated time shrinks from 1 to 4 slaves.
# Usage: simulated_matches_sequential.sh SEQUENTIAL_PROGRAM SMPI_BUILD_DIR
set -euo pipefail
sequential=$1
export SMPI_BUILD=$2
here="$(cd "$(dirname "$0")" && pwd)"
run_simulated="$here/../../sim/run-simulated"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
options=(--scene office --unshot deferred --lines 1e5 --lines-per-bundle 8192)
compare() { python3 "$here/../cluster/compare_radiosity.py" "$@"; }
simulated_seconds() { sed -n 's/.*Simulated time: \([0-9.e+-]*\) seconds.*/\1/p' "$1"; }

"$sequential" "${options[@]}" --out-csv "$work/sequential.csv" 2>/dev/null
for k in 1 4 16; do
  "$run_simulated" -n "$k" -p modern "${options[@]}" --out-csv "$work/k$k.csv" 2>"$work/k$k.log" >/dev/null
done
echo -n "simulated, 1 slave, against sequential: "; compare "$work/sequential.csv" "$work/k1.csv" --relative 1e-12
timeout 120 "$run_simulated" -n 128 -p modern "${options[@]}" --out-csv "$work/k128.csv" 2>"$work/k128.log" >/dev/null ||
  { echo "128 simulated slaves did not finish within 120 s" >&2; exit 1; }
for k in 4 16 128; do
  echo -n "simulated, $k slaves, against 1: "; compare "$work/k1.csv" "$work/k$k.csv" --identical
done
"$run_simulated" -n 4 -p paper "${options[@]}" --out-csv "$work/paper.csv" 2>/dev/null >/dev/null
echo -n "paper's cluster, 4 slaves: "; compare "$work/k1.csv" "$work/paper.csv" --identical
MSSP_SPECULATION=off "$run_simulated" -n 4 -p modern "${options[@]}" --out-csv "$work/off.csv" 2>/dev/null >/dev/null
echo -n "speculation off, 4 slaves: "; compare "$work/k1.csv" "$work/off.csv" --identical
one=$(simulated_seconds "$work/k1.log") four=$(simulated_seconds "$work/k4.log")
echo "simulated time: 1 slave $one s, 4 slaves $four s"
python3 -c "import sys; sys.exit(0 if float('$four') < float('$one') else 1)" ||
  { echo "4 slaves are not faster than 1 in the simulation" >&2; exit 1; }
