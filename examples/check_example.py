#!/usr/bin/env python3
"""Runs a translated example under mpirun (or SimGrid SMPI, sim/run-simulated on the modern
platform) with several slave counts and checks its output against the sequential build's:
the promise of the pragma language (docs/DESIGN.md, "The promise"):

- every line is identical, except
- lines 'reduced NAME HEX' (values computed from floating-point reductions, printed with %a):
  the same bits for every slave count, and within 1e-12 relative of the sequential value
  (--reduced-tolerance sets another bound), and
- lines that start with a prefix given by --ignore-prefix (repeatable), such as a program's
  own timing 'time_seconds: X': not compared at all.

With --expect-squashes, the runtime's statistics (MSSP_STATS) must show squashed instances
(in one run at least: timing decides how many): mispredictions went through the generated
code and were recovered.

usage: check_example.py --mpiexec MPIEXEC --launch mpmd|combined|simulated --slaves 1,2,4
                        --sequential BIN [--master BIN --slave BIN] --combined BIN
                        [--expect-squashes] [--ignore-prefix PREFIX]... [--reduced-tolerance R]
                        [-- ARGS...]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

RUN_SIMULATED = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "sim", "run-simulated")


def run(command, environment=None):
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300,
                          env=environment)
    if done.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited with {done.returncode}\n{done.stderr}\n{done.stdout}")
    return done.stdout.splitlines()


def split(lines, ignored=()):
    """Exact lines, and the reduced values by name (as written, %a); lines that start with an
    ignored prefix are dropped."""
    exact, reduced = [], {}
    for line in lines:
        if any(line.startswith(prefix) for prefix in ignored):
            continue
        words = line.split()
        if len(words) == 3 and words[0] == "reduced":
            reduced[words[1]] = words[2]
        else:
            exact.append(line)
    return exact, reduced


def main():
    parser = argparse.ArgumentParser()
    for option in ("--mpiexec", "--launch", "--slaves", "--sequential", "--combined"):
        parser.add_argument(option, required=True)
    parser.add_argument("--master")
    parser.add_argument("--slave")
    parser.add_argument("--expect-squashes", action="store_true")
    parser.add_argument("--ignore-prefix", action="append", default=[])
    parser.add_argument("--reduced-tolerance", type=float, default=1e-12)
    parser.add_argument("arguments", nargs="*")
    options = parser.parse_args()
    if options.launch == "mpmd" and not (options.master and options.slave):
        parser.error("--launch mpmd needs --master and --slave")
    expected_exact, expected_reduced = split(run([options.sequential] + options.arguments),
                                             options.ignore_prefix)
    mpirun = [options.mpiexec, "--allow-run-as-root", "--oversubscribe"]
    first_bits = None
    total_squashed = 0
    for slaves in [int(k) for k in options.slaves.split(",")]:
        environment = dict(os.environ)
        if options.launch == "mpmd":
            command = mpirun + ["-np", "1", options.master] + options.arguments + [":", "-np", str(slaves), options.slave]
        elif options.launch == "simulated":  # the combined program built by smpicxx, in SMPI_BUILD/bin
            environment["SMPI_BUILD"] = os.path.dirname(os.path.dirname(os.path.abspath(options.combined)))
            command = [RUN_SIMULATED, "-n", str(slaves), "-p", "modern", "--program",
                       os.path.basename(options.combined)] + options.arguments
        else:
            command = mpirun + ["-np", str(slaves + 1), options.combined] + options.arguments
        label = f"{options.launch} with {slaves} slaves"
        with tempfile.TemporaryDirectory() as folder:
            stats_file = os.path.join(folder, "stats.json")
            exact, reduced = split(run(command, dict(environment, MSSP_STATS=stats_file)), options.ignore_prefix)
            squashed = json.load(open(stats_file))["instances_squashed"] if options.expect_squashes else 0
        total_squashed += squashed
        if exact != expected_exact:
            sys.exit(f"FAIL: {label} printed\n" + "\n".join(exact) + "\nthe sequential program printed\n" +
                     "\n".join(expected_exact))
        if reduced.keys() != expected_reduced.keys():
            sys.exit(f"FAIL: {label} printed the reduced values {sorted(reduced)}, expected {sorted(expected_reduced)}")
        for name, bits in reduced.items():
            value, reference = float.fromhex(bits), float.fromhex(expected_reduced[name])
            if abs(value - reference) > options.reduced_tolerance * abs(reference):
                sys.exit(f"FAIL: {label}: {name} = {value!r}, the sequential program's is {reference!r}")
        if first_bits is None:
            first_bits = reduced
        elif reduced != first_bits:
            sys.exit(f"FAIL: {label}: reduced values {reduced} differ in their bits from {first_bits}")
        print(f"{label}: same output as the sequential program; reduced values {reduced or 'none'}" +
              (f"; {squashed} instances squashed" if options.expect_squashes else ""))
    if options.expect_squashes and total_squashed == 0:
        sys.exit("FAIL: no instance was squashed in any run, so no misprediction was recovered")


if __name__ == "__main__":
    main()
