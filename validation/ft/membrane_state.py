#!/usr/bin/env python3
"""The membrane's element-scale state at several times of one capsule: area, area dilation,
compressed fraction and the angles between neighbouring triangles.

usage: membrane_state.py PREFIX [T ...]           (ft_held_front output: PREFIX_tri.txt, PREFIX_t0.txt, PREFIX_t<T>.txt)
       membrane_state.py --snapshots RUNDIR       (every step of RUNDIR/snapshots.h5; its step 0 is the reference)

Measures, per time (lengths in units of a):
  area             the membrane's area (sum of its flat triangles)
  J min / max      area dilation of a triangle, current / reference area
  frac. τ₂ < 0     fraction of triangles whose smaller neo-Hookean tension is compressive:
                   τ₂ = G_s/(λ₁λ₂)(λ₂² − 1/(λ₁λ₂)²) < −10⁻⁹ G_s, with the principal stretches λ₁ ≥ λ₂ of the
                   flat triangle from the reference one (membrane_roughness.py's stretches and
                   neo_hookean_tau2: the law of common/laws/neo_hookean.hpp)
  dihedral mean / p99 / max
                   the angle between the normals of the two triangles of every edge, degrees. A smooth
                   surface meshed like the reference gives the sphere's value (2.5° for the 2562-node
                   icosphere, 5.0° for 642 nodes) times its curvature; folded triangle pairs give ~180°.
Positions from ft_held_front are the front's own (unwrapped) coordinates; snapshots of bemcapsule are
unbounded. Python 3 with numpy and h5py.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from membrane_roughness import neo_hookean_tau2, stretches  # noqa: E402


def state(tri, X0, X):
    a, b, c = (X[tri[:, i]] for i in range(3))
    n = np.cross(b - a, c - a)
    area = 0.5 * np.linalg.norm(n, axis=1)
    l1, l2 = stretches(X0, X, tri)
    un = n / np.linalg.norm(n, axis=1)[:, None]
    edges = {}
    for t, (i, j, k) in enumerate(tri):
        for e in ((i, j), (j, k), (k, i)):
            edges.setdefault((min(e), max(e)), []).append(t)
    pairs = np.array([v for v in edges.values() if len(v) == 2])
    cosang = np.clip(np.einsum('ij,ij->i', un[pairs[:, 0]], un[pairs[:, 1]]), -1.0, 1.0)
    ang = np.degrees(np.arccos(cosang))
    J = l1 * l2
    return {"area": area.sum(), "J min": J.min(), "J max": J.max(),
            "frac. τ₂ < 0": float(np.mean(neo_hookean_tau2(l1, l2, 1.0) < -1e-9)),
            "dihedral mean": ang.mean(), "dihedral p99": np.percentile(ang, 99), "dihedral max": ang.max()}


def table(rows):
    keys = list(rows[0][1])
    print("| t′ | " + " | ".join(keys) + " |")
    print("|---" * (len(keys) + 1) + "|")
    for t, s in rows:
        print(f"| {t:g} | " + " | ".join(f"{s[k]:.4g}" for k in keys) + " |")


def main(argv):
    if len(argv) == 2 and argv[0] == "--snapshots":
        import h5py
        with h5py.File(f"{argv[1]}/snapshots.h5", "r") as f:
            steps = sorted(k for k in f if k.startswith("step_"))
            tri = f[steps[0]]["tri"][()]
            X0 = f[steps[0]]["x"][()]
            rows = [(float(f[k].attrs.get("time", np.nan)), state(tri, X0, f[k]["x"][()])) for k in steps[1:]]
    elif len(argv) >= 1 and not argv[0].startswith("-"):
        prefix = argv[0]
        tri = np.loadtxt(f"{prefix}_tri.txt", dtype=int)
        X0 = np.loadtxt(f"{prefix}_t0.txt")
        rows = [(float(T), state(tri, X0, np.loadtxt(f"{prefix}_t{T}.txt"))) for T in argv[1:]]
    else:
        sys.exit(__doc__)
    if not rows:
        sys.exit("membrane_state.py: no times")
    table(rows)


if __name__ == "__main__":
    main(sys.argv[1:])
