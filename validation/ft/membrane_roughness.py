#!/usr/bin/env python3
"""Roughness ("kinks") and local strain of a capsule membrane, front tracking (FT) vs boundary elements (BEM).

usage: membrane_roughness.py [--times 3,10,20,50] [--out FILE.json] LABEL=RUNDIR [LABEL=RUNDIR ...]

RUNDIR is an ftcapsule or bemcapsule output folder (case.toml, snapshots.h5, diagnostics.h5). For every run
and every requested time t′ (the nearest snapshot; none within 0.5 ⇒ no row) it prints one markdown table row and, with --out,
writes every value to a JSON file. Python 3 with numpy and h5py only.

Positions. FT writes node positions wrapped into its periodic box; they are unwrapped in x and z along the
mesh's edges from node 0 (each node at the image nearest a placed neighbour), the box L being the snapshot file's domain attribute if it has
one, else case.toml [fronttrack] domain. BEM is unbounded in x and z and is used as written. The solver is
taken from diagnostics.h5's "solver" attribute (else run.json, else: flow.h5 present ⇒ FT).

Measures (lengths in units of the capsule radius a):
  Δ            grid spacing: FT domain/cells from case.toml [fronttrack]; BEM has no grid, and Δ = 10/96 a
               (the 96-cell FT grid of the 10a box) is reported for it only as the reference of the fixed cut.
  sec. max / RMS dev
               the closed curve where the plane z = z_c (z_c = node-mean z) cuts the triangulated membrane,
               resampled at 4096 points uniform in arc length s; x(s), y(s) are low-passed by a periodic
               Fourier filter that keeps wavelengths ≥ λ_c, and the signed normal distance of the curve from
               its low-pass is taken. Max |·| and RMS of it. λ_c = 4Δ₉₆ = 4·10/96 a = 0.417a for EVERY run (a
               fixed physical cut), so runs on different grids are compared on the same band. This measures
               the grid-scale kinks of the section directly; a smooth shape gives ~0 (BEM: faceting floor of
               its mesh only).
  frac. τ₂ < 0 the fraction of nodes whose τ₂ < −10⁻³ μγ̇a, τ₂ being the smaller principal Cauchy tension of
               the neo-Hookean law, the paper's (2.3)–(2.4) as common/laws/neo_hookean.hpp and law.hpp write it:
                 W = (G_s/2)(λ₁² + λ₂² + 1/(λ₁λ₂)²),  τ₂ = (1/λ₁) ∂W/∂λ₂ = G_s/(λ₁λ₂) (λ₂² − 1/(λ₁λ₂)²),
               G_s = μγ̇a/Ca (μ = 1, γ̇ = [flow] shear_rate, a = [particle] radius, Ca = [particle] capillary).
               λ₁ ≥ λ₂ are the principal stretches of each flat triangle, from the reference mesh (the t′ = 0
               snapshot, the undeformed sphere) and the current one, as common/membrane/elastic_membrane.cpp
               does. A node's value is the mean over its adjacent triangles. Compressed membrane (τ₂ < 0) has
               no stiffness against buckling in this law (no bending), so it marks where kinks can grow.
               The value is checked against the solver's own tension_2 field where the snapshot has it.
  J − 1 min / max
               area dilation λ₁λ₂ − 1 over triangles (checked against the snapshot's area_dilation field):
               local over-compression (J − 1 ≪ 0) or over-stretching of the membrane mesh.
  D, y_c       Taylor deformation and centroid height at the diagnostics output nearest t′ (diagnostics.h5,
               group /diagnostics): the integral quantities that the kinks might or might not affect.
"""
import argparse
import json
import pathlib
import sys
import tomllib

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from membrane_mesh import unwrap  # noqa: E402

D96 = 10.0 / 96          # the 96-cell grid spacing of the 10a box: reference Δ for BEM and for the fixed cut
LAM_CUT = 4.0 * D96      # fixed low-pass cut, wavelengths >= 0.417a are kept
N_ARC = 4096             # uniform arc-length resampling of the section
TAU2_COMPRESSED = -1e-3  # a node counts as compressed where tau_2 < this [mu gamma_dot a]
MAX_SNAPSHOT_GAP = 0.5   # a time with no snapshot this close (in t') gives no row


# ---------------------------------------------------------------- run metadata
def read_case(run):
    with open(run / "case.toml", "rb") as f:
        return tomllib.load(f)


