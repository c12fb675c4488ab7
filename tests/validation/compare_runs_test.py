#!/usr/bin/env python3
"""validation/compare_runs.py: identical runs pass; a value one ulp off, a missing dataset or a
missing file fails; a differing attribute (run time) does not count; a differing run's held
(quasi_steady) change is max |new − old| / max |old| of each column. Run by ctest
(Validation.compare_runs)."""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "validation", "compare_runs.py")
fail = []


def write(root, rid, vy, attr, with_height=True, v_lat=(0.02, 0.04), period=(np.nan, 3.0)):
    d = os.path.join(root, rid)
    os.makedirs(os.path.join(d, "h_2"), exist_ok=True)
    open(os.path.join(d, "run.json"), "w").write("{}")
    with h5py.File(os.path.join(d, "diagnostics.h5"), "w") as f:
        f.attrs["wall_seconds"] = attr
        f.create_group("diagnostics")["vy"] = vy
        q = f.create_group("quasi_steady")
        q["v_lat"] = np.array(v_lat)
        q["tank_treading_period"] = np.array(period)
    if with_height:
        with h5py.File(os.path.join(d, "h_2", "diagnostics.h5"), "w") as f:
            f.create_group("diagnostics")["t"] = np.arange(3.0)


def run(new, old, out=None):
    r = subprocess.run([sys.executable, TOOL, new, old], capture_output=True, text=True)
    if out is not None:
        out.append(r.stdout)
    return r.returncode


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
    # v_lat 0.02 → 0.02001: |Δ| = 1e-5 over max |old| = 0.04, 2.5e-4.
    write(new, "a", v, 1.0, v_lat=(0.02001, 0.04))
    text = []
    if run(new, old, text) != 1 or "held change: v_lat 0.00025" not in text[0] \
            or "largest held change: v_lat 0.00025 (a)" not in text[0]:
        fail.append("a held change must be reported as max |new - old| / max |old|: " + text[0])
    if "tank_treading_period 0" not in text[0]:
        fail.append("an unchanged column with a NaN must show 0: " + text[0])
    write(new, "a", v, 1.0, period=(2.0, 3.0))
    text = []
    run(new, old, text)
    if "tank_treading_period inf" not in text[0]:
        fail.append("a NaN that became a number must show inf: " + text[0])
    if run(new, os.path.join(tmp, "none")) != 2:
        fail.append("a missing folder is bad input (exit 2)")

print("\n".join(fail) if fail else "compare_runs: all checks passed")
sys.exit(1 if fail else 0)
