#!/usr/bin/env python3
"""Implicit against explicit Couette advection on the Figs. 2–4 case (base_advection_check.sh).

Reads OUTDIR/{implicit,explicit}/diagnostics.h5 and OUTDIR/{implicit,explicit}.time ("wall user
sys" seconds) and writes RESULTS/comparison.{json,md}: h = y_c, D, V_lat, V_slip of both runs at
t' = 10 … 50, their relative differences, and the cost. The acceptance (issue: FT Δt from the
physics) is fixed beforehand: h(t' = 50) and D(t' = 50) within 1 %, with a CPU time at most half
the explicit run's.
"""
import json
import pathlib
import sys

import h5py
import numpy as np

TIMES = [10.0, 20.0, 30.0, 40.0, 50.0]
TOL = 0.01


def load(path):
    with h5py.File(path, "r") as f:
        d = f["diagnostics"]
        run = {k: d[k][:] for k in ("t", "yc", "D", "vy", "v_slip", "dt")}
    # Steps: each output interval is divided into equal steps (fronttrack landing_step), and dt
    # holds the last step of each interval.
    run["steps"] = int(np.round(np.diff(run["t"]) / run["dt"][1:]).sum())
    return run


def at(run, key, t):
    i = int(np.argmin(np.abs(run["t"] - t)))
    if abs(run["t"][i] - t) > 1e-6:
        raise SystemExit(f"base_advection_table: no sample at t' = {t}")
    return float(run[key][i])


def cost(path):
    wall, user, sys_ = (float(x) for x in path.read_text().split()[:3])
    return {"wall_s": wall, "cpu_s": user + sys_}


def held_table(out):
    """The held point's values per step (OUTDIR/held_<base>_dt<dt>), relative to the smallest
    implicit step: the time error of V_lat, V_slip, S22, D."""
    runs = {}
    for p in sorted(out.glob("held_*_dt*")):
        if not (p / "diagnostics.h5").exists():
            continue
        _, base, dt = p.name.split("_", 2)
        with h5py.File(p / "diagnostics.h5", "r") as f:
            q = f["quasi_steady"]
            runs[(base, float(dt[2:]))] = {"v_lat": float(q["v_lat"][0]), "v_slip": float(q["v_slip"][0]),
                                           "S22": float(q["S_mem"][0][1][1]), "D": float(q["D"][0]),
                                           "converged": int(q["converged"][0])}
            dts = h5py.File(p / "h_2" / "diagnostics.h5", "r")["diagnostics"]["dt"][()]
            runs[(base, float(dt[2:]))]["dt_used"] = float(np.max(dts))
    fixed = sorted(k for k in runs if k[0] == "implicit" and k[1] > 0)
    if not fixed:
        return []
    ref = runs[fixed[0]]
    lines = ["", "## Time error at a held point", "",
             "NH ε = 0.1, h = 2, Δ = a/6.4 (64 × 64 × 32), 2562 nodes, held until steady to 1e-3. "
             f"Relative to the implicit step Δt = {fixed[0][1]:g}; the largest step of each run is given.", "",
             "| base advection | Δt | V_lat | V_slip | S22 | D | ΔV_lat | ΔV_slip | ΔS22 | ΔD |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for k in sorted(runs, key=lambda k: (k[0], k[1] if k[1] > 0 else 1e9)):
        r = runs[k]
        d = {q: (r[q] - ref[q]) / abs(ref[q]) for q in ("v_lat", "v_slip", "S22", "D")}
        lines.append(f"| {k[0]} | {('auto, ' if k[1] == 0 else '')}{r['dt_used']:.4g} | {r['v_lat']:.5f} | "
                     f"{r['v_slip']:.5f} | {r['S22']:.4f} | {r['D']:.4f} | {d['v_lat']:+.2%} | "
                     f"{d['v_slip']:+.2%} | {d['S22']:+.2%} | {d['D']:+.2%} |")
    return lines


def main():
    out, res = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    res.mkdir(parents=True, exist_ok=True)
    runs = {m: load(out / m / "diagnostics.h5") for m in ("implicit", "explicit")}
    costs = {m: cost(out / f"{m}.time") for m in runs}
    rows = []
    for t in TIMES:
        row = {"t": t}
        for k in ("yc", "D", "vy", "v_slip"):
            a, b = at(runs["implicit"], k, t), at(runs["explicit"], k, t)
            row[k] = {"implicit": a, "explicit": b, "rel": (a - b) / abs(b)}
        rows.append(row)
    last = rows[-1]
    speed = costs["explicit"]["cpu_s"] / costs["implicit"]["cpu_s"]
    for m in runs:
        costs[m].update(steps=runs[m]["steps"], mean_dt=float(runs[m]["t"][-1]) / runs[m]["steps"],
                        ms_per_step=1e3 * costs[m]["cpu_s"] / runs[m]["steps"])
    verdict = {"h_50": abs(last["yc"]["rel"]) <= TOL, "D_50": abs(last["D"]["rel"]) <= TOL,
               "cpu_ratio_at_least_2": speed >= 2.0}
    json.dump({"rows": rows, "cost": costs, "cpu_speedup": speed, "tolerance": TOL,
               "pass": verdict}, open(res / "comparison.json", "w"), indent=1)
    lines = ["# Implicit against explicit Couette advection: Figs. 2–4 case", "",
             "NH, ε = 0.6, λ = 1, Re = 0.05, released at h0 = 1.2, 96 × 96 × 48 on 10 × 10 × 5, "
             "10242 nodes, t' = 50 (`validation/ft/base_advection_check.sh`). Acceptance fixed "
             f"beforehand: h and D at t' = 50 within {TOL:.0%}, CPU time at most half.", "",
             "| t' | h implicit | h explicit | Δh/h | D implicit | D explicit | ΔD/D | ΔV_lat/V_lat | ΔV_slip/V_slip |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['t']:g} | {r['yc']['implicit']:.4f} | {r['yc']['explicit']:.4f} | "
                     f"{r['yc']['rel']:+.2%} | {r['D']['implicit']:.4f} | {r['D']['explicit']:.4f} | "
                     f"{r['D']['rel']:+.2%} | {r['vy']['rel']:+.1%} | {r['v_slip']['rel']:+.1%} |")
    lines += ["", "| run | steps | mean Δt | wall s | CPU s | CPU ms per step |", "|---|---|---|---|---|---|"]
    for m, c in costs.items():
        lines.append(f"| {m} | {c['steps']} | {c['mean_dt']:.5f} | {c['wall_s']:.0f} | {c['cpu_s']:.0f} | "
                     f"{c['ms_per_step']:.1f} |")
    lines += ["", f"Mean step {costs['implicit']['mean_dt'] / costs['explicit']['mean_dt']:.2f} × the explicit one; "
              f"CPU speed-up: {speed:.2f} ×. Verdicts: " +
              ", ".join(f"{k} {'pass' if v else 'FAIL'}" for k, v in verdict.items()) + "."]
    held = held_table(out)
    if held:
        lines += held
    (res / "comparison.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
