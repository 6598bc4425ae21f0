#!/usr/bin/env python3
"""Fault injection for the cluster (runtime/README.md, "Faults"): a translated program is run
once undisturbed, then once per fault, each at a point drawn from a seeded generator (how far
into the run, which slave), and every run is judged against the undisturbed one.

Faults:
  kill-slave         SIGKILL of one slave
  kill-slave-starting  SIGKILL of one slave as soon as every rank has started, before its hello
  kill-master        SIGKILL of the master
  stop-slave-short   SIGSTOP of one slave, SIGCONT after a quarter of MSSP_SLAVE_TIMEOUT
  stop-slave-long    SIGSTOP of one slave, SIGCONT after twice MSSP_SLAVE_TIMEOUT
  stop-master-long   SIGSTOP of the master, SIGCONT after twice MSSP_SLAVE_TIMEOUT
  pause-job          SIGSTOP of mpirun and every rank, SIGCONT after twice MSSP_SLAVE_TIMEOUT

What each must lead to is OUTCOME below: the job finishes with the undisturbed output (stdout
and every output file byte for byte; a JSON file's *_seconds aside), or it ends, non-zero,
within BOUND_SECONDS of the fault, with a line naming the rank that was lost, leaving every
output file as it was before the run (and no temporary beside them), or every one as the
undisturbed run wrote it (the master had its answer before it lost the rank). The points are drawn in
the work, from when every slave said hello (the heartbeat thread the runtime names appears), but
for kill-slave-starting: MPI cannot start without that slave, and the job ends
(runtime/src/process/startup_watch.h).
A slave stopped for long while it has no work is waited for by nobody: the job must then go on
to the undisturbed output once the slave is continued.

usage: inject_faults.py --mpiexec MPIEXEC --bin BIN_DIR --program stencil|radiosity|cg|office [--slaves K]
                        [--transport shm|tcp] [--seed S] [--rounds N] --faults F1,F2,...
"""
import argparse
import json
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time

SLAVE_TIMEOUT = 2.0      # MSSP_SLAVE_TIMEOUT of every run, the undisturbed one too
BOUND_SECONDS = 15.0     # a lost rank ends the job within this long after the fault
STOPPED_LONG = 2 * SLAVE_TIMEOUT
STOPPED_SHORT = SLAVE_TIMEOUT / 4

UNDISTURBED = "the undisturbed output"
LOST = "a non-zero exit naming the lost rank"
# The one place that says what a fault must do. A lost slave costs time, not the run: the
# program function runs again on the slaves left (runtime/src/master/recovery.h), when mpirun
# keeps them running (RECOVERY below). A slave stopped for long is declared lost and killed.
LOST_SLAVE = UNDISTURBED
OUTCOME = {
    "kill-slave": LOST_SLAVE,
    "kill-slave-starting": LOST,
    "stop-slave-long": LOST_SLAVE,
    "kill-master": LOST,
    "stop-slave-short": UNDISTURBED,
    "stop-master-long": UNDISTURBED,
    "pause-job": UNDISTURBED,
}
TRANSPORTS = {"shm": "self,vader,tcp", "tcp": "self,tcp"}
# mpirun keeps the other ranks running when one is lost (as --mca orte_enable_recovery 1
# --mca orte_abort_on_non_zero_status 0 would; the ranks see these too).
RECOVERY = {"OMPI_MCA_orte_enable_recovery": "1", "OMPI_MCA_orte_abort_on_non_zero_status": "0"}
# The programs: master, slave, arguments ({out}/NAME: an output file, in a folder of each run's),
# and whether every slave is needed to the end (the stencil's rows stay on the slaves until the
# master fetches them when the program function returns; the solver's scratch rows never come
# back). Each runs a second or two here, so that most points fall in its work. Lines of stdout
# that start with IGNORED (a program's own timing) are not compared.
IGNORED = b"time_seconds:"
PROGRAMS = {
    "stencil": ("stencil_master", "stencil_slave", ["64", "600"], True),
    # bench/programs: conjugate gradients, its rows and halos on the slaves.
    "cg": ("cg_master", "cg_slave", ["220"], True),
    # The office, hierarchical, with its scratch rows and partial sums on the slaves.
    "office": ("multipath_master", "multipath_slave",
               ["--scene", "office", "--lines", "600000", "--hierarchy", "auto", "--unshot", "deferred",
                "--image-size", "64x64", "--out-csv", "{out}/office.csv", "--out-json", "{out}/office.json"], False),
    # A small image: the solve, not the rendering, is most of the run.
    "radiosity": ("multipath_master", "multipath_slave",
                  ["--scene", "cornell_box", "--lines", "300000", "--lines-per-bundle", "8192", "--patch-area", "0.01",
                   "--unshot", "deferred", "--image-size", "64x64", "--out-csv", "{out}/radiosity.csv",
                   "--out-png", "{out}/radiosity.png", "--out-json", "{out}/radiosity.json"], False),
}
HEARTBEAT_THREAD = "mssp-heartbeat"  # runtime/src/slave_loop.cpp
OLD_CONTENT = b"an output of an earlier run, which a failed run must leave as it is\n"


