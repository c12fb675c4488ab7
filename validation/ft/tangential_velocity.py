#!/usr/bin/env python3
"""The front tracking's membrane velocity against the BEM's on the same shape.

usage: tangential_velocity.py CASE.toml PREFIX T [T ...] [--bem BIN] [--set TABLE.KEY=V ...]

PREFIX is the output of `ft_held_front CASE PREFIX T...` (the held front's nodes, PREFIX_t<T>.txt,
the fluid velocity interpolated there, PREFIX_t<T>_u.txt, and in PREFIX_diag.txt's header the
kernel, the grid spacing Δ and the sheet slip c_sheet of fronttrack/slip_correction.hpp). For each T the BEM velocity of the
same shape, with the same membrane law and mesh, comes from `bem_shape_velocity CASE ...` (the
--set options are passed to it: give it the FT run's particle keys). Per time it prints:

  δu/u_t       rms of δu = u_FT − u_BEM over rms of the BEM's tangential velocity relative to its
               mean (area-weighted nodes)
  T, ω         the magnitudes of the rigid part of δu (least squares δu ≈ T + ω × (x − x_c) − c f_t)
  c/Δ          the fitted coefficient of the membrane's own tangential load f_t = F_t / A_node
               (force per area on the fluid, μ = 1), in units of the grid spacing Δ
  c_sheet/Δ    the same coefficient for a flat sheet aligned with the grid (no fit; (S1) of
               fronttrack/slip_correction.hpp, as ft_held_front writes it)
  R²           share of the tangential variance of δu (rigid part removed) that −c f_t explains
  c_s/Δ, c_r/Δ the same fit with f_t split into its part smooth on the grid scale, a Gaussian average
               of width Δ over the surface's nodes (area-weighted), and the rest (the mesh-scale
               part): R²_sr the variance explained by the two; f_r/f_t the rms of the mesh-scale
               part over that of f_t
  frac. J<1    the fraction of triangles whose area shrank (J < 1)

Python 3 with numpy.
"""
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def read(name, cols):
    a = np.loadtxt(name, ndmin=2)
    if a.shape[1] != cols:
        sys.exit(f"tangential_velocity.py: {name} has {a.shape[1]} columns, expected {cols}")
    return a


def geometry(tri, X):
    a, b, c = (X[tri[:, i]] for i in range(3))
    n2 = np.cross(b - a, c - a)
    area = 0.5 * np.linalg.norm(n2, axis=1)
    node_area = np.zeros(len(X))
    node_n = np.zeros_like(X)
    for k in range(3):
        np.add.at(node_area, tri[:, k], area / 3.0)
        np.add.at(node_n, tri[:, k], n2)
    node_n /= np.linalg.norm(node_n, axis=1)[:, None]
    return area, n2 / (2.0 * area)[:, None], node_area, node_n


def smooth(X, A, V, sigma, chunk=512):
    """Area-weighted Gaussian average of the node field V over the nodes within a few sigma."""
    out = np.zeros_like(V)
    for s0 in range(0, len(X), chunk):
        d2 = ((X[s0:s0 + chunk, None, :] - X[None, :, :]) ** 2).sum(axis=2)
        g = np.exp(-0.5 * d2 / sigma ** 2) * A[None, :]
        out[s0:s0 + chunk] = (g @ V) / g.sum(axis=1)[:, None]
    return out


