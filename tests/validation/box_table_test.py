#!/usr/bin/env python3
"""validation/ft/box_table.py on synthetic held runs: a row held to t_end without meeting the
steadiness test enters with the means of its series' second half, the correction averaged over
the same samples and an error from the two quarters; a steady row is used as it is; a measured
change carries the root sum of squares of its rows' errors. caps_box_correction is replaced by a
stand-in whose shares are known. Run by ctest (Validation.box_table)."""
import json
import os
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "validation", "ft"))
import box_table  # noqa: E402

fail = []
t = np.arange(0.0, 40.0001, 0.1)
KEYS = ("images_x", "top_mean", "top_modes", "dV_slip", "images_y", "top_y", "dV_lat",
        "V_slip_iso", "V_lat_iso")


def stand_in(path):
    """One row per /quasi_steady row of a run file, ten per series file (dV_slip = 0.01 m)."""
    if os.path.basename(os.path.dirname(str(path))).startswith("h_"):
        return [dict({k: 0.0 for k in KEYS}, h=1.5, dV_slip=0.01 * m, dV_lat=-0.001)
                for m in range(1, 11)]
    return [dict({k: 0.0 for k in KEYS}, h=1.5, dV_slip=0.5, dV_lat=0.5)]


box_table.parts = stand_in


def make_run(root, name, converged, mean_slip, wiggle):
    d = os.path.join(root, name)
    os.makedirs(os.path.join(d, "h_1.5"))
    # A fluctuation about mean_slip after a transient; its last sample is off the mean.
    vs = mean_slip * (1 + wiggle * np.sin(2.0 * t)) + 0.05 * np.exp(-t)
    S = np.zeros((len(t), 3, 3))
    S[:, 1, 1] = -9.0 * (1 + wiggle * np.cos(2.0 * t))
    S[:, 0, 1] = S[:, 1, 0] = 11.0
    with h5py.File(os.path.join(d, "h_1.5", "diagnostics.h5"), "w") as f:
        g = f.create_group("diagnostics")
        g["t"], g["v_slip"], g["vy"], g["D"] = t, vs, 0.5 * vs, 0.5 + 0 * t
        g["S_mem"], g["S_vrat"] = S, np.zeros_like(S)
    with h5py.File(os.path.join(d, "diagnostics.h5"), "w") as f:
        for k, v in (("fronttrack.domain", [10.0, 10.0, 5.0]), ("fronttrack.cells", [64, 64, 32])):
            f.attrs[k] = json.dumps(v)
        f.attrs["flow.reynolds"] = 0.05
        q = f.create_group("quasi_steady")
        q["h"], q["converged"] = [1.5], np.array([converged], dtype=np.uint8)
        q["v_slip"], q["v_lat"], q["D"] = [vs[-1]], [0.5 * vs[-1]], [0.5]
        q["S_mem"], q["S_vrat"] = S[-1:], np.zeros((1, 3, 3))
    return d


with tempfile.TemporaryDirectory() as root:
    make_run(root, "unsteady", 0, 0.10, 0.1)
    make_run(root, "steady", 1, 0.08, 0.0)
    (a,), (b,) = box_table.load(root, "unsteady"), box_table.load(root, "steady")
    if abs(a["v_slip"] - 0.10) > 2e-3 or "err" not in a or "mean" not in a.get("value", ""):
        fail.append(f"unsteady row: v_slip {a['v_slip']}, not the series mean 0.10")
    # Samples m = 5..10 lie at t ≥ 20: the mean of 0.05 … 0.10.
    if abs(a["dV_slip"] - 0.075) > 1e-12 or abs(a["dV_lat"] + 0.001) > 1e-12:
        fail.append(f"share: {a['dV_slip']}, {a['dV_lat']} (want 0.075, -0.001)")
    if abs(a["v_slip_iso"] - (a["v_slip"] - 0.075)) > 1e-12:
        fail.append("isolated = mean − share")
    if abs(a["S22"] + 9.0) > 0.1 or abs(a["S12"] - 11.0) > 1e-12:
        fail.append(f"stresslet means: {a['S22']}, {a['S12']}")
    if not (0.0 < a["err"]["v_slip"] < 0.003):
        fail.append(f"error of the mean: {a['err']['v_slip']}")
    if abs(b["v_slip"] - (0.08 + 0.05 * np.exp(-40.0))) > 1e-15 or "err" in b or b["dV_slip"] != 0.5:
        fail.append("a steady row must be used as it is")
    c = box_table.compare(a, b)["v_slip"]
    if abs(c["measured"] - (a["v_slip"] - b["v_slip"])) > 1e-15 or c["measured_error"] != a["err"]["v_slip"]:
        fail.append(f"change and its error: {c}")

print("\n".join(fail) if fail else "box_table: all checks passed")
sys.exit(1 if fail else 0)
