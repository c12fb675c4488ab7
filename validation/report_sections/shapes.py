"""Fig. 2: the capsule's shape in the shear plane at the seed's times, from the snapshots of the
Figs. 2-4 releases (both solvers). The cross-sections are kept in RESULTS/fig02_shapes.json
once read, so that the report can be rebuilt where the snapshots (not committed) are absent."""
import json
import os

import matplotlib.pyplot as plt

from membrane_mesh import unwrap
from report_sections.common import LABEL

TIMES = (0.0, 1.0, 3.0, 10.0, 20.0, 50.0)  # the seed names t' = 1, 3 and 50 in its §4.1
CACHE = "fig02_shapes.json"


def _section_of(x, tri, zc):
    """Segments where the plane z = zc cuts the triangles: [[x1, y1, x2, y2], ...]."""
    segs = []
    for t in tri:
        pts = []
        for i, j in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            a, b = x[i], x[j]
            da, db = a[2] - zc, b[2] - zc
            if (da < 0) != (db < 0):
                s = da / (da - db)
                pts.append((a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])))
        if len(pts) == 2:
            segs.append([pts[0][0], pts[0][1], pts[1][0], pts[1][1]])
    return segs


def extract(run_dir, box):
    """{t: {"xc", "yc", "segments"}} at TIMES from run_dir/snapshots.h5; {} without it."""
    path = os.path.join(run_dir, "snapshots.h5")
    if not os.path.exists(path):
        return {}
    import h5py  # only where snapshots are read
    import numpy as np
    out = {}
    with h5py.File(path, "r") as f:
        steps = {float(f[k].attrs["time"]): k for k in f if k.startswith("step_")}
        for t in TIMES:
            near = min(steps, key=lambda s: abs(s - t)) if steps else None
            if near is None or abs(near - t) > 0.26:
                continue
            g = f[steps[near]]
            tri = np.asarray(g["tri"]).tolist()
            xa = unwrap(np.asarray(g["x"]), box, tri)
            x = xa.tolist()
            c = xa.mean(axis=0)
            out[f"{t:g}"] = {"t": near, "xc": float(c[0]), "yc": float(c[1]),
                             "segments": _section_of(x, tri, float(c[2]))}
    return out


def _releases(rep):
    return [r for r in rep.runs if r.get("figure") == "fig03_04" and r["params"].get("wall", True)
            and abs(r["params"]["h0"] - 1.2) < 1e-9 and not r["id"].startswith("results_")]


def load(rep):
    cache = os.path.join(rep.results, CACHE) if rep.results else None
    shapes = {}
    if cache and os.path.exists(cache):
        with open(cache) as f:
            shapes = json.load(f)
    changed = False
    for r in _releases(rep):
        d = r.get("dir")
        if not d or not rep.results:
            continue
        box = None
        if r["params"]["solver"].startswith("ftcapsule"):
            box = [float(v) for v in r["params"]["domain"].strip("[]").split(",")]
        got = extract(os.path.join(rep.results, d), box)
        if got:
            shapes[r["id"]] = {"solver": r["params"]["solver"], "shapes": got}
            changed = True
    if cache and changed:
        with open(cache, "w") as f:
            json.dump(shapes, f)
    return shapes


def fig02(rep):
    rep.section("Fig. 2: shapes in the shear plane during the migration (NH, ε = 0.6, h0/a = 1.2)", "fig02")
    shapes = load(rep)
    runs = [(rid, s) for rid, s in sorted(shapes.items()) if s["shapes"]]
    if not runs:
        rep.add("p", "No snapshots of the Figs. 2-4 releases in this suite (run.snapshot_interval = 0).")
        return
    times = [f"{t:g}" for t in TIMES if any(f"{t:g}" in s["shapes"] for _, s in runs)]
    fig, ax = plt.subplots(len(runs), len(times), figsize=(2.1 * len(times), 2.4 * len(runs)),
                           squeeze=False, sharey=True)
    for i, (rid, s) in enumerate(runs):
        k = "ft" if s["solver"].startswith("ftcapsule") else "bem"
        for j, t in enumerate(times):
            a = ax[i][j]
            sh = s["shapes"].get(t)
            if sh:
                for x1, y1, x2, y2 in sh["segments"]:
                    a.plot([x1 - sh["xc"], x2 - sh["xc"]], [y1, y2], "-", color="C0" if k == "bem" else "C1", lw=1.2)
                a.plot([0], [sh["yc"]], "k+", ms=5)
                a.set_title(f"{LABEL[k]}, t′ = {sh['t']:g}, h/a = {sh['yc']:.2f}")
            a.axhline(0, color="k", lw=2)
            a.set(xlim=(-2.6, 2.6), ylim=(-0.1, 4.6), aspect="equal", xlabel="(x − x_c)/a")
            if j == 0:
                a.set_ylabel("y/a")
    rep.save(fig, "fig02.png", "Fig. 2: cross-sections z = z_c of the membrane at t′ = "
             + ", ".join(times) + " (BEM top row if both; the thick line is the wall, + the centroid). "
             "The seed: symmetric ellipsoid at t′ = 1, a tail toward the wall after t′ = 3, "
             "nearly symmetric again at h/a ≈ 3.0 at t′ = 50.")
