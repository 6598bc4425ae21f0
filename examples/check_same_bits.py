#!/usr/bin/env python3
"""Runs a translated example (the combined program) with several slave counts and every
combination of the runtime settings given with --vary, and requires the same output, byte for
byte, from every run: how a loop is cut into instances (MSSP_INSTANCE_ITERATIONS) or where its
rows live (MSSP_RESIDENCE) must not change a single bit, reductions included.

usage: check_same_bits.py --mpiexec MPIEXEC --combined BIN --slaves 1,2,3
                          [--vary NAME=V1,V2,...]... [--ignore-prefix PREFIX]... [-- ARGS...]
A value 'unset' leaves the variable out of the environment (the runtime's default). Lines that
start with an --ignore-prefix (a program's own timing) are left out of the comparison.
"""
import argparse
import itertools
import os
import subprocess
import sys


def main():
    parser = argparse.ArgumentParser()
    for option in ("--mpiexec", "--combined", "--slaves"):
        parser.add_argument(option, required=True)
    parser.add_argument("--vary", action="append", default=[], metavar="NAME=V1,V2")
    parser.add_argument("--ignore-prefix", action="append", default=[], metavar="PREFIX")
    parser.add_argument("arguments", nargs="*")
    options = parser.parse_args()
    names, choices = [], []
    for vary in options.vary:
        name, _, values = vary.partition("=")
        names.append(name)
        choices.append(values.split(","))
    reference, reference_run = None, None
    for values in itertools.product(*choices):
        environment = dict(os.environ)
        for name, value in zip(names, values):
            environment.pop(name, None)
            if value != "unset":
                environment[name] = value
        for slaves in options.slaves.split(","):
            command = [options.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(int(slaves) + 1),
                       options.combined, *options.arguments]
            done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300,
                                  env=environment)
            run = ", ".join([f"{slaves} slaves"] + [f"{n}={v}" for n, v in zip(names, values)])
            if done.returncode != 0:
                sys.exit(f"FAIL: {run}: exited with {done.returncode}\n{done.stderr}")
            output = "".join(line for line in done.stdout.splitlines(keepends=True)
                             if not line.startswith(tuple(options.ignore_prefix)))
            if reference is None:
                reference, reference_run = output, run
            elif output != reference:
                sys.exit(f"FAIL: {run} printed\n{output}\nbut {reference_run} printed\n{reference}")
            print(f"ok: {run}")


if __name__ == "__main__":
    main()
