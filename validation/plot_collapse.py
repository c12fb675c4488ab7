#!/usr/bin/env python3
"""The paper's Fig. 4: V_lat and D against h/a for several front-tracking starts h0, with the
boundary-element quasi-steady points and the correlation (4.18) (ε_cr = 0.15).
Usage: plot_collapse.py OUT.png EPS BEM_quasi_steady.h5 FT1.h5 [FT2.h5 ...]"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    out, eps, bem, fts = sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4:]
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for f in fts:
        h = h5py.File(f, "r", locking=False)
        d = h["diagnostics"]
        label = f"front tracking, h0 = {h.attrs.get('particle.h0', '?')}"
        ax[0].plot(d["yc"][:], d["vy"][:], lw=1, label=label)
        ax[1].plot(d["yc"][:], d["D"][:], lw=1, label=label)
    q = h5py.File(bem, "r", locking=False)["quasi_steady"]
    ax[0].plot(q["h"][:], q["v_lat"][:], "ko", label="boundary elements, quasi-steady")
    ax[1].plot(q["h"][:], q["D"][:], "ko", label="boundary elements, quasi-steady")
    h = np.linspace(1.4, 3.1, 50)
    ecr = 0.15
    corr = (0.65 * ecr + 0.021) / h**2 + (0.02 * (eps - ecr) ** 0.6 / h**1.35 if eps > ecr else 0)
    ax[0].plot(h, corr, "k--", label="correlation (4.18), ε_cr = 0.15")
    ax[0].set(xlabel="h/a", ylabel="V_lat / γ̇a", title=f"migration velocity, ε = {eps} (Fig. 4)")
    ax[1].set(xlabel="h/a", ylabel="D", title="deformation (Fig. 4 inset)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