def solver_of(run):
    p = run / "diagnostics.h5"
    if p.exists():
        with h5py.File(p, "r") as f:
            s = f.attrs.get("solver")
            if s is not None:
                return s.decode() if isinstance(s, bytes) else str(s)
    p = run / "run.json"
    if p.exists():
        s = json.loads(p.read_text()).get("solver")
        if s:
            return s
    return "ftcapsule" if (run / "flow.h5").exists() else "bemcapsule"


def _attr_vector(attrs, names):
    for n in names:
        if n in attrs:
            v = attrs[n]
            if isinstance(v, bytes):
                v = v.decode()
            if isinstance(v, str):
                v = json.loads(v)
            return [float(q) for q in np.ravel(v)]
    return None


def ft_box(run, case):
    """The periodic box [Lx, Ly, Lz]: the snapshot file's attribute if present, else case.toml."""
    with h5py.File(run / "snapshots.h5", "r") as f:
        v = _attr_vector(f.attrs, ("domain", "fronttrack.domain", "box"))
    if v is None:
        v = [float(q) for q in case["fronttrack"]["domain"]]
    return v


# ---------------------------------------------------------------- snapshots
def snapshot_times(f):
    return {float(f[k].attrs["time"]): k for k in f if k.startswith("step_")}


def read_snapshot(run, t, box):
    """(time, x, tri, stored fields) of the snapshot nearest t, plus the t' = 0 reference positions."""
    with h5py.File(run / "snapshots.h5", "r") as f:
        steps = snapshot_times(f)
        near = min(steps, key=lambda s: abs(s - t))
        g = f[steps[near]]
        tri = g["tri"][...].astype(np.int64)
        x = unwrap(g["x"][...], box, tri)
        stored = {k: g[k][...] for k in ("tension_2", "area_dilation") if k in g}
        g0 = f[steps[min(steps)]]
        if min(steps) != 0.0:
            raise SystemExit(f"{run}: no t' = 0 snapshot for the reference mesh (first is {min(steps)})")
        x0 = unwrap(g0["x"][...], box, g0["tri"][...].astype(np.int64))
        if not np.array_equal(g0["tri"][...], g["tri"][...]):
            raise SystemExit(f"{run}: the triangulation changed between t' = 0 and t' = {near}")
    return near, x, x0, tri, stored


# ---------------------------------------------------------------- strain (neo-Hookean)
def stretches(x0, x, tri):
    """Principal stretches lambda_1 >= lambda_2 per flat triangle: eigenvalues of C = F^T F, from the
    invariants tr C = tr(G0^-1 G), det C = det G / det G0 of the edge metrics G0 (reference) and G (current)."""
    def metric(p):
        a = p[tri[:, 1]] - p[tri[:, 0]]
        b = p[tri[:, 2]] - p[tri[:, 0]]
        return np.einsum("ij,ij->i", a, a), np.einsum("ij,ij->i", a, b), np.einsum("ij,ij->i", b, b)
    E, Fm, G = metric(x0)
    e, f, g = metric(x)
    det0 = E * G - Fm * Fm
    tr = (G * e - 2 * Fm * f + E * g) / det0
    det = (e * g - f * f) / det0
    m = 0.5 * tr
    d = np.sqrt(np.maximum(m * m - det, 0.0))
    return np.sqrt(m + d), np.sqrt(np.maximum(m - d, 0.0))


def neo_hookean_tau2(l1, l2, Gs):
    J = l1 * l2
    return Gs / J * (l2 * l2 - 1.0 / (J * J))


def node_mean(cell, tri, n):
    s = np.zeros(n)
    c = np.zeros(n)
    for k in range(3):
        np.add.at(s, tri[:, k], cell)
        np.add.at(c, tri[:, k], 1.0)
    return s / c


