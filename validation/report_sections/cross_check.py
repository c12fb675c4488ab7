"""The cross-method acceptance: front tracking extrapolated to Δ → 0 against the BEM.

The suites run the front tracking at one grid, where its smeared membrane inflates S₂₂ (issue
#11); the values that can be compared with the BEM are the grid-extrapolated, box-corrected,
inertia-free ones of validation/ft/acceptance.py, committed in validation/results/acceptance.json.
This section shows them as they are (they come from their own held runs, not from this suite).
"""
import json
import os

from report_sections.common import fmt

ACCEPTANCE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                          "results", "acceptance.json")
# Held points with and without the experimental slip correction (validation/ft/slip_check.py).
SLIP = os.path.join(os.path.dirname(ACCEPTANCE), "interface", "slip_correction.json")
QUANTITIES = [("v_lat", "V_lat"), ("v_slip", "V_slip"), ("S22", "S₂₂"), ("D", "D")]


def load(path=ACCEPTANCE):
    """The acceptance rows, or None when the file is absent or unreadable."""
    try:
        with open(path) as f:
            rows = json.load(f)
    except (OSError, ValueError):
        return None
    return rows if isinstance(rows, list) else None


def by_point(rows):
    """{(ε, h): {quantity: row}} in ε, h order."""
    pts = {}
    for r in rows:
        pts.setdefault((r["eps"], r["h"]), {})[r["quantity"]] = r
    return dict(sorted(pts.items()))


def cell(r):
    """'FT ± grid error / BEM ± mesh error (FT − BEM, status)' of one quantity at one point."""
    ft = fmt(r["ft"])
    if r.get("ft_grid_error") is not None:
        ft += f" ± {fmt(r['ft_grid_error'], 2)}"
    if r["grid"] != "extrapolated":
        ft += "*"
    bem = fmt(r["bem"])
    if r.get("bem_error") is not None:
        bem += f" ± {fmt(r['bem_error'], 2)}"
    if not r.get("bem_converged"):
        bem += "†"
    return f"{ft} / {bem} ({100 * r['rel']:+.1f} %, {r['status']})"


def slip_correction(rep, path=SLIP):
    """The experiment of fronttrack/slip_correction.hpp at the paper's grid, one grid per value."""
    rows = load(path)
    if not rows:
        return
    grid = [r for r in rows if r["spacing"] == "a/9.6"]
    slip = [r for r in grid if r["mode"] == "slip"]
    keys = [k for k, _ in QUANTITIES]
    inside = sum(abs(r[f"rel_{k}"]) <= r[f"tol_{k}"] for r in slip for k in keys)
    rep.add("p", "The front tracking's membrane slips against its own tangential load by "
                 "c = (Δ/2μ) Σ w_i w_j |i − j| (fronttrack/slip_correction.hpp, measured against the "
                 "BEM on the same shapes: validation/results/interface/tangential_velocity.md). "
                 "Correcting it is an experiment (ft_held_front --slip-correction), not yet the "
                 "solver's method, so the table above and the suites are without it. At the "
                 f"paper's grid, Δ = a/9.6, on one grid: {inside} of {len(keys) * len(slip)} values "
                 f"of {len(slip)} held points are within the tolerances with the correction "
                 "(validation/results/interface/slip_correction.md; V_lat and V_slip less the "
                 "box's and the inertial shares; FT − BEM relative):")
    table = []
    for r in sorted(grid, key=lambda r: (r["eps"], r["h"], r["mode"])):
        table.append([r["eps"], r["h"], "corrected" if r["mode"] == "slip" else "as the solver is"]
                     + [f"{100 * r[f'rel_{k}']:+.1f} %" + ("" if abs(r[f"rel_{k}"]) <= r[f"tol_{k}"] else " ✗")
                        for k in keys] + [f"{100 * r['compressed']:.0f} %"])
    rep.add("table", ["ε", "h/a", "front tracking"] + [n for _, n in QUANTITIES]
            + ["τ₂ < 0 at t′ = 40"], table)


def extrapolated(rep, path=ACCEPTANCE, slip=SLIP):
    rep.section("Cross-check: front tracking at Δ → 0 against the boundary elements", "crosscheck")
    rows = load(path)
    if not rows:
        rep.add("p", f"No acceptance table ({os.path.relpath(path)}): run "
                     "validation/ft/acceptance_runs.sh and validation/ft/acceptance.py.")
        return
    pts = by_point(rows)
    closed = [k for k, q in pts.items() if all(r["status"] == "pass" for r in q.values())]
    extrap = [k for k, q in pts.items() if all(r["grid"] == "extrapolated" for r in q.values())]
    tol = {name: next(r["tolerance"] for r in rows if r["quantity"] == key)
           for key, name in QUANTITIES if any(r["quantity"] == key for r in rows)}
    rep.add("p", f"{len(closed)} of {len(pts)} held points (NH, λ = 1) agree in all four "
                 f"quantities; {len(extrap)} have a front-tracking grid sequence. Front tracking: "
                 "Richardson-extrapolated from three or four grids (a/6.4 … a/16) with the "
                 "difference of two extrapolations as its error, the box's share removed "
                 "(common/theory/box_correction) and the inertial share removed (runs at "
                 "Re = 0.05 and 0.005); * = a single grid, not extrapolated. BEM: "
                 + "/".join(sorted({str(10 * 4 ** r["bem_level"] + 2) for r in rows}))
                 + " nodes, error = the change from the next coarser mesh; † = not steady to the "
                 "tolerance within its run. Tolerances, fixed before the runs: "
                 + ", ".join(f"{n} {100 * t:g} %" for n, t in tol.items())
                 + ". These are committed results of their own held runs "
                 "(validation/results/acceptance.md, from validation/ft/acceptance.py), not of "
                 "this suite: the suite's front-tracking values elsewhere in this report are at "
                 "its single grid, where S₂₂ is 30–70 % too large.")
    table = []
    for (e, h), q in pts.items():
        table.append([e, h] + [cell(q[k]) if k in q else "—" for k, _ in QUANTITIES]
                     + ["yes" if (e, h) in closed else "no"])
    rep.add("table", ["ε", "h/a"] + [f"{n}: FT / BEM" for _, n in QUANTITIES] + ["all pass"],
            table)
    slip_correction(rep, slip)
