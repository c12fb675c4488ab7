#!/usr/bin/env python3
"""Table of validation/ft/box_check.sh: held front-tracking points in several boxes, the
measured change of V_slip and V_lat between boxes against the change the box correction
predicts (common/theory/box_correction.hpp, from each run's measured stresslet).
Criterion (fixed before the runs): |predicted - measured| <= 0.2 |measured|.
A held row that ran to t_end without meeting the steadiness test (converged = 0 in /quasi_steady)
enters with the means of held_value.py: each quantity is its mean over the second half of the
height's series; its predicted share is the correction at the mean stresslet of that window (the
share is linear in S, so this is the window's mean share; the acceptance table instead shifts the
mean by the last sample's share). Such a row's error is half the difference of the means over the
two quarters of that window, a rough one-realisation estimate that leaves out the share's own
fluctuation; a measured change gets the root sum of squares of its two rows' errors.
Usage: box_table.py OUTDIR RUN [RUN ...]   (RUN: a folder under OUTDIR with diagnostics.h5)"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import held_value  # noqa: E402

TOL = 0.2
# The capsule's own wall image as a point stresslet (4.17): V_x = −3S₁₂/(32πh²), V_y = −9S₂₂/(64πh²).
# Not part of the box correction; shown because the box also changes S (the images strain the
# capsule), and with S the capsule's own-image drift, which no image sum removes.
OWN = {"v_slip": lambda r: 3 * r["S12"] / (32 * np.pi * r["h"] ** 2),
       "v_lat": lambda r: -9 * r["S22"] / (64 * np.pi * r["h"] ** 2)}


def parts(path):
    """The correction's parts per row, from caps_box_correction (the box of the file)."""
    text = subprocess.run(["./build/common/caps_box_correction", str(path)], check=True,
                          capture_output=True, text=True).stdout.splitlines()
    head = next(i for i, l in enumerate(text) if l.split()[:2] == ["h", "images_x"])
    keys = text[head].split()
    return [dict(zip(keys, map(float, l.split()))) for l in text[head + 1:] if l.strip()]


def share_at(run_file, h, S):
    """The correction's parts for a capsule of stresslet S held at h in the run's box: a one-row
    /quasi_steady file with the run's attributes, through caps_box_correction (so that the share
    of a fluctuating series is taken at its mean S, by linearity its mean share)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "mean.h5"
        with h5py.File(run_file, "r") as src, h5py.File(path, "w") as f:
            for k, v in src.attrs.items():
                f.attrs[k] = v
            d = f.create_group("diagnostics")
            d["t"], d["S_mem"], d["S_vrat"] = [0.0], S[None], np.zeros((1, 3, 3))
            q = f.create_group("quasi_steady")
            for k in ("h", "v_lat", "v_slip", "D", "phi", "tank_treading_period", "converged"):
                q[k] = [h if k == "h" else 0.0]
            q["S_mem"], q["S_vrat"] = S[None], np.zeros((1, 3, 3))
        return parts(path)[0]


def held_mean(row, hist, run_file):
    """Replaces the last-sample values of an unsteady held row by its series means (module doc);
    the row is left as it is when the series is too short for a mean."""
    got = {q: held_value.series_mean(hist.parent.parent, row["h"], q)
           for q in ("v_slip", "v_lat", "D", "S22")}
    if any(v is None for v in got.values()):
        return row
    t0, t1 = got["v_slip"][2], got["v_slip"][3]
    with h5py.File(hist, "r") as f:
        d = f["diagnostics"]
        t = d["t"][()]
        w = t >= t0
        S = (d["S_mem"][()] + d["S_vrat"][()])[w].mean(axis=0)
        series = {q: np.asarray(held_value.SERIES[q](d), dtype=float) for q in got}
    half = t[w] < 0.5 * (t0 + t1)
    errs = {}
    for q, (mean, rms, _, _) in got.items():
        y = series[q][w]
        errs[q] = 0.5 * abs(y[half].mean() - y[~half].mean()) if half.any() and (~half).any() else float("nan")
        row[q] = mean
        row[q + "_rms"] = rms
    row["S11"], row["S12"] = float(S[0, 0]), float(S[0, 1])
    p = share_at(run_file, row["h"], S)
    for c in ("dV_slip", "dV_lat", "images_x", "top_mean", "top_modes", "images_y", "top_y"):
        row[c] = float(p[c])
    row["v_slip_iso"] = row["v_slip"] - row["dV_slip"]
    row["v_lat_iso"] = row["v_lat"] - row["dV_lat"]
    row["err"] = errs
    row["value"] = f"mean t' {t0:g}-{t1:g}"
    return row


def load(outdir, name):
    """The /quasi_steady rows of a run; for a run stopped before it wrote them, the last sample
    of each height's history (converged = 0)."""
    path = Path(outdir) / name / "diagnostics.h5"
    if path.exists() and len(h5py.File(path, "r").get("quasi_steady/h", [])) > 0:
        f = h5py.File(path, "r")
        q = f["quasi_steady"]
        series = [(path, i, {k: q[k][i] for k in q}) for i in range(len(q["h"]))]
    else:
        series = []
        for hist in sorted(Path(outdir, name).glob("h_*/diagnostics.h5")):
            d = h5py.File(hist, "r")["diagnostics"]
            series.append((hist, -1, dict(h=d["yc"][-1], converged=0, v_lat=d["vy"][-1], v_slip=d["v_slip"][-1],
                                          D=d["D"][-1], S_mem=d["S_mem"][-1], S_vrat=d["S_vrat"][-1], t=d["t"][-1])))
        f = h5py.File(series[0][0], "r")
    box = json.loads(f.attrs["fronttrack.domain"])
    cells = json.loads(f.attrs["fronttrack.cells"])
    rows = []
    for file, i, q in series:
        p = parts(file)[i]
        S = q["S_mem"] + q["S_vrat"]
        rows.append(dict(run=name, box=box, cells=cells, Re=float(f.attrs["flow.reynolds"]),
                         h=float(q["h"]), converged=int(q["converged"]), v_lat=float(q["v_lat"]),
                         v_slip=float(q["v_slip"]), D=float(q["D"]), S12=float(S[0][1]), S22=float(S[1][1]),
                         S11=float(S[0][0]), dV_slip=p["dV_slip"], dV_lat=p["dV_lat"], images_x=p["images_x"],
                         top_mean=p["top_mean"], top_modes=p["top_modes"], images_y=p["images_y"],
                         top_y=p["top_y"], v_slip_iso=float(q["v_slip"]) - p["dV_slip"],
                         v_lat_iso=float(q["v_lat"]) - p["dV_lat"]))
        if "t" in q:
            rows[-1]["stopped_at_t"] = float(q["t"])
        elif not rows[-1]["converged"]:  # held to t_end, not steady
            hist = held_value.height_dir(Path(outdir) / name, rows[-1]["h"]) / "diagnostics.h5"
            if hist.exists():
                held_mean(rows[-1], hist, path)
    return rows


