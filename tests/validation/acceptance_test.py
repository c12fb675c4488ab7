#!/usr/bin/env python3
"""The acceptance table's BEM mesh extrapolation (validation/ft/acceptance.py, bem_mesh_value)
held values (validation/ft/held_value.py) and the grid step redone for committed rows
(regrid) and the FT grid sequences' extrapolation (grid_sequence.estimate) on synthetic input. Mesh sequences: an exact second-order sequence is extrapolated to
its limit with order 2; a non-monotone one, or one whose observed order is outside [1, 3], is
not extrapolated. Run by ctest (Validation.acceptance)."""
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "validation", "ft"))
from acceptance import bem_mesh_value  # noqa: E402

fail = []
v_inf, C = 0.0213, 0.05
# Edge length halves per level: v(L) = v∞ + C 4^(−L), order 2.
val, err, how = bem_mesh_value({L: v_inf + C * 4.0 ** (-L) for L in (3, 4, 5)})
if abs(val - v_inf) > 1e-14 or "order 2.00" not in how:
    fail.append(f"second order: {val!r} vs {v_inf!r}, {how}")
if abs(err - C * 4.0 ** (-5)) > 1e-14:
    fail.append(f"error should be the extrapolation's change: {err!r}")
# Only the three finest levels count.
val4, _, _ = bem_mesh_value({2: 9.0, 3: v_inf + C / 64, 4: v_inf + C / 256, 5: v_inf + C / 1024})
if abs(val4 - v_inf) > 1e-14:
    fail.append("a fourth, coarser level must not enter")
# Non-monotone: the finest level, error = its last change.
val, err, how = bem_mesh_value({3: 1.0, 4: 1.1, 5: 1.05})
if val != 1.05 or abs(err - 0.05) > 1e-15 or "not extrapolated" not in how:
    fail.append(f"non-monotone: {val}, {err}, {how}")
# Observed order 4 (outside [1, 3]): not extrapolated.
val, err, how = bem_mesh_value({3: 1.0 + 16 ** -3, 4: 1.0 + 16 ** -4, 5: 1.0 + 16 ** -5})
if val != 1.0 + 16 ** -5 or "not extrapolated" not in how:
    fail.append(f"order 4: {val}, {how}")
# Two levels: the finest, error the difference.
val, err, how = bem_mesh_value({3: 2.0, 4: 2.5})
if val != 2.5 or err != 0.5 or how != "finest level":
    fail.append(f"two levels: {val}, {err}, {how}")

# held_value: a steady row is used as it is; an unsteady one by the mean of its series' second
# half (here a fluctuation of ±4 % about 0.02 after a transient), not by its last sample.
import tempfile  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402

from held_value import held_value  # noqa: E402

with tempfile.TemporaryDirectory() as d:
    t = np.arange(0, 30.0001, 0.05)
    vy = 0.02 * (1 + 0.04 * np.sin(2.7 * t)) + 0.01 * np.exp(-t)
    os.makedirs(os.path.join(d, "h_2"))
    with h5py.File(os.path.join(d, "h_2", "diagnostics.h5"), "w") as f:
        g = f.create_group("diagnostics")
        g["t"], g["vy"] = t, vy
    last = float(vy[-1])
    v, fl, how = held_value(d, {"h": 2.0, "converged": 0, "v_lat": last}, "v_lat")
    if abs(v - 0.02) > 2e-4 or not (0.0004 < fl < 0.0007) or "mean" not in how:
        fail.append(f"unsteady row: {v}, {fl}, {how}")
    v, fl, how = held_value(d, {"h": 2.0, "converged": 1, "v_lat": last}, "v_lat")
    if v != last or fl != 0.0:
        fail.append("a steady row must be used as it is")
    # Isolated: shifted by the row's own box share (raw − isolated = 0.003).
    v, _, _ = held_value(d, {"h": 2.0, "converged": 0, "v_lat": last, "v_lat_isolated": last - 0.003},
                         "v_lat_isolated")
    if abs(v - (0.02 - 0.003)) > 2e-4:
        fail.append(f"isolated: {v}")

# regrid (acceptance.py --previous): a committed row whose runs are not at hand gets its FT value
# from the grid file as main() computes it: raw_inf = extrapolated isolated + box, FT compared =
# raw_inf − box − inertia; without a grid entry the finest grid's box-corrected value; the status
# from the row's own tolerance.
from acceptance import regrid  # noqa: E402

row = {"eps": 0.6, "h": 1.5, "quantity": "v_lat", "tolerance": 0.05, "bem": 0.050,
       "ft_raw": 0.061, "box": -0.002, "inertia": 0.0014}
r = regrid(row, {(0.6, 1.5, "v_lat_isolated"): (0.0515, 0.001)})
want = 0.0515 - 0.0014
if abs(r["ft"] - want) > 1e-15 or r["grid"] != "extrapolated" or r["status"] != "pass":
    fail.append(f"regrid isolated: {r['ft']} vs {want}, {r['grid']}, {r['status']}")
if abs(r["grid_share"] - (0.061 + 0.0014 - (0.0515 - 0.002))) > 1e-15:
    fail.append(f"regrid grid share: {r['grid_share']}")
r = regrid(row, {(0.6, 1.5, "v_lat"): (0.0600, 0.001)})  # raw extrapolated: no box added back
if abs(r["ft"] - (0.0600 + 0.002 - 0.0014)) > 1e-15 or r["status"] != "fail":
    fail.append(f"regrid raw: {r['ft']}, {r['status']}")
