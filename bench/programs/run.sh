#!/usr/bin/env bash
# Runs the ordinary programs of bench/programs sequentially and on 1 master + 1, 2 and 4
# slaves, the runs interleaved (sequential, K=1, K=2, K=4, repeated R times), each under
# `timeout 120`. Prints a Markdown table: per program and K the median of the program's own
# compute time (its line `time_seconds: X`), sequential / cluster, the bytes the master sent
# and received (MSSP_STATS) and whether the output was the sequential one (check_example.py's
# rule: exact lines, values of floating-point reductions within 1e-10 relative).
# Usage: bench/programs/run.sh BUILD_DIR [--quick] [--repeat R]    (R=3 by default)
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
usage() { echo "usage: $0 BUILD_DIR [--quick] [--repeat R]" >&2; exit 2; }
[[ $# -ge 1 ]] || usage
bin="$(cd "$1" && pwd)/bin" || usage
shift
quick=0 repeat=3
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) quick=1 ;;
    --repeat) repeat="${2:?}"; shift ;;
    *) usage ;;
  esac
  shift
done
programs=(cg jacobi kmeans sieve gravity forest diffusion wave)
declare -A size
if ((quick)); then
  size=([cg]="60" [jacobi]="64 400" [kmeans]="50000 8" [sieve]="50000000" [gravity]="400 5" [forest]="128 40" [diffusion]="64 100" [wave]="64 100")
else
  size=([cg]="450" [jacobi]="500 6000" [kmeans]="1000000 16" [sieve]="1500000000" [gravity]="3000 70"
        [forest]="768 250" [diffusion]="600 1500" [wave]="1000 2000")
fi
slave_counts=(1 2 4)
for program in "${programs[@]}"; do
  for file in "${program}_sequential" "${program}_master" "${program}_slave"; do
    [[ -x "$bin/$file" ]] || { echo "run.sh: $bin/$file is missing (build the bench/programs targets)" >&2; exit 2; }
  done
done
# The environment of the examples' tests: shared memory without the single-copy mechanism.
export OMPI_MCA_btl=self,vader,tcp OMPI_MCA_btl_vader_single_copy_mechanism=none
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpirun=(mpirun --allow-run-as-root --oversubscribe)

# Which runtime the build holds: that of the source tree it was configured from.
source_dir=$(sed -n 's/^mssp_SOURCE_DIR:STATIC=//p' "$bin/../CMakeCache.txt" 2>/dev/null)
if commit=$(git -C "$source_dir" log -1 --format=%h -- runtime 2>/dev/null) && [[ -n $commit ]]; then
  runtime="runtime as of commit $commit"
  [[ -z $(git -C "$source_dir" status --porcelain -- runtime translator) ]] ||
    runtime+=" plus uncommitted changes in runtime/ or translator/"
else
  runtime="runtime of ${source_dir:-an unknown source tree} (not a git checkout)"
fi
echo "load at start: $(uptime)"
echo "$runtime; $(date -u '+%Y-%m-%d %H:%M UTC'); $repeat run(s) of each"
# One run: NAME KIND K REP, where KIND is seq or cluster; records a line of results.tsv:
# program kind K rep status output-file stats-file (status: ok, timeout or exit-N).
run_one() {
  local program=$1 kind=$2 k=$3 rep=$4
  local out="$work/$program.$k.$rep.out" err="$work/$program.$k.$rep.err" stats="$work/$program.$k.$rep.json"
  local status
  # shellcheck disable=SC2086  # the size is a list of words
  if [[ $kind == seq ]]; then
    timeout -k 5 120 "$bin/${program}_sequential" ${size[$program]} >"$out" 2>"$err"
  else
    MSSP_STATS="$stats" timeout -k 5 120 "${mpirun[@]}" -np 1 "$bin/${program}_master" ${size[$program]} \
      : -np "$k" "$bin/${program}_slave" >"$out" 2>"$err"
  fi
  status=$?
  case $status in
    0) status=ok ;;
    124 | 137) status=timeout ;;
    *) status="exit-$status" ;;
  esac
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$program" "$kind" "$k" "$rep" "$status" "$out" "$stats" >>"$work/results.tsv"
  echo "  $program ${size[$program]} $([[ $kind == seq ]] && echo sequential || echo "K=$k"): $status" \
       "$(grep -h '^time_seconds:' "$out" 2>/dev/null)" >&2
}
for program in "${programs[@]}"; do
  for ((rep = 1; rep <= repeat; ++rep)); do
    run_one "$program" seq 0 "$rep"
    for k in "${slave_counts[@]}"; do run_one "$program" cluster "$k" "$rep"; done
  done
