#!/usr/bin/env python3
"""Run a validation suite, analyse it with caps_analyze and write the report.

usage: run_suite.py SUITE [--out DIR] [--build DIR] [--jobs N] [--threads N] [--report DIR]
                          [--no-report] [--only SUBSTRING]... [--list]

SUITE is smoke, standard or paper (validation/suites.py). Every run gets OUT/runs/ID with the
solver's output and run.json (hash, status, exit code, wall time). A run whose run.json has
the same hash (case file, overrides, solver binary) and a final status is skipped; an
interrupted one is resumed (ftcapsule --resume from its checkpoint) or rerun (bemcapsule).
Then OUT/manifest.tsv, OUT/suite.json, OUT/analysis.json (caps_analyze) and the report.
Exit status: 0 when every run ended ok, 1 when a
run failed or the analysis or report failed, 2 on bad arguments, 130 when interrupted.
"""
import argparse
import concurrent.futures as cf
import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "validation"))
import suites  # noqa: E402

FINAL = {"ok", "failed", "bad-input", "error"}
_binary_hashes = {}
_stop = threading.Event()
_children = set()
_children_lock = threading.Lock()


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def binary_hash(path):
    if path not in _binary_hashes:
        _binary_hashes[path] = sha256_file(path)
    return _binary_hashes[path]


def run_hash(run, binary):
    h = hashlib.sha256()
    with open(os.path.join(ROOT, run.case), "rb") as f:
        h.update(f.read())
    h.update("\0".join([run.solver] + run.overrides()).encode())
    h.update(binary_hash(binary).encode())
    return h.hexdigest()


def case_values(case):
    """The case file's entries as flat 'table.key' -> text (for the cost estimate)."""
    with open(os.path.join(ROOT, case), "rb") as f:
        data = tomllib.load(f)
    out = {}
    for table, entries in data.items():
        for k, v in entries.items():
            out[f"{table}.{k}"] = (json.dumps(v) if isinstance(v, list) else str(v))
    return out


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


def classify(run, rc, message):
    if rc == 0:
        return "ok"
    if rc in (130, -signal.SIGINT, -signal.SIGTERM):
        return "running"  # interrupted: resumed next time
    if rc == 2:
        return "bad-input"
    if rc == 3:
        return "failed"
    return "error"


def execute(run, binary, out_dir, threads, log):
    """Runs one case unless it is current; returns its run.json record."""
    d = os.path.join(out_dir, "runs", run.id)
    rec_path = os.path.join(d, "run.json")
    want = run_hash(run, binary)
    rec = read_json(rec_path)
    if rec and rec.get("hash") == want and rec.get("status") in FINAL:
        rec["skipped"] = True
        log(f"current  {run.id} ({rec['status']})")
        return rec
    resume = (rec is not None and rec.get("hash") == want and rec.get("status") == "running"
              and run.solver == "ftcapsule" and os.path.exists(os.path.join(d, "checkpoint.h5")))
    previous = rec.get("wall_s", 0.0) if resume else 0.0
    if not resume:
        shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d, exist_ok=True)
    cmd = [binary, "run", os.path.join(ROOT, run.case), "--out", d, "--quiet",
           "--threads", str(threads)]
    for o in run.overrides():
        cmd += ["--set", o]
    if resume:
        cmd.append("--resume")
    rec = {"id": run.id, "figure": run.figure, "solver": run.solver, "case": run.case,
           "overrides": run.overrides(), "hash": want, "status": "running",
           "command": " ".join(cmd[:1] + [os.path.relpath(c, ROOT) if c.startswith(ROOT) else c
                                          for c in cmd[1:]]),
           "threads": threads, "resumed": resume, "wall_s": previous}
    write_json(rec_path, rec)
    if _stop.is_set():
        return rec
    log(("resume   " if resume else "run      ") + run.id)
    t0 = time.monotonic()
    with open(os.path.join(d, "stdout.txt"), "ab") as so, open(os.path.join(d, "stderr.txt"), "ab") as se:
        env = dict(os.environ, OMP_NUM_THREADS=str(threads))
        p = subprocess.Popen(cmd, stdout=so, stderr=se, env=env, start_new_session=True)
        with _children_lock:
            _children.add(p)
        rc = p.wait()
        with _children_lock:
            _children.discard(p)
    rec["wall_s"] = previous + time.monotonic() - t0
    rec["exit_code"] = rc
    rec["message"] = last_line(os.path.join(d, "stderr.txt")) if rc != 0 else ""
    rec["status"] = classify(run, rc, rec["message"])
    if rec["status"] != "running":  # the checkpoint only serves a resume; keep results small
        try:
            os.remove(os.path.join(d, "checkpoint.h5"))
        except FileNotFoundError:
            pass
    write_json(rec_path, rec)
    log(f"{rec['status']:<8} {run.id} ({rec['wall_s']:.1f} s){': ' + rec['message'] if rc else ''}")
    return rec


class Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        self.exit(2, f"run_suite: {message} (see --help)\n")


def main():
    ap = Parser(description=__doc__.split("\n\n")[0])
    ap.add_argument("suite", choices=sorted(suites.RESOLUTION))
    ap.add_argument("--out", help="output folder (default out/validation/SUITE)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"), help="CMake build folder")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    ap.add_argument("--threads", type=int, default=0,
                    help="OpenMP threads per run (default: cores / jobs, at least 1)")
    ap.add_argument("--report", help="report folder (default validation/report for standard "
                                     "and paper, OUT/report for smoke)")
    ap.add_argument("--no-report", action="store_true", help="stop after the analysis")
    ap.add_argument("--only", action="append",
                    help="run only the runs whose id contains this text (repeatable: any of them)")
    ap.add_argument("--list", action="store_true", help="list the runs and their estimated cost")
    a = ap.parse_args()
    if a.jobs < 1 or a.threads < 0:
        ap.error("--jobs must be >= 1 and --threads >= 0")
    threads = a.threads or max(1, (os.cpu_count() or 1) // a.jobs)
    out_dir = os.path.abspath(a.out or os.path.join(ROOT, "out", "validation", a.suite))
    report_dir = os.path.abspath(a.report or (os.path.join(out_dir, "report") if a.suite == "smoke"
                                              else os.path.join(ROOT, "validation", "report")))
    binaries = {"bemcapsule": os.path.join(a.build, "bem", "bemcapsule"),
                "ftcapsule": os.path.join(a.build, "fronttrack", "ftcapsule")}
    analyze = os.path.join(a.build, "validation", "analysis", "caps_analyze")

    runs = suites.runs(a.suite)
    if a.only:
        runs = [r for r in runs if any(t in r.id for t in a.only)]
    cost = {r.id: suites.estimate_seconds(r, case_values(r.case)) for r in runs}
    total = sum(cost.values())
    if a.list:
        for r in runs:
            print(f"{r.id:<36} {r.solver:<11} {cost[r.id]:8.0f} s  {' '.join(r.overrides())}")
        print(f"{len(runs)} runs, estimated {total / 60:.1f} core-minutes, "
              f"{total / 60 / min(a.jobs, os.cpu_count() or 1):.1f} min with {a.jobs} jobs")
        return 0
    for name, path in list(binaries.items()) + [("caps_analyze", analyze)]:
        if not os.access(path, os.X_OK):
            print(f"run_suite: {path}: not built (cmake --build {a.build})", file=sys.stderr)
            return 2

    os.makedirs(out_dir, exist_ok=True)
    lock = threading.Lock()

    def log(msg):
        with lock:
            print(f"[{a.suite}] {msg}", flush=True)

    log(f"{len(runs)} runs, {a.jobs} at a time with {threads} thread(s) each; estimated "
        f"{total / 60 / a.jobs:.1f} min when nothing is current")

    def on_signal(signum, frame):
        _stop.set()
        with _children_lock:
            for p in list(_children):
                try:
                    os.killpg(p.pid, signal.SIGTERM)  # ftcapsule writes a checkpoint
                except ProcessLookupError:
                    pass

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)

    t0 = time.monotonic()
    order = sorted(runs, key=lambda r: -cost[r.id])  # longest first packs the two slots best
    records = {}
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {pool.submit(execute, r, binaries[r.solver], out_dir, threads, log): r
                   for r in order}
        for f in cf.as_completed(futures):
            r = futures[f]
            try:
                records[r.id] = f.result()
            except Exception as e:  # noqa: BLE001 - one broken run must not stop the suite
                records[r.id] = {"id": r.id, "status": "error", "message": str(e), "wall_s": 0.0}
                log(f"error    {r.id}: {e}")
    elapsed = time.monotonic() - t0

    # Manifest for caps_analyze (relative dirs) and the suite record.
    cols = ["id", "figure", "solver", "dir", "file", "status", "exit_code", "wall_s", "threads",
            "skipped", "message", "overrides"]
    with open(os.path.join(out_dir, "manifest.tsv"), "w") as f:
        f.write("\t".join(cols) + "\n")
        for c in suites.COMMITTED:
            path = os.path.join(ROOT, c.file)
            row = [c.id, c.figure, "", os.path.dirname(os.path.relpath(path, out_dir)),
                   os.path.relpath(path, out_dir), "ok", "", f"{c.wall_s:.2f}", "", 1,
                   "committed result: " + c.note, ""]
            f.write("\t".join(str(x) for x in row) + "\n")
        for r in runs:
            rec = records.get(r.id, {})
            row = {"id": r.id, "figure": r.figure, "solver": r.solver,
                   "dir": os.path.join("runs", r.id), "file": "",
                   "status": rec.get("status", "missing"),
                   "exit_code": rec.get("exit_code", ""), "wall_s": f"{rec.get('wall_s', 0.0):.2f}",
                   "threads": rec.get("threads", threads), "skipped": int(bool(rec.get("skipped"))),
                   "message": rec.get("message", ""), "overrides": " ".join(r.overrides())}
            f.write("\t".join(str(row[c]).replace("\t", " ").replace("\n", " ") for c in cols) + "\n")
    counts = {}
    for rec in records.values():
        counts[rec["status"]] = counts.get(rec["status"], 0) + 1
    previous = read_json(os.path.join(out_dir, "suite.json")) or {}
    ran = [rec for rec in records.values() if not rec.get("skipped")]
    suite_rec = {
        "suite": a.suite, "jobs": a.jobs, "threads_per_run": threads,
        "wall_s_this_invocation": elapsed,
        "runs_executed_this_invocation": len(ran),
        "sum_run_wall_s": sum(rec.get("wall_s", 0.0) for rec in records.values()),
        "estimated_s": total / a.jobs, "counts": counts,
        "finished": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
        "host_cores": os.cpu_count(),
    }
    # The wall time of the invocation that executed every run (nothing current) is the suite's
    # cost; a later invocation that executes nothing keeps it.
    if a.only:
        suite_rec["full_wall_s"] = None  # a part of the suite says nothing about the whole
        suite_rec["only"] = " ".join(a.only)
    elif len(ran) == len(runs):
        suite_rec["full_wall_s"] = elapsed
    elif not ran and previous.get("suite") == a.suite and not previous.get("only"):
        suite_rec["full_wall_s"] = previous.get("full_wall_s")  # nothing changed since
    else:
        suite_rec["full_wall_s"] = None  # part rerun: the suite was not timed as a whole
    write_json(os.path.join(out_dir, "suite.json"), suite_rec)
    log(f"runs done in {elapsed:.1f} s: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    if _stop.is_set():
        log("interrupted; run again to resume")
        return 130

    res = suites.RESOLUTION[a.suite]
    status = 0
    p = subprocess.run([analyze, os.path.join(out_dir, "manifest.tsv"), "--out",
                        os.path.join(out_dir, "analysis.json"), "--t-min", str(res.t_min),
                        "--window", str(res.window), "--exclude-from-fits", "convergence"])
    if p.returncode != 0:
        log("caps_analyze failed")
        return 1
    if not a.no_report:
        t1 = time.monotonic()
        p = subprocess.run([sys.executable, os.path.join(ROOT, "validation", "make_report.py"),
                            os.path.join(out_dir, "analysis.json"),
                            os.path.join(out_dir, "suite.json"), "--out", report_dir])
        if p.returncode != 0:
            log("report failed")
            return 1
        log(f"report: {os.path.join(report_dir, 'index.html')} ({time.monotonic() - t1:.1f} s)")
    bad = {k: v for k, v in counts.items() if k != "ok"}
    if bad:
        log("some runs did not succeed: " + ", ".join(f"{v} {k}" for k, v in sorted(bad.items())))
        status = 1
    return status


if __name__ == "__main__":
    sys.exit(main())
