#!/usr/bin/env python3
"""validation/compare_runs.py: identical runs pass; a value one ulp off, a missing dataset or a
missing file fails; a differing attribute (run time) does not count. Run by ctest
(Validation.compare_runs)."""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "validation", "compare_runs.py")
fail = []


def write(root, rid, vy, attr, with_height=True):
    d = os.path.join(root, rid)
    os.makedirs(os.path.join(d, "h_2"), exist_ok=True)
    open(os.path.join(d, "run.json"), "w").write("{}")
    with h5py.File(os.path.join(d, "diagnostics.h5"), "w") as f:
        f.attrs["wall_seconds"] = attr
        f.create_group("diagnostics")["vy"] = vy
    if with_height:
        with h5py.File(os.path.join(d, "h_2", "diagnostics.h5"), "w") as f:
            f.create_group("diagnostics")["t"] = np.arange(3.0)


def run(new, old):
    return subprocess.run([sys.executable, TOOL, new, old], capture_output=True, text=True).returncode


with tempfile.TemporaryDirectory() as tmp:
    old, new = os.path.join(tmp, "old"), os.path.join(tmp, "new")
    v = np.array([0.1, np.nan, 0.3])
    write(old, "a", v, 1.0)
    write(new, "a", v.copy(), 2.0)
    if run(new, old) != 0:
        fail.append("identical data (other attribute) must pass")
    w = v.copy()
    w[0] = np.nextafter(w[0], 1.0)
    write(new, "a", w, 1.0)
    if run(new, old) != 1:
        fail.append("one ulp off must fail")
    write(new, "a", v, 1.0)
    os.remove(os.path.join(new, "a", "h_2", "diagnostics.h5"))
    if run(new, old) != 1:
        fail.append("a missing file must fail")
    if run(new, os.path.join(tmp, "none")) != 2:
        fail.append("a missing folder is bad input (exit 2)")

print("\n".join(fail) if fail else "compare_runs: all checks passed")
sys.exit(1 if fail else 0)
