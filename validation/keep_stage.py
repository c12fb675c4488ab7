#!/usr/bin/env python3
"""Keep the finished runs of a stage: copy them from the results folder a stage ran into
(`run_stage.sh SUITE SCRATCH ...`) to the committed one, without what the workflow and the
analysis do not read, so that the full invocation later finds them current.

usage: keep_stage.py SCRATCH DEST SUITE PREFIX... [--exact]
  e.g. keep_stage.py /scratch/paperres validation/results paper fig06_ft fig10_ft
  --exact: the PREFIX arguments are whole run ids (fig05_bem_eps0.1 without fig05_bem_eps0.15)

For every run of SUITE whose id starts with a prefix and whose SCRATCH/SUITE/runs/ID/run.json
has a final status (ok, failed, bad-input, error; a running or interrupted run is skipped):
DEST/SUITE/runs/ID is replaced by the run's folder less snapshots*, flow*, checkpoint* and
*.tmp, and each HDF5 file is rewritten with gzip (level 6) on its chunkable datasets
(lossless; attributes kept). The params file DEST/SUITE/params/ID.json is written by the
workflow itself. Prints one line per run and a summary; exit 2 on bad arguments.
"""
import json
import os
import shutil
import sys

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suites  # noqa: E402

FINAL = ("ok", "failed", "bad-input", "error")
DROP = ("snapshots", "flow", "checkpoint")


def dropped(name):
    return name.startswith(DROP) or name.endswith(".tmp")


def repack(src, dst):
    """Copy HDF5 file src to dst with gzip on every dataset that can be chunked."""
    with h5py.File(src, "r") as a, h5py.File(dst, "w") as b:
        def copy(ga, gb):
            gb.attrs.update(dict(ga.attrs))
            for k, v in ga.items():
                if isinstance(v, h5py.Group):
                    copy(v, gb.create_group(k))
                elif v.shape and v.size and v.dtype.kind in "fiub":
                    gb.create_dataset(k, data=v[()], compression="gzip", compression_opts=6,
                                      chunks=True).attrs.update(dict(v.attrs))
                else:
                    ga.copy(v, gb, name=k)
        copy(a, b)


def keep(run_dir, dest):
    tmp = dest + ".keep.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    for root, dirs, files in os.walk(run_dir):
        dirs[:] = [d for d in dirs if not dropped(d)]
        out = os.path.join(tmp, os.path.relpath(root, run_dir))
        os.makedirs(out, exist_ok=True)
        for f in files:
            if dropped(f):
                continue
            if f.endswith(".h5"):
                repack(os.path.join(root, f), os.path.join(out, f))
            else:
                shutil.copy2(os.path.join(root, f), os.path.join(out, f))
    shutil.rmtree(dest, ignore_errors=True)  # replaced only once the copy is whole
    os.replace(tmp, dest)


def main(argv):
    exact = "--exact" in argv
    argv = [a for a in argv if a != "--exact"]
    if len(argv) < 4:
        print(__doc__.split("\n\n")[1].strip(), file=sys.stderr)
        return 2
    scratch, dest_root, suite, prefixes = argv[0], argv[1], argv[2], argv[3:]
    if suite not in suites.RESOLUTION:
        print(f"keep_stage.py: no suite '{suite}'", file=sys.stderr)
        return 2
    ids = [r.id for r in suites.runs(suite)
           if any(r.id == p if exact else r.id.startswith(p) for p in prefixes)]
    if not ids:
        print(f"keep_stage.py: no run of '{suite}' {'is' if exact else 'starts with'} "
              f"{' '.join(prefixes)}", file=sys.stderr)
        return 2
    kept, skipped = 0, 0
    for rid in ids:
        src = os.path.join(scratch, suite, "runs", rid)
        try:
            with open(os.path.join(src, "run.json")) as f:
                status = json.load(f).get("status")
        except (OSError, ValueError):
            status = None
        if status not in FINAL:
            print(f"{rid}: skipped ({status or 'no run.json'})")
            skipped += 1
            continue
        dest = os.path.join(dest_root, suite, "runs", rid)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        keep(src, dest)
        print(f"{rid}: kept ({status})")
        kept += 1
    print(f"keep_stage.py: {kept} runs kept, {skipped} skipped, of {len(ids)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
