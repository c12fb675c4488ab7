#!/usr/bin/env python3
"""Observed orders and Richardson-extrapolated values of a front-tracking grid sequence.

Reads RUNDIR/n<N>/diagnostics.h5 (/quasi_steady, one held height, N cells in x) and writes
OUTDIR/grid_sequence.json (a list of {h, eps, quantity, value, error, order, per_grid}) and
OUTDIR/grid_sequence.md; with RUNDIR/kernels/<kernel>_r<r>/ (the paper grid, other kernels and
retractions) also OUTDIR/kernels.json and a second table, set beside the boundary-element held
points given as BEM files (their /quasi_steady row at the same h). The order comes from the three finest grids alone (never from a
reference value): (f1 - f2)/(f2 - f3) = (Δ1^p - Δ2^p)/(Δ2^p - Δ3^p), solved for p by bisection.
The error estimate is the difference of the extrapolations from the two finest triples when four
grids exist, else the grid convergence index 1.25 |f3 - f2|/((Δ2/Δ3)^p - 1).
Usage: grid_sequence.py [--merge] RUNDIR OUTDIR [BEM.h5 ...]
  --merge: keep the committed rows and sections of OUTDIR that RUNDIR does not recompute.
"""
import json
import pathlib
import sys

import h5py
import numpy as np

from acceptance import ORDER_RANGE
from held_value import held_value

QUANTITIES = {"S22": lambda q, i: q["S_mem"][i][1][1] + q["S_vrat"][i][1][1],
              "v_lat": lambda q, i: q["v_lat"][i], "v_slip": lambda q, i: q["v_slip"][i],
              "D": lambda q, i: q["D"][i], "v_lat_isolated": lambda q, i: q["v_lat_isolated"][i],
              "v_slip_isolated": lambda q, i: q["v_slip_isolated"][i]}


def has_rows(path):
    try:
        with h5py.File(path, "r") as f:
            return "quasi_steady" in f and len(f["quasi_steady"]["h"]) > 0
    except OSError:
        return False


def held_row(q, i, name):
    """Row i of a /quasi_steady table as held_value wants it: h, converged, the quantity and,
    for an isolated velocity, its raw value."""
    r = {"h": round(float(q["h"][i]), 2), "converged": int(q["converged"][i]),
         name: float(QUANTITIES[name](q, i))}
    if name.endswith("_isolated"):
        base = name.replace("_isolated", "")
        r[base] = float(QUANTITIES[base](q, i))
    return r


