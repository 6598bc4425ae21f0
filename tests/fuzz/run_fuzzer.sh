#!/usr/bin/env bash
# Runs a fuzz target from a copy of its seed corpus: run_fuzzer.sh FUZZER SEEDS WORK_CORPUS
# [LIBFUZZER_OPTIONS...]. A crash, a leak of sanitizer errors or a hang (-timeout) fails it,
# and the input that did it is left in WORK_CORPUS/../ as crash-* (or timeout-*).
set -euo pipefail
fuzzer=$1
seeds=$2
corpus=$3
shift 3
mkdir -p "$corpus"
cp -n "$seeds"/* "$corpus"/ 2>/dev/null || true
cd "$(dirname "$corpus")"
exec "$fuzzer" -timeout=10 -rss_limit_mb=2048 -close_fd_mask=3 "$@" "$corpus"
