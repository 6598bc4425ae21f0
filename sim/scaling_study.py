#!/usr/bin/env python3
"""The scaling study of the cluster solver on simulated clusters (SimGrid SMPI).

Runs the office scene on 1, 2, 4, ..., 128 simulated slave nodes of the modern and the
paper's cluster, with and without speculation, conjugate gradients (bench/programs/cg.cpp) on
the modern one, varies the chunk size (--lines-per-bundle),
validates the simulation against real runs on this machine at 1 and 2 slaves, fits the
analytic model of sim/README.md and writes docs/SCALING.md with its plots
(docs/scaling-*.png, drawn by gnuplot).

The node series solves a problem sized for the biggest cluster (--lines 3.2e7 in chunks of
262144: 123 chunks a pass, about one per slave at 128 nodes); the chunk sweep and the
validation against real runs use a smaller one (--sweep-lines 4e6), so the study stays
under half an hour.

Usage: sim/scaling_study.py [--quick] [--lines N] [--chunk LINES] [--sweep-lines N] [--out-md FILE]
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

from scaling_report import write_report

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RUN_SIMULATED = os.path.join(TOP, "sim", "run-simulated")
BUILD = os.environ.get("BUILD", os.path.join(TOP, "build"))
SMPI_BUILD = os.environ.get("SMPI_BUILD", os.path.join(TOP, "build-smpi"))
# A platform's node speed against smpi/host-speed (1Gf): how much slower than this machine.
SLOWDOWN = {"modern": 1.0, "paper": 4.0, "workstation": 1.0}
LINK_BYTES_PER_SECOND = {"modern": 12.5e9, "paper": 125e6}
SIMULATED_TIME = re.compile(r"Simulated time: ([0-9.eE+-]+) seconds")
SOLVER_OPTIONS = ["--scene", "office", "--unshot", "deferred"]
# Conjugate gradients sized for a cluster: N x N points, a fixed number of iterations.
CG_SIZE = [1024, 100]
RUN_TIMEOUT_SECONDS = 600


def fail(message):
    print(f"scaling-study: error: {message}", file=sys.stderr)
    sys.exit(1)


def _simulated_run(platform, slaves, program_arguments, env_settings):
    """One run of sim/run-simulated: its simulated seconds, the runtime's statistics, the real
    seconds it took here."""
    with tempfile.TemporaryDirectory() as work:
        stats_path = os.path.join(work, "stats.json")
        env = dict(os.environ, MSSP_STATS=stats_path, SMPI_BUILD=SMPI_BUILD, **env_settings)
        command = [RUN_SIMULATED, "-n", str(slaves), "-p", platform] + program_arguments
        started = time.monotonic()
        try:
            done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=RUN_TIMEOUT_SECONDS)
        except subprocess.TimeoutExpired:
            fail(f"{' '.join(command)} did not finish within {RUN_TIMEOUT_SECONDS} s")
        real = time.monotonic() - started
        found = SIMULATED_TIME.search(done.stderr)
        if done.returncode != 0 or not found or not os.path.exists(stats_path):
            tail = done.stderr.strip().splitlines()[-3:]
            fail(f"{' '.join(command)} failed (exit {done.returncode}): {' | '.join(tail)}")
        with open(stats_path) as f:
            stats = json.load(f)
    row = {"platform": platform, "slaves": slaves, "seconds": float(found.group(1)), "real_seconds": real}
    row.update({k: stats[k] for k in ("instances_issued", "instances_committed", "instances_squashed",
                                      "value_predictions", "value_mispredictions", "branch_predictions",
                                      "branch_mispredictions", "bytes_sent", "bytes_received",
                                      "master_idle_seconds", "wall_seconds")})
    return row


def simulate(platform, slaves, lines, chunk, speculation=True, merges=None):
    """The office scene on a simulated cluster. merges: None for the runtime's choice, or
    "master"/"slaves" (MSSP_MERGES)."""
    settings = {}
    if not speculation:
        settings["MSSP_SPECULATION"] = "off"
    if merges:
        settings["MSSP_MERGES"] = merges
    row = _simulated_run(platform, slaves, SOLVER_OPTIONS + ["--lines", str(lines), "--lines-per-bundle", str(chunk)],
                         settings)
    row.update({"lines": lines, "chunk": chunk, "speculation": speculation})
    if merges:
        row["merges"] = merges
    print(f"  {platform:9s} {slaves:4d} slaves chunk {chunk:7d} speculation {'on ' if speculation else 'off'}"
          f" {row['seconds']:8.3f} s simulated ({row['real_seconds']:5.1f} s real)", flush=True)
    return row


def simulate_cg(platform, slaves, size):
    """Conjugate gradients (bench/programs/cg.cpp, as msspc translated it) on a simulated cluster."""
    row = _simulated_run(platform, slaves, ["--program", "cg_smpi"] + [str(v) for v in size], {})
    print(f"  cg {platform:9s} {slaves:4d} slaves {row['seconds']:8.3f} s simulated"
          f" ({row['real_seconds']:5.1f} s real)", flush=True)
    return row


def cg_sequential_seconds(size):
    """The sequential CG's whole run on this machine (best of three), as the simulated time is
    the whole run of the cluster program."""
    program = os.path.join(BUILD, "bin", "cg_sequential")
    if not os.access(program, os.X_OK):
        fail(f"{program} is missing: build the project first (BUILD names the build folder)")
    best = math.inf
    for _ in range(3):
        started = time.monotonic()
        subprocess.run([program] + [str(v) for v in size], check=True, capture_output=True)
        best = min(best, time.monotonic() - started)
    return best


def sequential_seconds(lines, chunk):
    """The sequential solver's wall time on this machine (the best of three runs)."""
    program = os.path.join(BUILD, "bin", "multipath")
    if not os.access(program, os.X_OK):
        fail(f"{program} is missing: build the project first (BUILD names the build folder)")
    best = math.inf
    with tempfile.TemporaryDirectory() as work:
        summary = os.path.join(work, "run.json")
        for _ in range(3):
            subprocess.run([program] + SOLVER_OPTIONS + ["--lines", str(lines), "--lines-per-bundle", str(chunk),
                                                         "--out-json", summary],
                           check=True, capture_output=True)
            with open(summary) as f:
                best = min(best, json.load(f)["wall_seconds"])
    return best


