#!/usr/bin/env python3
"""Acceptance table of front tracking (FT) against the boundary elements (BEM), NH, λ = 1
(issue: cross-method agreement, item 6), regenerated from held-run outputs.

  acceptance.py RUNS [--grid validation/results/interface/grid_sequence.json] [--out validation/results]
               [--previous validation/results/acceptance.json]

RUNS holds the folders of validation/ft/acceptance_runs.sh: bem_eps<ε>_level<L>/ and
ft_eps<ε>_Re<Re>_n<cells>/, each with a /quasi_steady table (diagnostics.h5).
The optional grid file is a JSON list of {"h", "eps", "quantity", "value", "error"}: Richardson-
extrapolated FT values (quantity: v_lat, v_slip, S22, D, raw in the paper's box, or v_lat_isolated,
v_slip_isolated); where it is absent or has no entry, the FT value is the finest grid's, marked so.

FT value compared = grid-extrapolated (if given), box-corrected (isolated: V − ΔV_box from the
run's own stresslet), at the smallest Re run (the inertial share V(Re_max) − V(Re_min) is shown).
BEM value = with three levels or more, the Richardson extrapolation of the three finest
(bem_mesh_value: edge ratio 2 per level, observed order accepted in [1, 3], else not
extrapolated), its error the change from the finest level; with two levels, the finest level
and the difference as its error.
Tolerances (the issue's, fixed): V_lat 5 %, V_slip 10 %, S22 10 %, D 3 %."""
import argparse
import json
import math
import re
from pathlib import Path

import h5py

from held_value import held_value

TOL = {"v_lat": 0.05, "v_slip": 0.10, "S22": 0.10, "D": 0.03}
LABEL = {"v_lat": "V_lat", "v_slip": "V_slip", "S22": "S₂₂", "D": "D"}
EPS, HEIGHTS = (0.1, 0.3, 0.6), (1.5, 2.0, 3.0)


def rows_of(path):
    f = h5py.File(path / "diagnostics.h5", "r")
    q = f["quasi_steady"]
    out = {}
    for i in range(len(q["h"])):
        S = q["S_mem"][i] + q["S_vrat"][i]
        r = dict(h=float(q["h"][i]), converged=int(q["converged"][i]), v_lat=float(q["v_lat"][i]),
                 v_slip=float(q["v_slip"][i]), D=float(q["D"][i]), S22=float(S[1][1]))
        if "v_lat_isolated" in q:
            r["v_lat_isolated"] = float(q["v_lat_isolated"][i])
            r["v_slip_isolated"] = float(q["v_slip_isolated"][i])
        r["h"] = round(r["h"], 2)
        # Unsteady rows: the mean of the series' second half, not the last sample (held_value.py).
        raw = dict(r)
        for k in [k for k in r if k not in ("h", "converged")]:
            r[k], r[k + "_fluct"], r["how"] = held_value(path, raw, k)
        out[r["h"]] = r
    return out, {k: f.attrs[k] for k in ("fronttrack.cells", "fronttrack.domain", "flow.reynolds")
                 if k in f.attrs}


def load(runs):
    bem, ft = {}, {}
    for d in sorted(Path(runs).iterdir()):
        if not (d / "diagnostics.h5").exists():
            continue
        m = re.fullmatch(r"bem_eps([\d.]+)_level(\d+)", d.name)
        if m:
            bem.setdefault(float(m[1]), {})[int(m[2])] = rows_of(d)[0]
        m = re.fullmatch(r"ft_eps([\d.]+)_Re([\d.]+)_n(\w+)", d.name)
        if m:
            rows, attrs = rows_of(d)
            ft.setdefault(float(m[1]), {}).setdefault(m[3], {})[float(m[2])] = (rows, attrs)
    return bem, ft


def grid_values(path):
    if not path or not Path(path).exists():
        return {}
    out = {}
    for e in json.loads(Path(path).read_text()):
        out[(round(float(e["eps"]), 3), round(float(e["h"]), 2), e["quantity"])] = (
            float(e["value"]), float(e.get("error", 0.0)))
    return out


ORDER_RANGE = (1.0, 3.0)  # flat triangles: second order expected; outside, no extrapolation