# ---------------------------------------------------------------- z = z_c section
def section_loop(x, tri, zc):
    """Ordered closed polyline (k x 2, counter-clockwise from the rightmost point) where the plane z = zc
    cuts the triangulated surface; the longest loop if there are several."""
    d = x[:, 2] - zc
    pts, seg = {}, []
    for t in tri:
        keys = []
        for i, j in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            if (d[i] < 0) != (d[j] < 0):
                k = (min(i, j), max(i, j))
                if k not in pts:
                    s = d[k[0]] / (d[k[0]] - d[k[1]])
                    pts[k] = x[k[0], :2] + s * (x[k[1], :2] - x[k[0], :2])
                keys.append(k)
        if len(keys) == 2:
            seg.append(keys)
    adj = {}
    for a, b in seg:
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    seen, loops = set(), []
    for start in adj:
        if start in seen:
            continue
        loop, prev, cur = [start], None, start
        seen.add(start)
        while True:
            nxt = [q for q in adj[cur] if q != prev]
            if not nxt or nxt[0] == start or nxt[0] in seen:
                break
            loop.append(nxt[0])
            seen.add(nxt[0])
            prev, cur = cur, nxt[0]
        loops.append(loop)
    P = np.array([pts[k] for k in max(loops, key=len)])
    keep = [0]                                   # drop (near-)duplicate consecutive points
    for i in range(1, len(P)):
        if np.linalg.norm(P[i] - P[keep[-1]]) > 1e-7:
            keep.append(i)
    P = P[keep]
    if np.linalg.norm(P[0] - P[-1]) < 1e-7:
        P = P[:-1]
    if np.sum(P[:, 0] * np.roll(P[:, 1], -1) - np.roll(P[:, 0], -1) * P[:, 1]) < 0:
        P = P[::-1]
    return np.roll(P, -int(np.argmax(P[:, 0])), axis=0)


def polygon_centroid(P):
    x, y = P[:, 0], P[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cr = x * yn - xn * y
    A = cr.sum() / 2
    return np.array([((x + xn) * cr).sum() / (6 * A), ((y + yn) * cr).sum() / (6 * A)])


def section_deviation(P, lam_c=LAM_CUT, n=N_ARC):
    """Signed normal distance (+ outward) of the section, resampled uniformly in arc length, from its
    periodic Fourier low-pass keeping wavelengths >= lam_c (modes m <= perimeter/lam_c)."""
    Q = np.vstack([P, P[:1]])
    s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(Q, axis=0), axis=1))])
    si = np.linspace(0, s[-1], n, endpoint=False)
    R = np.stack([np.interp(si, s, Q[:, 0]), np.interp(si, s, Q[:, 1])], axis=1)
    F = np.fft.rfft(R, axis=0)
    F[int(s[-1] / lam_c) + 1:] = 0
    Lo = np.fft.irfft(F, n, axis=0)
    tg = np.gradient(Lo, axis=0)
    tg /= np.linalg.norm(tg, axis=1)[:, None]
    nrm = np.stack([tg[:, 1], -tg[:, 0]], axis=1)
    if np.sum(np.einsum("ij,ij->i", nrm, Lo - polygon_centroid(P))) < 0:
        nrm = -nrm
    return np.einsum("ij,ij->i", R - Lo, nrm), float(s[-1])


# ---------------------------------------------------------------- diagnostics
def diagnostics_at(run, t):
    with h5py.File(run / "diagnostics.h5", "r") as f:
        g = f["diagnostics"]
        tt = g["t"][...]
        i = int(np.argmin(np.abs(tt - t)))
        return float(tt[i]), float(g["D"][i]), float(g["yc"][i])


# ---------------------------------------------------------------- one run
def analyse(label, run, times):
    case = read_case(run)
    solver = solver_of(run)
    ft = solver.startswith("ft")
    if ft:
        box = ft_box(run, case)
        spacing = [float(L) / float(c) for L, c in zip(case["fronttrack"]["domain"], case["fronttrack"]["cells"])]
        if max(spacing) - min(spacing) > 1e-12 * max(spacing):
            print(f"warning: {label}: anisotropic cells {spacing}; Δ = Δx is reported", file=sys.stderr)
        delta = spacing[0]
    else:
        box, delta = None, D96
    p = case["particle"]
    if p.get("law", "neo-hookean") != "neo-hookean":
        raise SystemExit(f"{label}: law {p.get('law')!r}; the τ₂ formula here is the neo-Hookean one")
    Gs = 1.0 * float(case["flow"]["shear_rate"]) * float(p["radius"]) / float(p["capillary"])
    rows = []
    for t in times:
        try:
            ts, x, x0, tri, stored = read_snapshot(run, t, box)
        except ValueError as e:  # a mesh that cannot be unwrapped
            raise SystemExit(f"membrane_roughness.py: {label}: {e}")
        if abs(ts - t) > MAX_SNAPSHOT_GAP:   # e.g. the run stopped earlier: no row rather than a repeated one
            print(f"warning: {label}: no snapshot within {MAX_SNAPSHOT_GAP} of t' = {t:g} (nearest {ts:g}); skipped",
                  file=sys.stderr)
            continue
        zc = float(x[:, 2].mean())
        hp, perim = section_deviation(section_loop(x, tri, zc))
        l1, l2 = stretches(x0, x, tri)
        tau2 = neo_hookean_tau2(l1, l2, Gs)
        dJ = l1 * l2 - 1.0
        tau2_node = node_mean(tau2, tri, len(x))
        td, D, yc = diagnostics_at(run, t)
        row = dict(label=label, run=str(run), solver=solver, t_request=t, t=ts, t_diag=td,
                   Delta=delta, Delta_is_reference=not ft, box=box, n_nodes=len(x), n_tri=len(tri),
                   lam_cut=LAM_CUT, perimeter=perim,
                   sec_max_dev=float(np.abs(hp).max()), sec_rms_dev=float(np.sqrt(np.mean(hp ** 2))),
                   frac_nodes_tau2_neg=float((tau2_node < TAU2_COMPRESSED).mean()),
                   tau2_min=float(tau2.min()), J1_min=float(dJ.min()), J1_max=float(dJ.max()),
                   frac_tri_J1_neg=float((dJ < 0).mean()), D=D, yc=yc)
        # the solver's own per-triangle fields, where written: agreement of the recomputed strain
        if "tension_2" in stored:
            row["check_tau2_maxabs_diff"] = float(np.abs(stored["tension_2"] - tau2).max())
        if "area_dilation" in stored:
            row["check_J1_maxabs_diff"] = float(np.abs(stored["area_dilation"] - dJ).max())
        rows.append(row)
    return rows


