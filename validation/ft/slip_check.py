#!/usr/bin/env python3
"""Held FT points with and without the slip correction (fronttrack/slip_correction.hpp) against the BEM.

usage: slip_check.py DIR [--out FILE.md]      (run from the repository root, with build/ built)
       (--out also writes FILE.json, the same rows, which the report's cross-check section reads)

DIR holds `ft_held_front` outputs named n<cells>_<eps>_<h>_<plain|slip>_diag.txt (`validation/ft/slip_check.sh DIR`
makes them: NH, λ = 1, 2562 nodes, the paper's box, Re = 0.05, held at h for t′ = 40). Per point and run:
the means over t′ = 20–40 of V_lat, V_slip, S₂₂ (S_mem) and D, and V_lat's rms about its mean; the box's
share ΔV of each run from its own mean stresslet (common/theory/box_correction through caps_box_correction,
as box_table.py does); the compared value V − ΔV − inertia, with the inertial share (Re 0.05 against 0.005)
of validation/results/acceptance.json, measured without the correction at Δ = a/6.4 and taken as it is;
the BEM value and tolerances of acceptance.json; the fraction of triangles with a compressive τ₂ at t′ = 40
(membrane_state.py). Where three grids ran, the observed order of S₂₂ from them.
Python 3 with numpy and h5py.
"""
import glob
import json
import math
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import box_table  # noqa: E402
import membrane_state  # noqa: E402

BOX_RUN = "validation/results/paper/runs/fig05_ft_eps0.6/diagnostics.h5"  # the paper's box, its attributes
TOL = {"v_lat": 0.05, "v_slip": 0.10, "S22": 0.10, "D": 0.03}


def window(path, t0=20.0, t1=40.0):
    d = np.loadtxt(path)
    if d.ndim != 2 or d.shape[1] != 16:
        sys.exit(f"slip_check.py: {path} is not an ft_held_front diagnostics file (16 columns)")
    w = (d[:, 0] >= t0 - 1e-9) & (d[:, 0] <= t1 + 1e-9)
    if w.sum() < 5:
        sys.exit(f"slip_check.py: {path} has fewer than 5 samples in t′ = {t0:g}–{t1:g}")
    m = d[w].mean(axis=0)
    return {"D": m[1], "S": m[3:12].reshape(3, 3), "S22": m[7], "v_lat": m[12], "v_slip": m[13],
            "v_lat_rms": d[w, 12].std() / abs(m[12])}


def compressed(prefix, T=40):
    tri = np.loadtxt(prefix + "_tri.txt", dtype=int)
    s = membrane_state.state(tri, np.loadtxt(prefix + "_t0.txt"), np.loadtxt(f"{prefix}_t{T}.txt"))
    return s["frac. τ₂ < 0"]