def compare(a, b):
    """Box a against box b at one height: measured and predicted changes of V_slip, V_lat."""
    out = dict(a=a["run"], b=b["run"], h=a["h"])
    for v, c in (("v_slip", "dV_slip"), ("v_lat", "dV_lat")):
        meas, pred = a[v] - b[v], a[c] - b[c]
        own = OWN[v](a) - OWN[v](b)
        err = float(np.hypot(a.get("err", {}).get(v, 0.0), b.get("err", {}).get(v, 0.0)))
        out[v] = dict(measured=meas, predicted=pred, ratio=pred / meas if meas else float("nan"),
                      passed=bool(abs(pred - meas) <= TOL * abs(meas)), own_image_change=own,
                      ratio_with_own=(pred + own) / meas if meas else float("nan"),
                      measured_error=err)
    return out


def main():
    outdir, names = sys.argv[1], sys.argv[2:]
    runs = {n: load(outdir, n) for n in names}
    heights = sorted({round(r["h"], 3) for rs in runs.values() for r in rs})
    lines = ["# Box correction against larger boxes", "",
             "Held front-tracking points (validation/ft/box_check.sh); S = S_mem + S_vrat of each run; "
             "ΔV: the box's share predicted by common/theory/box_correction (images + top mean + top modes); "
             "iso = V − ΔV. Criterion: |predicted − measured| ≤ 20 % of |measured|. conv = 0: not steady; "
             "a run stopped before its table enters with its last sample, a row held to t_end with its "
             "series means over the second half (marked *; the correction averaged over the same "
             "samples) and an error of half the difference of the two quarters' means.", "",
             "| box (a) | cells | Re | h | conv | V_slip | V_lat | D | S₁₂ | S₂₂ | images_x | top_mean | top_modes "
             "| ΔV_slip | ΔV_lat | V_slip iso | V_lat iso |", "|" + "---|" * 17]
    for n in names:
        for r in runs[n]:
            lines.append("| {} | {} | {:g} | {:.3f} | {} | {:.5f} | {:.5f} | {:.4f} | {:.3f} | {:.3f} | {:.5f} | "
                         "{:.5f} | {:.5f} | {:.5f} | {:.5f} | {:.5f} | {:.5f} |".format(
                             "×".join(f"{x:g}" for x in r["box"]), "×".join(map(str, r["cells"])), r["Re"],
                             r["h"], str(r["converged"]) + ("*" if "err" in r else ""), r["v_slip"], r["v_lat"], r["D"], r["S12"], r["S22"],
                             r["images_x"], r["top_mean"], r["top_modes"], r["dV_slip"], r["dV_lat"],
                             r["v_slip_iso"], r["v_lat_iso"]))
    comps = []
    for h in heights:
        at = [next((r for r in runs[n] if abs(r["h"] - h) < 1e-3), None) for n in names]
        at = [r for r in at if r is not None]
        pairs = [(at[i], at[i + 1]) for i in range(len(at) - 1)]
        if len(at) > 2:
            pairs.append((at[0], at[-1]))
        comps += [compare(a, b) for a, b in pairs]
    lines += ["", "Own-image change: the point-stresslet drift (4.17) of S_A minus that of S_B (the box changes "
              "the capsule's S, and with it its own wall-induced drift; not part of the correction, shown for the cause).", "",
              "| h | box A → box B | quantity | measured V_A − V_B | predicted ΔV_A − ΔV_B | predicted/measured "
              "| within 20 % | own-image change | (predicted + own)/measured | error of the measured change |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    box_of = {n: "×".join(f"{x:g}" for x in runs[n][0]["box"]) for n in names}
    for c in comps:
        for v, label in (("v_slip", "V_slip"), ("v_lat", "V_lat")):
            d = c[v]
            lines.append(f"| {c['h']:.3f} | {box_of[c['a']]} → {box_of[c['b']]} | {label} | {d['measured']:+.5f} | "
                         f"{d['predicted']:+.5f} | {d['ratio']:.3f} | {'yes' if d['passed'] else 'no'} | "
                         f"{d['own_image_change']:+.5f} | {d['ratio_with_own']:.3f} | "
                         f"{'±%.5f' % d['measured_error'] if d['measured_error'] else '—'} |")
    Path(outdir, "box_check.md").write_text("\n".join(lines) + "\n")
    Path(outdir, "box_check.json").write_text(json.dumps(dict(runs=runs, comparisons=comps), indent=1))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
