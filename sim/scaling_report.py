"""docs/SCALING.md from the scaling study's measurements (sim/scaling_study.py)."""
import datetime
import math
import os
import platform as host_platform


def _machine():
    model = host_platform.processor() or "unknown processor"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{model}, {os.cpu_count()} cores"


def _by(rows, **keys):
    return sorted((r for r in rows if not r.get("sweep") and not r.get("merges") and all(r[k] == v for k, v in keys.items())),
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
               " gain of speculation | master busy | master link in / out | blocks issued | squashed |"
               " value mispredicted / predicted | branch mispredicted / predicted |")
    out.append("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in on:
        o = off.get(r["slaves"])
        efficiency = one["seconds"] / (r["slaves"] / one["slaves"] * r["seconds"])
        gain = f"{(o['seconds'] / r['seconds'] - 1) * 100:+.1f} %" if o else "-"
        link_busy = f"{_link_in(r, link):.0%} / {_link_out(r, link):.0%}"
        out.append(f"| {r['slaves']} | {r['seconds']:.3f} | {o['seconds']:.3f} | {sequential / r['seconds']:.2f} |"
                   f" {sequential / o['seconds']:.2f} | {efficiency:.2f} | {gain} | {_master_busy(r):.0%} |"
                   f" {link_busy} | {r['instances_issued']} | {r['instances_squashed']} |"
                   f" {r['value_mispredictions']} / {r['value_predictions']} |"
                   f" {r['branch_mispredictions']} / {r['branch_predictions']} |" if o else
                   f"| {r['slaves']} | {r['seconds']:.3f} | - | {sequential / r['seconds']:.2f} | - | {efficiency:.2f} |"
                   f" - | {_master_busy(r):.0%} | {link_busy} | {r['instances_issued']} | - | - | - |")


def _link_in(r, link):
    return r["bytes_received"] / link / r["wall_seconds"]


def _link_out(r, link):
    return r["bytes_sent"] / link / r["wall_seconds"]


def _peak(rows, platform, chunk):
    on = _by(rows, platform=platform, chunk=chunk, speculation=True)
    return min(on, key=lambda r: r["seconds"]) if on else None


def _efficiency(rows, platform, chunk, nodes):
    on = _by(rows, platform=platform, chunk=chunk, speculation=True)
    at = [r for r in on if r["slaves"] == nodes]
    return on[0]["seconds"] / (nodes / on[0]["slaves"] * at[0]["seconds"]) if at and on else None


def _findings(rows, chunk, sequential, slowdown, link, models):
    out = ["## Findings", ""]
    for platform in ("modern", "paper"):
        on = _by(rows, platform=platform, chunk=chunk, speculation=True)
        if not on:
            continue
        peak = _peak(rows, platform, chunk)
        last = on[-1]
        before = on[-2] if len(on) > 1 else on[-1]
        e32 = _efficiency(rows, platform, chunk, 32)
        e32 = "-" if e32 is None else f"{e32:.2f}"
        growing = "still grows" if last["seconds"] < before["seconds"] else "falls"
        received = (f"{on[0]['bytes_received'] / 1e6:.1f} MB with 1 slave, {last['bytes_received'] / 1e6:.1f} MB with"
                    f" {last['slaves']}")
        out.append(f"- {platform}: the speed-up peaks at {peak['slaves']} nodes"
                   f" ({sequential * slowdown[platform] / peak['seconds']:.2f}); relative efficiency at 32 nodes"
                   f" {e32}; from {before['slaves']} to {last['slaves']} nodes the"
                   f" speed-up {growing}. The master is busy {_master_busy(peak):.0%} of the time at the peak and"
                   f" {_master_busy(last):.0%} at {last['slaves']} nodes; its link carries"
                   f" {_link_in(peak, link[platform]):.0%} of its bandwidth in and {_link_out(peak, link[platform]):.0%}"
                   f" out at the peak, {_link_in(last, link[platform]):.0%} in and"
                   f" {_link_out(last, link[platform]):.0%} out at {last['slaves']} nodes. It receives {received}"
                   " (from 8 slaves on, the per-patch partial sums stay on the slaves and one sum per loop comes"
                   f" back) and sends {last['bytes_sent'] / 1e6:.1f} MB at {last['slaves']} nodes (from 8 slaves on,"
                   " what every slave reads, the geometry once and the shares every iteration, goes down a tree"
                   " of slaves: two copies leave the master).")
    out.append("- What is left on the master (sim/README.md): per chunk, a small result to receive and"
               " commit and the merge orders; per slave and iteration, a run message and, down the tree, a"
               " Forward order and its reply; per iteration, two small blocks (absorb, shares) it runs itself,"
               " the pass waiting for them; and the in-order commit, which waits for the slowest chunk of a"
               " pass. Its cost per message grows with the slave count in simulated time (sim/README.md).")
    for platform, model in models.items():
        sweep = [r for r in rows if r.get("sweep") and r["platform"] == platform]
        if model and sweep:
            best = {min((r for r in sweep if r["slaves"] == n), key=lambda r: r["seconds"])["chunk"]
                    for n in {r["slaves"] for r in sweep}}
            out.append(f"- Model, {platform}: {model['t_block'] * 1e3:.3f} ms of master time per block and"
                       f" {model['t_slave'] * 1e3:.3f} ms per slave and pass; what moves the peak out is less master"
                       " work per block and per slave (sim/README.md: the results it commits, the shares it"
                       f" sends every slave each iteration) and fewer, larger blocks (the chunk table: the fastest chunk is"
                       f" {', '.join(str(c) for c in sorted(best))} lines against the {chunk} of the node series).")
    gains = []
    for platform in ("modern", "paper"):
        on = {r["slaves"]: r for r in _by(rows, platform=platform, chunk=chunk, speculation=True)}
        off = {r["slaves"]: r for r in _by(rows, platform=platform, chunk=chunk, speculation=False)}
        gains += [(platform, n, off[n]["seconds"] / on[n]["seconds"] - 1) for n in on if n in off]
    if gains:
        mean = sum(g for _, _, g in gains) / len(gains)
        spread = math.sqrt(sum((g - mean) ** 2 for _, _, g in gains) / max(1, len(gains) - 1))
        squashed = sum(r["instances_squashed"] for r in rows if r["speculation"] and not r.get("sweep"))
        mispredicted = sum(r["branch_mispredictions"] for r in rows if r["speculation"] and not r.get("sweep"))
        predicted = sum(r["branch_predictions"] for r in rows if r["speculation"] and not r.get("sweep"))
        values = sum(r["value_predictions"] for r in rows if r["speculation"] and not r.get("sweep"))
        out.append(f"- Speculation on against off: mean gain {mean * 100:+.1f} % (standard deviation"
                   f" {spread * 100:.1f} %, {len(gains)} pairs of single runs; per node count in the tables). Over"
                   f" those runs {mispredicted} of {predicted} branch predictions missed, {values} values were"
                   f" predicted and {squashed} blocks squashed: the office scene's blocks are independent within"
                   " a pass, so speculation only overlaps the convergence test with the next pass, and the gain"
                   " is within the noise of the master's measured processing time.")
    out.append("")
    return out


def _merges_section(rows, chunk):
    """The sub-master's work (partial sums merged on the slaves) against merging on the master."""
    forced = sorted((r for r in rows if r.get("merges") == "master" and r["chunk"] == chunk),
                    key=lambda r: (r["platform"], r["slaves"]))
    if not forced:
        return []
    out = ["## The sub-master's work: partial sums merged on the slaves", "",
           "The paper's master/slave program hands part of the master's work to a sub-master. Here that",
           "part is the per-patch partial sums: from 8 slaves on the runtime keeps them on the slaves,",
           "which merge them in the tree order on the master's orders (runtime/README.md), so the master",
           "receives one sum per loop instead of one per chunk. The same runs with the partials merged on",
           "the master (`MSSP_MERGES=master`; the same tree, so the same bits):", "",
           "| platform | nodes | merged on the slaves (s) | on the master (s) | rel. efficiency, slaves |"
           " rel. efficiency, master | master received, slaves | master received, master |"
           " master busy, slaves | master busy, master |",
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in forced:
        on = _by(rows, platform=r["platform"], chunk=chunk, speculation=True)
        same = [o for o in on if o["slaves"] == r["slaves"]]
        if not on or not same:
            continue
        o, one = same[0], on[0]
        efficiency = lambda x: one["seconds"] / (x["slaves"] / one["slaves"] * x["seconds"])
        out.append(f"| {r['platform']} | {r['slaves']} | {o['seconds']:.3f} | {r['seconds']:.3f} |"
                   f" {efficiency(o):.2f} | {efficiency(r):.2f} | {o['bytes_received'] / 1e6:.1f} MB |"
                   f" {r['bytes_received'] / 1e6:.1f} MB | {_master_busy(o):.0%} | {_master_busy(r):.0%} |")
    out.append("")
    return out


def _cg_section(cg, link):
    """Conjugate gradients on the modern cluster: an ordinary iterative program, as msspc
    translated it, whose vectors stay on the slaves."""
    if not cg or not cg["rows"]:
        return []
    n, iterations = cg["size"]
    rows = sorted(cg["rows"], key=lambda r: r["slaves"])
    one = rows[0]
    out = ["## Conjugate gradients on the modern cluster", "",
           f"bench/programs/cg.cpp as msspc translates it (`cg_smpi`: the combined program built with smpicxx),",
           f"the 2-D Poisson problem on {n} x {n} points, {iterations} iterations, 1 master + N slaves. Sequential",
           f"program on this machine (`cg_sequential`, the whole run, best of 3): {cg['sequential']:.3f} s; the",
           "simulated time is the cluster program's whole run too.", "",
           "| nodes | time (s) | speed-up | rel. efficiency | master busy | master busy per block issued | master sent / received per iteration | blocks issued |",
           "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        efficiency = one["seconds"] / (r["slaves"] / one["slaves"] * r["seconds"])
        out.append(f"| {r['slaves']} | {r['seconds']:.3f} | {cg['sequential'] / r['seconds']:.2f} | {efficiency:.2f} |"
                   f" {_master_busy(r):.0%} | {_master_busy(r) * r['wall_seconds'] / r['instances_issued'] * 1e6:.0f} us |"
                   f" {r['bytes_sent'] / iterations / 1e3:.1f} kB /"
                   f" {r['bytes_received'] / iterations / 1e3:.1f} kB | {r['instances_issued']} |")
    by_nodes = {r["slaves"]: r for r in rows}
    best = min(rows, key=lambda r: r["seconds"])
    out += ["", f"Fastest at {best['slaves']} nodes: {best['seconds']:.3f} s, speed-up {cg['sequential'] / best['seconds']:.2f}."]
    if 32 in by_nodes and 64 in by_nodes:
        grows = by_nodes[64]["seconds"] < by_nodes[32]["seconds"]
        out.append(f"From 32 to 64 nodes the speed-up {'still grows' if grows else 'falls'}"
                   f" ({cg['sequential'] / by_nodes[32]['seconds']:.2f} to {cg['sequential'] / by_nodes[64]['seconds']:.2f});"
                   f" master busy {_master_busy(by_nodes[64]):.0%} at 64 nodes, its link"
                   f" {_link_out(by_nodes[64], link):.0%} busy out.")
    return out + [""]


def write_report(path, lines, chunk, sweep_lines, sequential, rows, validation, models, slowdown, link, chunks, predict, passes_of,
                 elapsed, cg=None):
    out = ["# Scaling study: the cluster solver on simulated clusters (SimGrid SMPI)", "",
           "Written by `scripts/scaling-study` (sim/scaling_study.py); do not edit by hand. How the",
           "simulation works, the platforms and the calibration: sim/README.md.", "",
           f"Office scene, deferred unshot power, {lines} lines, chunk (`--lines-per-bundle`) {chunk} lines",
           f"(a problem sized for 128 nodes: {math.ceil(lines / chunk)} chunks a pass) unless stated; the chunk sweep"
           f" and the validation", f"against real runs solve {sweep_lines} lines. Nodes = slave nodes; the master has a node of its own. Sequential solver on this",
           f"machine: {sequential:.3f} s (best of 3); on a paper-cluster node that is"
           f" {sequential * slowdown['paper']:.3f} s (node speed 1/{slowdown['paper']:g} of this machine's core).",
           "Speed-up = sequential time / simulated time; relative efficiency = T(1) / (N T(N)), against",
           "the run with one slave. 'master busy' = the share of the master's run not spent waiting for",
           "a message; 'master link in / out' = bytes the master received / sent over its link's bandwidth",
           "and the run time.",
           f"The whole study took {elapsed / 60:.1f} minutes on this machine ({_machine()}, shared with",
           f"other builds; report written {datetime.date.today().isoformat()}).", ""]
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
    out += _findings(rows, chunk, sequential, slowdown, link, models)
    out += _merges_section(rows, chunk)
    out += _cg_section(cg, link["modern"])
    out += ["![running time](scaling-time.png)", "", "![speed-up](scaling-speedup.png)", "",
            "![relative efficiency](scaling-efficiency.png)", "", "## The chunk size", "",
            f"Simulated seconds (speculation on, {sweep_lines} lines) for each chunk size:", ""]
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
            "T(N, c) = T_serial + W / min(N, K_pass) + K t_block + P N t_slave: W the parallel work",
            "(the one-slave run, in proportion to the lines), K the blocks issued (K_pass = ceil(lines / c)",
            "of them a pass, P passes: first shot, casting, the iterations), the master's cost t_block per",
            "block (sending it, receiving and committing its result) and t_slave per slave and pass (the",
            "fields every slave reads, sent to each). The master's side adds to the slaves' side: a pass",
            "starts only once its inputs have reached the slaves. Fitted by least squares to every run",
            "with more than one slave (speculation on, node series and chunk sweep):", "",
            "| platform | T_serial (s) | W (s) | t_block (ms) | t_slave (ms per slave and pass) | rms relative error |",
            "|---|---:|---:|---:|---:|---:|"]
    for platform, model in models.items():
        if model:
            out.append(f"| {platform} | {model['serial']:.3f} | {model['work']:.3f} | {model['t_block'] * 1e3:.3f} |"
                       f" {model['t_slave'] * 1e3:.3f} | {model['rms_relative_error']:.1%} |")
    out += ["", "Where it bends: the slaves' side W / N falls while the master's side P N t_slave rises, so",
            "the run is fastest near N* = sqrt(W / (P t_slave)) (while K_pass >= N); a larger chunk lowers",
            "K t_block but leaves only K_pass blocks a pass for the slaves. The model's predictions,",
            "against the simulation:", "",
            "| platform | nodes | chunk | simulated (s) | model (s) |", "|---|---:|---:|---:|---:|"]
    for r in sorted((r for r in rows if not r.get("sweep") and not r.get("merges") and r["speculation"]),
                    key=lambda r: (r["platform"], r["chunk"], r["slaves"])):
        model = models.get(r["platform"])
        if model:
            out.append(f"| {r['platform']} | {r['slaves']} | {r['chunk']} | {r['seconds']:.3f} | {predict(model, r):.3f} |")
    for platform, model in models.items():
        if not model:
            continue
        peak = math.sqrt(model["work"] / (model["passes"] * model["t_slave"])) if model["t_slave"] > 0 else math.inf
        out += ["", f"{platform}: {model['passes']:.1f} passes; the master spends {model['t_block'] * 1e3:.3f} ms per"
                f" block and {model['t_slave'] * 1e3:.3f} ms per slave and pass; the model's peak N* = {peak:.0f} nodes."]
    out.append("")
    with open(path, "w") as f:
        f.write("\n".join(out))
