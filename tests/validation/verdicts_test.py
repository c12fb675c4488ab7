#!/usr/bin/env python3
"""The report's verdicts (validation/report_sections/verdicts.py) on synthetic analysis input:
a value inside its tolerance holds, outside it does not, and too few steady points (or points
that are not steady) make the claim not testable. Run by ctest (Validation.verdicts)."""
import copy
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "validation"))
from report_sections import verdicts as V  # noqa: E402

CLAIMS = V.load_claims(os.path.join(ROOT, "validation", "verdicts.toml"))
fail = []


def check(what, got, want):
    if got != want:
        fail.append(f"{what}: {got!r}, expected {want!r}")


def run(solver, eps, points, rid=None, status="ok", law="neo-hookean", label="NH"):
    return {"id": rid or f"{solver}_eps{eps}", "figure": "fig05_07_08_09", "status": status,
            "has_data": True,
            "params": {"solver": "bemcapsule quasi-steady" if solver == "bem" else "ftcapsule quasi-steady",
                       "type": "capsule", "law": law, "law_label": label, "capillary": eps,
                       "lambda": 1, "h0": 1.25, "wall": True, "mode": "quasi-steady"},
            "points": points}


def point(h, v, vs, converged=1, **kw):
    p = {"h": h, "v_lat": v, "v_slip": vs, "D": 0.3, "converged": converged, "source": "quasi-steady",
         "v_stresslet": v, "tank_treading_period": float("nan"), "v_lat_isolated": float("nan"),
         "v_slip_isolated": float("nan")}
    p.update(kw)
    return p


def power_fit(solver, eps, quantity, exponent):
    return {"solver": solver, "quantity": quantity, "type": "capsule", "law": "neo-hookean",
            "lambda": 1, "capillary": eps, "points": 4,
            "fit": {"converged": True, "exponent": {"value": exponent, "ci95": 0.05}}}


def analysis(runs, power_laws=()):
    return {"runs": runs, "fits": {"power_laws": list(power_laws), "critical_capillary": [],
                                   "viscosity_ratio": []}}


def verdict(a, key, solver):
    return V.CLAIMS[key](a, CLAIMS[key], solver)["verdict"]


# Exponent claims: V_lat ∝ (a/h)² at ε ≤ 0.1, tolerance from verdicts.toml.
tol = CLAIMS["vlat_exponent_small"]["tol"]
heights = [1.5, 2.0, 2.5, 3.0]
r = run("bem", 0.1, [point(h, 0.02 / h ** 2, 0.05 / h ** 2) for h in heights])
check("exponent 2 holds", verdict(analysis([r], [power_fit("bem", 0.1, "v_lat", 2.0)]), "vlat_exponent_small", "bem"), V.HOLDS)
check("exponent inside tol holds",
      verdict(analysis([r], [power_fit("bem", 0.1, "v_lat", 2.0 + 0.9 * tol)]), "vlat_exponent_small", "bem"), V.HOLDS)
check("exponent outside tol fails",
      verdict(analysis([r], [power_fit("bem", 0.1, "v_lat", 2.0 + 1.1 * tol)]), "vlat_exponent_small", "bem"), V.FAILS)
check("no fit (too few steady heights) is not testable",
      verdict(analysis([r], []), "vlat_exponent_small", "bem"), V.UNTESTABLE)
check("a fit at large ε does not count for small ε",
      verdict(analysis([r], [power_fit("bem", 0.6, "v_lat", 2.0)]), "vlat_exponent_small", "bem"), V.UNTESTABLE)

# (4.17) for h ≥ 2.5: ratio V_lat / V_(4.17) within ± tol; points that are not steady do not count.
tol = CLAIMS["stresslet_far"]["tol"]
good = run("bem", 0.3, [point(h, 0.01, 0.02, v_stresslet=0.01 * (1 + 0.5 * tol)) for h in heights])
check("(4.17) inside tol holds", verdict(analysis([good]), "stresslet_far", "bem"), V.HOLDS)
bad = copy.deepcopy(good)
bad["points"][-1]["v_stresslet"] = 0.01 / (1 - 1.5 * tol)
check("(4.17) outside tol fails", verdict(analysis([bad]), "stresslet_far", "bem"), V.FAILS)
# A held point's height is its centroid's mean: 2.49998 for a nominal 2.5 belongs to h ≥ 2.5.
drift = run("bem", 0.3, [point(h, 0.01, 0.02, v_stresslet=0.01) for h in (1.5, 2.0, 2.49998, 3.0)])
drift["points"][2]["v_stresslet"] = 0.01 / (1 - 1.5 * tol)
check("(4.17): a held point 2e-5 below h/a = 2.5 counts", verdict(analysis([drift]), "stresslet_far", "bem"), V.FAILS)
unsteady = copy.deepcopy(bad)
for p in unsteady["points"]:
    p["converged"] = 0
