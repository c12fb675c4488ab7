#!/usr/bin/env python3
"""validation/ft/series_windows.py: window means of a synthetic held series with a known linear
drift, the change from the second window to the last, and exit 2 on a missing series. Run by
ctest (Validation.series_windows)."""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "validation", "ft", "series_windows.py")
sys.path.insert(0, os.path.dirname(TOOL))
import series_windows  # noqa: E402

fail = []
with tempfile.TemporaryDirectory() as tmp:
    run = os.path.join(tmp, "run")
    os.makedirs(os.path.join(run, "h_1.5"))
    t = np.arange(0.0, 80.0 + 1e-9, 0.5)  # 161 samples; windows of 20 hold 40 each
    n = len(t)
    S = np.zeros((n, 3, 3))
    S[:, 1, 1] = -5.0
    with h5py.File(os.path.join(run, "h_1.5", "diagnostics.h5"), "w") as f:
        d = f.create_group("diagnostics")
        d["t"] = t
        d["vy"] = 0.05 + 1e-4 * t  # drifts
        d["v_slip"] = np.full(n, 0.1)
        d["D"] = 0.3 + 0.01 * np.sin(2 * np.pi * t / 4.0)  # five whole periods a window: mean 0.3
        d["S_mem"] = S
        d["S_vrat"] = np.zeros((n, 3, 3))
        d["area"] = np.full(n, 12.6)
        d["volume"] = np.full(n, 4.19)
    rows = series_windows.windows(run, 1.5, 20.0)
    if [(a, b) for a, b, _ in rows] != [(0, 20), (20, 40), (40, 60), (60, 80)]:
        fail.append(f"windows: {[(a, b) for a, b, _ in rows]}")
    # The mean of 0.05 + 1e-4 t over t = 20, 20.5, ..., 39.5 is 0.05 + 1e-4 · 29.75.
    if abs(rows[1][2]["v_lat"] - (0.05 + 1e-4 * 29.75)) > 1e-12:
        fail.append(f"window mean of v_lat: {rows[1][2]['v_lat']}")
    if abs(rows[2][2]["D"] - 0.3) > 1e-12 or abs(rows[0][2]["S22"] + 5.0) > 1e-12:
        fail.append("window means of D or S22")
    out = subprocess.run([sys.executable, TOOL, run, "1.5"], capture_output=True, text=True)
    want = (0.05 + 1e-4 * 69.75) / (0.05 + 1e-4 * 29.75) - 1
    if out.returncode != 0 or f"v_lat {want:+.2%}" not in out.stdout or "v_slip +0.00%" not in out.stdout:
        fail.append("change line: " + out.stdout + out.stderr)
    if subprocess.run([sys.executable, TOOL, run, "2.0"], capture_output=True).returncode != 2:
        fail.append("a missing height must exit 2")

print("\n".join(fail) if fail else "series_windows: all checks passed")
sys.exit(1 if fail else 0)