def bem_mesh_value(values):
    """{level: value} → (value, error, how). Three finest levels with monotone changes and an
    observed order p = log2(|Δ₁|/|Δ₂|) in ORDER_RANGE: the Richardson value v₃ + Δ₂/(2^p − 1), its
    error |value − v₃| (the change the extrapolation makes); otherwise the finest level, its error
    the change from the next coarser one (None with one level)."""
    L = sorted(values)
    v = [values[k] for k in L]
    if len(v) >= 3:
        d1, d2 = v[-2] - v[-3], v[-1] - v[-2]
        if d1 * d2 > 0 and abs(d2) < abs(d1):
            p = math.log2(abs(d1) / abs(d2))
            if ORDER_RANGE[0] <= p <= ORDER_RANGE[1]:
                ext = v[-1] + d2 / (2.0 ** p - 1.0)
                return ext, abs(ext - v[-1]), f"extrapolated, order {p:.2f}"
            return v[-1], abs(v[-1] - v[-2]), f"finest level, not extrapolated (order {p:.2f} outside [1, 3])"
        return v[-1], abs(v[-1] - v[-2]), "finest level, not extrapolated (not monotone)"
    if len(v) == 2:
        return v[-1], abs(v[-1] - v[-2]), "finest level"
    return v[-1], None, "finest level"


def finest(d):
    """The entry of the finest FT grid (most cells)."""
    return d[max(d, key=lambda n: eval(d[n][min(d[n])][1]["fronttrack.cells"].replace(" ", "").replace(",", "*")
                                        .strip("[]")))] if d else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs")
    ap.add_argument("--grid", default="validation/results/interface/grid_sequence.json")
    ap.add_argument("--out", default="validation/results")
    ap.add_argument("--previous", help="an earlier acceptance.json: a point none of whose runs is in "
                    "RUNS keeps its run values from it, and only its grid step is recomputed")
    a = ap.parse_args()
    bem, ft = load(a.runs)
    grid = grid_values(a.grid)
    previous = {}
    if a.previous:
        try:
            previous = {(r["eps"], r["h"], r["quantity"]): r for r in json.loads(Path(a.previous).read_text())}
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise SystemExit(f"acceptance.py: --previous {a.previous}: not an acceptance table ({e})")
    table = []
    for eps in EPS:
        for h in HEIGHTS:
            has_runs = any(h in lv for lv in bem.get(eps, {}).values()) or \
                any(h in rows for res in ft.get(eps, {}).values() for rows, _ in res.values())
            if previous and not has_runs:
                missing = [q for q in ("v_lat", "v_slip", "S22", "D") if (eps, h, q) not in previous]
                if missing:
                    raise SystemExit(f"acceptance.py: ε = {eps}, h/a = {h}: no runs in {a.runs} and no "
                                     f"{', '.join(missing)} row in {a.previous}")
                table += [regrid(previous[(eps, h, q)], grid) for q in ("v_lat", "v_slip", "S22", "D")]
                continue
            levels = bem.get(eps, {})
            b = {L: levels[L][h] for L in sorted(levels) if h in levels[L]}
            f = finest(ft.get(eps, {}))
            for q in ("v_lat", "v_slip", "S22", "D"):
                row = dict(eps=eps, h=h, quantity=q, tolerance=TOL[q], status="not run")
                if b:
                    L = max(b)
                    val, err, how = bem_mesh_value({k: b[k][q] for k in b})
                    used = sorted(b)[-3:] if how.startswith("extrapolated") else [L]
                    row.update(bem=val, bem_level=L, bem_levels=sorted(b), bem_mesh=how,
                               bem_converged=min(b[k]["converged"] for k in used),
                               bem_error=err, bem_fluct=b[L][q + "_fluct"], bem_value=b[L]["how"])
                if f and any(h in rows for rows, _ in f.values()):
                    res = sorted(r for r in f if h in f[r][0])
                    lo, hi = f[res[0]][0][h], f[res[-1]][0][h]
                    row.update(ft_cells=f[res[0]][1]["fronttrack.cells"], ft_re=res[0], ft_raw=lo[q],
                               ft_converged=lo["converged"], ft_fluct=lo[q + "_fluct"], ft_value=lo["how"])
                    box = lo[q] - lo[q + "_isolated"] if q in ("v_lat", "v_slip") else 0.0
                    row["box"] = box if q in ("v_lat", "v_slip") else None  # S, D: not modelled
                    row["inertia"] = hi[q] - lo[q] if len(res) > 1 else None
                    row["inertia_re"] = (res[-1], res[0]) if len(res) > 1 else None
                    grid_step(row, grid)
                if "ft" in row and "bem" in row:
                    judge(row)
                table.append(row)
    write(table, ft, bem, a)


