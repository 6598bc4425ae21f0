#!/usr/bin/env bash
# Runs the runtime benchmarks and prints them as Markdown rows for docs/PERFORMANCE.md.
# Usage: bench/runtime/run_benchmarks.sh BUILD_DIR/bin   (2 cores assumed, as on the dev VM)
set -euo pipefail
bin=${1:?usage: run_benchmarks.sh BIN_DIR}
mpirun="mpirun --allow-run-as-root --oversubscribe"
shm="OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none"
tcp="OMPI_MCA_btl=self,tcp"

field() { python3 -c "import json,sys; print(json.loads(sys.stdin.read())['$1'])"; }
run() {  # run ENV RANKS ARGS... -> JSON line
  local env=$1 ranks=$2
  shift 2
  env $env $mpirun -np "$ranks" "$bin/bench_block_cost" "$@" | tail -1
}

echo "| measurement | ranks | transport | wait | result |"
echo "| --- | --- | --- | --- | --- |"
for transport in shm tcp; do
  for ranks in 2 3; do
    env_vars=${!transport}
    wait=$([ "$ranks" = 2 ] && echo "spin, then sleep" || echo "yield, then sleep (3 ranks > 2 cores)")
    chain=$(run "$env_vars" "$ranks" --chain 5000 | field us_per_instance)
    echo "| empty instance, dependent chain (issue to commit) | $ranks | $transport | $wait | $chain us |"
    pipelined=$(run "$env_vars" "$ranks" --count 20000 | field us_per_instance)
    echo "| empty instance, independent (pipelined) | $ranks | $transport | $wait | $pipelined us |"
  done
done
for ranks in 2 3; do
  sleep_chain=$(run "$shm MSSP_WAIT=sleep" "$ranks" --chain 3000 | field us_per_instance)
  echo "| empty instance, dependent chain, MSSP_WAIT=sleep | $ranks | shm | sleep only | $sleep_chain us |"
done

# Throughput: the same computation (calibrated once) with 1 and with 2 slaves.
iterations=$(run "$shm" 2 --count 10 --work-us 1000 | field work_iterations)
one=$(run "$shm" 2 --count 1000 --work-iterations "$iterations" | field seconds)
two_json=$(run "$shm" 3 --count 1000 --work-iterations "$iterations")
two=$(field seconds <<<"$two_json")
master_cpu=$(field master_cpu_fraction <<<"$two_json")
ratio=$(python3 -c "print(f'{$one / $two:.2f}')")
echo "| 1000 x 1 ms instances: 1 slave $one s, 2 slaves $two s (master CPU $master_cpu of wall) | 2 / 3 | shm | auto | speed-up $ratio |"

cached=$(run "$shm" 3 --count 400 --geometry 100000 | field bytes_sent_per_instance)
uncached=$(run "$shm MSSP_CACHE=off" 3 --count 400 --geometry 100000 | field bytes_sent_per_instance)
echo "| bytes sent per instance reading an 800 kB field: version cache on / off | 3 | shm | auto | $cached / $uncached |"
