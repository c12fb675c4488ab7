#!/usr/bin/env python3
"""validation/ft/membrane_state.py against exact values: an octahedron stretched uniformly
(J = 4, no compression, the octahedron's neighbour angle), the same octahedron squeezed along
one axis (compressed triangles), and one vertex pushed through the opposite face (a fold of
≈ 180°). Run by ctest (Validation.membrane_state)."""
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "validation", "ft", "membrane_state.py")
sys.path.insert(0, os.path.dirname(TOOL))
import membrane_state  # noqa: E402

X0 = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
TRI = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
# Angle between the normals of two faces sharing an edge: 180° − the dihedral angle
# arccos(−1/3) of the regular octahedron = arccos(1/3) = 70.53°.
OCT = math.degrees(math.acos(1.0 / 3.0))

fail = []
s = membrane_state.state(TRI, X0, 2.0 * X0)
if abs(s["J min"] - 4.0) > 1e-12 or abs(s["J max"] - 4.0) > 1e-12:
    fail.append(f"uniform stretch: J {s['J min']}, {s['J max']}")
if s["frac. τ₂ < 0"] != 0.0:
    fail.append(f"uniform stretch: compressed {s['frac. τ₂ < 0']}")
if abs(s["dihedral mean"] - OCT) > 1e-9 or abs(s["dihedral max"] - OCT) > 1e-9:
    fail.append(f"uniform stretch: angle {s['dihedral mean']} against {OCT}")
if abs(s["area"] - 4.0 * 8 * math.sqrt(3) / 2) > 1e-12:  # 8 faces of side √2, scaled by 2²
    fail.append(f"area {s['area']}")

# Squeezed to half along z: every face has λ₂ < 1 with λ₁λ₂² < 1 (τ₂ < 0 of neo-Hookean).
sq = X0 * np.array([1.0, 1.0, 0.5])
s = membrane_state.state(TRI, X0, sq)
if s["frac. τ₂ < 0"] != 1.0:
    fail.append(f"squeeze: compressed fraction {s['frac. τ₂ < 0']}")

# Vertex 4 pushed through to z = −0.9: its four faces turn over against their neighbours.
fold = X0.copy()
fold[4] = [0, 0, -0.9]
s = membrane_state.state(TRI, X0, fold)
if s["dihedral max"] < 170.0:
    fail.append(f"fold: max angle {s['dihedral max']}")

with tempfile.TemporaryDirectory() as tmp:
    p = os.path.join(tmp, "run")
    np.savetxt(p + "_tri.txt", TRI, fmt="%d")
    np.savetxt(p + "_t0.txt", X0)
    np.savetxt(p + "_t5.txt", 2.0 * X0)
    r = subprocess.run([sys.executable, TOOL, p, "5"], capture_output=True, text=True)
    if r.returncode != 0 or "| 5 | 27.71 | 4 | 4 | 0 | 70.53 |" not in r.stdout:
        fail.append(f"CLI: {r.returncode} {r.stdout} {r.stderr}")
    r = subprocess.run([sys.executable, TOOL], capture_output=True, text=True)
    if r.returncode == 0:
        fail.append("no arguments: exit 0")

for f in fail:
    print("FAIL", f)
sys.exit(1 if fail else 0)
