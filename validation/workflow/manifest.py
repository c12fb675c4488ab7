#!/usr/bin/env python3
"""OUT/manifest.tsv (the runs for caps_analyze) and OUT/suite.json (counts and wall times for
the report) from each run's run.json: the job of the Snakefile's rule `manifest`.

usage: manifest.py SUITE OUT [--only TEXT]... [--started FILE]
       manifest.py SUITE OUT --check [--report DIR]

--started names the file in which the workflow recorded when and how this invocation began
(executor, jobs at a time, threads); the suite's wall time is measured from there when every
run executed in this invocation.
--check prints the suite's counts from OUT/suite.json and exits with 1 when a run did not end
ok (the suite's exit status).
"""
import argparse
import json
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "validation"))
import suites  # noqa: E402

COLUMNS = ["id", "figure", "solver", "dir", "file", "status", "exit_code", "wall_s", "threads",
           "skipped", "message", "overrides", "finished", "current"]


def current(out, rid, rec):
    """1 when the run's record holds the hash of its params file (this suite definition and
    binary), 0 when it is an older result, "" without a params file."""
    params = read_json(os.path.join(out, "params", rid + ".json"))
    if not params or not rec:
        return ""
    return int(rec.get("hash") == params.get("hash"))


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def check(suite, out, report):
    counts = read_json(os.path.join(out, "suite.json"))["counts"]
    if report:
        print(f"[{suite}] report: {os.path.join(report, 'index.html')}")
    bad = {k: v for k, v in counts.items() if k != "ok"}
    if bad:
        print(f"[{suite}] some runs did not succeed: "
              + ", ".join(f"{v} {k}" for k, v in sorted(bad.items())), file=sys.stderr)
        return 1
    print(f"[{suite}] all {sum(counts.values())} runs ok")
    return 0


def busy_wall_s(records):
    """Seconds during which at least one of the runs was executing: the length of the union of
    their [finished − wall_s, finished] intervals. For a suite run in stages (or with runs kept
    from earlier invocations) this is its measured wall time, overlaps counted once."""
    spans = sorted((r["finished"] - r["wall_s"], r["finished"]) for r in records
                   if isinstance(r.get("finished"), (int, float)) and isinstance(r.get("wall_s"), (int, float)))
    total, end = 0.0, float("-inf")
    for a, b in spans:
        if b > end:
            total += b - max(a, end)
            end = b
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("suite", choices=sorted(suites.RESOLUTION))
    ap.add_argument("out")
    ap.add_argument("--only", action="append", default=[])
    ap.add_argument("--started")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--report")
    a = ap.parse_args()
    out = os.path.abspath(a.out)
    if a.check:
        return check(a.suite, out, a.report)
    runs = [r for r in suites.runs(a.suite) if not a.only or any(t in r.id for t in a.only)]
    invocation = (read_json(a.started) or {}) if a.started else {}
    started = invocation.get("started")
    records = {r.id: read_json(os.path.join(out, "runs", r.id, "run.json")) or {} for r in runs}
    # A run executed in this invocation when its record was finished after the start.
    ran = [r.id for r in runs if started and records[r.id].get("finished", 0) >= started]

    with open(os.path.join(out, "manifest.tsv"), "w") as f:
        f.write("\t".join(COLUMNS) + "\n")
        for c in suites.COMMITTED:
            path = os.path.join(ROOT, c.file)
            row = [c.id, c.figure, "", os.path.dirname(os.path.relpath(path, out)),
                   os.path.relpath(path, out), "ok", "", f"{c.wall_s:.2f}", "", 1,
                   "committed result: " + c.note, "", "", ""]
            f.write("\t".join(str(x) for x in row) + "\n")
        for r in runs:
            rec = records[r.id]
            row = {"id": r.id, "figure": r.figure, "solver": r.solver,
                   "dir": os.path.join("runs", r.id), "file": "",
                   "status": rec.get("status", "missing"),
                   "exit_code": rec.get("exit_code", ""), "wall_s": f"{rec.get('wall_s', 0.0):.2f}",
                   "threads": rec.get("threads", ""), "skipped": int(r.id not in ran),
                   "message": rec.get("message", ""), "overrides": " ".join(r.overrides()),
                   "finished": time.strftime("%Y-%m-%d %H:%M", time.gmtime(rec["finished"]))
                   if rec.get("finished") else "",
                   "current": current(out, r.id, rec)}
            f.write("\t".join(str(row[c]).replace("\t", " ").replace("\n", " ") for c in COLUMNS) + "\n")

    counts = {}
    for rec in records.values():
        counts[rec.get("status", "missing")] = counts.get(rec.get("status", "missing"), 0) + 1
    estimate = sum(suites.estimate_seconds(r, suites.case_values(ROOT, r.case)) for r in runs)
    jobs = max(1, invocation.get("jobs") or 1)
    now = time.time()
    previous = read_json(os.path.join(out, "suite.json")) or {}
    rec = {
        "suite": a.suite, "executor": invocation.get("executor", "local"), "jobs": jobs,
        "threads_per_run": invocation.get("threads", 1),
        "wall_s_this_invocation": now - started if started else None,
        "runs_executed_this_invocation": len(ran),
        "resumed_runs": sum(1 for r in records.values() if r.get("resumed")),
        "sum_run_wall_s": sum(r.get("wall_s", 0.0) for r in records.values()),
        "sum_run_cpu_s": sum(r.get("cpu_s", 0.0) for r in records.values()),
        "busy_wall_s": busy_wall_s(records.values()),
        "estimated_s": estimate / jobs,
        "counts": counts,
        "finished": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime(now)),
        "host_cores": os.cpu_count(),
    }
    # The wall time of an invocation that executed every run is the suite's cost; a later one
    # that executes some of them says nothing about the whole.
    if a.only:
        rec["full_wall_s"] = None
        rec["only"] = " ".join(a.only)
    elif started and len(ran) == len(runs):
        rec["full_wall_s"] = now - started
    elif not ran and previous.get("suite") == a.suite and not previous.get("only"):
        rec["full_wall_s"] = previous.get("full_wall_s")
    else:
        rec["full_wall_s"] = None
    tmp = os.path.join(out, "suite.json.tmp")
    with open(tmp, "w") as f:
        json.dump(rec, f, indent=1)
        f.write("\n")
    os.replace(tmp, os.path.join(out, "suite.json"))
    print(f"[{a.suite}] {len(runs)} runs ({len(ran)} in this invocation): "
          + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