# ---------------------------------------------------------------- output
HEADER = ("| run | solver | Δ/a | t′ (snapshot) | sec. max dev [a] | sec. RMS dev [a] | frac. nodes τ₂<0 "
          "| J−1 min | J−1 max | D | y_c/a |")


def table_row(r):
    dl = f"{r['Delta']:.4f}" + (" (ref.)" if r["Delta_is_reference"] else "")
    return (f"| {r['label']} | {r['solver']} | {dl} | {r['t']:g} | {r['sec_max_dev']:.4f} | {r['sec_rms_dev']:.5f} | "
            f"{r['frac_nodes_tau2_neg']:.4f} | {r['J1_min']:+.4f} | {r['J1_max']:+.4f} | {r['D']:.4f} | {r['yc']:.4f} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--times", default="3,10,20,50", help="comma-separated t′ (nearest snapshot is used)")
    ap.add_argument("--out", help="write all values to this JSON file")
    ap.add_argument("runs", nargs="+", metavar="LABEL=RUNDIR")
    a = ap.parse_args(argv)
    times = [float(s) for s in a.times.split(",") if s.strip()]
    runs = []
    for spec in a.runs:
        if "=" not in spec:
            ap.error(f"{spec!r}: expected LABEL=RUNDIR")
        label, d = spec.split("=", 1)
        runs.append((label, pathlib.Path(d)))
    rows = []
    print(f"Section: z = z_c (node-mean z); low-pass keeps λ ≥ 4Δ₉₆ = {LAM_CUT:.4f}a for every run (fixed cut). "
          f"BEM has no grid: its Δ is the 96-cell reference 10/96 a. τ₂ < 0 means τ₂ < {TAU2_COMPRESSED:g} μγ̇a "
          "(node = mean of adjacent triangles), neo-Hookean (2.3)–(2.4) from the t′ = 0 and current meshes. "
          "D, y_c from diagnostics.h5 at the output nearest t′.\n")
    print(HEADER)
    print("|" + "---|" * HEADER.count(" | ") + "---|")
    for label, d in runs:
        for r in analyse(label, d, times):
            rows.append(r)
            print(table_row(r), flush=True)
    checks = [(r["label"], r["t"], r.get("check_tau2_maxabs_diff"), r.get("check_J1_maxabs_diff")) for r in rows]
    worst_tau = max((c[2] for c in checks if c[2] is not None), default=None)
    worst_J = max((c[3] for c in checks if c[3] is not None), default=None)
    if worst_tau is not None or worst_J is not None:
        fmt = lambda v: "n/a" if v is None else f"{v:.2e}"
        print(f"\nrecomputed vs the snapshots' own fields: max |τ₂ − tension_2| = {fmt(worst_tau)} μγ̇a, "
              f"max |(J−1) − area_dilation| = {fmt(worst_J)}")
    if a.out:
        with open(a.out, "w") as f:
            json.dump(dict(lam_cut=LAM_CUT, delta_96=D96, tau2_threshold=TAU2_COMPRESSED, times=times, rows=rows),
                      f, indent=1)


if __name__ == "__main__":
    main()
