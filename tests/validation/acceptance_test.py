#!/usr/bin/env python3
"""The BEM mesh extrapolation of the acceptance table (validation/ft/acceptance.py,
bem_mesh_value) on synthetic level sequences: an exact second-order sequence is extrapolated to
its limit with order 2; a non-monotone one, or one whose observed order is outside [1, 3], is
not extrapolated. Run by ctest (Validation.acceptance)."""
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "validation", "ft"))
from acceptance import bem_mesh_value  # noqa: E402

fail = []
v_inf, C = 0.0213, 0.05
# Edge length halves per level: v(L) = v∞ + C 4^(−L), order 2.
val, err, how = bem_mesh_value({L: v_inf + C * 4.0 ** (-L) for L in (3, 4, 5)})
if abs(val - v_inf) > 1e-14 or "order 2.00" not in how:
    fail.append(f"second order: {val!r} vs {v_inf!r}, {how}")
if abs(err - C * 4.0 ** (-5)) > 1e-14:
    fail.append(f"error should be the extrapolation's change: {err!r}")
# Only the three finest levels count.
val4, _, _ = bem_mesh_value({2: 9.0, 3: v_inf + C / 64, 4: v_inf + C / 256, 5: v_inf + C / 1024})
if abs(val4 - v_inf) > 1e-14:
    fail.append("a fourth, coarser level must not enter")
# Non-monotone: the finest level, error = its last change.
val, err, how = bem_mesh_value({3: 1.0, 4: 1.1, 5: 1.05})
if val != 1.05 or abs(err - 0.05) > 1e-15 or "not extrapolated" not in how:
    fail.append(f"non-monotone: {val}, {err}, {how}")
# Observed order 4 (outside [1, 3]): not extrapolated.
val, err, how = bem_mesh_value({3: 1.0 + 16 ** -3, 4: 1.0 + 16 ** -4, 5: 1.0 + 16 ** -5})
if val != 1.0 + 16 ** -5 or "not extrapolated" not in how:
    fail.append(f"order 4: {val}, {how}")
# Two levels: the finest, error the difference.
val, err, how = bem_mesh_value({3: 2.0, 4: 2.5})
if val != 2.5 or err != 0.5 or how != "finest level":
    fail.append(f"two levels: {val}, {err}, {how}")

for f in fail:
    print("FAIL", f)
print("acceptance:", "ok" if not fail else f"{len(fail)} failures")
sys.exit(1 if fail else 0)
