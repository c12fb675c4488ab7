#!/usr/bin/env python3
"""Whether a held point's series is stationary: the means of V_lat, V_slip, D, S₂₂, the area and
the volume over consecutive windows of its diagnostics (per-height series RUN/h_H), so that a
drift is told apart from a fluctuation about a fixed mean (ft/held_value.py assumes the latter
for a point that is not steady). Works for both solvers' held runs.

usage: series_windows.py RUN H [WIDTH]
  RUN: a held run's folder; H: the height (its h_H folder); WIDTH: window length in t′ (default 20).
Prints one row per full window (t_from, t_to, the means) and the relative change of each mean
from the second window (past the approach from the start shape; the first with fewer than three
windows) to the last. Exit 2 on bad arguments or a missing series."""
import sys

import h5py
import numpy as np

import held_value

QUANTITIES = {**held_value.SERIES, "area": lambda d: d["area"][()], "volume": lambda d: d["volume"][()]}


def windows(run, h, width):
    """[(t_from, t_to, {quantity: mean})] over the full windows [k·width, (k+1)·width)."""
    path = held_value.height_dir(run, h) / "diagnostics.h5"
    with h5py.File(path, "r") as f:
        d = f["diagnostics"]
        t = d["t"][()]
        series = {q: np.asarray(get(d), dtype=float) for q, get in QUANTITIES.items()}
    out = []
    k = 0
    while (k + 1) * width <= t[-1] + 1e-9:
        m = (t >= k * width - 1e-9) & (t < (k + 1) * width - 1e-9)
        if m.any():
            out.append((k * width, (k + 1) * width, {q: float(y[m].mean()) for q, y in series.items()}))
        k += 1
    return out


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    try:
        h = float(argv[2])
        width = float(argv[3]) if len(argv) == 4 else 20.0
        rows = windows(argv[1], h, width)
    except (ValueError, OSError, KeyError) as e:
        print(f"series_windows.py: {e}", file=sys.stderr)
        return 2
    if not rows:
        print("series_windows.py: no full window", file=sys.stderr)
        return 2
    names = list(QUANTITIES)
    print("| t′ | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    for a, b, m in rows:
        print(f"| {a:g}–{b:g} | " + " | ".join(f"{m[q]:.5g}" for q in names) + " |")
    first, last = rows[1] if len(rows) > 2 else rows[0], rows[-1]
    print(f"change from t′ {first[0]:g}–{first[1]:g} to {last[0]:g}–{last[1]:g}: " +
          ", ".join(f"{q} {last[2][q] / first[2][q] - 1:+.2%}" for q in names))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