def fail(message):
    sys.exit(f"FAIL: {message}")


def children_of():
    """pid -> list of child pids, from /proc."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as stat:
                parent = int(stat.read().rsplit(")", 1)[1].split()[1])
        except (OSError, IndexError, ValueError):
            continue
        children.setdefault(parent, []).append(int(entry))
    return children


def descendants(pid):
    tree, found, todo = children_of(), [], [pid]
    while todo:
        for child in tree.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def executable(pid):
    try:
        return os.path.basename(os.readlink(f"/proc/{pid}/exe"))
    except OSError:
        return ""


def rank_of(pid):
    try:
        with open(f"/proc/{pid}/environ", "rb") as environ:
            for entry in environ.read().split(b"\0"):
                if entry.startswith(b"OMPI_COMM_WORLD_RANK="):
                    return int(entry.split(b"=", 1)[1])
    except OSError:
        pass
    return None


def has_thread(pid, name):
    try:
        for task in os.listdir(f"/proc/{pid}/task"):
            with open(f"/proc/{pid}/task/{task}/comm") as comm:
                if comm.read().strip() == name:
                    return True
    except OSError:
        pass
    return False


def signal_all(pids, sig):
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass


class Run:
    """One mpirun of the program, its ranks found by their executables."""

    def __init__(self, options, out):
        self.options = options
        self.out = out
        arguments = [a.replace("{out}", out) for a in options.arguments]
        command = [options.mpiexec, "--allow-run-as-root", "--oversubscribe",
                   "-np", "1", options.master, *arguments, ":", "-np", str(options.slaves), options.slave]
        environment = dict(os.environ, MSSP_SLAVE_TIMEOUT=str(SLAVE_TIMEOUT),
                           OMPI_MCA_btl=TRANSPORTS[options.transport],
                           OMPI_MCA_btl_vader_single_copy_mechanism="none", **RECOVERY)
        self.stdout = tempfile.TemporaryFile()
        self.stderr = tempfile.TemporaryFile()
        self.process = subprocess.Popen(command, stdout=self.stdout, stderr=self.stderr, env=environment,
                                        start_new_session=True)
        self.started = time.monotonic()

    def until(self, found, what):
        """What found() returns once it returns something, polled while the job runs (None if
        the job ended first); a job that takes a minute to get there is killed."""
        while self.process.poll() is None:
            result = found()
            if result:
                return result
            if time.monotonic() - self.started > 60:
                self.kill()
                fail(f"{what} within 60 s")
            time.sleep(0.02)
        return None

    def ranks(self):
        """{rank: pid} once every rank has started."""
        names = {os.path.basename(self.options.master), os.path.basename(self.options.slave)}

        def every_rank():
            found = {rank_of(pid): pid for pid in descendants(self.process.pid) if executable(pid) in names}
            found.pop(None, None)
            return found if len(found) == self.options.slaves + 1 else None
        return self.until(every_rank, "the ranks did not all start")

    def greeted(self, ranks):
        """Whether the job reached its work (every slave said hello, then started its heartbeat
        thread, which the runtime names) before it ended."""
        slaves = [pid for rank, pid in ranks.items() if rank != 0]
        return self.until(lambda: all(has_thread(pid, HEARTBEAT_THREAD) for pid in slaves),
                          "the slaves did not all say hello") is not None

    def all_pids(self):
        return [self.process.pid] + descendants(self.process.pid)

    def wait(self, seconds):
        """The exit status, or None if the job still runs after `seconds`."""
        try:
            return self.process.wait(timeout=max(0.0, seconds))
        except subprocess.TimeoutExpired:
            return None

    def kill(self):
        os.killpg(self.process.pid, signal.SIGKILL)
        self.process.wait()

    def outputs(self):
        """stdout without the IGNORED lines, and stderr."""
        self.stdout.seek(0)
        self.stderr.seek(0)
        stdout = b"".join(line for line in self.stdout.read().splitlines(keepends=True) if not line.startswith(IGNORED))
        return stdout, self.stderr.read().decode(errors="replace")


def folder_contents(folder):
    contents = {}
    for name in sorted(os.listdir(folder)):
        with open(os.path.join(folder, name), "rb") as f:
            contents[name] = f.read()
    return contents


def without_timings(name, content):
    """A JSON output without its measured *_seconds: the rest must not change."""
    if not name.endswith(".json"):
        return content

    def strip(value):
        if isinstance(value, dict):
            return {k: strip(v) for k, v in value.items() if not k.endswith("seconds")}
        if isinstance(value, list):
            return [strip(v) for v in value]
        return value
    try:
        return json.dumps(strip(json.loads(content)), sort_keys=True).encode()
    except ValueError:  # not the program's JSON (an earlier run's file, a truncated one)
        return content


def output_names(options):
    return [os.path.basename(a) for a in options.arguments if a.startswith("{out}/")]


def undisturbed(options, work):
    out = os.path.join(work, "undisturbed")
    os.mkdir(out)
    run = Run(options, out)
    ranks = run.ranks()
    if ranks is None or not run.greeted(ranks):
        fail(f"the undisturbed run ended before its slaves said hello: {run.outputs()[1]}")
    working = time.monotonic()
    status = run.wait(300)
    duration = time.monotonic() - working
    stdout, stderr = run.outputs()
    if status != 0:
        fail(f"the undisturbed run exited {status}:\n{stderr}")
    print(f"undisturbed run: {duration:.2f} s after its slaves said hello", flush=True)
    return stdout, folder_contents(out), duration


def inject(options, work, fault, seed, reference):
    expected_stdout, expected_files, duration = reference
    draw = random.Random(f"{seed}/{fault}")
    at = draw.uniform(0.0, 0.6) * duration   # into the work, from the slaves' hello
    victim_rank = draw.randint(1, options.slaves) if "slave" in fault else 0
    out = os.path.join(work, f"{fault}-{seed}")
    os.mkdir(out)
    for _ in range(4):  # a run faster than the undisturbed one may end before the point
        label = f"{fault} (seed {seed}: rank {victim_rank} at {at:.2f} s, {options.transport})"
        for name in output_names(options):
            with open(os.path.join(out, name), "wb") as f:
                f.write(OLD_CONTENT)
        run = Run(options, out)
        ranks = run.ranks()
        if fault == "kill-slave-starting":
            if ranks is not None and not has_thread(ranks[victim_rank], HEARTBEAT_THREAD):
                break
            print(f"missed: {label}: the slave had said hello; again", flush=True)
            run.kill()
            continue
        if ranks is not None and run.greeted(ranks) and run.wait(at) is None:
            break
        print(f"missed: {label}: the job ended before the fault; again at half the time", flush=True)
        at /= 2
    else:
        fail(f"{label}: every run ended before the fault")
    victim = ranks[victim_rank]
    faulted = time.monotonic()
    if fault.startswith("kill"):
        signal_all([victim], signal.SIGKILL)
    elif fault == "pause-job":
        stopped = run.all_pids()
        signal_all(stopped, signal.SIGSTOP)
        time.sleep(STOPPED_LONG)
        signal_all(stopped, signal.SIGCONT)
    else:
        signal_all([victim], signal.SIGSTOP)
        run.wait(STOPPED_SHORT if fault.endswith("short") else STOPPED_LONG)
        signal_all([victim], signal.SIGCONT)
    # A job that goes on has the rest of its work to do too (as long as all of it, on a noisy machine).
    bound = BOUND_SECONDS + (duration if OUTCOME[fault] == UNDISTURBED else 0)
    status = run.wait(bound - (time.monotonic() - faulted))
    if status is None:
        run.kill()
        fail(f"{label}: the job was still running {bound:.0f} s after the fault")
    ended = time.monotonic() - faulted
    stdout, stderr = run.outputs()
    files = folder_contents(out)
    # A slave stopped while it has no work (the rest of the run is the other slaves') is silent
    # without being waited for: the job goes on once it is continued. Not where every slave
    # keeps rows the master fetches at the end (a stopped slave was waited for there, unjudged).
    idle_stop = (fault.startswith("stop-slave") and status == 0 and ended >= STOPPED_LONG
                 and not options.every_slave_needed)
    if OUTCOME[fault] == UNDISTURBED or idle_stop:
        if status != 0:
            fail(f"{label}: exited {status}:\n{stderr}")
        if stdout != expected_stdout:
            fail(f"{label}: printed\n{stdout.decode(errors='replace')}\ninstead of\n"
                 f"{expected_stdout.decode(errors='replace')}")
        if sorted(files) != sorted(expected_files):
            fail(f"{label}: left the files {sorted(files)}, the undisturbed run {sorted(expected_files)}")
        for name, content in files.items():
            if without_timings(name, content) != without_timings(name, expected_files[name]):
                fail(f"{label}: {name} differs from the undisturbed run's")
        # The master's line when it ran the program function again; none when the slave was
        # lost after the program function had returned (the output was complete).
        recovered = [line for line in stderr.splitlines()
                     if re.search(rf"mssp: slave rank {victim_rank} \(pid {victim} .*runs again from its start", line)]
        print(f"ok: {label}: the undisturbed output, {ended:.2f} s after the fault"
              + (" (stopped without work)" if idle_stop else "")
              + (f": {recovered[0].strip()}" if recovered else " (no run started again)"), flush=True)
        return
    if status == 0:
        fail(f"{label}: exited 0 after losing rank {victim_rank}:\n{stderr}")
    # The master's own line for a slave (which says "not seen" for a slave killed while the job
    # started, before the master could find its pid), or Open MPI's for a rank it saw die (which
    # may say PID 0 for a rank killed while MPI starts).
    # A lost master is named by each slave as it ends (mpirun, which keeps the other ranks
    # running, says nothing): the same line from every slave counts as one.
    naming = [line for line in stderr.splitlines()
              if re.search(rf"mssp: slave rank {victim_rank} \((pid {victim}|not seen) ", line)
              or re.search(rf"process rank {victim_rank} with PID ({victim}|0) ", line)
              or (victim_rank == 0 and re.search(rf"mssp: slave rank \d+: the master \(rank 0, pid {victim}\)", line))]
    if not naming:
        fail(f"{label}: exit {status} {ended:.2f} s after the fault, no line names rank {victim_rank} (pid {victim}):\n{stderr}")
    mssp_lines = {re.sub(r"^mssp: slave rank \d+: the master", "mssp: the master", line)
                  for line in stderr.splitlines() if line.startswith("mssp: ")}
    if len(mssp_lines) > 1:
        fail(f"{label}: more than one line of the runtime's:\n{stderr}")
    # The outputs are all as they were, or, when the master had its answer before it lost the
    # rank (and wrote it before the job was ended), all the undisturbed run's; never a mix.
    names = output_names(options)
    kept = [name for name in names if files.get(name) == OLD_CONTENT]
    answered = [name for name in names if name in files and
                without_timings(name, files[name]) == without_timings(name, expected_files[name])]
    if sorted(kept) != sorted(names) and sorted(answered) != sorted(names):
        fail(f"{label}: outputs as they were {kept}, as the undisturbed run's {answered}, of {names}")
    for name in names:
        files.pop(name, None)
    # A master killed while it wrote leaves its temporaries (nothing runs after a SIGKILL); any
    # other lost rank, none.
    if files and fault != "kill-master":
        fail(f"{label}: left {sorted(files)} beside the outputs")
    outputs = "" if not names else " (outputs as they were)" if kept else " (outputs complete)"
    print(f"ok: {label}: exit {status} {ended:.2f} s after the fault{outputs}: {naming[0].strip()}", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    for option in ("--mpiexec", "--bin", "--faults"):
        parser.add_argument(option, required=True)
    parser.add_argument("--program", choices=sorted(PROGRAMS), required=True)
    parser.add_argument("--slaves", type=int, default=2)
    parser.add_argument("--transport", choices=sorted(TRANSPORTS), default="shm")
    parser.add_argument("--seed", type=int, default=15)
    parser.add_argument("--rounds", type=int, default=1, help="seeds seed, seed + 1, ...")
    options = parser.parse_args()
    master, slave, options.arguments, options.every_slave_needed = PROGRAMS[options.program]
    options.master, options.slave = (os.path.join(options.bin, name) for name in (master, slave))
    faults = options.faults.split(",")
    for fault in faults:
        if fault not in OUTCOME:
            parser.error(f"unknown fault '{fault}'; the faults are {', '.join(OUTCOME)}")
    with tempfile.TemporaryDirectory() as work:
        reference = undisturbed(options, work)
        for seed in range(options.seed, options.seed + options.rounds):
            for fault in faults:
                inject(options, work, fault, seed, reference)


if __name__ == "__main__":
    main()
