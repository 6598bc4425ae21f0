#!/usr/bin/env python3
"""Runs a translated example (the combined program) with several slave counts and several
instance sizings (MSSP_INSTANCE_ITERATIONS, unset = sized by measured cost) and requires the
same output, byte for byte, from every run: how a parallel_for without chunk() is cut must
not change a single bit, reductions included.

usage: check_same_bits.py --mpiexec MPIEXEC --combined BIN --slaves 1,2,3
                          --iterations auto,1,7,100000 [-- ARGS...]
"""
import argparse
import os
import subprocess
import sys


def main():
    parser = argparse.ArgumentParser()
    for option in ("--mpiexec", "--combined", "--slaves", "--iterations"):
        parser.add_argument(option, required=True)
    parser.add_argument("arguments", nargs="*")
    options = parser.parse_args()
    reference, reference_run = None, None
    for sizing in options.iterations.split(","):
        environment = dict(os.environ)
        environment.pop("MSSP_INSTANCE_ITERATIONS", None)
        if sizing != "auto":
            environment["MSSP_INSTANCE_ITERATIONS"] = sizing
        for slaves in options.slaves.split(","):
            command = [options.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(int(slaves) + 1), options.combined,
                       *options.arguments]
            done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300,
                                  env=environment)
            run = f"{slaves} slaves, MSSP_INSTANCE_ITERATIONS={sizing}"
            if done.returncode != 0:
                sys.exit(f"FAIL: {run}: exited with {done.returncode}\n{done.stderr}")
            if reference is None:
                reference, reference_run = done.stdout, run
            elif done.stdout != reference:
                sys.exit(f"FAIL: {run} printed\n{done.stdout}\nbut {reference_run} printed\n{reference}")
            print(f"ok: {run}")


if __name__ == "__main__":
    main()
