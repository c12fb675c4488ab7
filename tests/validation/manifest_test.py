#!/usr/bin/env python3
"""The suite's measured wall time when it ran in stages (validation/workflow/manifest.py,
busy_wall_s): the union of the runs' own intervals, overlaps counted once, so that two stages
side by side are not counted twice and a gap between sittings is not counted. A plain sum of
the wall times, or the span from first start to last end, fails here. Run by ctest
(Validation.manifest)."""
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "validation"))
sys.path.insert(0, os.path.join(ROOT, "validation", "workflow"))
import manifest  # noqa: E402

fail = []


def rec(start, end):
    return {"finished": float(end), "wall_s": float(end - start)}


cases = [
    ([], 0.0),
    ([rec(0, 10)], 10.0),
    ([rec(0, 10), rec(5, 15)], 15.0),                  # side by side: overlap once
    ([rec(0, 10), rec(2, 3)], 10.0),                   # nested
    ([rec(0, 10), rec(100, 110)], 20.0),               # a gap between sittings is not counted
    ([rec(20, 25), rec(0, 10), rec(5, 15), {"status": "missing"}], 20.0),  # any order; no record
]
for runs, want in cases:
    got = manifest.busy_wall_s(runs)
    if abs(got - want) > 1e-9:
        fail.append(f"{[(r.get('finished', 0) - r.get('wall_s', 0), r.get('finished')) for r in runs]}: {got}, want {want}")

print("\n".join("FAIL: " + f for f in fail) or "manifest: all checks passed")
sys.exit(1 if fail else 0)
