"""Cost model of the validation runs, calibrated from measured runs on this machine.

Times are CPU seconds of the solver (run.json `cpu_s`, written by workflow/run_case.py) where
recorded, else wall seconds × threads. A run belongs to a class: solver, resolution (BEM mesh level, or FT cells), particle type and
λ = 1 or not. For each class the calibration stores the single-thread seconds per unit of
simulated time t′ as c · ε^(−p) (ε: the capillary number of the run; p is fitted when the
class was measured at two or more ε, since the step of both solvers shrinks with ε), and the
fraction of the requested time a quasi-steady run actually simulates (it stops a height once
steady). Measurements come from finished runs (run.json: wall time and threads; the
diagnostics: the simulated time), or from short runs that `calibrate --measure SUITE` starts
for the classes a suite uses but no finished run covers.

    python3 validation/cost_model.py calibrate RUN_DIR_OR_SUITE_DIR... [--measure SUITE] [--keep]
    python3 validation/cost_model.py show

--keep: the classes of the committed calibration that no given run covers stay as they are
(marked `kept` with the date they were calibrated), so finished runs of a few classes refine
those without dropping the others' measurements.

writes / prints validation/cost_model.json. A class with no measurement falls back to the
guessed model in suites.py, and `suites.py SUITE` says which runs are estimated that way.
"""
import glob
import json
import math
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CALIBRATION = os.path.join(HERE, "cost_model.json")


def _array(text):
    return [int(float(v)) for v in str(text).strip("[]").split(",")]


def run_class(solver, v):
    """The class key of a run from its flat case values ('table.key' -> text)."""
    kind = v.get("particle.type", "capsule").strip('"')
    lam = "lam1" if float(v.get("particle.viscosity_ratio", 1)) == 1 else "lam!=1"
    if solver == "bemcapsule":
        res = f"level{int(v.get('particle.mesh_level', 5))}"
        wall = "" if str(v.get("flow.wall", "true")).lower() != "false" else " unbounded"
        return f"bemcapsule {res} {kind} {lam}{wall}"
    cells = "x".join(str(n) for n in _array(v.get("fronttrack.cells", "[96, 96, 48]")))
    return f"ftcapsule {cells} {kind} {lam}"


def requested_time(v):
    """t′ the run asks for: t_end per held height in quasi-steady mode."""
    t_end = float(v.get("run.t_end", 50))
    if v.get("run.mode", "").strip('"') == "quasi-steady":
        return t_end * len(str(v.get("run.heights", "[1.5]")).strip("[]").split(","))
    return t_end


def _h5_time(path):
    """Last time of a diagnostics file (h5py if present, else h5dump)."""
    try:
        import h5py
        with h5py.File(path, "r") as f:
            t = f["diagnostics/t"]
            return float(t[-1]) if t.shape[0] else 0.0
    except ImportError:
        out = subprocess.run(["h5dump", "-d", "/diagnostics/t", "-y", "-w", "0", path],
                             capture_output=True, text=True).stdout
        vals = out.split("DATA {", 1)[-1].split("}", 1)[0].replace(",", " ").split()
        return float(vals[-1]) if vals else 0.0


def simulated_time(run_dir):
    """t′ simulated by a finished run: the sum over its held heights, or its own time."""
    heights = sorted(glob.glob(os.path.join(run_dir, "h_*", "diagnostics.h5")))
    files = heights or [os.path.join(run_dir, "diagnostics.h5")]
    return sum(_h5_time(f) for f in files if os.path.exists(f))


def _flat_values(run_dir):
    """The run's case as flat 'table.key' -> text, read from the case.toml it wrote."""
    import tomllib
    for name in ("case.toml",) + tuple(os.path.relpath(p, run_dir) for p in
                                      sorted(glob.glob(os.path.join(run_dir, "h_*", "case.toml")))):
        path = os.path.join(run_dir, name)
        if os.path.exists(path):
            with open(path, "rb") as f:
                data = tomllib.load(f)
            return {f"{t}.{k}": (json.dumps(x) if isinstance(x, list) else str(x))
                    for t, e in data.items() for k, x in e.items()}
    return None


