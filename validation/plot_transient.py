#!/usr/bin/env python3
"""Plot a transient run's diagnostics (the paper's Fig. 3 quantities: D, phi, V_lat, V_slip,
x_c, y_c against t' = γ̇t) and V_lat against h (Fig. 4) from one or more diagnostics.h5 files.
Usage: plot_transient.py OUT.png RUN1/diagnostics.h5 [RUN2/diagnostics.h5 ...]"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    out, files = sys.argv[1], sys.argv[2:]
    fig, ax = plt.subplots(2, 2, figsize=(10, 7.5))
    for f in files:
        h = h5py.File(f, "r", locking=False)
        d = h["diagnostics"]
        label = f"{h.attrs.get('solver', '?')} h0={h.attrs.get('particle.h0', '?')}"
        t = d["t"][:]
        ax[0, 0].plot(t, d["D"][:], label=f"D, {label}")
        ax[0, 0].plot(t, d["phi"][:] / np.pi, "--", label=f"φ/π, {label}")
        ax[0, 1].plot(t, d["vy"][:], label=f"V_lat, {label}")
        ax[0, 1].plot(t, d["v_slip"][:], "--", label=f"V_slip, {label}")
        ax[1, 0].plot(t, d["xc"][:] / 10, label=f"x_c/10, {label}")
        ax[1, 0].plot(t, d["yc"][:], "--", label=f"y_c, {label}")
        ax[1, 1].plot(d["yc"][:], d["vy"][:], label=label)
    ax[0, 0].set(xlabel="t' = γ̇t", title="deformation and inclination (Fig. 3a)")
    ax[0, 1].set(xlabel="t'", ylabel="velocity / γ̇a", title="lateral and slip velocity (Fig. 3b)")
    ax[1, 0].set(xlabel="t'", ylabel="position / a", title="centre of mass (Fig. 3b inset)")
    ax[1, 1].set(xlabel="h/a", ylabel="V_lat / γ̇a", title="migration velocity vs height (Fig. 4)")
    for a in ax.flat:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
