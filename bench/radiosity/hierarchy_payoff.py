#!/usr/bin/env python3
"""Does the hierarchy pay? Hierarchical against flat multipath at equal error on the objects.

Error: on cells of CELL metres (5 cm) of each object (patches grouped by material, objects
being the materials given with --objects, cells by patch centroid), the area-weighted mean
luminance of each cell against the same cell of a reference; then the area-weighted RMS of the
relative errors over all cells of all objects. The reference is the mean of flat immediate
runs of many lines (seeds disjoint from the measured ones); its own noise, from their spread,
is printed. Every run gets the same first shot (--first-shot-lines, same seed), so its noise is
the same in all and stays out of the comparison of the multipath stages.

Time: CPU seconds of the multipath stages, from a second run of each point with a small first
shot (--timing-first-shot): its CPU time (getrusage of the child) minus that of a flat run with
one line (set-up, first shot, output), so the hierarchy's own set-up (planning, transmittances)
counts against it. The first shot of the error runs would dominate their CPU time and its
jitter under load. Runs are interleaved (every method at every line count, then the next seed).

The errors include a floor that no number of lines removes: the reference's own noise and the
first shot's (the same rays in both methods at a seed). Fitting flat's errors to
e^2 = a / lines + f^2 gives f; equal error is then compared both on the errors as measured and
on the errors with f^2 taken out (what the lines themselves leave).

Usage: bench/radiosity/hierarchy_payoff.py [--scene gallery] [--objects spot,teapot,plinth]
           [--flat-lines 1e5,3e5,1e6] [--hier-lines 3e4,1e5,3e5] [--hier-options "--hierarchy 2"]
           [--reference-cache FILE]   (the reference takes most of the time: about 8 x 10 s here)
The office: --scene office --objects wood,desk,chair,metal.
"""
import argparse
import math
import os
import pickle
import statistics
import sys
import tempfile
from importlib.machinery import SourceFileLoader

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
accuracy = SourceFileLoader("accuracy_study", os.path.join(TOP, "scripts", "accuracy-study")).load_module()