def grid_step(row, grid):
    """The FT value compared, from the row's ft_raw (smallest Re, run grid), box and inertia: the
    grid-extrapolated raw value at the larger Re (the grid sequence's Re, 0.05 unless it says),
    raw_inf = extrapolated isolated value + box (or the extrapolated raw value), then
    FT = raw_inf − box − inertia; without a grid entry, ft_raw − box."""
    q, box, inertia = row["quantity"], row.get("box") or 0.0, row.get("inertia") or 0.0
    g, iso = grid.get((row["eps"], row["h"], q + "_isolated")), True
    if g is None:
        g, iso = grid.get((row["eps"], row["h"], q)), False
    if g is not None:
        raw_inf = g[0] + (box if iso else 0.0)
        row.update(grid="extrapolated", ft_grid=raw_inf, ft_grid_error=g[1],
                   grid_share=row["ft_raw"] + inertia - raw_inf, ft=raw_inf - box - inertia)
    else:
        row.update(grid="finest grid, not extrapolated", grid_share=None, ft=row["ft_raw"] - box)


def judge(row):
    row["rel"] = (row["ft"] - row["bem"]) / abs(row["bem"])
    row["status"] = "pass" if abs(row["rel"]) <= row["tolerance"] else "fail"


def regrid(r, grid):
    """A committed row (its runs not at hand) with the FT grid step redone from the grid file."""
    r = dict(r)
    if "ft_raw" in r:
        grid_step(r, grid)
        if "bem" in r:
            judge(r)
    return r


def rel(r):
    return "—" if "rel" not in r else f"{100 * r['rel']:+.1f} %"


def fmt(v, p=5):
    return "—" if v is None else f"{v:.{p}f}"


def write(table, ft, bem, a):
    md = ["# Acceptance: front tracking against the boundary elements (NH, λ = 1)", "",
          "Regenerated by `validation/ft/acceptance.py` from the held runs of `validation/ft/acceptance_runs.sh`. "
          "FT: box-corrected (isolated), at the smallest Re run, grid-extrapolated where "
          "`validation/results/interface/grid_sequence.json` has the point (else the finest grid run, marked). "
          "BEM: mesh-extrapolated from three levels where they ran (observed order in [1, 3]; error column: "
          "the change the extrapolation makes), else the finest level (error: the change from the next coarser one). "
          "Tolerances: V_lat 5 %, V_slip 10 %, S₂₂ 10 %, D 3 %.", "",
          "A held point that is not steady (\\*) enters with the mean over the second half of its series, "
          "not its last sample (`validation/ft/held_value.py`); its rms about that mean is the fluct. column.", "",
          "| ε | h/a | quantity | BEM | BEM err | BEM fluct. | FT compared | FT raw | FT fluct. | box ΔV | inertia | FT grid | FT−BEM | tol | status |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in table:
        p = 4 if r["quantity"] in ("S22", "D") else 5
        md.append(f"| {r['eps']} | {r['h']} | {LABEL[r['quantity']]} | {fmt(r.get('bem'), p)}"
                  f"{'' if r.get('bem_converged', 1) else '*'} | {fmt(r.get('bem_error'), p)} | {fmt(r.get('bem_fluct') or None, p)} | "
                  f"{fmt(r.get('ft'), p)} | "
                  f"{fmt(r.get('ft_raw'), p)}{'' if r.get('ft_converged', 1) else '*'} | {fmt(r.get('ft_fluct') or None, p)} | "
                  f"{fmt(r.get('box') if 'ft' in r else None, p)} | "
                  f"{fmt(r.get('inertia'), p)} | {r.get('grid', '—')} | "
                  f"{rel(r)} | "
                  f"{100 * r['tolerance']:.0f} % | {r['status']} |")
    md += ["", "Summary (FT compared / BEM, FT − BEM relative, status):", ""] + summary(table)
    md += ["", "\\* not steady to the tolerance within t_end (the series mean is used). Box ΔV: the box correction at the smallest Re "
           "(predicts the change of V_slip between boxes up to 20 × 10 × 10 within 0.3–8 %, 23 % in the step to 20 × 20 × 20; for V_lat it leaves the box's "
           "effect on the capsule's own S, ≈ 0.001–0.0015 γ̇a at h/a = 2 in the paper's box, "
           "validation/results/ft_box). S₂₂, D: no box term is modelled.", ""]
    md += decomposition(table)
    md += inertia(table)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "acceptance.md").write_text("\n".join(md) + "\n")
    (out / "acceptance.json").write_text(json.dumps(table, indent=1))
    print("\n".join(md))


