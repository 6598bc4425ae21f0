#!/usr/bin/env bash
# Runs the runtime benchmarks and prints them as Markdown rows for docs/PERFORMANCE.md.
# Usage: bench/runtime/run_benchmarks.sh BUILD_DIR/bin [REPEATS]   (a 2-core machine assumed)
# Each cost is the best of REPEATS runs (default 5): on a shared machine other processes take
# the cores at random moments, and the best run is the one they disturbed least. The
# throughput speed-up is the median over REPEATS back-to-back pairs (1 slave, 2 slaves).
set -euo pipefail
bin=${1:?usage: run_benchmarks.sh BIN_DIR [REPEATS]}
repeats=${2:-5}
mpirun="mpirun --allow-run-as-root --oversubscribe"
shm="OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none"
tcp="OMPI_MCA_btl=self,tcp"

field() { python3 -c "import json,sys; print(json.loads(sys.stdin.read())['$1'])"; }
run() {  # run ENV RANKS ARGS... -> JSON line
  local env=$1 ranks=$2
  shift 2
  env $env $mpirun -np "$ranks" "$bin/bench_block_cost" "$@" | tail -1
}
best() {  # best FIELD ENV RANKS ARGS... -> the smallest FIELD over the repeats
  local name=$1
  shift
  for _ in $(seq "$repeats"); do run "$@" | field "$name"; done | sort -g | head -1
}

echo "| measurement | ranks | transport | wait | best of $repeats |"
echo "| --- | --- | --- | --- | --- |"
for transport in shm tcp; do
  for ranks in 2 3; do
    env_vars=${!transport}
    wait=$([ "$ranks" = 2 ] && echo "spin, then sleep" || echo "yield, then sleep (3 ranks > 2 cores)")
    chain=$(best us_per_instance "$env_vars" "$ranks" --chain 5000)
    echo "| empty instance, dependent chain (issue to commit) | $ranks | $transport | $wait | $chain us |"
    pipelined=$(best us_per_instance "$env_vars" "$ranks" --count 20000)
    echo "| empty instance, independent (pipelined) | $ranks | $transport | $wait | $pipelined us |"
  done
done
for ranks in 2 3; do
  sleep_chain=$(best us_per_instance "$shm MSSP_WAIT=sleep" "$ranks" --chain 3000)
  echo "| empty instance, dependent chain, MSSP_WAIT=sleep | $ranks | shm | sleep only | $sleep_chain us |"
done

# Throughput: the same computation (calibrated once) with 1 and with 2 slaves, interleaved.
iterations=$(run "$shm" 2 --count 10 --work-us 1000 | field work_iterations)
one=() two=() cpu=()
for _ in $(seq "$repeats"); do
  one+=("$(run "$shm" 2 --count 1000 --work-iterations "$iterations" | field seconds)")
  json=$(run "$shm" 3 --count 1000 --work-iterations "$iterations")
  two+=("$(field seconds <<<"$json")")
  cpu+=("$(field master_cpu_fraction <<<"$json")")
done
# Each pair ran back to back under about the same load: the median of the pairs' ratios.
read -r median_one median_two median_cpu ratios median_ratio < <(python3 - "${one[*]}" "${two[*]}" "${cpu[*]}" <<'PY'
import statistics, sys
one, two, cpu = ([float(x) for x in a.split()] for a in sys.argv[1:4])
ratios = [a / b for a, b in zip(one, two)]
print(statistics.median(one), statistics.median(two), statistics.median(cpu),
      ",".join(f"{r:.2f}" for r in ratios), f"{statistics.median(ratios):.2f}")
PY
)
echo "| 1000 instances of ~1 ms: 1 slave $median_one s, 2 slaves $median_two s (medians; master CPU $median_cpu of wall); pair ratios $ratios | 2 / 3 | shm | auto | speed-up $median_ratio (median) |"

# What value speculation buys: a chain of ~1 ms blocks, each reading the token the previous
# one wrote, with speculate(token: stride), 2 slaves; MSSP_SPECULATION=off against on.
ratios=()
for _ in $(seq "$repeats"); do
  off=$(run "$shm MSSP_SPECULATION=off" 3 --chain 300 --predicted 1 --work-iterations "$iterations" | field seconds)
  on=$(run "$shm" 3 --chain 300 --predicted 1 --work-iterations "$iterations" | field seconds)
  ratios+=("$(python3 -c "print(f'{$off / $on:.2f}')")")
done
median=$(printf '%s\n' "${ratios[@]}" | sort -g | sed -n "$(( (repeats + 1) / 2 ))p")
echo "| chain of 300 predictable ~1 ms blocks, speculation off / on; pair ratios ${ratios[*]} | 3 | shm | auto | speed-up $median (median) |"

cached=$(run "$shm" 3 --count 400 --geometry 100000 | field bytes_sent_per_instance)
uncached=$(run "$shm MSSP_CACHE=off" 3 --count 400 --geometry 100000 | field bytes_sent_per_instance)
echo "| bytes sent per instance reading an 800 kB field: version cache on / off | 3 | shm | auto | $cached / $uncached |"
