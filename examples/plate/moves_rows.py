#!/usr/bin/env python3
"""The plate's grid is written flat (t[i * n + j]) and msspc partitions it by rows: a slave keeps
the rows it computes and receives only the rows next to its own. Checked with MSSP_STATS: for 2
and 4 slaves, what moves per sweep (the bytes the master sends and receives, and the halo rows
slaves send each other: rows_between_slaves elements of 8 bytes, the plate's doubles) stays
under a quarter of one grid, where reading the grid whole would move all of it to a slave
every sweep.

usage: moves_rows.py MPIEXEC PLATE N MAX_SWEEPS
"""
import json
import os
import subprocess
import sys
import tempfile

mpiexec, plate, n, max_sweeps = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
grid_bytes = n * n * 8
for slaves in (2, 4):
    with tempfile.TemporaryDirectory() as folder:
        stats_path = os.path.join(folder, "stats.json")
        done = subprocess.run([mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(slaves + 1), plate,
                               str(n), max_sweeps], stdout=subprocess.PIPE, text=True, timeout=300,
                              env=dict(os.environ, MSSP_STATS=stats_path))
        if done.returncode != 0:
            sys.exit(f"FAIL: plate exited with {done.returncode}")
        sweeps = int(next(line.split()[1] for line in done.stdout.splitlines() if line.startswith("sweeps ")))
        stats = json.load(open(stats_path))
    per_sweep = (stats["bytes_sent"] + stats["bytes_received"] + 8 * stats["rows_between_slaves"]) / sweeps
    print(f"{slaves} slaves: {per_sweep:.0f} bytes per sweep, one grid is {grid_bytes}")
    if per_sweep >= grid_bytes / 4:
        sys.exit(f"FAIL: {slaves} slaves moved {per_sweep:.0f} bytes per sweep, a quarter grid or more")
