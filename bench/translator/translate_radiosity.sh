#!/usr/bin/env bash
# How long msspc takes to translate the radiosity solver (target: under 3 s).
#   bench/translator/translate_radiosity.sh [BUILD_DIR] [RUNS]
# Runs msspc RUNS times (default 5) on radiosity_src/multipath_program.cpp with the flags of
# BUILD_DIR/compile_commands.json and prints every run's wall and CPU (user + system) time
# and the medians. On a loaded machine the CPU time is the steadier figure.
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$top/build}"
runs="${2:-5}"
msspc="$build/bin/msspc"
[ -x "$msspc" ] || { echo "translate_radiosity: error: $msspc is missing: build the msspc target first" >&2; exit 2; }
[ -f "$build/compile_commands.json" ] || { echo "translate_radiosity: error: no $build/compile_commands.json" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
wall=() cpu=()
for ((run = 1; run <= runs; ++run)); do
  /usr/bin/time -f '%e %U %S' -o "$out/time" \
    "$msspc" "$top/radiosity_src/multipath_program.cpp" -o "$out" -p "$build" --root "$top"
  read -r elapsed user system < "$out/time"
  wall+=("$elapsed")
  cpu+=("$(echo "$user + $system" | bc -l)")
  printf 'run %d: wall %.2f s, cpu %.2f s\n' "$run" "$elapsed" "${cpu[-1]}"
done
median() { printf '%s\n' "$@" | sort -g | sed -n "$(( ($# + 1) / 2 ))p"; }
printf 'median of %d runs: wall %.2f s, cpu %.2f s (target: under 3 s); output %s lines\n' "$runs" \
  "$(median "${wall[@]}")" "$(median "${cpu[@]}")" "$(cat "$out"/*.cpp | wc -l)"
