"""The cost model recovers a known law from synthetic measurements (validation/cost_model.py):
seconds per t′ = c ε^(−p), the steady fraction of quasi-steady runs, and classes that keep
λ, the particle type and the resolution apart. A model that ignored ε or λ fails here."""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "validation"))
import cost_model  # noqa: E402

fails = 0


def check(ok, what):
    global fails
    print(("ok   " if ok else "FAIL ") + what)
    fails += not ok


# Synthetic runs of one class: core seconds = t_sim · 2.0 ε^(−0.5), quasi-steady runs that
# simulate 40 % of their requested time.
key = cost_model.run_class("bemcapsule", {"particle.mesh_level": "3"})
samples = [{"class": key, "run": f"r{e}", "eps": e, "core_s": 10 * 2.0 * e ** -0.5, "t_sim": 10.0,
            "t_req": 25.0, "mode": "quasi-steady"} for e in (0.05, 0.1, 0.3, 0.6)]
m = cost_model.fit(samples)[key]
check(abs(m["c"] - 2.0) < 1e-9 and abs(m["p"] - 0.5) < 1e-9, f"c, p recovered: {m['c']:.6f}, {m['p']:.6f}")
check(abs(m["steady_fraction"] - 0.4) < 1e-12, "steady fraction 0.4")

# One ε only: p = 0 and c the measured rate.
one = cost_model.fit(samples[:1])[key]
check(one["p"] == 0.0 and abs(one["c"] - 2.0 * 0.05 ** -0.5) < 1e-9, "single ε: p = 0")

# Classes: λ, particle type, resolution and the unbounded flow are separate classes.
keys = {cost_model.run_class("bemcapsule", v) for v in (
    {"particle.mesh_level": "3"}, {"particle.mesh_level": "4"},
    {"particle.mesh_level": "3", "particle.viscosity_ratio": "5"},
    {"particle.mesh_level": "3", "particle.type": "drop"},
    {"particle.mesh_level": "3", "flow.wall": "false"})}
keys |= {cost_model.run_class("ftcapsule", v) for v in (
    {"fronttrack.cells": "[64, 64, 32]"}, {"fronttrack.cells": "[96, 96, 48]"},
    {"fronttrack.cells": "[96, 96, 48]", "particle.viscosity_ratio": "0.5"})}
check(len(keys) == 8, f"8 distinct classes: {sorted(keys)}")

# estimate(): requested time × steady fraction × c ε^(−p), from a calibration file.
with tempfile.TemporaryDirectory() as tmp:
    cost_model.CALIBRATION = os.path.join(tmp, "cost_model.json")
    with open(cost_model.CALIBRATION, "w") as f:
        json.dump({"classes": {key: m}}, f)
    cost_model._CLASSES = None
    v = {"particle.mesh_level": "3", "particle.capillary": "0.1", "run.mode": "quasi-steady",
         "run.heights": "[1.5, 2.0, 3.0]", "run.t_end": "20"}
    want = 3 * 20 * 0.4 * 2.0 * 0.1 ** -0.5
    got = cost_model.estimate("bemcapsule", v)
    check(abs(got - want) < 1e-9, f"estimate {got:.3f} = {want:.3f}")
    check(cost_model.estimate("bemcapsule", {**v, "particle.viscosity_ratio": "2"}) is None,
          "an unmeasured class (λ ≠ 1) is not estimated from the λ = 1 class")
    check(abs(cost_model.estimate("bemcapsule", {**v, "run.mode": "transient"}) - 20 * 2.0 * 0.1 ** -0.5) < 1e-9,
          "transient: the whole t_end")

# calibrate --keep: a class no given run covers keeps its committed entry, marked; a class a
# run covers is refitted from that run; without --keep only the fitted classes remain.
other = cost_model.run_class("ftcapsule", {"fronttrack.cells": "[96, 96, 48]"})
with tempfile.TemporaryDirectory() as tmp:
    cost_model.CALIBRATION = os.path.join(tmp, "cost_model.json")
    os.makedirs(os.path.join(tmp, "runs", "r1"))
    open(os.path.join(tmp, "runs", "r1", "run.json"), "w").write("{}")
    cost_model.sample = lambda d: dict(samples[0])  # one synthetic run of `key`
    for keep, want_other in ((True, True), (False, False)):
        with open(cost_model.CALIBRATION, "w") as f:
            json.dump({"calibrated": "2026-01-01", "classes": {key: dict(m, c=99.0), other: dict(m, c=7.0)}}, f)
        cost_model.main(["calibrate", os.path.join(tmp, "runs")] + (["--keep"] if keep else []))
        got = json.load(open(cost_model.CALIBRATION))["classes"]
        check(abs(got[key]["c"] - 2.0 * 0.05 ** -0.5) < 1e-9 and "kept" not in got[key],
              f"--keep={keep}: the covered class is refitted")
        check((other in got) == want_other and (not want_other or (got[other]["c"] == 7.0
              and got[other]["kept"] == "2026-01-01")), f"--keep={keep}: the uncovered class kept: {want_other}")

sys.exit(1 if fails else 0)
