#!/usr/bin/env python3
"""One run of a suite: the job of the Snakefile's rule `run`.

usage: run_case.py PARAMS RECORD --binary B --case C --id ID --figure F [--threads N]

RECORD is OUT/runs/ID/run.json; the solver writes its output into that folder, with
stdout.txt and stderr.txt. The run continues an interrupted one (attempt.json with the same
hash and ftcapsule's checkpoint.h5 in the folder) with --resume; otherwise the folder is
emptied first, so a fresh start needs no --force. The thread count is the allocation's
(SLURM_CPUS_PER_TASK) inside a Slurm job, else --threads.

Exit status 0 when the run reached a final status (ok; failed: exit 3; bad-input: exit 2;
error), with run.json written; 130 when it was interrupted (SIGINT or SIGTERM: ftcapsule writes
its checkpoint; attempt.json keeps the wall time so far), with no run.json, so that the
workflow runs the job again and it resumes.
"""
import argparse
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import time


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def write_json(path, data):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


def last_line(path):
    try:
        with open(path, errors="replace") as f:
            lines = [l.strip() for l in f.read().replace("\r", "\n").split("\n") if l.strip()]
        return lines[-1] if lines else ""
    except OSError:
        return ""


def classify(rc):
    if rc == 0:
        return "ok"
    if rc in (130, -signal.SIGINT, -signal.SIGTERM):
        return "interrupted"
    if rc == 2:
        return "bad-input"
    if rc == 3:
        return "failed"
    return "error"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("params")
    ap.add_argument("record")
    ap.add_argument("--binary", required=True)
    ap.add_argument("--case", required=True)
    ap.add_argument("--id", required=True)
    ap.add_argument("--figure", default="")
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    with open(a.params) as f:
        params = json.load(f)
    d = os.path.dirname(os.path.abspath(a.record))
    attempt_path = os.path.join(d, "attempt.json")
    ckpt = os.path.join(d, "checkpoint.h5")
    threads = int(os.environ.get("SLURM_CPUS_PER_TASK") or a.threads)

    prev = read_json(attempt_path)
    resume = (prev is not None and prev.get("hash") == params["hash"]
              and params["solver"] == "ftcapsule" and os.path.exists(ckpt))
    if not resume:
        shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d, exist_ok=True)
    cmd = [a.binary, "run", a.case, "--out", d, "--quiet", "--threads", str(threads)]
    for o in params["overrides"]:
        cmd += ["--set", o]
    if resume:
        cmd.append("--resume")
    rec = {"id": a.id, "figure": a.figure, "solver": params["solver"], "case": a.case,
           "overrides": params["overrides"], "hash": params["hash"], "status": "running",
           "command": " ".join(cmd), "threads": threads,
           "resumed": resume, "attempts": (prev.get("attempts", 1) + 1) if resume else 1,
           "wall_s": prev.get("wall_s", 0.0) if resume else 0.0,
           "cpu_s": prev.get("cpu_s", 0.0) if resume else 0.0,
           "slurm_job_id": os.environ.get("SLURM_JOB_ID", "")}
    write_json(attempt_path, rec)

    t0 = time.monotonic()
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    with open(os.path.join(d, "stdout.txt"), "ab") as so, open(os.path.join(d, "stderr.txt"), "ab") as se:
        # The solver stays in this process group, where a terminal's Ctrl-C and Slurm's signals
        # reach it directly; the handler passes on a signal sent to this process alone.
        p = subprocess.Popen(cmd, stdout=so, stderr=se, env=env)

        def forward(signum, frame):
            try:
                os.kill(p.pid, signal.SIGTERM)  # ftcapsule writes its checkpoint
            except ProcessLookupError:
                pass

        signal.signal(signal.SIGINT, forward)
        signal.signal(signal.SIGTERM, forward)
        rc = p.wait()
    rec["wall_s"] += time.monotonic() - t0
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)  # the solver's user + system time
    rec["cpu_s"] += (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    rec["exit_code"] = rc
    rec["max_rss_mb"] = round(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024, 1)
    rec["message"] = last_line(os.path.join(d, "stderr.txt")) if rc != 0 else ""
    rec["status"] = classify(rc)
    if rec["status"] == "interrupted":
        write_json(attempt_path, rec)
        print(f"run_case: {a.id} interrupted ({rec['message']}); run again to resume", file=sys.stderr)
        return 130
    try:  # the checkpoint only serves a resume; keep results small
        os.remove(ckpt)
    except FileNotFoundError:
        pass
    rec["finished"] = time.time()
    write_json(a.record, rec)
    os.remove(attempt_path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