def _values_from_meta(meta):
    """Older runs wrote no case.toml: the suite's case file plus the run's overrides."""
    sys.path.insert(0, HERE)
    import suites
    v = suites.case_values(ROOT, meta["case"])
    for o in meta.get("overrides", []):
        k, _, x = o.partition("=")
        v[k] = x
    return v


def sample(run_dir):
    """One measurement {class, eps, core_s, t_sim, t_req} of a finished run, or None."""
    meta_path = os.path.join(run_dir, "run.json")
    if not os.path.exists(meta_path):
        return None
    with open(meta_path) as f:
        meta = json.load(f)
    if meta.get("status") != "ok" or not meta.get("wall_s"):
        return None
    v = _flat_values(run_dir)
    if v is None and "case" in meta:
        v = _values_from_meta(meta)
    if v is None:
        return None
    t_sim = simulated_time(run_dir)
    if t_sim <= 0:
        return None
    return {"class": run_class(meta["solver"], v), "run": meta["id"],
            "eps": float(v.get("particle.capillary", 0.1)),
            # CPU seconds where recorded (a loaded machine inflates the wall time), else wall × threads
            "core_s": (float(meta["cpu_s"]) if meta.get("cpu_s") else
                       float(meta["wall_s"]) * int(meta.get("threads", 1))),
            "t_sim": t_sim, "t_req": requested_time(v),
            "mode": v.get("run.mode", "").strip('"')}


def fit(samples):
    """Per class: c, p of seconds per t′ = c ε^(−p) (p by least squares in logs, c the mean of
    the runs' rates at that p), and the mean fraction of the requested time that quasi-steady
    runs simulate."""
    classes = {}
    for s in samples:
        classes.setdefault(s["class"], []).append(s)
    out = {}
    for key, ss in sorted(classes.items()):
        xs = [math.log(s["eps"]) for s in ss]
        ys = [math.log(s["core_s"] / s["t_sim"]) for s in ss]
        p = 0.0
        if len(set(round(x, 6) for x in xs)) >= 2:
            mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
            p = -sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        # c and the steady fraction as arithmetic means (p from the log fit): the model's sums
        # over a suite are then unbiased, whereas the geometric mean and the median steady
        # fraction put the paper suite's first stages 15–25 % low.
        c = sum(math.exp(y + p * x) for x, y in zip(xs, ys)) / len(ys)
        qs = [min(1.0, s["t_sim"] / s["t_req"]) for s in ss if s["mode"] == "quasi-steady"]
        out[key] = {"c": c, "p": p, "runs": len(ss),
                    "eps": [min(s["eps"] for s in ss), max(s["eps"] for s in ss)],
                    "steady_fraction": sum(qs) / len(qs) if qs else 1.0,
                    "from": sorted(s["run"] for s in ss)}
    return out


def load():
    if not os.path.exists(CALIBRATION):
        return {}
    with open(CALIBRATION) as f:
        return json.load(f).get("classes", {})


_CLASSES = None


def estimate(solver, v):
    """Calibrated single-thread seconds of a run, or None if its class was never measured."""
    global _CLASSES
    if _CLASSES is None:
        _CLASSES = load()
    m = _CLASSES.get(run_class(solver, v))
    if m is None:
        return None
    eps = float(v.get("particle.capillary", 0.1))
    frac = m["steady_fraction"] if v.get("run.mode", "").strip('"') == "quasi-steady" else 1.0
    return requested_time(v) * frac * m["c"] * eps ** (-m["p"])


