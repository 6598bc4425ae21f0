#!/usr/bin/env bash
# The cluster solver against the sequential solver on the same work (office scene, deferred
# unshot), by the wall_seconds each writes in its JSON summary, over N interleaved pairs since
# the two cores are shared: the best of each side, and the ratio within each pair. Then the
# bytes moved with and without the version cache, and the speculation statistics of one run.
# Prints Markdown.
# Usage: bench/cluster/cluster_speedup.sh [LINES=2e6] [PAIRS=10]   (BUILD=build by default)
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${BUILD:-$top/build}/bin"
lines=${1:-2e6} pairs=${2:-10}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
options=(--scene office --lines "$lines" --unshot deferred)
wall() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_seconds'])" "$1"; }
best() { sort -g | head -1; }

for ((i = 0; i < pairs; ++i)); do
  "$bin/multipath" "${options[@]}" --out-json "$work/seq.json" 2>/dev/null
  wall "$work/seq.json" >> "$work/seq.times"
  "$top/scripts/multipath-cluster" -n 2 "${options[@]}" --out-json "$work/par.json" 2>/dev/null
  wall "$work/par.json" >> "$work/par.times"
done
seq=$(best < "$work/seq.times") par=$(best < "$work/par.times")
echo "| office, $lines lines, deferred | best of $pairs |"
echo "|---|---|"
echo "| sequential multipath (one thread) | $seq s |"
echo "| 1 master + 2 slaves | $par s |"
echo "| speed-up | $(python3 -c "print(f'{$seq / $par:.2f}')") |"
# The machine's speed drifts by tens of percent from minute to minute, and a best-of ratio
# takes each side's luckiest minute: the ratios of the pairs, each run next to the other, say
# more about what the cluster gains.
python3 - "$work/seq.times" "$work/par.times" <<'PY'
import statistics, sys
seq, par = ([float(x) for x in open(f)] for f in sys.argv[1:3])
ratios = sorted(s / p for s, p in zip(seq, par))
print(f"| speed-up of each pair: median, lowest to highest | {statistics.median(ratios):.2f}, "
      f"{ratios[0]:.2f} to {ratios[-1]:.2f} |")
PY
echo
echo "| run (1 master + 2 slaves) | instances | bytes sent | bytes received | iterations | sent per iteration |"
echo "|---|---|---|---|---|---|"
for cache in on off; do
  MSSP_CACHE=$cache MSSP_STATS="$work/stats.json" "$top/scripts/multipath-cluster" -n 2 "${options[@]}" \
    --out-json "$work/run.json" 2>/dev/null
  python3 - "$work/stats.json" "$work/run.json" "$cache" <<'PY'
import json, sys
s, r = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
it = max(1, r["iterations"])
print(f"| version cache {sys.argv[3]} | {s['instances_committed']} | {s['bytes_sent'] / 1e6:.1f} MB | "
      f"{s['bytes_received'] / 1e6:.1f} MB | {r['iterations']} | {s['bytes_sent'] / it / 1e6:.2f} MB |")
PY
done
echo
MSSP_STATS="$work/stats.json" "$top/scripts/multipath-cluster" -n 2 "${options[@]}" --out-json "$work/run.json" 2>/dev/null
echo '```json'
cat "$work/stats.json"
echo '```'