def reference_cells(args, binary, workdir, log):
    cache = args.reference_cache
    if cache and os.path.exists(cache):
        with open(cache, "rb") as f:
            ref = pickle.load(f)
        log(f"reference from {cache}: {ref['note']}")
        return ref["cells"]
    runs = []
    for k in range(args.reference_runs):
        patches, _, cpu = accuracy.run_solver(binary, args.scene, args.reference_lines, 1000 + k,
                                     ["--tolerance", "1e-6", *args.common], workdir)
        runs.append(accuracy.cell_means(patches, args.objects, args.cell))
        log(f"reference run {k + 1}/{args.reference_runs}: {cpu:.1f} s CPU")
    cells = {key: (runs[0][key][0], statistics.fmean(r[key][1] for r in runs)) for key in runs[0]}
    # The mean's own relative error per cell, area-weighted RMS.
    num = sum(a * (statistics.stdev(r[key][1] for r in runs) / math.sqrt(len(runs)) / m) ** 2
              for key, (a, m) in cells.items() if m > 0)
    den = sum(a for a, m in cells.values() if m > 0)
    note = (f"mean of {len(runs)} flat runs of {args.reference_lines:.0e} lines, {len(cells)} cells, "
            f"own relative noise {math.sqrt(num / den):.2e}")
    log(f"reference: {note}")
    if cache:
        with open(cache, "wb") as f:
            pickle.dump({"cells": cells, "note": note}, f)
    return cells


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(TOP, "build"))
    parser.add_argument("--scene", default="gallery")
    parser.add_argument("--objects", default="spot,teapot,plinth", help="materials of the objects, comma-separated")
    parser.add_argument("--cell", type=float, default=0.05)
    parser.add_argument("--flat-lines", default="1e5,3e5,1e6")
    parser.add_argument("--hier-lines", default="3e4,1e5,3e5")
    parser.add_argument("--hier-options", default="",
                        help="options of the hierarchical runs (--hierarchy auto unless they give --hierarchy)")
    parser.add_argument("--common", default="--first-shot-lines 2e6", help="options of every run")
    parser.add_argument("--timing-first-shot", default="1e5", help="first-shot rays of the timing runs")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--reference-lines", type=float, default=1e7)
    parser.add_argument("--reference-runs", type=int, default=3)
    parser.add_argument("--reference-cache", default="", help="pickle the reference here, or read it if there")
    args = parser.parse_args()
    args.objects = set(args.objects.split(","))
    args.common = args.common.split()
    binary = os.path.join(args.build, "bin", "multipath")

    def log(text):
        print(text, flush=True)

    log(f"{args.scene}, load {os.getloadavg()[0]:.1f}: objects {sorted(args.objects)}, cells of {args.cell} m")
    with tempfile.TemporaryDirectory() as workdir:
        reference = reference_cells(args, binary, workdir, log)
        methods = {"flat": (["--hierarchy", "off"], [float(x) for x in args.flat_lines.split(",")]),
                   "hierarchical": ((["--hierarchy", "auto"] if "--hierarchy" not in args.hier_options else []) +
                                    args.hier_options.split(),
                                    [float(x) for x in args.hier_lines.split(",")])}
        results = {(m, n): [] for m, (_, counts) in methods.items() for n in counts}
        baseline = []
        timing = ["--first-shot-lines", args.timing_first_shot]
        for seed in range(1, args.seeds + 1):
            _, _, cpu = accuracy.run_solver(binary, args.scene, 1, seed, methods["flat"][0] + timing, workdir)
            baseline.append(cpu)
            for method, (options, counts) in methods.items():
                for n in counts:
                    patches, summary, _ = accuracy.run_solver(binary, args.scene, n, seed, options + args.common, workdir)
                    error = accuracy.cell_error(accuracy.cell_means(patches, args.objects, args.cell), reference)
                    _, _, cpu = accuracy.run_solver(binary, args.scene, n, seed, options + timing, workdir)
                    results[(method, n)].append((error, cpu))
                    if seed == 1 and n == counts[0]:
                        log(f"{method}: {summary['hierarchy']['reason']}")
                    log(f"seed {seed} {method} {n:.0e} lines: error {error:.3e}, {cpu:.2f} s CPU "
                        f"({summary['iterations']} iterations, load {os.getloadavg()[0]:.1f})")
        curves = {m: [] for m in methods}
        base = statistics.median(baseline)
        for (method, n), rows in results.items():
            error = math.sqrt(statistics.fmean(e * e for e, _ in rows))
            cpu = statistics.median(c for _, c in rows) - base
            curves[method].append((n, cpu, error))
            log(f"{method} {n:.0e} lines: RMS error {error:.3e}, multipath CPU {cpu:.2f} s (median of {len(rows)}, "
                f"minus {base:.2f} s of a flat 1-line run)")
        floor2 = accuracy.error_floor_squared(curves["flat"])
        log(f"error floor (flat's errors fitted to a / lines + f^2): f = {math.sqrt(floor2):.3e}")
        for label, take in (("as measured", 0.0), ("floor taken out", floor2)):
            excess = {m: [(n, t, math.sqrt(max(e * e - take, 1e-12))) for n, t, e in c] for m, c in curves.items()}
            for _, t, target in sorted(excess["flat"])[1:]:
                flat_time, _ = accuracy.time_to_reach(excess["flat"], target)
                hier_time, extrapolated = accuracy.time_to_reach(excess["hierarchical"], target)
                log(f"{label}: at flat's error {target:.3e}: flat {flat_time:.2f} s, hierarchical {hier_time:.2f} s"
                    f"{' (extrapolated)' if extrapolated else ''}: hierarchical {flat_time / hier_time:.2f} times as fast")


if __name__ == "__main__":
    sys.exit(main())