def analyse(tri, X0, X, u_ft, u_bem, F, spacing):
    _, _, A, n = geometry(tri, X)
    w = A / A.sum()
    xc = w @ X
    f = F / A[:, None]
    ft = f - np.einsum("ij,ij->i", f, n)[:, None] * n
    du = u_ft - u_bem
    # Least squares du ≈ T + ω × r − c f_t over the nodes' three components, weighted by area.
    r = X - xc
    N = len(X)
    M = np.zeros((3 * N, 7))
    for k in range(3):
        M[k::3, k] = 1.0
    # ω × r: x: ω_y r_z − ω_z r_y; y: ω_z r_x − ω_x r_z; z: ω_x r_y − ω_y r_x
    M[0::3, 4], M[0::3, 5] = r[:, 2], -r[:, 1]
    M[1::3, 5], M[1::3, 3] = r[:, 0], -r[:, 2]
    M[2::3, 3], M[2::3, 4] = r[:, 1], -r[:, 0]
    M[:, 6] = -ft.reshape(-1)
    sw = np.sqrt(np.repeat(w, 3))
    coef, *_ = np.linalg.lstsq(M * sw[:, None], du.reshape(-1) * sw, rcond=None)
    rigid = (M[:, :6] @ coef[:6]).reshape(N, 3)
    res = du - rigid
    res_t = res - np.einsum("ij,ij->i", res, n)[:, None] * n
    pred = -coef[6] * ft
    var_t = w @ np.einsum("ij,ij->i", res_t, res_t)
    r2 = 1.0 - (w @ np.einsum("ij,ij->i", res_t - pred, res_t - pred)) / var_t
    ub = u_bem - w @ u_bem
    ub_t = ub - np.einsum("ij,ij->i", ub, n)[:, None] * n
    scale = math.sqrt(w @ np.einsum("ij,ij->i", ub_t, ub_t))
    # The same fit with f_t split into its grid-smooth and its mesh-scale parts.
    fs = smooth(X, A, ft, spacing)
    fs -= np.einsum("ij,ij->i", fs, n)[:, None] * n
    fr = ft - fs
    M2 = np.hstack([M[:, :6], -fs.reshape(-1, 1), -fr.reshape(-1, 1)])
    coef2, *_ = np.linalg.lstsq(M2 * sw[:, None], du.reshape(-1) * sw, rcond=None)
    res2 = du - (M2[:, :6] @ coef2[:6]).reshape(N, 3)
    res2_t = res2 - np.einsum("ij,ij->i", res2, n)[:, None] * n
    pred2 = -coef2[6] * fs - coef2[7] * fr
    r2sr = 1.0 - (w @ np.einsum("ij,ij->i", res2_t - pred2, res2_t - pred2)) / (w @ np.einsum("ij,ij->i", res2_t, res2_t))
    from membrane_roughness import stretches  # noqa: E402
    l1, l2 = stretches(X0, X, tri)
    J = l1 * l2
    out = {"δu/u_t": math.sqrt(w @ np.einsum("ij,ij->i", du, du)) / scale,
           "T": float(np.linalg.norm(coef[:3])), "ω": float(np.linalg.norm(coef[3:6])),
           "c/Δ": coef[6] / spacing, "R²": r2, "c_s/Δ": coef2[6] / spacing, "c_r/Δ": coef2[7] / spacing,
           "R²_sr": r2sr, "f_r/f_t": math.sqrt((w @ (fr * fr).sum(axis=1)) / (w @ (ft * ft).sum(axis=1)))}
    out["frac. J<1"] = float(np.mean(J < 1.0))
    return out


def transfer(prefix):
    """Kernel, Δ and c_sheet from the header of ft_held_front's PREFIX_diag.txt."""
    try:
        with open(prefix + "_diag.txt") as f:
            w = f.readline().split()
        if w[:2] != ["#", "kernel"] or w[3] != "spacing" or w[5] != "c_sheet":
            raise ValueError
        return w[2], float(w[4]), float(w[6])
    except (OSError, ValueError, IndexError):
        sys.exit(f"tangential_velocity.py: {prefix}_diag.txt has no ft_held_front header (kernel, spacing, c_sheet)")


def main(argv):
    sys.path.insert(0, HERE)
    bem, sets, pos = None, [], []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("--bem", "--set"):
            if i + 1 >= len(argv):
                sys.exit(f"tangential_velocity.py: {a} needs a value")
            if a == "--bem":
                bem = argv[i + 1]
            else:
                sets += ["--set", argv[i + 1]]
            i += 2
        else:
            pos.append(a)
            i += 1
    if len(pos) < 3:
        sys.exit(__doc__.split("\n\n")[1])
    case, prefix, times = pos[0], pos[1], pos[2:]
    kernel, spacing, c_sheet = transfer(prefix)
    bem = bem or os.path.join(HERE, "..", "..", "build", "bem", "bem_shape_velocity")
    tri = read(prefix + "_tri.txt", 3).astype(int)
    X0 = read(prefix + "_t0.txt", 3)
    print(f"kernel {kernel}, Δ = {spacing:g} a: c_sheet/Δ = {c_sheet / spacing:.4f} (δu_t = −c f_t)")
    rows = []
    for T in times:
        X = read(f"{prefix}_t{T}.txt", 3)
        u_ft = read(f"{prefix}_t{T}_u.txt", 3)
        out = f"{prefix}_t{T}_bem.txt"
        r = subprocess.run([bem, case, f"{prefix}_t{T}.txt", out] + sets, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"tangential_velocity.py: bem_shape_velocity failed: {r.stderr.strip()}")
        b = read(out, 6)
        rows.append((T, analyse(tri, X0, X, u_ft, b[:, :3], b[:, 3:], spacing)))
    keys = list(rows[0][1])
    print("| t′ | " + " | ".join(keys) + " |")
    print("|---" * (len(keys) + 1) + "|")
    for T, s in rows:
        print(f"| {T} | " + " | ".join(f"{s[k]:.4g}" for k in keys) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