check("(4.17) with no steady point is not testable", verdict(analysis([unsteady]), "stresslet_far", "bem"), V.UNTESTABLE)
only_bad_unsteady = copy.deepcopy(bad)
only_bad_unsteady["points"][-1]["converged"] = 0
check("an unsteady point outside tol is left out",
      verdict(analysis([only_bad_unsteady]), "stresslet_far", "bem"), V.HOLDS)
res = V.CLAIMS["stresslet_far"](analysis([only_bad_unsteady]), CLAIMS["stresslet_far"], "bem")
check("left-out count", res["left_out"], 1)
failed_run = copy.deepcopy(good)
failed_run["status"] = "failed"
check("a failed run's points do not count", verdict(analysis([failed_run]), "stresslet_far", "bem"), V.UNTESTABLE)
# Front tracking: the box-corrected velocity is the one judged.
ft = run("ft", 0.3, [point(h, 0.01 * (1 + 3 * tol), 0.02, v_stresslet=0.01, v_lat_isolated=0.01) for h in heights])
check("FT judged on v_lat_isolated", verdict(analysis([ft]), "stresslet_far", "ft"), V.HOLDS)
for p in ft["points"]:
    p["v_lat_isolated"] = float("nan")
check("FT without isolated value judged on v_lat", verdict(analysis([ft]), "stresslet_far", "ft"), V.FAILS)
# With the cross-check's Δ → 0 values (acceptance rows) the FT is judged on them, with (4.17)
# from their own S₂₂: V_(4.17) = −(9/(64π)) S₂₂/h² (an exact ratio r is built in).


def acceptance(ratio, h=3.0, grid="extrapolated"):
    s22 = -4.0
    v = ratio * 9 / (64 * 3.141592653589793) * -s22 / h ** 2
    return [{"eps": 0.3, "h": h, "quantity": "v_lat", "ft": v, "grid": grid},
            {"eps": 0.3, "h": h, "quantity": "S22", "ft": s22, "grid": grid}]


a_ext = dict(analysis([ft]), acceptance=acceptance(1 + 0.9 * tol))
check("FT at Δ → 0 inside tol holds (its grid points fail)", verdict(a_ext, "stresslet_far", "ft"), V.HOLDS)
check("FT at Δ → 0: the points used", V.CLAIMS["stresslet_far"](a_ext, CLAIMS["stresslet_far"], "ft")["used"], 1)
check("FT at Δ → 0 outside tol fails",
      verdict(dict(analysis([ft]), acceptance=acceptance(1 - 1.1 * tol)), "stresslet_far", "ft"), V.FAILS)
check("a single-grid acceptance row is not used",
      verdict(dict(analysis([ft]), acceptance=acceptance(1.0, grid="finest grid, not extrapolated")),
              "stresslet_far", "ft"), V.FAILS)
check("an acceptance row below h_min is not used",
      verdict(dict(analysis([ft]), acceptance=acceptance(1.0, h=2.0)), "stresslet_far", "ft"), V.FAILS)
check("the BEM ignores the FT acceptance rows",
      verdict(dict(analysis([bad]), acceptance=acceptance(1.0)), "stresslet_far", "bem"), V.FAILS)

# Tank-treading period linear in ε: at least min_eps steady periods at a height.
n = CLAIMS["ttp_linear"]["min_eps"]
lin = [run("bem", e, [point(1.5, 0.01, 0.02, tank_treading_period=12.5 + 5 * e)]) for e in (0.05, 0.1, 0.3, 0.6)]
check("linear periods hold", verdict(analysis(lin), "ttp_linear", "bem"), V.HOLDS)
check("too few ε is not testable", verdict(analysis(lin[: n - 1]), "ttp_linear", "bem"), V.UNTESTABLE)
kinked = copy.deepcopy(lin)
kinked[1]["points"][0]["tank_treading_period"] = 20.0
check("non-linear periods fail", verdict(analysis(kinked), "ttp_linear", "bem"), V.FAILS)

