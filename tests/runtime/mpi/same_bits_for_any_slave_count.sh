#!/usr/bin/env bash
# The walk program's final state (digest) is the same for 1, 2, 3 and 5 slaves, for both
# launch styles, with speculation off and with the big reduce's partials merged on the slaves
# instead of the master (MSSP_MERGES: the same tree, so the same bits), and with tiny blocks
# at the head kept off the master (MSSP_HEAD_ON_MASTER=off); every run also checks
# itself against the sequential original. Usage: same_bits_for_any_slave_count.sh MPIRUN BIN_DIR
set -euo pipefail
mpirun=$1
bin=$2
args=(--limit 25 --cells 60)
digest() { grep '^digest ' <<<"$1" | cut -d' ' -f2; }

reference=""
check() {
  local label=$1
  shift
  local out
  out=$("$@") || { echo "FAIL: $label exited non-zero"; echo "$out"; exit 1; }
  local d
  d=$(digest "$out")
  echo "$label: digest $d"
  [ -n "$d" ] || { echo "FAIL: $label printed no digest"; exit 1; }
  if [ -z "$reference" ]; then reference=$d; fi
  [ "$d" = "$reference" ] || { echo "FAIL: $label differs from the first run"; exit 1; }
}

for slaves in 1 2 3 5; do
  MSSP_PREDICT=always check "mpmd, $slaves slaves" \
    $mpirun -np 1 "$bin/walk_master" "${args[@]}" : -np "$slaves" "$bin/walk_slave"
done
for slaves in 1 3; do
  MSSP_MERGES=slaves MSSP_PREDICT=always check "merges on the slaves, $slaves slaves" \
    $mpirun -np 1 "$bin/walk_master" "${args[@]}" : -np "$slaves" "$bin/walk_slave"
done
check "combined, 3 slaves" $mpirun -np 4 "$bin/walk_combined" "${args[@]}"
MSSP_SPECULATION=off check "speculation off, 2 slaves" \
  $mpirun -np 1 "$bin/walk_master" "${args[@]}" : -np 2 "$bin/walk_slave"
MSSP_HEAD_ON_MASTER=off check "every block on the slaves, 2 slaves" \
  $mpirun -np 1 "$bin/walk_master" "${args[@]}" : -np 2 "$bin/walk_slave"
echo "all runs agree"
