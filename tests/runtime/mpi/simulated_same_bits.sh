#!/usr/bin/env bash
# The combined walk program built with smpicxx runs on a simulated cluster (smpirun) with
# forced mispredictions and ends with the same digest as on Open MPI, for 1, 3 and 5 slaves.
# Usage: simulated_same_bits.sh SMPIRUN WALK_SMPI PLATFORM MPIRUN WALK_COMBINED
set -euo pipefail
smpirun=$1
walk_smpi=$2
platform=$3
mpirun=$4
walk_combined=$5
# Squashes depend on the simulated timing (benchmarked from real time), the bits may not.
args=(--limit 25 --cells 60)
expected=$(MSSP_PREDICT=always $mpirun -np 3 "$walk_combined" "${args[@]}" | grep '^digest ')
echo "Open MPI: $expected"
for ranks in 2 4 6; do
  got=$(MSSP_PREDICT=always "$smpirun" -np "$ranks" -platform "$platform" --cfg=network/model:CM02 \
          "$walk_smpi" "${args[@]}" 2>/dev/null | grep '^digest ')
  echo "SMPI, $ranks ranks: $got"
  [ "$got" = "$expected" ] || { echo "FAIL: the simulated run differs"; exit 1; }
done
echo "ok"