def summary(table):
    """One line per (ε, h): FT / BEM for the four quantities (also pasted into validation/README.md)."""
    by = {(r["eps"], r["h"], r["quantity"]): r for r in table}
    md = ["| ε | h/a | V_lat FT / BEM | V_slip FT / BEM | S₂₂ FT / BEM | D FT / BEM |", "|---|---|---|---|---|---|"]
    for eps in EPS:
        for h in HEIGHTS:
            cells = []
            for q, p in (("v_lat", 5), ("v_slip", 5), ("S22", 3), ("D", 4)):
                r = by[(eps, h, q)]
                if "rel" not in r:
                    cells.append("not run")
                    continue
                star = "" if r.get("ft_converged", 1) else "*"
                cells.append(f"{r['ft']:.{p}f}{star} / {r['bem']:.{p}f} ({100 * r['rel']:+.0f} %, {r['status']})")
            md.append(f"| {eps} | {h:g} | " + " | ".join(cells) + " |")
    return md


def decomposition(table):
    """FT raw (paper box, run grid, larger Re) − BEM = grid + box + inertia + remainder."""
    md = ["## Decomposition of FT − BEM in the paper's box (10a × 10a × 5a)", "",
          "FT raw at the run's grid and Re = the larger Re run, minus the BEM: "
          "grid = raw − grid-extrapolated (where the grid sequence has the point), box = the predicted "
          "ΔV_box, inertia = V(Re_max) − V(Re_min), remainder = the rest.", "",
          "| ε | h/a | quantity | FT raw − BEM | grid | box | inertia | remainder |", "|---|---|---|---|---|---|---|---|"]
    for r in table:
        if "ft" not in r or "bem" not in r:
            continue
        inertia = r.get("inertia") or 0.0
        raw = r["ft_raw"] + inertia  # at the larger Re
        grid = r.get("grid_share")
        total = raw - r["bem"]
        box = r["box"] or 0.0
        rem = total - (grid or 0.0) - box - inertia
        p = 4 if r["quantity"] in ("S22", "D") else 5
        md.append(f"| {r['eps']} | {r['h']} | {LABEL[r['quantity']]} | {total:+.{p}f} | "
                  f"{'not run' if grid is None else f'{grid:+.{p}f}'} | {'—' if r['box'] is None else f'{box:+.{p}f}'} | "
                  f"{'not run' if r.get('inertia') is None else f'{inertia:+.{p}f}'} | {rem:+.{p}f} |")
    return md


def inertia(table):
    """The inertial share V(Re_max) − V(Re_min) of V_lat and V_slip, and h²·δV_lat beside the
    (a/h)² intercept 0.021 of (4.18), which the seed ascribed to inertia."""
    md = ["", "## Inertial share (paper's box, run grid)", "",
          "δV = V(Re_max) − V(Re_min). If the intercept 0.021 (a/h)² of (4.18) were inertial, h²·δV_lat "
          "would be ≈ 0.021 at every h (times (Re_max − Re_min)/Re_max for the split).", "",
          "| ε | h/a | Re | δV_lat | share of V_lat | h²·δV_lat | δV_slip | share of V_slip |",
          "|---|---|---|---|---|---|---|---|"]
    by = {(r["eps"], r["h"], r["quantity"]): r for r in table}
    for (eps, h, q), r in by.items():
        if q != "v_lat" or r.get("inertia") is None:
            continue
        s = by[(eps, h, "v_slip")]
        hi_lat, hi_slip = r["ft_raw"] + r["inertia"], s["ft_raw"] + s["inertia"]
        md.append(f"| {eps} | {h} | {r['inertia_re'][0]:g} vs {r['inertia_re'][1]:g} | {r['inertia']:+.5f} | "
                  f"{100 * r['inertia'] / hi_lat:+.1f} % | {h * h * r['inertia']:+.4f} | {s['inertia']:+.5f} | "
                  f"{100 * s['inertia'] / hi_slip:+.1f} % |")
    return md


if __name__ == "__main__":
    main()
