"""The value of a held (quasi-steady) point for the acceptance and grid-sequence tables.

A held row that met the steadiness test is used as it is. A row that did not is the last sample
of a quantity that still fluctuates about a stationary mean (measured: the 2562-node BEM at
ε = 0.1 has V_lat fluctuating by ±2 % rms, the same with a fixed Heun step of 0.001 as with the
adaptive step at two tolerances, so it is no time error). Its last sample is then a random phase
of that fluctuation, so the value used is the mean over the second half of the height's series
(t ≥ t_last/2, past the approach from the start shape), and the rms about it is kept as the
fluctuation. That assumes a stationary series: the FT at ε = 0.6, h/a = 1.5 (a/6.4) is not one,
it drifts over t′ = 20–160 (V_lat +9 %; validation/README.md; check with series_windows.py). The isolated FT velocities are shifted by the row's own
box correction (raw − isolated), which depends on the slowly varying stresslet only.
"""
import pathlib

import h5py
import numpy as np

SERIES = {"v_lat": lambda d: d["vy"][()], "v_slip": lambda d: d["v_slip"][()],
          "D": lambda d: d["D"][()],
          "S22": lambda d: d["S_mem"][()][:, 1, 1] + d["S_vrat"][()][:, 1, 1]}


def height_dir(run, h):
    """The per-height folder of a held run, named as both solvers name it (h_%.4g)."""
    return pathlib.Path(run) / f"h_{h:.4g}"


def series_mean(run, h, quantity):
    """(mean, rms, t_from, t_last) over the second half of the height's series; None if absent."""
    base = quantity.replace("_isolated", "")
    path = height_dir(run, h) / "diagnostics.h5"
    if base not in SERIES or not path.exists():
        return None
    with h5py.File(path, "r") as f:
        d = f["diagnostics"]
        t = d["t"][()]
        if len(t) < 4:
            return None
        y = np.asarray(SERIES[base](d), dtype=float)
    m = t >= 0.5 * t[-1]
    return float(y[m].mean()), float(y[m].std()), float(t[m][0]), float(t[-1])


def held_value(run, row, quantity):
    """(value, fluctuation, how) of one quantity of a held row {h, converged, quantity: ...}."""
    v = float(row[quantity])
    if row["converged"]:
        return v, 0.0, "steady row"
    s = series_mean(run, row["h"], quantity)
    if s is None:
        return v, None, "not steady: last sample (no series)"
    mean, rms, t0, t1 = s
    if quantity.endswith("_isolated"):  # the row's box share, raw − isolated
        mean -= float(row[quantity.replace("_isolated", "")]) - v
    return mean, rms, f"not steady: mean over t' {t0:.3g}–{t1:.3g}"
