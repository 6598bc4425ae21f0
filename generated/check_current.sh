#!/usr/bin/env bash
# Fails when the committed generated/ files differ from what msspc writes today.
# Usage: check_current.sh GENERATED_DIR MSSPC_COMMAND...
set -u
committed=$1; shift
fresh=$(mktemp -d)
trap 'rm -rf "$fresh"' EXIT
"$@" -o "$fresh" || { echo "generated_is_current: msspc failed"; exit 1; }
status=0
for file in "$fresh"/*; do
  name=$(basename "$file")
  if ! diff -u "$committed/$name" "$file" > "$fresh.diff" 2>&1; then
    echo "generated/$name is stale; run: cmake --build build --target regenerate"
    head -40 "$fresh.diff"
    status=1
  fi
done
rm -f "$fresh.diff"
[ "$status" -eq 0 ] && echo "generated/ matches msspc's output"
exit $status
