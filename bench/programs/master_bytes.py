#!/usr/bin/env python3
"""What an iterative program moves through the master per step does not grow with its grid:
only scalars and instance headers go through it, while the halos (the rows a stencil reads
across a slave's share) go from slave to slave, and swapped buffers are renamed where they are.
Runs the translated program (arguments: grid side, then steps or iterations) at two grid sizes
and two step counts with 2 slaves under MSSP_STATS and compares per-step figures (the difference
between the two counts, so the one-time start and end, which move whole vectors, cancel out).
    master_bytes.py MPIEXEC COMBINED [--sizes SMALL LARGE] [--steps FEW MANY]"""
import argparse
import json
import os
import subprocess
import tempfile

parser = argparse.ArgumentParser()
parser.add_argument("mpiexec")
parser.add_argument("combined")
parser.add_argument("--sizes", type=int, nargs=2, default=[100, 400], help="grid sides (default: 16 times the cells)")
parser.add_argument("--steps", type=int, nargs=2, default=[10, 30])
args = parser.parse_args()
(SMALL, LARGE), (FEW, MANY) = args.sizes, args.steps


def stats(n, steps):
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "stats.json")
        env = dict(os.environ, MSSP_STATS=path)
        subprocess.run([args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", "3", args.combined, str(n),
                        str(steps)], env=env, check=True, stdout=subprocess.DEVNULL)
        return json.load(open(path))


def per_step(n):
    few, many = stats(n, FEW), stats(n, MANY)
    return {k: (many[k] - few[k]) / (MANY - FEW) for k in ("bytes_sent", "bytes_received", "rows_between_slaves")}


small, large = per_step(SMALL), per_step(LARGE)
print(f"per step, {SMALL}x{SMALL}: {small}")
print(f"per step, {LARGE}x{LARGE}: {large}")
through_master = lambda s: s["bytes_sent"] + s["bytes_received"]
# The cells grow (LARGE/SMALL)^2 times; a halo through the master would add 2 rows of 8-byte
# doubles per share boundary and loop (6.4 KB a loop at 400), a swapped grid all of it, well
# beyond the factor allowed here.
assert through_master(large) < 3 * through_master(small) + 2048, "bytes through the master grow with the grid"
assert large["rows_between_slaves"] > 0, "no halo went from slave to slave"
print("ok")
