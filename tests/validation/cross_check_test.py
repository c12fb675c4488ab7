#!/usr/bin/env python3
"""The report's cross-check section (validation/report_sections/cross_check.py) on synthetic
acceptance rows: a point closes only when all four quantities pass, a single-grid value is
marked, and a missing acceptance file gives a note instead of a table. Run by ctest
(Validation.cross_check)."""
import json
import os
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "validation"))
from report_sections import cross_check as X  # noqa: E402

fail = []


class Rep:
    def __init__(self):
        self.blocks = []

    def section(self, title, anchor=None):
        self.blocks.append(("section", title))

    def add(self, *block):
        self.blocks.append(block)


def row(eps, h, q, status, grid="extrapolated"):
    return {"eps": eps, "h": h, "quantity": q, "tolerance": 0.05, "status": status, "bem": 1.0,
            "bem_level": 4, "bem_converged": 1, "bem_error": 0.01, "grid": grid,
            "ft_grid_error": 0.02 if grid == "extrapolated" else None, "ft": 1.03,
            "rel": 0.03 if status == "pass" else 0.3}


rows = [row(0.1, 2.0, q, "pass") for q in ("v_lat", "v_slip", "S22", "D")]
rows += [row(0.6, 2.0, q, "pass" if q != "S22" else "fail", grid="finest grid, not extrapolated")
         for q in ("v_lat", "v_slip", "S22", "D")]
with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "acceptance.json")
    with open(path, "w") as f:
        json.dump(rows, f)
    rep = Rep()
    X.extrapolated(rep, path, slip=os.path.join(d, 'none.json'))
    text = [b[1] for b in rep.blocks if b[0] == "p"]
    tables = [b for b in rep.blocks if b[0] == "table"]
    if not text or not text[0].startswith("1 of 2 held points"):
        fail.append(f"closed count: {text[:1]!r}")
    if "1 have a front-tracking grid sequence" not in text[0]:
        fail.append("grid-sequence count missing")
    if len(tables) != 1 or len(tables[0][2]) != 2:
        fail.append("expected one table with two rows")
    else:
        r01, r06 = tables[0][2]
        if r01[-1] != "yes" or r06[-1] != "no":
            fail.append(f"all-pass column: {r01[-1]!r}, {r06[-1]!r}")
        if "*" in r01[2] or "*" not in r06[2]:
            fail.append("single-grid marker")
        if "± 0.02" not in r01[2]:
            fail.append("FT error missing")
    rep = Rep()
    X.extrapolated(rep, os.path.join(d, "absent.json"))
    if any(b[0] == "table" for b in rep.blocks) or "No acceptance table" not in rep.blocks[-1][1]:
        fail.append("missing file must give a note and no table")

# The slip-correction table: only the a/9.6 rows, the count of values inside their tolerances,
# and ✗ on a value outside (here: D at ε = 0.3, 4 % against 3 %, and the uncorrected row).
def slip(eps, mode, spacing, rel):
    r = {"eps": eps, "h": 2.0, "spacing": spacing, "mode": mode, "compressed": 0.05}
    for q, tol in (("v_lat", 0.05), ("v_slip", 0.10), ("S22", 0.10), ("D", 0.03)):
        r[f"rel_{q}"], r[f"tol_{q}"] = rel, tol
    return r


with tempfile.TemporaryDirectory() as d:
    acc = os.path.join(d, "acceptance.json")
    with open(acc, "w") as f:
        json.dump(rows, f)
    sp = os.path.join(d, "slip.json")
    with open(sp, "w") as f:
        json.dump([slip(0.1, "slip", "a/9.6", 0.02), slip(0.3, "slip", "a/9.6", 0.04),
                   slip(0.1, "plain", "a/9.6", 0.2), slip(0.1, "slip", "a/6.4", 0.2)], f)
    rep = Rep()
    X.extrapolated(rep, acc, slip=sp)
    tables = [b for b in rep.blocks if b[0] == "table"]
    text = [b[1] for b in rep.blocks if b[0] == "p"]
    if len(tables) != 2 or len(tables[1][2]) != 3:
        fail.append("slip table: expected a second table with the three a/9.6 rows")
    elif not any("7 of 8 values of 2 held points" in t for t in text):
        fail.append(f"slip count: {text[-1]!r}")
    else:
        flags = {(r[0], r[2]): r[3] for r in tables[1][2]}
        if flags[(0.3, "corrected")] != "+4.0 %" or not flags[(0.1, "as the solver is")].endswith("✗"):
            fail.append(f"slip marks: {flags}")

for f in fail:
    print("FAIL", f)
print("cross_check:", "ok" if not fail else f"{len(fail)} failures")
sys.exit(1 if fail else 0)
