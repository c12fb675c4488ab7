#!/usr/bin/env python3
"""Whether rerun runs reproduce committed ones bit for bit: every dataset of every HDF5 file
under OLD/ID equals the same dataset under NEW/ID (NaN equal to NaN; attributes such as run
times and commits are not compared). Used to show that a solver change which should not change
the numbers does not (validation/results/paper/README.md, stage 8), and, for one that should,
by how much the held values moved: for each run that differs, every column c of each file's
`quasi_steady` table gets max |c_new − c_old| / max |c_old| (stage 9).

usage: compare_runs.py NEW_RUNS OLD_RUNS [ID ...]
  NEW_RUNS, OLD_RUNS: folders of run folders (e.g. SCRATCH/paper/runs, validation/results/paper/runs);
  ID: the runs to compare (default: every run folder of NEW_RUNS with a run.json).
Prints one line per run (for a differing run, also a line "held change:" with those numbers),
the largest held change of each column over all runs, and a summary; exit 0 if all are identical, 1 if any differs or is
missing, 2 on bad arguments."""
import os
import sys

import h5py
import numpy as np


def h5_files(new, old):
    """(rel, old file, new file or None if missing) for every HDF5 file under old, opened."""
    for dirpath, _, files in os.walk(old):
        for fn in sorted(files):
            if not fn.endswith(".h5"):
                continue
            rel = os.path.relpath(os.path.join(dirpath, fn), old)
            if not os.path.exists(os.path.join(new, rel)):
                yield rel, None, None
                continue
            with h5py.File(os.path.join(old, rel), "r") as a, h5py.File(os.path.join(new, rel), "r") as b:
                yield rel, a, b


def differences(new, old):
    """The 'file:dataset' names under old that are missing from new or differ."""
    bad = []
    for rel, a, b in h5_files(new, old):
        if b is None:
            bad.append(rel + " missing")
            continue
        names = []
        a.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        for n in names:
            if n not in b or not np.array_equal(a[n][()], b[n][()], equal_nan=True):
                bad.append(f"{rel}:{n}")
    return bad


def held_changes(new, old):
    """{column: max |new − old| / max |old|} over the quasi_steady tables of the run's HDF5 files
    (a column whose shape changed counts as inf)."""
    out = {}
    for _, a, b in h5_files(new, old):
        if b is None or "quasi_steady" not in a or "quasi_steady" not in b:
            continue
        for c, d in a["quasi_steady"].items():
            x = np.asarray(d[()], dtype=float)
            y = np.asarray(b["quasi_steady"][c][()], dtype=float) if c in b["quasi_steady"] else None
            if y is None or y.shape != x.shape or not np.array_equal(np.isnan(x), np.isnan(y)):
                r = float("inf")  # NaN (e.g. no tank-treading period) must stay NaN
            else:
                ok = ~np.isnan(x)
                scale = np.abs(x[ok]).max() if ok.any() else 0.0
                diff = np.abs(y[ok] - x[ok]).max() if ok.any() else 0.0
                r = 0.0 if diff == 0 else (diff / scale if scale > 0 else float("inf"))
            out[c] = max(out.get(c, 0.0), r)
    return out


def main(argv):
    if len(argv) < 3 or not all(os.path.isdir(d) for d in argv[1:3]):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    new_root, old_root, ids = argv[1], argv[2], argv[3:]
    if not ids:
        ids = sorted(d for d in os.listdir(new_root) if os.path.exists(os.path.join(new_root, d, "run.json")))
    same = 0
    largest = {}
    for rid in ids:
        old = os.path.join(old_root, rid)
        bad = differences(os.path.join(new_root, rid), old) if os.path.isdir(old) else ["no committed run"]
        print(rid, "identical" if not bad else "DIFFERS: " + " ".join(bad[:5]))
        same += not bad
        if bad and os.path.isdir(old):
            held = held_changes(os.path.join(new_root, rid), old)
            if held:
                print("  held change:", ", ".join(f"{c} {r:.2g}" for c, r in sorted(held.items())))
            for c, r in held.items():
                if r > largest.get(c, (0.0, ""))[0]:
                    largest[c] = (r, rid)
    if largest:
        print("largest held change:", ", ".join(f"{c} {r:.2g} ({rid})" for c, (r, rid) in sorted(largest.items())))
    print(f"{same} of {len(ids)} runs identical")
    return 0 if same == len(ids) and ids else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
