#!/usr/bin/env python3
"""Effective hydrodynamic radius of the kernel-smeared membrane, per kernel, from stiff held
capsules at mid-channel (validation/ft/retraction_calibration.sh): S12 averaged over the last
time unit of each run, S12(ε → 0) by linear extrapolation from ε = 0.02, 0.01, the box's share (caps_box_strain) removed, then
a_e = (S12 / ((10/3)π))^(1/3) = 1 + cΔ and the calibrated retraction r = c (for r = 0 runs);
for runs at r > 0 the residual a_e - 1 in cells. Prints one line per kernel and retraction:
"KERNEL r_calibrated c S12_0 S12(0.02) S12(0.01) noise box_factor a_e".
Usage: retraction_calibration.py OUTDIR CELLS
"""
import json
import math
import pathlib
import re
import subprocess
import sys

import h5py
import numpy as np

out, n = pathlib.Path(sys.argv[1]), int(sys.argv[2])
S_rigid = 10.0 / 3.0 * math.pi
runs = {}
for p in sorted(out.glob(f"n{n}_*_eps*_r*")):
    m = re.match(rf"n{n}_(\w+?)_eps([\d.]+)_r([\d.]+)$", p.name)
    f = p / "diagnostics.h5"
    if not m or not f.exists():
        continue
    q = h5py.File(f)["quasi_steady"]
    if len(q["h"]) == 0:
        continue
    d = h5py.File(next(p.glob("h_*")) / "diagnostics.h5")["diagnostics"]
    t, S = d["t"][()], d["S_mem"][()][:, 0, 1]
    # The mean over the last time unit: S12 wanders by ±0.5 % as the mesh turns through the grid.
    late = t >= t[-1] - 1.0 - 1e-9
    S_mean = float(np.mean(S[late]))
    drift = float(np.std(S[late]) / S_mean)
    L = h5py.File(f).attrs["fronttrack.domain"]
    L = json.loads(L.decode() if isinstance(L, bytes) else L) if not hasattr(L, "__len__") or isinstance(L, (str, bytes)) else list(L)
    runs[(m[1], float(m[3]), float(m[2]))] = (S_mean, drift, L, float(q["h"][0]))

tool = pathlib.Path(__file__).resolve().parents[2] / "build/common/caps_box_strain"
print("# kernel r_calibrated c S12(eps->0) S12(0.02) S12(0.01) noise(rms/mean, last 1.0) box_factor a_e")
for (k, r) in sorted({(k, r) for k, r, _ in runs}):
    if (k, r, 0.02) not in runs or (k, r, 0.01) not in runs:
        continue
    (s2, d2, L, h), (s1, d1, _, _) = runs[(k, r, 0.02)], runs[(k, r, 0.01)]
    S0 = 2.0 * s1 - s2  # linear in ε
    box = 1.0
    if tool.exists():
        txt = subprocess.run([str(tool), str(S0), str(h), *map(str, L)], capture_output=True,
                             text=True, check=True).stdout
        box = 1.0 + float(re.search(r"relative (\S+)", txt)[1])
    a_e = (S0 / box / S_rigid) ** (1.0 / 3.0)
    delta = L[0] / n  # Δ = L_x/N_x (cubic cells)
    c = (a_e - 1.0) / delta
    print(f"{k} {r + c:.3f} {c:.4f} {S0:.4f} {s2:.4f} {s1:.4f} {max(abs(d1), abs(d2)):.1e} "
          f"{box:.5f} {a_e:.5f}")