r = regrid(row, {})
if abs(r["ft"] - (0.061 + 0.002)) > 1e-15 or r["grid"] != "finest grid, not extrapolated" or r["status"] != "fail":
    fail.append(f"regrid without grid entry: {r['ft']}, {r['grid']}, {r['status']}")

# grid_sequence.estimate (FT grid sequences): an exact order-2 sequence on Δ = a/6.4, a/9.6, a/12.8
# is extrapolated to its limit; with a fourth grid the error is the difference of the two
# extrapolations (0 here); an observed order outside [1, 3] (here 0.5 and 4) or a non-monotone
# sequence gives the finest value with the last change as its error.
from grid_sequence import estimate  # noqa: E402

d3 = [1 / 6.4, 1 / 9.6, 1 / 12.8]
e = estimate([0.02 + 0.3 * x ** 2 for x in d3], d3)
if abs(e["value"] - 0.02) > 1e-12 or abs(e["order"] - 2) > 1e-6 or "GCI" not in e["error_estimate"]:
    fail.append(f"grid order 2: {e}")
d4 = d3 + [1 / 16]
e = estimate([0.02 + 0.3 * x ** 2 for x in d4], d4)
if abs(e["value"] - 0.02) > 1e-12 or e["error"] > 1e-12:
    fail.append(f"grid order 2, four grids: {e}")
for p_obs in (0.5, 4.0):
    f3 = [0.02 + 0.3 * x ** p_obs for x in d3]
    e = estimate(f3, d3)
    if e["value"] != f3[-1] or abs(e["error"] - abs(f3[-1] - f3[-2])) > 1e-15 or "outside [1, 3]" not in e["note"]:
        fail.append(f"grid order {p_obs}: {e}")
e = estimate([0.03, 0.02, 0.025], d3)
if e["value"] != 0.025 or e["order"] is not None:
    fail.append(f"grid non-monotone: {e}")

# grid_sequence.py --merge with a finer grid alone: the committed sequence (a/6.4, a/9.6, a/12.8
# of an exact order-2 law at ε = 0.3, h = 2) gains the a/16 run's value, is extrapolated from
# the four grids to the law's limit with the two extrapolations' difference (0) as its error,
# and its old section of the table is replaced, not repeated.
import json  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402

law = {"S22": (-5.3, 40.0), "v_lat": (0.033, 0.5), "v_slip": (0.05, 2.0), "D": (0.42, 0.3),
       "v_lat_isolated": (0.034, 0.5), "v_slip_isolated": (0.03, 1.0)}
value = lambda q, x: law[q][0] + law[q][1] * x ** 2
with tempfile.TemporaryDirectory() as tmp:
    out, runs = os.path.join(tmp, "interface"), os.path.join(tmp, "runs", "eps0.3", "n160")
    os.makedirs(out)
    os.makedirs(runs)
    labels = {"a/6.4": 1 / 6.4, "a/9.6": 1 / 9.6, "a/12.8": 1 / 12.8}
    committed = [{"h": 2.0, "eps": 0.3, "quantity": q, "per_grid": {k: value(q, x) for k, x in labels.items()},
                  "converged": {k: True for k in labels}} for q in law]
    with open(os.path.join(out, "grid_sequence.json"), "w") as f:
        json.dump(committed, f)
    with open(os.path.join(out, "grid_sequence.md"), "w") as f:
        f.write("# Front-tracking grid sequences at held heights\n\n## ε = 0.3\n\n| h | quantity | a/6.4 | a/9.6 | "
                "a/12.8 | order | extrapolated | error |\n|---|---|---|---|---|---|---|---|\n"
                + "".join(f"| 2.00 | {q} | 1 | 1 | 1 | 2 | 1 | 1 |\n" for q in law))
    x = 1 / 16
    with h5py.File(os.path.join(runs, "diagnostics.h5"), "w") as f:
        for k, v in {"fronttrack.domain": "[10.0, 10.0, 5.0]", "particle.capillary": 0.3,
                     "flow.reynolds": 0.05, "fronttrack.kernel": "peskin4",
                     "fronttrack.base_advection": "explicit"}.items():
            f.attrs[k] = v
        q = f.create_group("quasi_steady")
        S = np.zeros((1, 3, 3))
        S[0, 1, 1] = value("S22", x)
        q["S_mem"], q["S_vrat"] = S, np.zeros((1, 3, 3))
        for k in ("v_lat", "v_slip", "D", "v_lat_isolated", "v_slip_isolated"):
            q[k] = [value(k, x)]
        q["h"], q["converged"] = [2.0], [1]
    r = subprocess.run([sys.executable, os.path.join(ROOT, "validation", "ft", "grid_sequence.py"), "--merge",
                        os.path.join(tmp, "runs"), out], capture_output=True, text=True)
    if r.returncode != 0:
        fail.append(f"grid_sequence.py --merge: {r.stderr.strip()}")
    else:
        rows = json.load(open(os.path.join(out, "grid_sequence.json")))
        md = open(os.path.join(out, "grid_sequence.md")).read()
        for row in rows:
            q = row["quantity"]
            if (len(row["per_grid"]) != 4 or abs(row["value"] - law[q][0]) > 1e-9 * max(1, abs(law[q][0]))
                    or row["error"] > 1e-9 or "two finest" not in row.get("error_estimate", "")):
                fail.append(f"merge of a/16 into the committed sequence, {q}: {row}")
        if md.count("## ε = 0.3") != 1 or "from the committed table" not in md:
            fail.append("merge: the ε = 0.3 section was not replaced once")

for f in fail:
    print("FAIL", f)
print("acceptance:", "ok" if not fail else f"{len(fail)} failures")
sys.exit(1 if fail else 0)