def _measure(suite, known, workdir):
    """Short runs (2 % of t_end, at least 0.5 t′) at the smallest and largest ε of each class
    of SUITE that no finished run covers; returns their run directories."""
    sys.path.insert(0, HERE)
    import suites
    picks = {}
    for r in suites.runs(suite):
        v = {**suites.case_values(ROOT, r.case), **{k: str(x) for k, x in r.sets.items()}}
        key = run_class(r.solver, v)
        if key in known:
            continue
        picks.setdefault(key, []).append((float(v.get("particle.capillary", 0.1)), r, v))
    dirs = []
    for key, items in sorted(picks.items()):
        items.sort(key=lambda x: x[0])
        for eps, r, v in {items[0][0]: items[0], items[-1][0]: items[-1]}.values():
            t = max(0.5, 0.02 * float(v.get("run.t_end", 50)))
            out = os.path.join(workdir, f"{r.id}_calib")
            sets = {**r.sets, "run.t_end": t, "run.mode": "transient",
                    "run.snapshot_interval": 0}
            sets.pop("run.heights", None)
            sets.pop("run.turns", None)
            cmd = [os.path.join(ROOT, "build", "bem" if r.solver == "bemcapsule" else "fronttrack",
                                r.solver), "run", os.path.join(ROOT, r.case), "--out", out,
                   "--quiet", "--threads", "1"]
            for k, x in sorted(sets.items()):
                cmd += ["--set", f"{k}={x}"]
            print(f"measuring {key} at ε = {eps}: {r.id}, t′ = {t}", flush=True)
            t0 = time.monotonic()
            rc = subprocess.run(cmd).returncode
            wall = time.monotonic() - t0
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, "run.json"), "w") as f:
                json.dump({"id": f"{r.id} (calibration, t′ = {t})", "solver": r.solver,
                           "status": "ok" if rc == 0 else "failed", "wall_s": wall,
                           "threads": 1}, f)
            dirs.append(out)
    return dirs


def main(argv):
    if argv[:1] == ["show"]:
        for key, m in sorted(load().items()):
            print(f"{key:<40} {m['c']:10.3g} s/t′ · ε^(−p), p = {m['p']:5.2f}  ({m['runs']} runs, "
                  f"ε {m['eps'][0]}–{m['eps'][1]}, steady fraction {m['steady_fraction']:.2f})"
                  + (f", kept from {m['kept']}" if "kept" in m else ""))
        return 0
    if argv[:1] != ["calibrate"] or len(argv) < 2:
        print(__doc__.strip().split("\n\n")[2], file=sys.stderr)
        return 2
    args, measure = argv[1:], None
    keep = "--keep" in args
    args = [a for a in args if a != "--keep"]
    if "--measure" in args:
        i = args.index("--measure")
        measure, args = args[i + 1], args[:i] + args[i + 2:]
    dirs = []
    for a in args:
        dirs += [os.path.dirname(p) for p in glob.glob(os.path.join(a, "**", "run.json"),
                                                       recursive=True)]
    samples = [s for s in (sample(d) for d in sorted(set(dirs))) if s]
    if measure:
        known = {s["class"] for s in samples}
        with tempfile.TemporaryDirectory() as tmp:
            samples += [s for s in (sample(d) for d in _measure(measure, known, tmp)) if s]
    if not samples:
        print("cost_model: no finished run found", file=sys.stderr)
        return 1
    host = os.uname().nodename
    classes = fit(samples)
    kept = 0
    if keep and os.path.exists(CALIBRATION):
        with open(CALIBRATION) as f:
            old = json.load(f)
        for key, m in old.get("classes", {}).items():
            if key not in classes:
                classes[key] = dict(m, kept=m.get("kept", old.get("calibrated", "?")))
                kept += 1
    with open(CALIBRATION, "w") as f:
        json.dump({"host": host, "cores": os.cpu_count(),
                   "calibrated": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                   "classes": dict(sorted(classes.items()))}, f, indent=1)
        f.write("\n")
    print(f"cost_model: {len(samples)} runs, {len(classes) - kept} classes fitted, {kept} kept -> {CALIBRATION}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