def real_cluster_seconds(slaves, lines, chunk):
    """The combined cluster program under Open MPI on this machine (shared memory, as
    scripts/multipath-cluster runs it): the program's own wall time, best of three."""
    program = os.path.join(BUILD, "bin", "multipath_cluster")
    if not os.access(program, os.X_OK):
        return None
    mpirun = ["mpirun", "--oversubscribe"] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    env = dict(os.environ, OMPI_MCA_btl="self,vader,tcp", OMPI_MCA_btl_vader_single_copy_mechanism="none")
    best = math.inf
    with tempfile.TemporaryDirectory() as work:
        summary = os.path.join(work, "run.json")
        for _ in range(3):
            subprocess.run(mpirun + ["-np", str(slaves + 1), program] + SOLVER_OPTIONS +
                           ["--lines", str(lines), "--lines-per-bundle", str(chunk), "--out-json", summary],
                           check=True, capture_output=True, env=env, timeout=RUN_TIMEOUT_SECONDS)
            with open(summary) as f:
                best = min(best, json.load(f)["wall_seconds"])
    return best


def passes_of(row):
    """Passes over the lines (first shot, casting, the iterations): blocks issued per pass."""
    return row["instances_issued"] / max(1, math.ceil(row["lines"] / row["chunk"]))


def fit_model(rows, platform):
    """The analytic model of sim/README.md fitted to one platform's runs (speculation on):
        T(N, c) = T_serial + W / min(N, K_pass) + K t_block + P N t_slave
    W the parallel work (the one-slave run, in proportion to the lines), K the blocks issued
    (K_pass = ceil(lines / c) of them a pass, P passes), the master's cost t_block per block
    (sending it, receiving and committing its result) and t_slave per slave and pass (the
    fields every slave reads, sent to each): least squares over every run. The master's side
    adds to the slaves' side: each pass starts only once its inputs have reached the slaves."""
    chosen = [r for r in rows if r["platform"] == platform and r["speculation"] and not r.get("merges")]
    one = [r for r in chosen if r["slaves"] == 1]
    if not one:
        return None
    base = min(one, key=lambda r: r["seconds"])
    serial = base["seconds"] - base["wall_seconds"]  # scene setup and output, outside the runtime
    model = {"serial": serial, "work": base["wall_seconds"], "lines": base["lines"], "passes": passes_of(base),
             "t_block": 0.0, "t_slave": 0.0}
    fitted = [r for r in chosen if r["slaves"] > 1]
    xs = [r["instances_issued"] for r in fitted]
    ys = [passes_of(r) * r["slaves"] for r in fitted]
    ts = [r["seconds"] - predict(model, r) for r in fitted]  # what the slaves' side leaves
    sxx = sum(x * x for x in xs); syy = sum(y * y for y in ys); sxy = sum(x * y for x, y in zip(xs, ys))
    det = sxx * syy - sxy * sxy
    if len(fitted) < 2 or abs(det) < 1e-12:
        return None
    sxt = sum(x * t for x, t in zip(xs, ts)); syt = sum(y * t for y, t in zip(ys, ts))
    model["t_block"] = (sxt * syy - syt * sxy) / det
    model["t_slave"] = (sxx * syt - sxy * sxt) / det
    # A cost cannot be negative: where the fit says so, the other term explains the runs alone.
    if model["t_block"] < 0:
        model["t_block"], model["t_slave"] = 0.0, max(0.0, syt / syy)
    elif model["t_slave"] < 0:
        model["t_block"], model["t_slave"] = max(0.0, sxt / sxx), 0.0
    model["rms_relative_error"] = math.sqrt(
        sum(((predict(model, r) - r["seconds"]) / r["seconds"]) ** 2 for r in fitted) / len(fitted))
    return model


