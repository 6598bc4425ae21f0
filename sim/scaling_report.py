"""docs/SCALING.md from the scaling study's measurements (sim/scaling_study.py)."""
import math


def _by(rows, **keys):
    return sorted((r for r in rows if not r.get("sweep") and all(r[k] == v for k, v in keys.items())),
                  key=lambda r: r["slaves"])


def _master_busy(r):
    return 1.0 - r["master_idle_seconds"] / r["wall_seconds"] if r["wall_seconds"] > 0 else 0.0


def _scaling_table(out, rows, platform, chunk, sequential, link):
    on = _by(rows, platform=platform, chunk=chunk, speculation=True)
    off = {r["slaves"]: r for r in _by(rows, platform=platform, chunk=chunk, speculation=False)}
    if not on:
        return
    one = on[0]
    out.append("| nodes | time on (s) | time off (s) | speed-up on | speed-up off | rel. efficiency on |"
               " gain of speculation | master busy | master link busy | blocks issued | squashed |"
               " value mispredicted / predicted | branch mispredicted / predicted |")
    out.append("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in on:
        o = off.get(r["slaves"])
        efficiency = one["seconds"] / (r["slaves"] / one["slaves"] * r["seconds"])
        gain = f"{(o['seconds'] / r['seconds'] - 1) * 100:+.1f} %" if o else "-"
        link_busy = r["bytes_received"] / link / r["wall_seconds"]
        out.append(f"| {r['slaves']} | {r['seconds']:.3f} | {o['seconds']:.3f} | {sequential / r['seconds']:.2f} |"
                   f" {sequential / o['seconds']:.2f} | {efficiency:.2f} | {gain} | {_master_busy(r):.0%} |"
                   f" {link_busy:.0%} | {r['instances_issued']} | {r['instances_squashed']} |"
                   f" {r['value_mispredictions']} / {r['value_predictions']} |"
                   f" {r['branch_mispredictions']} / {r['branch_predictions']} |" if o else
                   f"| {r['slaves']} | {r['seconds']:.3f} | - | {sequential / r['seconds']:.2f} | - | {efficiency:.2f} |"
                   f" - | {_master_busy(r):.0%} | {link_busy:.0%} | {r['instances_issued']} | - | - | - |")


def _peak(rows, platform, chunk):
    on = _by(rows, platform=platform, chunk=chunk, speculation=True)
    return min(on, key=lambda r: r["seconds"]) if on else None


def write_report(path, lines, chunk, sequential, rows, validation, models, slowdown, link, chunks, predict, elapsed):
    out = ["# Scaling study: the cluster solver on simulated clusters (SimGrid SMPI)", "",
           "Written by `scripts/scaling-study` (sim/scaling_study.py); do not edit by hand. How the",
           "simulation works, the platforms and the calibration: sim/README.md.", "",
           f"Office scene, deferred unshot power, {lines} lines, chunk (`--lines-per-bundle`) {chunk} lines",
           f"unless stated. Nodes = slave nodes; the master has a node of its own. Sequential solver on this",
           f"machine: {sequential:.3f} s (best of 3); on a paper-cluster node that is"
           f" {sequential * slowdown['paper']:.3f} s (node speed 1/{slowdown['paper']:g} of this machine's core).",
           "Speed-up = sequential time / simulated time; relative efficiency = T(1) / (N T(N)), against",
           "the run with one slave. 'master busy' = the share of the master's run not spent waiting for",
           "a message; 'master link busy' = bytes the master received / its link's bandwidth / run time.",
           f"The whole study took {elapsed / 60:.1f} minutes on this machine.", ""]
    for platform, title in (("modern", "Modern cluster (many-core nodes, 100 Gb/s, 1 us)"),
                            ("paper", "The paper's cluster (Pentium IV 3 GHz, 1 Gb Ethernet)")):
        out += [f"## {title}", ""]
        _scaling_table(out, rows, platform, chunk, sequential * slowdown[platform], link[platform])
        peak = _peak(rows, platform, chunk)
        if peak:
            out += ["", f"Fastest at {peak['slaves']} nodes: {peak['seconds']:.3f} s, speed-up"
                    f" {sequential * slowdown[platform] / peak['seconds']:.2f}; master busy"
                    f" {_master_busy(peak):.0%} there."]
        out.append("")
    out += ["![running time](scaling-time.png)", "", "![speed-up](scaling-speedup.png)", "",
            "![relative efficiency](scaling-efficiency.png)", "", "## The chunk size", "",
            "Simulated seconds (speculation on) for each chunk size:", ""]
    sweep = [r for r in rows if r.get("sweep")]
    keys = sorted({(r["platform"], r["slaves"]) for r in sweep})
    out.append("| platform, nodes | " + " | ".join(str(c) for c in chunks) + " | best (simulated) | best (model) |")
    out.append("|---|" + "---:|" * (len(chunks) + 2))
    for platform, slaves in keys:
        chosen = {r["chunk"]: r for r in sweep if r["platform"] == platform and r["slaves"] == slaves}
        best = min(chosen.values(), key=lambda r: r["seconds"])
        model = models.get(platform)
        modelled = "-"
        if model:
            modelled = str(min(chunks, key=lambda c: predict(model, best, c)))
        out.append(f"| {platform}, {slaves} | " + " | ".join(
            f"{chosen[c]['seconds']:.3f}" if c in chosen else "-" for c in chunks) +
            f" | {best['chunk']} | {modelled} |")
    out += ["", "![chunk size](scaling-chunk.png)", "", "## Validation against real runs on this machine", "",
            "The workstation platform (sim/platforms/workstation.xml) against the combined program under",
            "Open MPI on this machine (scripts/multipath-cluster --combined, best of 3, the program's own",
            "wall time):", "", "| slaves | simulated (s) | real (s) | gap |", "|---:|---:|---:|---:|"]
    for slaves, simulated, real in validation:
        gap = f"{(simulated / real - 1) * 100:+.1f} %" if real else "no real build (build/bin/multipath_cluster)"
        out.append(f"| {slaves} | {simulated:.3f} | {real:.3f} | {gap} |" if real else
                   f"| {slaves} | {simulated:.3f} | - | {gap} |")
    out += ["", "## The analytic model", "",
            "T(N, c) = T_serial + max(W / min(N, K_pass) + K t_slave / N, K t_master), with K = the blocks",
            "issued (K_pass = ceil(lines / c) per pass, the same number of passes for every c), W the",
            "parallel work, t_slave a block's fixed cost on its slave, t_master the master's busy time per",
            "block (receiving the result and committing it). Fitted by least squares to each platform's",
            "runs (speculation on):", "",
            "| platform | T_serial (s) | W (s) | t_slave (ms) | t_master (ms) | rms relative error |",
            "|---|---:|---:|---:|---:|---:|"]
    for platform, model in models.items():
        if model:
            out.append(f"| {platform} | {model['serial']:.3f} | {model['work']:.3f} | {model['t_slave'] * 1e3:.3f} |"
                       f" {model['t_master'] * 1e3:.3f} | {model['rms_relative_error']:.1%} |")
    out += ["", "The model's bound: the master caps the speed-up at (T_serial + W) / (T_serial + K t_master);",
            "for N slaves the best chunk makes the slaves' side W / N equal to the master's K t_master,",
            "c* = lines x passes x t_master x N / W, as long as that leaves at least N blocks a pass.", ""]
    for platform, model in models.items():
        if model:
            example = next(r for r in rows if r["platform"] == platform)
            passes = example["instances_issued"] / max(1, math.ceil(example["lines"] / example["chunk"]))
            for n in (16, 64, 128):
                best = lines * passes * model["t_master"] * n / model["work"] if model["work"] > 0 else math.inf
                out.append(f"- {platform}, {n} nodes: c* = {best:.0f} lines ({math.ceil(lines / best) if best > 0 else 0}"
                           f" blocks a pass)")
    out.append("")
    with open(path, "w") as f:
        f.write("\n".join(out))
