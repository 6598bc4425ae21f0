#!/usr/bin/env python3
"""A loop that reads what the loop before it writes goes to the slaves before that loop has
committed: its instances leave the master as soon as the writer's are sent, and the rows they
read come from the writers' slaves as their runs end (runtime/README.md, "Loops issued ahead").
Runs the combined program with MSSP_TRACE on 2 slaves and requires, for at least MIN_SHARE of
the reader loop's passes, that its first instance was sent before the last instance of the
writer loop just before it committed.

usage: loop_ahead.py --mpiexec MPIEXEC --program PROGRAM --writer BLOCK --reader BLOCK
                     [--min-share S] -- ARGS...
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def passes(events, writer, reader):
    """(writer commit end, reader first send) for each pass of the reader after a writer pass."""
    found, writer_ends, reader_sends = [], [], []
    for event in sorted(events, key=lambda e: e["args"]["sequence"]):
        name = event["name"].split(" [")[0]
        if name == writer:
            if reader_sends:  # a new writer pass after a reader pass
                found.append((max(writer_ends), min(reader_sends)))
                writer_ends, reader_sends = [], []
            writer_ends.append(event["args"]["ended_us"])
        elif name == reader and writer_ends:
            reader_sends.append(event["ts"])
    if writer_ends and reader_sends:
        found.append((max(writer_ends), min(reader_sends)))
    return found


def main():
    parser = argparse.ArgumentParser()
    for option in ("--mpiexec", "--program", "--writer", "--reader"):
        parser.add_argument(option, required=True)
    parser.add_argument("--min-share", type=float, default=0.9)
    parser.add_argument("arguments", nargs="*")
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        trace = os.path.join(work, "trace.json")
        command = [options.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", "3", options.program,
                   *options.arguments]
        done = subprocess.run(command, env=dict(os.environ, MSSP_TRACE=trace), stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE, text=True, timeout=120)
        if done.returncode != 0:
            sys.exit(f"FAIL: {' '.join(command)} exited with {done.returncode}\n{done.stderr}")
        with open(trace) as f:
            data = json.load(f)
    events = [e for e in (data["traceEvents"] if isinstance(data, dict) else data)
              if e.get("ph") == "X" and e.get("cat") == "committed"]
    found = passes(events, options.writer, options.reader)
    if not found:
        sys.exit(f"FAIL: no pass of '{options.reader}' after '{options.writer}' in the trace")
    ahead = sum(1 for writer_end, reader_send in found if reader_send < writer_end)
    share = ahead / len(found)
    print(f"'{options.reader}' sent before '{options.writer}' committed in {ahead} of {len(found)} passes")
    if share < options.min_share:
        sys.exit(f"FAIL: that is {share:.2f} of them, fewer than {options.min_share}")


if __name__ == "__main__":
    main()