def predict(model, row, chunk=None):
    """The model's running time for the row's slaves and lines, at the row's or another chunk."""
    per_pass = math.ceil(row["lines"] / (chunk or row["chunk"]))
    slave_side = model["work"] * row["lines"] / model["lines"] / min(row["slaves"], per_pass)  # work ~ lines
    master_side = per_pass * model["passes"] * model["t_block"] + model["passes"] * row["slaves"] * model["t_slave"]
    return model["serial"] + slave_side + master_side


def gnuplot(script):
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def write_data(path, header, lines):
    with open(path, "w") as f:
        f.write("# " + " ".join(header) + "\n")
        for line in lines:
            f.write(" ".join(str(v) for v in line) + "\n")


def plots(rows, sequential, chunk, docs, work):
    """Figs. 11, 12 and 13 of the paper: time, speed-up and relative efficiency against nodes."""
    series = []
    for platform in ("modern", "paper"):
        for speculation in (True, False):
            chosen = sorted((r for r in rows if r["platform"] == platform and r["chunk"] == chunk
                             and r["speculation"] == speculation and not r.get("sweep") and not r.get("merges")),
                            key=lambda r: r["slaves"])
            if not chosen:
                continue
            one = chosen[0]["seconds"]
            seq = sequential * SLOWDOWN[platform]
            path = os.path.join(work, f"{platform}-{'on' if speculation else 'off'}.dat")
            write_data(path, ["nodes", "seconds", "speedup", "efficiency"],
                       [(r["slaves"], r["seconds"], seq / r["seconds"],
                         one / (r["slaves"] / chosen[0]["slaves"] * r["seconds"])) for r in chosen])
            series.append((platform, speculation, path, seq))
    common = ("set terminal pngcairo size 900,600 font ',11'\nset logscale x 2\nset key top left\n"
              "set grid\nset xlabel 'slave nodes'\n")
    lines = ", ".join(f"'{p}' using 1:2 with linespoints title '{pl}, speculation {'on' if s else 'off'}'"
                      for pl, s, p, _ in series)
    seq_lines = ", ".join(f"{q} with lines dashtype 2 title 'sequential, {pl} node'"
                          for pl, s, p, q in series if s)
    gnuplot(common + f"set output '{docs}/scaling-time.png'\nset logscale y\nset ylabel 'running time (simulated s)'\n"
            f"set title 'Office scene: running time (chunk {chunk} lines)'\nplot {lines}, {seq_lines}\n")
    lines = ", ".join(f"'{p}' using 1:3 with linespoints title '{pl}, speculation {'on' if s else 'off'}'"
                      for pl, s, p, _ in series)
    gnuplot(common + f"set output '{docs}/scaling-speedup.png'\nset logscale y 2\nset ylabel 'speed-up over the sequential solver'\n"
            f"set title 'Office scene: speed-up (chunk {chunk} lines)'\nplot {lines}, x with lines dashtype 3 title 'linear'\n")
    lines = ", ".join(f"'{p}' using 1:4 with linespoints title '{pl}, speculation {'on' if s else 'off'}'"
                      for pl, s, p, _ in series)
    gnuplot(common + f"set output '{docs}/scaling-efficiency.png'\nset yrange [0:1.1]\n"
            f"set ylabel 'relative efficiency T(1) / (N T(N))'\n"
            f"set title 'Office scene: relative efficiency (chunk {chunk} lines)'\nplot {lines}, 0.8 with lines dashtype 2 title '0.8'\n")