# Membrane laws at h/a = 1.5 (labels as the law registry writes them).
def laws(v_sk10, s_sk10, spread=0.0):
    out = []
    for e in (0.1, 0.3):
        for law, label, v, vs in (("neo-hookean", "NH", 0.03, 0.06), ("skalak", "SK C=1", 0.03 * (1 + spread), 0.06),
                                  ("evans-skalak", "ES A=3", 0.03, 0.06), ("skalak", "SK C=10", v_sk10, s_sk10)):
            out.append(run("bem", e, [point(1.5, v, vs)], rid=f"{label}{e}", law=law, label=label))
    return analysis(out)


check("stiff law lower V_lat, higher V_slip holds", verdict(laws(0.02, 0.07), "laws_stiff", "bem"), V.HOLDS)
check("stiff law higher V_lat fails", verdict(laws(0.04, 0.07), "laws_stiff", "bem"), V.FAILS)
tol = CLAIMS["laws_similar"]["tol"]
check("similar laws hold", verdict(laws(0.02, 0.07, 0.5 * tol), "laws_similar", "bem"), V.HOLDS)
check("dissimilar laws fail", verdict(laws(0.02, 0.07, 2 * tol), "laws_similar", "bem"), V.FAILS)

# ε_cr: inside the paper's range holds, outside fails, not bracketed by the data is not testable.
def crit(value, caps, ci=0.01):
    a = analysis([])
    a["fits"]["critical_capillary"] = [{"set": "bem | mesh", "heights": "all", "intercept_fitted": True,
                                        "points": 24, "capillaries": caps,
                                        "fit": {"converged": True, "eps_cr": {"value": value, "ci95": ci},
                                                "intercept": {"value": 0.0, "ci95": 0.01}}}]
    return a


caps6 = [0.05, 0.1, 0.2, 0.3, 0.45, 0.6]
check("eps_cr in range holds", verdict(crit(0.15, caps6), "eps_cr", "bem"), V.HOLDS)
check("eps_cr out of range fails", verdict(crit(0.25, caps6), "eps_cr", "bem"), V.FAILS)
check("eps_cr at the largest eps is not testable", verdict(crit(0.2, [0.05, 0.1, 0.2]), "eps_cr", "bem"), V.UNTESTABLE)
check("eps_cr with a zero interval is not testable", verdict(crit(0.15, caps6, 0.0), "eps_cr", "bem"), V.UNTESTABLE)

# β of (4.19): judged at the largest ε of the λ sweeps, and only when that ε is large (β still
# rises with ε at small ε): a β of 0.2 at ε = 0.1 alone is not testable.
def beta_fits(*eps_beta):
    a = analysis([])
    a["fits"]["viscosity_ratio"] = [{"solver": "ft", "type": "capsule", "h": 1.5, "capillary": e,
                                     "lambda": [0.5, 1, 2, 3, 5, 10],
                                     "fit": {"converged": True, "beta": {"value": b, "ci95": 0.01}}}
                                    for e, b in eps_beta]
    return a


tol = CLAIMS["beta"]["tol"]
check("beta at large eps inside tol holds", verdict(beta_fits((0.1, 0.05), (0.6, 0.2 + 0.9 * tol)), "beta", "ft"), V.HOLDS)
check("beta at large eps outside tol fails", verdict(beta_fits((0.1, 0.2), (0.6, 0.2 + 1.1 * tol)), "beta", "ft"), V.FAILS)
check("beta at small eps only is not testable", verdict(beta_fits((0.1, 0.2)), "beta", "ft"), V.UNTESTABLE)

# Every claim in verdicts.toml has a rule, and an empty analysis is not testable everywhere.
empty = analysis([])
for key, c, res in V.judge(empty, CLAIMS):
    for s, rr in res.items():
        check(f"{key} ({s}) on an empty analysis", rr["verdict"], V.UNTESTABLE)

print("\n".join("FAIL: " + f for f in fail) or f"verdicts: all checks passed ({len(CLAIMS)} claims)")
sys.exit(1 if fail else 0)
