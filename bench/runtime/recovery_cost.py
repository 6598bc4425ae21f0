#!/usr/bin/env python3
"""What a lost slave costs (runtime/src/master/recovery.h): a program at 1 master + K slaves,
undisturbed and with one slave killed at a fraction of the undisturbed run's time, in
interleaved pairs, under mpirun's recovery settings. Prints the median wall times of the jobs,
their ratio, and MSSP_STATS' recovery_seconds (from the call's start to the start of the run
that finished: the work thrown away, finding the loss and the reset) of the killed runs.

usage: recovery_cost.py --bin BUILD/bin [--slaves K] [--pairs N] [--at 0.5] PROGRAM [ARGS...]
  e.g. recovery_cost.py --bin build/bin cg 300
       recovery_cost.py --bin build/bin multipath --scene office --lines 1e6 --hierarchy auto
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

RECOVERY = {"OMPI_MCA_orte_enable_recovery": "1", "OMPI_MCA_orte_abort_on_non_zero_status": "0",
            "OMPI_MCA_btl": "self,vader,tcp", "OMPI_MCA_btl_vader_single_copy_mechanism": "none"}


def slave_pids(job, slave):
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                if os.path.basename(os.readlink(f"/proc/{entry}/exe")) == slave:
                    found.append(int(entry))
            except OSError:
                pass
    return found


def run(options, stats, kill_at=None):
    """Wall seconds of one job, and its statistics."""
    master = os.path.join(options.bin, f"{options.program}_master")
    slave = os.path.join(options.bin, f"{options.program}_slave")
    command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "1", master, *options.arguments,
               ":", "-np", str(options.slaves), slave]
    environment = dict(os.environ, MSSP_STATS=stats, **RECOVERY)
    started = time.monotonic()
    job = subprocess.Popen(command, env=environment, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if kill_at is not None:
        time.sleep(kill_at)
        victims = slave_pids(job, os.path.basename(slave))
        if victims:
            os.kill(victims[0], 9)
    if job.wait(timeout=600) != 0:
        raise SystemExit(f"{' '.join(command)} exited {job.returncode}")
    seconds = time.monotonic() - started
    with open(stats) as f:
        return seconds, json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bin", required=True)
    parser.add_argument("--slaves", type=int, default=2)
    parser.add_argument("--pairs", type=int, default=5)
    parser.add_argument("--at", type=float, default=0.5, help="the kill, as a fraction of the undisturbed time")
    parser.add_argument("program")
    parser.add_argument("arguments", nargs=argparse.REMAINDER)
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        stats = os.path.join(work, "stats.json")
        reference, _ = run(options, stats)
        undisturbed, killed, recovery, recoveries = [], [], [], 0
        for _ in range(options.pairs):
            seconds, _ = run(options, stats)
            undisturbed.append(seconds)
            seconds, figures = run(options, stats, kill_at=options.at * reference)
            killed.append(seconds)
            recovery.append(figures["recovery_seconds"])
            recoveries += figures["recoveries"]
    u, k = statistics.median(undisturbed), statistics.median(killed)
    print(f"{options.program} {' '.join(options.arguments)}, 1 + {options.slaves} slaves, a slave killed at "
          f"{options.at:.0%} of the undisturbed job ({options.at * reference:.2f} s), {options.pairs} pairs:")
    print(f"  undisturbed job {u:.2f} s (median), killed job {k:.2f} s, ratio {k / u:.2f}; "
          f"recovery_seconds {statistics.median(recovery):.2f} (median), {recoveries} recoveries in {options.pairs} runs")


if __name__ == "__main__":
    main()