def chunk_plot(rows, chunks, docs, work):
    series = []
    for platform in ("modern", "paper"):
        for slaves in sorted({r["slaves"] for r in rows if r.get("sweep") and r["platform"] == platform}):
            chosen = sorted((r for r in rows if r.get("sweep") and r["platform"] == platform and r["slaves"] == slaves),
                            key=lambda r: r["chunk"])
            path = os.path.join(work, f"chunk-{platform}-{slaves}.dat")
            write_data(path, ["chunk", "seconds"], [(r["chunk"], r["seconds"]) for r in chosen])
            series.append((platform, slaves, path))
    lines = ", ".join(f"'{p}' using 1:2 with linespoints title '{pl}, {n} slaves'" for pl, n, p in series)
    gnuplot("set terminal pngcairo size 900,600 font ',11'\nset logscale xy\nset grid\nset key top right\n"
            f"set output '{docs}/scaling-chunk.png'\nset xlabel 'chunk (lines per bundle)'\n"
            "set ylabel 'running time (simulated s)'\nset title 'Office scene: the chunk size'\n"
            f"plot {lines}\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="1, 4 and 16 nodes, one chunk sweep point")
    parser.add_argument("--lines", type=float, default=3.2e7, help="lines of the node series")
    parser.add_argument("--chunk", type=int, default=262144, help="chunk of the node series")
    parser.add_argument("--sweep-lines", type=float, default=4e6,
                        help="lines of the chunk sweep and of the validation against real runs")
    parser.add_argument("--out-md", default=os.path.join(TOP, "docs", "SCALING.md"))
    parser.add_argument("--out-json", default=os.path.join(TOP, "sim", "scaling-results.json"))
    parser.add_argument("--report-only", action="store_true",
                        help="no runs: rewrite the report and plots from --out-json")
    options = parser.parse_args()
    if options.report_only:
        report(options, **load_results(options.out_json))
        return
    lines = int(options.lines)
    sweep_lines = int(options.sweep_lines)
    started = time.monotonic()
    nodes = [1, 4, 16] if options.quick else [1, 2, 4, 8, 16, 32, 64, 128]
    sweep_nodes = [16] if options.quick else [4, 16, 64]
    chunks = [16384, 65536, 262144] if options.quick else [16384, 32768, 65536, 131072, 262144]

    print(f"sequential solver, {lines} lines", flush=True)
    sequential = sequential_seconds(lines, options.chunk)
    rows = []
    print("node counts", flush=True)
    for platform in ("modern", "paper"):
        for speculation in (True, False):
            for n in nodes:
                rows.append(simulate(platform, n, lines, options.chunk, speculation))
    print(f"conjugate gradients {CG_SIZE[0]} x {CG_SIZE[0]}, {CG_SIZE[1]} iterations", flush=True)
    cg = {"size": CG_SIZE, "sequential": cg_sequential_seconds(CG_SIZE),
          "rows": [simulate_cg("modern", n, CG_SIZE) for n in nodes]}
    print("partial sums merged on the master instead of the slaves", flush=True)
    for platform in ("modern", "paper"):
        for n in [n for n in nodes if n >= 16]:
            rows.append(simulate(platform, n, lines, options.chunk, merges="master"))
    print("chunk sizes", flush=True)
    for platform in ("modern", "paper"):
        for n in sweep_nodes:
            for c in chunks:
                same = [r for r in rows if r["platform"] == platform and r["slaves"] == n and r["chunk"] == c
                        and r["lines"] == sweep_lines and r["speculation"]]
                row = dict(same[0]) if same else simulate(platform, n, sweep_lines, c)
                row["sweep"] = True
                rows.append(row)
    print("validation against real runs on this machine", flush=True)
    validation = []
    for n in (1, 2):
        simulated = simulate("workstation", n, sweep_lines, 65536)
        validation.append((n, simulated["seconds"], real_cluster_seconds(n, sweep_lines, 65536)))
    elapsed = time.monotonic() - started
    results = {"lines": lines, "chunk": options.chunk, "sweep_lines": sweep_lines, "sequential": sequential, "rows": rows,
               "validation": validation, "chunks": chunks, "elapsed": elapsed, "cg": cg}
    with open(options.out_json, "w") as f:
        json.dump(results, f, indent=1)
    report(options, **results)


def load_results(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")


def report(options, lines, chunk, sequential, rows, validation, chunks, elapsed, sweep_lines=None, models=None, cg=None):
    models = {p: fit_model(rows, p) for p in ("modern", "paper")}  # refitted: the model may change
    docs = os.path.dirname(os.path.abspath(options.out_md))
    os.makedirs(docs, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        plots(rows, sequential, chunk, docs, work)
        chunk_plot(rows, chunks, docs, work)
    write_report(options.out_md, lines, chunk, sweep_lines or lines, sequential, rows, validation, models, SLOWDOWN,
                 LINK_BYTES_PER_SECOND, chunks, predict, passes_of, elapsed, cg)
    print(f"wrote {options.out_md} and its plots (study: {elapsed:.0f} s)")


if __name__ == "__main__":
    main()