def main(argv):
    if not argv or argv[0].startswith("-"):
        sys.exit(__doc__.split("\n\n")[1])
    folder, out = argv[0], None
    if len(argv) == 3 and argv[1] == "--out":
        out = argv[2]
    elif len(argv) != 1:
        sys.exit("usage: slip_check.py DIR [--out FILE.md]")
    acc = {(r["eps"], r["h"], r["quantity"]): r for r in json.load(open("validation/results/acceptance.json"))}
    runs = {}
    for p in glob.glob(os.path.join(folder, "n*_*_*_*_diag.txt")):
        m = re.fullmatch(r"n(\d+)_([0-9.]+)_([0-9.]+)_(plain|slip)_diag\.txt", os.path.basename(p))
        if m:
            runs[(float(m[2]), float(m[3]), int(m[1]), m[4])] = p
    if not runs:
        sys.exit(f"slip_check.py: no n<cells>_<eps>_<h>_<mode>_diag.txt in {folder}")
    lines = ["| ε | h/a | Δ | run | V_lat | V_lat rms | V_slip | S₂₂ | D | τ₂ < 0 at t′ = 40 |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    points = sorted({(e, h) for e, h, _, _ in runs})
    rows = []
    for e, h in points:
        bem = {q: acc[(e, h, q)]["bem"] for q in ("v_lat", "v_slip", "D")}
        bem["S22"] = acc[(e, h, "S22")]["bem"]
        inertia = {q: acc[(e, h, q)]["inertia"] for q in ("v_lat", "v_slip")}
        s22 = {}
        for (e2, h2, n, mode), p in sorted(runs.items(), key=lambda kv: (kv[0][2], kv[0][3])):
            if (e2, h2) != (e, h):
                continue
            w = window(p)
            share = box_table.share_at(BOX_RUN, h, w["S"])
            cmp_ = {"v_lat": w["v_lat"] - share["dV_lat"] - inertia["v_lat"],
                    "v_slip": w["v_slip"] - share["dV_slip"] - inertia["v_slip"], "S22": w["S22"], "D": w["D"]}
            rel = {q: cmp_[q] / bem[q] - 1.0 for q in cmp_}
            s22.setdefault(mode, {})[n] = w["S22"]

            def cell(q, fmt):
                flag = "" if abs(rel[q]) <= TOL[q] else " ✗"
                return f"{cmp_[q]:{fmt}} ({100 * rel[q]:+.1f} %{flag})"
            frac = compressed(p[:-len("_diag.txt")])
            rows.append({"eps": e, "h": h, "cells": n, "spacing": f"a/{n / 10:g}", "mode": mode,
                         "v_lat_rms": w["v_lat_rms"], "compressed": frac,
                         **{q: cmp_[q] for q in cmp_}, **{f"bem_{q}": bem[q] for q in bem},
                         **{f"rel_{q}": rel[q] for q in rel}, **{f"tol_{q}": TOL[q] for q in TOL}})
            lines.append(f"| {e:g} | {h:g} | a/{n / 10:g} | {mode} | {cell('v_lat', '.5f')} | {100 * w['v_lat_rms']:.1f} % | "
                         f"{cell('v_slip', '.5f')} | {cell('S22', '.3f')} | {cell('D', '.4f')} | {100 * frac:.1f} % |")
        lines.append(f"| {e:g} | {h:g} | | BEM | {bem['v_lat']:.5f} | | {bem['v_slip']:.5f} | {bem['S22']:.3f} | {bem['D']:.4f} | |")
        for mode, seq in s22.items():
            if all(n in seq for n in (64, 96, 128)):
                a, b, c = seq[64], seq[96], seq[128]
                if (a - b) * (b - c) > 0:
                    # Δ ratios 1.5 and 4/3: solve (a − b)/(b − c) = (1.5^p − 1)/(1 − (3/4)^p) for p by bisection.
                    f = lambda p: (1.5 ** p - 1) / (1 - 0.75 ** p) - (a - b) / (b - c)  # noqa: E731
                    lo, hi = 0.05, 8.0
                    if f(lo) * f(hi) < 0:
                        for _ in range(80):
                            mid = 0.5 * (lo + hi)
                            lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
                        lines.append(f"|  |  |  | {mode}: S₂₂ order {0.5 * (lo + hi):.2f} (a/6.4, a/9.6, a/12.8) | | | | | | |")
    text = ("Held FT points (NH, λ = 1, 2562 nodes, paper box 10 × 10 × 5, Re = 0.05; means over t′ = 20–40) "
            "without (plain) and with the slip correction (slip), against the BEM of `validation/results/acceptance.md`. "
            "V_lat and V_slip: the run's value less its box share (from its own mean S) and less the inertial share "
            "of acceptance.json; S₂₂ and D as measured. Relative to the BEM in brackets; ✗: outside the acceptance "
            "tolerance (V_lat 5 %, V_slip 10 %, S₂₂ 10 %, D 3 %), which is set for grid-extrapolated FT values, "
            "not for one grid.\n\n" + "\n".join(lines) + "\n")
    print(text)
    if out:
        with open(os.path.splitext(out)[0] + ".json", "w") as f:
            json.dump(rows, f, indent=1)
        with open(out, "w") as f:
            f.write("# Slip correction: held points against the BEM\n\nRegenerated by `validation/ft/slip_check.sh DIR` (the held runs) and `validation/ft/slip_check.py DIR --out FILE`.\n\n" + text)


if __name__ == "__main__":
    main(sys.argv[1:])