done

python3 - "$work/results.tsv" "$here/../../examples" "${programs[*]}" "${slave_counts[*]}" \
  "$(for p in "${programs[@]}"; do printf '%s=%s;' "$p" "${size[$p]}"; done)" <<'PY'
import json, statistics, sys
sys.path.insert(0, sys.argv[2])
from check_example import split  # the tests' rule for what must match

results, programs, slave_counts = sys.argv[1], sys.argv[3].split(), [int(k) for k in sys.argv[4].split()]
sizes = dict(item.split("=") for item in sys.argv[5].split(";") if item)
runs = {}
for line in open(results):
    program, kind, k, rep, status, out, stats = line.rstrip("\n").split("\t")
    runs.setdefault((program, int(k)), []).append((status, out, stats))

def output(path):
    return split(open(path).read().splitlines(), ["time_seconds:"])

def seconds(path):
    for line in open(path):
        if line.startswith("time_seconds:"):
            return float(line.split()[1])
    return None

def matches(expected, path):
    exact, reduced = output(path)
    if exact != expected[0] or reduced.keys() != expected[1].keys():
        return False
    return all(abs(float.fromhex(v) - float.fromhex(expected[1][n])) <= 1e-10 * abs(float.fromhex(expected[1][n]))
               for n, v in reduced.items())

def amount(count):
    for unit, scale in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if count >= scale:
            return f"{count / scale:.1f} {unit}"
    return f"{count:.0f} B"

def failures(entries):
    bad = [s for s, _, _ in entries if s != "ok"]
    return f" ({len(bad)} of {len(entries)}: {', '.join(sorted(set(bad)))})" if bad else ""

header = "| program | size | sequential s |"
rule = "|---|---|---|"
for k in slave_counts:
    header += f" K={k} s | seq/K={k} | K={k} sent / received | K={k} output |"
    rule += "---|---|---|---|"
print()
print(header)
print(rule)
for program in programs:
    seq = runs.get((program, 0), [])
    seq_ok = [(o, seconds(o)) for s, o, _ in seq if s == "ok" and seconds(o) is not None]
    row = f"| {program} | {sizes[program]} | "
    if not seq_ok:
        print(row + f"failed{failures(seq)} |" + " - | - | - | - |" * len(slave_counts))
        continue
    seq_median = statistics.median(t for _, t in seq_ok)
    expected = output(seq_ok[0][0])
    row += f"{seq_median:.3f}{failures(seq)} |"
    for k in slave_counts:
        entries = runs.get((program, k), [])
        ok = [(o, st) for s, o, st in entries if s == "ok" and seconds(o) is not None]
        if not ok:
            row += f" {', '.join(sorted(set(s for s, _, _ in entries)))} | - | - | - |"
            continue
        median = statistics.median(seconds(o) for o, _ in ok)
        stats = [json.load(open(st)) for _, st in ok]
        sent = amount(statistics.median(s["bytes_sent"] for s in stats))
        received = amount(statistics.median(s["bytes_received"] for s in stats))
        same = all(matches(expected, o) for o, _ in ok)
        row += (f" {median:.3f}{failures(entries)} | {seq_median / median:.2f} | {sent} / {received} |"
                f" {'same' if same else 'DIFFERENT'} |")
    print(row)
PY
echo
echo "load at end: $(uptime)"
