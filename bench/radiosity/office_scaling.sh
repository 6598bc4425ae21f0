#!/usr/bin/env bash
# Wall time (from the solver's own JSON summary) and peak memory (from GNU time) of the
# sequential solver on the office scene at 1e5, 1e6 and 1e7 lines. Prints a Markdown table.
# Usage: bench/radiosity/office_scaling.sh [build/bin/multipath]
set -euo pipefail
multipath=${1:-build/bin/multipath}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| lines | patches | transfers stored | iterations | first shot s | casting s | iterations s | wall s | peak memory MiB |"
echo "|---|---|---|---|---|---|---|---|---|"
for lines in 1e5 1e6 1e7; do
  /usr/bin/time -f "%M" -o "$work/mem" "$multipath" --scene office --lines "$lines" --out-json "$work/run.json" 2>/dev/null
  python3 - "$work/run.json" "$(cat "$work/mem")" "$lines" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); st = s["stage_seconds"]
print(f"| {sys.argv[3]} | {s['patches']} | {s['hits']} | {s['iterations']} | {st['first_shot']:.2f} | "
      f"{st['cast_lines']:.2f} | {st['iterations']:.2f} | {s['wall_seconds']:.2f} | {int(sys.argv[2]) / 1024:.0f} |")
PY
done