def order(f, d):
    """Observed order from three values f on spacings d (coarse to fine); None if not monotone."""
    r = (f[0] - f[1]) / (f[1] - f[2]) if f[1] != f[2] else np.inf
    if not np.isfinite(r) or r <= 0:
        return None
    g = lambda p: (d[0] ** p - d[1] ** p) / (d[1] ** p - d[2] ** p) - r
    lo, hi = 0.05, 8.0
    if g(lo) * g(hi) > 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(lo) * g(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def extrapolate(f, d, p):
    return f[2] + (f[2] - f[1]) / ((d[1] / d[2]) ** p - 1.0)


# Observed orders are accepted in the BEM meshes' ORDER_RANGE (acceptance.py), [1, 3]: the
# method is first to second order; outside it the grids are not in the asymptotic range (an
# order of 0.2 from noisy means extrapolated V_slip at ε = 0.6, h/a = 1.5 to a negative value).
ORDER_TEXT = "Order from the three finest grids only, accepted in [1, 3] (else the finest value)"


def estimate(f, d):
    """{value, error, order, note | error_estimate} of values f on spacings d (coarse to fine)."""
    p = order(f[-3:], d[-3:])
    if p is None:
        return dict(value=f[-1], error=abs(f[-1] - f[-2]), order=None,
                    note="not monotone on the three finest grids: finest value, error = last change")
    if not ORDER_RANGE[0] <= p <= ORDER_RANGE[1]:
        return dict(value=f[-1], error=abs(f[-1] - f[-2]), order=p,
                    note=f"observed order {p:.2f} outside [1, 3]: finest value, error = last change")
    v = extrapolate(f[-3:], d[-3:], p)
    if len(f) >= 4:
        p2 = order(f[-4:-1], d[-4:-1])
        v2 = extrapolate(f[-4:-1], d[-4:-1], p2) if p2 else f[-2]
        return dict(value=v, error=abs(v - v2), order=p, error_estimate="difference of the two finest extrapolations")
    return dict(value=v, error=1.25 * abs(f[-1] - f[-2]) / ((d[-2] / d[-1]) ** p - 1.0), order=p,
                error_estimate="GCI (Fs = 1.25)")


def spacings(row):
    """Δ/a of a committed row's grids, from its per_grid keys ("a/6.4" → 1/6.4)."""
    return [1.0 / float(k.split("/")[1]) for k in row["per_grid"]]


def table_line(r):
    o = "—" if r["order"] is None else f"{r['order']:.2f}"
    return (f"| {r['h']:.2f} | {r['quantity']} | " + " | ".join(f"{v:.5g}" for v in r["per_grid"].values())
            + f" | {o} | {r['value']:.5g} | {r['error']:.2g} |")


def attr(f, key):
    v = f.attrs[key]
    v = v.decode() if isinstance(v, bytes) else v
    if isinstance(v, str) and v[:1] == "[":
        return json.loads(v)
    return v


def bem_rows(files, h):
    """{label: {quantity: value}} of the BEM rows at height h."""
    out = {}
    for name in files:
        f = h5py.File(name)
        q = f["quasi_steady"]
        i = int(np.argmin(np.abs(q["h"][()] - h)))
        if abs(q["h"][i] - h) > 1e-3:
            continue
        nodes = 10 * 4 ** int(attr(f, "particle.mesh_level")) + 2
        out[f"BEM {nodes} nodes"] = {k: float(get(q, i)) for k, get in QUANTITIES.items()
                                     if k in ("S22", "v_lat", "v_slip", "D")}
    return out


def kernel_table(rundir, h, bem):
    rows = []
    for p in sorted(pathlib.Path(rundir, "kernels").glob("*_r*")):
        if not (p / "diagnostics.h5").exists():
            continue
        q = h5py.File(p / "diagnostics.h5")["quasi_steady"]
        if len(q["h"]) == 0:
            continue
        k, r = p.name.rsplit("_r", 1)
        r, _, mode = r.partition("_")
        row = {"kernel": k, "retraction": float(r), "retraction_mode": mode or "both",
               "h": round(float(q["h"][0]), 4),
               "converged": bool(q["converged"][0])}
        row.update({name: float(get(q, 0)) for name, get in QUANTITIES.items()})
        rows.append(row)
    md = []
    if rows:
        ref = next(iter(bem.values()), None)
        md += ["", f"## Kernels and retraction at the paper grid (Δ = a/9.6), h = {h:.2f}", "",
               "r in cells; ratios to the " + (next(iter(bem)) if ref else "(no BEM given)")
               + "; V_lat iso: with the box's share removed (theory/box_correction.hpp).", "",
               "| kernel | r (mode) | S22 | V_lat | V_lat iso | V_slip | V_slip iso | D | S22/BEM | V_lat iso/BEM | D/BEM |",
               "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            ratio = (lambda a, b: f"{r[a] / ref[b]:.3f}") if ref else (lambda a, b: "—")
            mode = "" if r["retraction"] == 0 else f" ({r['retraction_mode']})"
            md.append(f"| {r['kernel']} | {r['retraction']:g}{mode} | {r['S22']:.4f} | {r['v_lat']:.5f} | "
                      f"{r['v_lat_isolated']:.5f} | {r['v_slip']:.5f} | {r['v_slip_isolated']:.5f} | "
                      f"{r['D']:.4f} | {ratio('S22', 'S22')} | {ratio('v_lat_isolated', 'v_lat')} | "
                      f"{ratio('D', 'D')} |")
    for label, v in bem.items():
        md.append(f"\n{label} at h = {h:.2f}: S22 = {v['S22']:.4f}, V_lat = {v['v_lat']:.5f}, "
                  f"V_slip = {v['v_slip']:.5f}, D = {v['D']:.4f}.")
    return rows, md


def committed_grids(committed, eps, L, fresh):
    """{N: {(h, quantity): (value, converged)}} of the committed rows at ε on the grids that RUNDIR
    does not hold (N = L/Δ): a finer grid can be added to a committed sequence without its
    coarser runs at hand (--merge)."""
    out = {}
    for r in committed or []:
        if abs(float(r["eps"]) - eps) > 1e-9:
            continue
        for label, v in r["per_grid"].items():
            n = round(L * float(label.split("/")[1]))
            if n not in fresh:
                out.setdefault(n, {})[(round(float(r["h"]), 2), r["quantity"])] = (
                    v, bool(r.get("converged", {}).get(label, False)))
    return out


def sequence(rundir, committed=None):
    """Rows and the markdown table of one grid sequence (RUNDIR/n<N>, one ε, its held heights).
    committed (--merge): the committed rows, whose grids fill in those RUNDIR does not hold."""
    runs = sorted((int(p.name[1:]), p) for p in pathlib.Path(rundir).glob("n*")
                  if (p / "diagnostics.h5").exists())
    runs = [(n, p) for n, p in runs if has_rows(p / "diagnostics.h5")]  # finished runs only
    if not runs:
        return [], [], None
    f_first = h5py.File(runs[0][1] / "diagnostics.h5")
    L = float(attr(f_first, "fronttrack.domain")[0])
    eps = float(attr(f_first, "particle.capillary"))
    old = committed_grids(committed, eps, L, {n for n, _ in runs})
    if len(runs) + len(old) < 3:
        print(f"grid_sequence.py: {len(runs) + len(old)} grids for {rundir}, need 3: left out",
              file=sys.stderr)
        return [], [], None
    tables = [(n, h5py.File(p / "diagnostics.h5")["quasi_steady"], h5py.File(p / "diagnostics.h5"))
              for n, p in runs]
    paths = [p for _, p in runs]
    n0, q0, f0 = tables[0]
    rows = []
    # The heights held on every grid (a grid may hold fewer: the finest, where a point that is
    # not steady would cost too much); row index of each height per grid.
    def index(q, h):
        hs = q["h"][()]
        k = int(np.argmin(np.abs(hs - h)))
        return k if abs(float(hs[k]) - h) <= 1e-2 else None
    common = [float(h) for h in q0["h"][()] if all(index(q, float(h)) is not None for _, q, _ in tables)
              and all((round(float(h), 2), "S22") in vals for vals in old.values())]
    left = [float(h) for _, q, _ in tables for h in q["h"][()] if round(float(h), 2) not in
            {round(x, 2) for x in common}]
    if left:
        print(f"grid_sequence.py: {rundir}: h = {sorted({round(x, 2) for x in left})} not held on "
              "every grid: left out", file=sys.stderr)
    for h in common:
        for name, get in QUANTITIES.items():
            # A row that is not steady enters with its series mean (held_value.py); a committed
            # grid with its committed value.
            val = {n: (held_value(path, held_row(q, index(q, h), name), name)[0],
                       bool(q["converged"][index(q, h)])) for path, (n, q, _) in zip(paths, tables)}
            val.update({n: vals[(round(h, 2), name)] for n, vals in old.items()})
            cells = sorted(val)
            f = [val[n][0] for n in cells]
            d = [L / n for n in cells]  # Δ/a (a = 1)
            conv = [val[n][1] for n in cells]
            row = {"h": round(float(h), 4), "eps": eps, "quantity": name,
                   "per_grid": {f"a/{1 / x:.3g}": v for x, v in zip(d, f)},
                   "converged": dict(zip([f"a/{1 / x:.3g}" for x in d], conv))}
            row.update(estimate(f, d))
            rows.append(row)
    all_cells = sorted({n for n, _, _ in tables} | set(old))
    grids = ", ".join(f"a/{n / L:.3g}" for n in all_cells) + (
        f" (a/{', a/'.join(f'{n / L:.3g}' for n in sorted(old))} from the committed table)" if old else "")
    held = ", ".join(f"{round(h, 2):g}" for h in common)
    md = ["", f"## ε = {eps:g}, h = {held}", "",
          f"NH capsule, λ = 1, ε = {eps}, 2562 nodes, Re = {attr(f0, 'flow.reynolds')}, box "
          f"{' × '.join(f'{x:g}' for x in attr(f0, 'fronttrack.domain'))} (a = 1), kernel "
          f"`{attr(f0, 'fronttrack.kernel')}`, base-flow advection "
          f"`{attr(f0, 'fronttrack.base_advection') if 'fronttrack.base_advection' in f0.attrs else 'explicit'}` "
          f"(of the coarsest run); grids Δ = {grids}.",
          ORDER_TEXT + "; error: "
          + ("difference of the two finest extrapolations." if len(all_cells) >= 4 else "GCI with Fs = 1.25."),
          "",
          "| h | quantity | " + " | ".join(f"a/{n / L:.3g}" for n in all_cells) + " | order | extrapolated | error |",
          "|---|---|" + "---|" * len(all_cells) + "---|---|---|"]
    md += [table_line(r) for r in rows]
    return rows, md, float(q0["h"][0])


def merge(out, rows, md):
    """--merge: the committed OUTDIR tables keep every (ε, h) this call did not recompute; a
    recomputed sequence replaces its rows and its section (same heading), new ones go before the
    kernel section. So one sequence can be added without the runs of the others at hand."""
    key = lambda r: (round(float(r["eps"]), 3), round(float(r["h"]), 2))
    new = {key(r) for r in rows}
    try:
        old = json.loads((out / "grid_sequence.json").read_text())
        text = (out / "grid_sequence.md").read_text().split("\n")
    except (OSError, ValueError) as e:
        sys.exit(f"grid_sequence.py --merge: no committed tables to merge into in {out} ({e})")
    # The kept rows are re-estimated from their per-grid values with the current rules, and their
    # table lines redrawn (the rules are the same for every sequence).
    kept = []
    for r in old:
        if key(r) not in new:
            r = {k: v for k, v in r.items() if k not in ("value", "error", "order", "note", "error_estimate")}
            r.update(estimate(list(r["per_grid"].values()), spacings(r)))
            kept.append(r)
    merged = kept + rows
    text = [ORDER_TEXT + line[len("Order from the three finest grids only"):]
            if line.startswith("Order from the three finest grids only;") else line for line in text]
    eps_of = None
    for i, line in enumerate(text):
        if line.startswith("## ε = "):
            eps_of = float(line[len("## ε = "):].split(",")[0])
        elif line.startswith("## "):
            eps_of = None
        elif eps_of is not None and line.startswith("| ") and not line.startswith("| h |"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            match = [r for r in kept if key(r) == (round(eps_of, 3), round(float(cells[0]), 2))
                     and r["quantity"] == cells[1]]
            if match:
                text[i] = table_line(match[0])
    sections, cur = [], []
    for line in text:
        if line.startswith("## ") and cur:
            sections.append(cur)
            cur = []
        cur.append(line)
    sections.append(cur)
    heads = [l for l in md if l.startswith("## ")]
    body = "\n".join(md).split("\n## ")
    added = [("## " + b).split("\n") for b in body[1:]]
    def recomputed(sec):  # an ε section all of whose rows this call recomputed
        if not sec[0].startswith("## ε = "):
            return False
        e = round(float(sec[0][len("## ε = "):].split(",")[0]), 3)
        hs = {round(float(l.strip("|").split("|")[0]), 2) for l in sec
              if l.startswith("| ") and not l.startswith("| h |")}
        return bool(hs) and all((e, h) in new for h in hs)
    sections = [s for s in sections if s[0] not in heads and not recomputed(s)]
    k = next((i for i, s in enumerate(sections) if s[0].startswith("## Kernels")), len(sections))
    sections[k:k] = [a + [""] for a in added]
    return merged, "\n".join(l for s in sections for l in s).rstrip("\n").split("\n")


def main(rundir, outdir, *bem_files):
    # RUNDIR/n<N> (ε = 0.1, h = 2) and RUNDIR/eps<E>/n<N> (one more sequence per ε); the kernels
    # stay in RUNDIR. --merge (first): add to the committed tables instead of replacing them.
    do_merge = rundir == "--merge"
    if do_merge:
        rundir, outdir, *bem_files = outdir, *bem_files
    sets = ([rundir] if any(pathlib.Path(rundir).glob("n*")) else []) + \
        sorted(str(p) for p in pathlib.Path(rundir).glob("eps*") if p.is_dir())
    rows, md, h0 = [], ["# Front-tracking grid sequences at held heights", "",
                        "Regenerate: `validation/ft/grid_sequence.sh OUTDIR`."], None
    committed = None
    if do_merge:
        try:
            committed = json.loads((pathlib.Path(outdir) / "grid_sequence.json").read_text())
        except (OSError, ValueError) as e:
            sys.exit(f"grid_sequence.py --merge: no committed tables to merge into in {outdir} ({e})")
    for d in sets:
        r, m, h = sequence(d, committed)
        rows += r
        md += m
        h0 = h if h0 is None else h0
    if not rows:
        sys.exit(f"grid_sequence.py: no sequence with three finished grids in {rundir}")
    out = pathlib.Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    if do_merge:
        rows, md = merge(out, rows, md)
        (out / "grid_sequence.json").write_text(json.dumps(rows, indent=1) + "\n")
        (out / "grid_sequence.md").write_text("\n".join(md) + "\n")
        print("\n".join(md))
        return
    (out / "grid_sequence.json").write_text(json.dumps(rows, indent=1) + "\n")
    kernels, kmd = kernel_table(rundir, h0, bem_rows(bem_files, h0))
    if kernels:
        (out / "kernels.json").write_text(json.dumps(kernels, indent=1) + "\n")
    md += kmd
    cal = out / "retraction_calibration.txt"
    if cal.exists():
        md += ["", "## Retraction calibration (validation/ft/retraction_calibration.sh)", "",
               "Rigid-sphere limit of a stiff capsule held at mid-channel, Δ = a/6.4, Re = 0.005; "
               "c = (a_e − a)/Δ with a_e from S12(ε → 0)/box_factor = (10/3)π a_e³.", "", "```",
               cal.read_text().rstrip(), "```"]
    (out / "grid_sequence.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main(*sys.argv[1:])
