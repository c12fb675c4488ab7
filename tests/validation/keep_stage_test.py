#!/usr/bin/env python3
"""validation/keep_stage.py on a synthetic stage: a finished run is copied with its HDF5 data
equal (gzip, lossless) and without snapshots, flow fields, checkpoints or temporary files; a run
without a final status is skipped and leaves the kept copy it would replace; unknown suites and
prefixes are refused. Run by ctest (Validation.keep_stage)."""
import json
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "validation"))
import suites  # noqa: E402

KEEP = os.path.join(ROOT, "validation", "keep_stage.py")
fail = []


def check(what, ok):
    if not ok:
        fail.append(what)


def make_run(folder, status, value):
    os.makedirs(os.path.join(folder, "h_1.5"), exist_ok=True)
    with open(os.path.join(folder, "run.json"), "w") as f:
        json.dump({"status": status}, f)
    for rel in ("diagnostics.h5", "h_1.5/diagnostics.h5", "snapshots.h5", "flow.h5", "checkpoint.h5"):
        with h5py.File(os.path.join(folder, rel), "w") as h:
            h.attrs["run_id"] = "abc"
            g = h.create_group("diagnostics")
            g.create_dataset("t", data=np.linspace(0, 1, 50))
            g.create_dataset("D", data=np.full(50, value))
            h.create_dataset("scalar", data=3.0)
    open(os.path.join(folder, "stdout.txt"), "w").write("log\n")
    open(os.path.join(folder, "run.json.tmp"), "w").write("{}")


with tempfile.TemporaryDirectory() as tmp:
    ids = [r.id for r in suites.runs("smoke")][:2]
    scratch, dest = os.path.join(tmp, "scratch"), os.path.join(tmp, "dest")
    make_run(os.path.join(scratch, "smoke", "runs", ids[0]), "ok", 0.25)
    make_run(os.path.join(scratch, "smoke", "runs", ids[1]), "running", 0.5)
    make_run(os.path.join(dest, "smoke", "runs", ids[1]), "ok", 0.75)  # kept earlier
    p = subprocess.run([sys.executable, KEEP, scratch, dest, "smoke", ids[0], ids[1]],
                       capture_output=True, text=True)
    check(f"exit 0 ({p.returncode}: {p.stderr})", p.returncode == 0)
    kept = os.path.join(dest, "smoke", "runs", ids[0])
    names = sorted(os.path.relpath(os.path.join(r, f), kept) for r, _, fs in os.walk(kept) for f in fs)
    check(f"kept files {names}", names == ["diagnostics.h5", "h_1.5/diagnostics.h5", "run.json", "stdout.txt"])
    with h5py.File(os.path.join(kept, "h_1.5", "diagnostics.h5"), "r") as h:
        check("data equal", np.array_equal(h["diagnostics/D"][()], np.full(50, 0.25))
              and np.array_equal(h["diagnostics/t"][()], np.linspace(0, 1, 50)) and h["scalar"][()] == 3.0)
        check("compressed", h["diagnostics/D"].compression == "gzip")
        check("attributes kept", h.attrs["run_id"] == "abc")
    with h5py.File(os.path.join(dest, "smoke", "runs", ids[1], "diagnostics.h5"), "r") as h:
        check("a running run leaves the kept copy", h["diagnostics/D"][0] == 0.75)
    check("summary line", "1 runs kept, 1 skipped" in p.stdout)
    # --exact: a whole id only (the first id less its last character matches nothing).
    q = subprocess.run([sys.executable, KEEP, scratch, dest, "smoke", ids[0][:-1], "--exact"],
                       capture_output=True, text=True)
    check(f"--exact with a partial id refused ({q.returncode})", q.returncode == 2)
    q = subprocess.run([sys.executable, KEEP, scratch, dest, "smoke", ids[0], "--exact"],
                       capture_output=True, text=True)
    check(f"--exact with the id keeps it ({q.stdout.strip()})", "1 runs kept, 0 skipped, of 1" in q.stdout)
    for args in (["nosuch", "fig"], ["smoke", "no_such_prefix"]):
        q = subprocess.run([sys.executable, KEEP, scratch, dest, *args], capture_output=True, text=True)
        check(f"{args} refused with exit 2 ({q.returncode})", q.returncode == 2 and q.stderr.count("\n") == 1)

print("\n".join("FAIL: " + f for f in fail) or "keep_stage: all checks passed")
sys.exit(1 if fail else 0)
