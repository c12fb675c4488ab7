#!/usr/bin/env python3
"""validation/ft/box_table.py on synthetic held runs: a row held to t_end without meeting the
steadiness test enters with the means of its series' second half, the box correction taken at
the window's mean stresslet and an error from the two quarters' means; a steady row is used as
it is; a measured change carries the root sum of squares of its rows' errors. caps_box_correction
is replaced by a stand-in whose share is 0.01 S₁₂ of the row it is given. Run by ctest
(Validation.box_table)."""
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
t = np.arange(403) * 0.1  # t_last = 40.2: window t ≥ 20.1; n − 1 = 402 is not a multiple of 10
KEYS = ("images_x", "top_mean", "top_modes", "dV_slip", "images_y", "top_y", "dV_lat",
        "V_slip_iso", "V_lat_iso")


def stand_in(path):
    """One row per /quasi_steady row, with dV_slip = 0.01 S₁₂ and dV_lat = −0.001 S₂₂."""
    with h5py.File(path, "r") as f:
        q = f["quasi_steady"]
        S = q["S_mem"][()] + q["S_vrat"][()]
        return [dict({k: 0.0 for k in KEYS}, h=float(q["h"][i]), dV_slip=0.01 * S[i, 0, 1],
                     dV_lat=-0.001 * S[i, 1, 1]) for i in range(len(S))]


box_table.parts = stand_in


def make_run(root, name, converged, mean_slip, wiggle, phase):
    d = os.path.join(root, name)
    os.makedirs(os.path.join(d, "h_1.5"))
    # A fluctuation about mean_slip after a transient; its last sample is off the mean.
    vs = mean_slip * (1 + wiggle * np.sin(2.0 * t + phase)) + 0.05 * np.exp(-t)
    S = np.zeros((len(t), 3, 3))
    S[:, 1, 1] = -9.0 * (1 + wiggle * np.cos(2.0 * t + phase)) - 2.0 * np.exp(-t)
    S[:, 0, 1] = S[:, 1, 0] = 11.0 * (1 + wiggle * np.sin(1.3 * t + phase))
    S[:, 0, 0] = 13.0 + np.exp(-t)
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
    return vs, S


def quarters_error(y):
    w = t >= 0.5 * t[-1]
    half = t[w] < 0.5 * (t[w][0] + t[-1])
    return 0.5 * abs(y[w][half].mean() - y[w][~half].mean())


with tempfile.TemporaryDirectory() as root:
    va, Sa = make_run(root, "a", 0, 0.10, 0.1, 0.0)
    vb, Sb = make_run(root, "b", 0, 0.08, 0.2, 1.0)
    make_run(root, "steady", 1, 0.07, 0.1, 0.0)
    (a,), (b,), (c,) = (box_table.load(root, n) for n in ("a", "b", "steady"))
    w = t >= 0.5 * t[-1]
    if abs(a["v_slip"] - va[w].mean()) > 1e-14 or "mean" not in a.get("value", ""):
        fail.append(f"unsteady row: v_slip {a['v_slip']}, not the second half's mean {va[w].mean()}")
    if abs(a["S22"] - Sa[w, 1, 1].mean()) > 1e-12 or abs(a["S12"] - Sa[w, 0, 1].mean()) > 1e-12 \
            or abs(a["S11"] - Sa[w, 0, 0].mean()) > 1e-12:
        fail.append(f"stresslet means: {a['S11']}, {a['S12']}, {a['S22']}")
    # The share at the window's mean S (not at the last sample, nor at a few samples of it).
    if abs(a["dV_slip"] - 0.01 * Sa[w, 0, 1].mean()) > 1e-14 or abs(a["dV_lat"] + 0.001 * Sa[w, 1, 1].mean()) > 1e-14:
        fail.append(f"share: {a['dV_slip']}, {a['dV_lat']}")
    if abs(a["v_slip_iso"] - (a["v_slip"] - a["dV_slip"])) > 1e-15:
        fail.append("isolated = mean − share")
    if abs(a["err"]["v_slip"] - quarters_error(va)) > 1e-15 or a["err"]["v_slip"] == 0.0:
        fail.append(f"error of the mean: {a['err']['v_slip']} vs {quarters_error(va)}")
    if abs(c["v_slip"] - (0.07 * (1 + 0.1 * np.sin(2.0 * t[-1])) + 0.05 * np.exp(-t[-1]))) > 1e-15 \
            or "err" in c or abs(c["dV_slip"] - 0.01 * Sa[-1, 0, 1]) > 1e-14:
        fail.append("a steady row must be used as it is (last sample, its own share)")
    d = box_table.compare(a, b)["v_slip"]
    if abs(d["measured"] - (a["v_slip"] - b["v_slip"])) > 1e-15 \
            or abs(d["measured_error"] - np.hypot(a["err"]["v_slip"], b["err"]["v_slip"])) > 1e-15:
        fail.append(f"change and its error: {d}")

print("\n".join(fail) if fail else "box_table: all checks passed")
sys.exit(1 if fail else 0)
