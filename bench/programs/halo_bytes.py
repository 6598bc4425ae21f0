#!/usr/bin/env python3
"""What conjugate gradients moves through the master per iteration does not grow with the grid:
only scalars and instance headers go through it, while the halos (the rows a stencil reads
across a slave's share) go from slave to slave. Runs the translated CG at two grid sizes and
two iteration counts with 2 slaves under MSSP_STATS and compares per-iteration figures (the
difference between the two counts, so the one-time start and end, which move whole vectors,
cancel out).
    halo_bytes.py MPIEXEC CG_COMBINED"""
import json
import os
import subprocess
import sys
import tempfile

mpiexec, combined = sys.argv[1], sys.argv[2]
SMALL, LARGE = 100, 400           # grid sides: 16 times the cells
FEW, MANY = 10, 30                # iterations


def stats(n, iterations):
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "stats.json")
        env = dict(os.environ, MSSP_STATS=path)
        subprocess.run([mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", "3", combined, str(n), str(iterations)],
                       env=env, check=True, stdout=subprocess.DEVNULL)
        return json.load(open(path))


def per_iteration(n):
    few, many = stats(n, FEW), stats(n, MANY)
    return {k: (many[k] - few[k]) / (MANY - FEW) for k in ("bytes_sent", "bytes_received", "rows_between_slaves")}


small, large = per_iteration(SMALL), per_iteration(LARGE)
print(f"per iteration, {SMALL}x{SMALL}: {small}")
print(f"per iteration, {LARGE}x{LARGE}: {large}")
through_master = lambda s: s["bytes_sent"] + s["bytes_received"]
# 16 times the cells; a halo through the master would add 2 rows of 8-byte doubles per share
# boundary and loop (6.4 KB a loop at 400), well beyond the factor allowed here.
assert through_master(large) < 3 * through_master(small) + 2048, "bytes through the master grow with the grid"
assert large["rows_between_slaves"] > 0, "no halo went from slave to slave"
print("ok")
