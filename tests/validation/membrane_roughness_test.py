#!/usr/bin/env python3
"""validation/ft/membrane_roughness.py on synthetic runs with known answers:
- a sphere shrunk uniformly by 0.9: every triangle has λ₁ = λ₂ = 0.9, so J − 1 = −0.19 and the
  neo-Hookean τ₂ = G_s (1 − 0.9⁻⁶) < 0 at every node; grown by 1.1: J − 1 = 0.21, no node in
  compression;
- a front-tracking run whose nodes are wrapped into the periodic box gives the same numbers as
  the unwrapped positions, and Δ = L/N of its grid;
- the section deviation at the fixed cut (wavelengths ≥ 0.417a kept) returns a wiggle of
  wavelength 0.21a and amplitude 0.005a, and ignores one of wavelength 1.05a.
Run by ctest (Validation.membrane_roughness)."""
import json
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SCRIPT = os.path.join(ROOT, "validation", "ft", "membrane_roughness.py")
fail = []


def check(what, ok):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        fail.append(what)


def sphere(level):
    """Unit sphere: an octahedron subdivided `level` times, nodes projected on the sphere."""
    x = [np.array(p, float) for p in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))]
    tri = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    for _ in range(level):
        mid, out = {}, []

        def m(i, j):
            k = (min(i, j), max(i, j))
            if k not in mid:
                p = x[i] + x[j]
                x.append(p / np.linalg.norm(p))
                mid[k] = len(x) - 1
            return mid[k]
        for a, b, c in tri:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        tri = out
    return np.array(x), np.array(tri, np.int32)


def write_run(folder, solver, frames, tri, box=None, cells=None):
    """frames: [(t, x)], the first at t = 0 (the reference sphere)."""
    os.makedirs(folder)
    case = "[particle]\nlaw = \"neo-hookean\"\ncapillary = 0.5\nradius = 1.0\n[flow]\nshear_rate = 1.0\n"
    if box:
        case += f"[fronttrack]\ndomain = {list(box)}\ncells = {list(cells)}\n"
    with open(os.path.join(folder, "case.toml"), "w") as f:
        f.write(case)
    with h5py.File(os.path.join(folder, "snapshots.h5"), "w") as f:
        for i, (t, x) in enumerate(frames):
            g = f.create_group(f"step_{i:06d}")
            g.attrs["time"] = t
            g["x"], g["tri"] = x, tri
    with h5py.File(os.path.join(folder, "diagnostics.h5"), "w") as f:
        f.attrs["solver"] = solver
        g = f.create_group("diagnostics")
        g["t"] = [t for t, _ in frames]
        g["D"] = np.zeros(len(frames))
        g["yc"] = np.full(len(frames), 2.0)


def run(args, out):
    r = subprocess.run([sys.executable, SCRIPT, "--out", out] + args, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout, r.stderr)
        raise SystemExit("membrane_roughness.py failed")
    with open(out) as f:
        return json.load(f)["rows"]


with tempfile.TemporaryDirectory() as tmp:
    # 1. Uniform compression and stretch: exact strains.
    x0, tri = sphere(4)
    centre = np.array([0.0, 2.0, 1.0])
    frames = [(0.0, x0 + centre), (1.0, 0.9 * x0 + centre), (2.0, 1.1 * x0 + centre)]
    write_run(os.path.join(tmp, "bem"), "bemcapsule", frames, tri)
    # 2. The same frames as front tracking, every other node wrapped into a 4 × 4 × 4 box.
    box = (4.0, 4.0, 4.0)
    wrapped = []
    for t, x in frames:
        w = x.copy()
        w[::2, 0] += box[0]
        w[1::4, 2] -= box[2]
        wrapped.append((t, w))
    write_run(os.path.join(tmp, "ft"), "ftcapsule", wrapped, tri, box, (32, 32, 32))
    rows = run(["--times", "1,2", f"B={tmp}/bem", f"F={tmp}/ft"], os.path.join(tmp, "a.json"))
    by = {(r["label"], r["t"]): r for r in rows}
    Gs = 1.0 * 1.0 / 0.5
    tau_shrunk = Gs * (1.0 - 0.9 ** -6)  # Gs/J (λ² − 1/J²) with λ = 0.9, J = λ²
    for lab in ("B", "F"):
        s, g = by[(lab, 1.0)], by[(lab, 2.0)]
        check(f"{lab}: shrunk sphere J − 1 = −0.19 on every triangle",
              abs(s["J1_min"] + 0.19) < 1e-12 and abs(s["J1_max"] + 0.19) < 1e-12)
        check(f"{lab}: shrunk sphere τ₂ = G_s(1 − 0.9⁻⁶) = {tau_shrunk:.4f}, every node compressed",
              abs(s["tau2_min"] - tau_shrunk) < 1e-6 * abs(tau_shrunk) and s["frac_nodes_tau2_neg"] == 1.0)
        check(f"{lab}: grown sphere J − 1 = 0.21, no node compressed",
              abs(g["J1_min"] - 0.21) < 1e-12 and abs(g["J1_max"] - 0.21) < 1e-12
              and g["frac_nodes_tau2_neg"] == 0.0)
    for t in (1.0, 2.0):
        b, f = by[("B", t)], by[("F", t)]
        check(f"t′ = {t:g}: the wrapped front-tracking run equals the unwrapped one",
              all(abs(b[k] - f[k]) < 1e-10 for k in ("J1_min", "J1_max", "sec_max_dev", "sec_rms_dev"))
              # τ₂ of an isotropic stretch takes λ₂ from √(m − √(m² − det)), m² − det ≈ 0: the
              # positions' rounding (1e-15 after a shift by the box) enters as its square root
              and abs(b["tau2_min"] - f["tau2_min"]) < 1e-6 * abs(b["tau2_min"]))
    check("Δ of the front-tracking run is L/N = 0.125", abs(by[("F", 1.0)]["Delta"] - 0.125) < 1e-15)

    # 3. The section at the fixed cut: a radial wiggle r = 1 + A cos(kφ) about the z axis.
    xs, tris = sphere(6)
    A = 0.005

    def wiggle(k):
        phi = np.arctan2(xs[:, 1], xs[:, 0])
        return xs * (1.0 + A * np.cos(k * phi))[:, None] + centre
    write_run(os.path.join(tmp, "w"), "bemcapsule",
              [(0.0, xs + centre), (1.0, wiggle(30)), (2.0, wiggle(6))], tris)
    rows = run(["--times", "0,1,2", f"W={tmp}/w"], os.path.join(tmp, "w.json"))
    dev = {r["t"]: r["sec_max_dev"] for r in rows}
    lam = {1.0: 2 * math.pi / 30, 2.0: 2 * math.pi / 6}
    print(f"section max deviation: sphere {dev[0.0]:.2e}, λ = {lam[1.0]:.3f}a {dev[1.0]:.2e}, "
          f"λ = {lam[2.0]:.3f}a {dev[2.0]:.2e} (A = {A})")
    check("smooth sphere: deviation below a tenth of A (faceting only)", dev[0.0] < 0.1 * A)
    check("wiggle below the cut (λ = 0.21a): deviation A within 10 %", abs(dev[1.0] - A) < 0.1 * A)
    check("wiggle above the cut (λ = 1.05a): kept by the low-pass, deviation below a tenth of A",
          dev[2.0] < 0.1 * A)

print("membrane_roughness: " + ("all passed" if not fail else f"{len(fail)} failed"))
sys.exit(1 if fail else 0)
