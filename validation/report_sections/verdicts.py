"""The verdicts: each claim of the seed (validation/verdicts.toml) judged on the analysis.

For every claim and solver, `judge(analysis, claims)` returns the value the analysis gives, the
points it used and left out, and a verdict: "holds", "does not hold" or "not testable here"
(too few steady points, a missing fit or run). Only steady held points (converged = 1, run ok)
enter, except where a claim is about a release (Figs. 3-4). Front-tracking velocities are the
box-corrected `v_lat_isolated` / `v_slip_isolated` of the held rows where the analysis has
them; for (4.17) the cross-check's values at Δ → 0 (`a["acceptance"]`) where they exist. Nothing here is typed in: the tolerances come from verdicts.toml, the values from
caps_analyze's JSON.
"""
import math
import tomllib

HOLDS, FAILS, UNTESTABLE = "holds", "does not hold", "not testable here"
SOLVERS = ("bem", "ft")
# A held point's height is its centroid's mean over the window: a held BEM capsule sits at
# 2.49998 for a nominal 2.5, a drop up to 0.005 away. Heights are matched to the nominal ones of
# the claims within this (the heights of a sweep are ≥ 0.25 apart).
H_TOL = 0.02


def load_claims(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


# -- selections ---------------------------------------------------------------------------------
def kind(r):
    return "ft" if r["params"]["solver"].startswith("ftcapsule") else "bem"


def ok(r):
    return r.get("status", "ok") == "ok" and r.get("has_data", False)


def steady(r, p):
    return ok(r) and p.get("converged") == 1


def finite(v):
    return isinstance(v, (int, float)) and math.isfinite(v)


def nh1(r, typ="capsule"):
    q = r["params"]
    return (q["type"] == typ and (typ == "drop" or q["law"] == "neo-hookean")
            and q["lambda"] == 1 and q.get("wall", True))


def v_lat(r, p):
    """The velocity a verdict uses: front tracking's box-corrected value where it exists."""
    return p["v_lat_isolated"] if kind(r) == "ft" and finite(p.get("v_lat_isolated")) else p["v_lat"]


def v_slip(r, p):
    return p["v_slip_isolated"] if kind(r) == "ft" and finite(p.get("v_slip_isolated")) else p["v_slip"]


def held(a, solver, pred):
    """(used, left_out) held points [(run, point)] of a solver whose run satisfies pred."""
    used, out = [], []
    for r in a["runs"]:
        if not r.get("has_data") and r.get("status") not in (None, "ok"):
            continue
        if "params" not in r or kind(r) != solver or not pred(r):
            continue
        for p in r.get("points", []):
            if p["source"] != "quasi-steady":
                continue
            (used if steady(r, p) else out).append((r, p))
    return used, out


def result(value, verdict, used=0, left_out=0, note=""):
    return {"value": value, "verdict": verdict, "used": used, "left_out": left_out, "note": note}


def untestable(note, used=0, left_out=0):
    return result(None, UNTESTABLE, used, left_out, note)


def within(v, claimed, tol):
    return HOLDS if abs(v - claimed) <= tol + 1e-12 else FAILS


def all_within(values, claimed, tol):
    return HOLDS if all(abs(v - claimed) <= tol + 1e-12 for v in values) else FAILS


def rng(values, digits=3):
    lo, hi = min(values), max(values)
    return f"{lo:.{digits}g}" if abs(hi - lo) < 10 ** -(digits + 1) else f"{lo:.{digits}g} … {hi:.{digits}g}"


# -- the claims -----------------------------------------------------------------------------------
def _release(a, solver):
    """The Figs. 2-4 release from h0 = 1.2 of this suite."""
    for r in a["runs"]:
        if ("params" in r and kind(r) == solver and r["params"].get("mode") != "quasi-steady"
                and r["params"].get("wall", True) and abs(r["params"]["h0"] - 1.2) < 1e-9
                and r["params"]["capillary"] == 0.6 and not r["id"].startswith("results_")):
            return r
    return None


def _h_at(r, t_at):
    """y_c at t_at: the last sample when the run ends there, else interpolated in the series."""
    sm = r.get("summary", {})
    if finite(sm.get("t_end")) and abs(sm["t_end"] - t_at) < 1e-6:
        return sm["final"]["yc"]
    t, y = r["series"]["t"], r["series"]["yc"]
    if not t or t[-1] < t_at - 1e-6:
        return None
    k = next(i for i, x in enumerate(t) if x >= t_at - 1e-9)
    return y[k] if k == 0 or t[k] == t_at else y[k - 1] + (y[k] - y[k - 1]) * (t_at - t[k - 1]) / (t[k] - t[k - 1])


def h_t50(a, c, solver):
    r = _release(a, solver)
    paper = next((q for q in a["runs"] if q["id"] == "results_fig03_ft_h1.2_paper" and q.get("has_data")), None)
    extra = ""
    if solver == "ft" and paper is not None and _h_at(paper, 50) is not None:
        extra = f"; the committed 96 × 96 × 48 release: {_h_at(paper, 50):.3f}"
    if r is None or not ok(r):
        return untestable("no release from h0 = 1.2" + extra)
    h = _h_at(r, 50)
    if h is None:
        return untestable(f"run ends at t′ = {r['summary'].get('t_end', 0):g}" + extra)
    return result(h, within(h, c["claimed"], c["tol"]), 1, 0, f"h/a at t′ = 50, {r['id']}{extra}")


def slip_ratio(a, c, solver):
    r = _release(a, solver)
    if r is None or not ok(r):
        return untestable("no release from h0 = 1.2")
    v = r["summary"].get("slip_over_lateral_after_t10")
    if not finite(v):
        return untestable("run shorter than t′ = 10")
    box = " (a release in the paper's box: not box-corrected)" if solver == "ft" else ""
    return result(v, within(v, c["claimed"], c["tol"]), 1, 0,
                  f"mean V_slip / mean V_lat, t′ > 10, {r['id']}{box}")


def collapse(a, c, solver):
    releases = [r for r in a["runs"] if "params" in r and kind(r) == solver and ok(r)
                and r["params"].get("mode") != "quasi-steady" and r["figure"] == "fig03_04"
                and r["params"].get("wall", True) and not r["id"].startswith("results_")]
    used, out = held(a, solver, lambda r: nh1(r) and r["params"]["capillary"] == 0.6)
    # The raw V (releases are not box-corrected). Several steady held runs at one height (the
    # ε sweep's and the longer tank-treading one's) enter with their mean, not the last one read.
    at = {}
    for _, p in used:
        at.setdefault(round(p["h"], 2), []).append(p["v_lat"])
    ref = {hk: sum(v) / len(v) for hk, v in at.items()}
    dev, seen = [], set()
    for r in releases:
        for p in r["points"]:
            hk = round(p["h"], 2)
            key = (r["id"], hk, round(p.get("t", 0.0), 6))  # a crossing listed twice counts once
            if p["source"] == "crossing" and hk in ref and key not in seen:
                seen.add(key)
                dev.append((p["v_lat"] / ref[hk] - 1, r["id"], hk))
    heights = {d[2] for d in dev}
    if len(heights) < c["min_heights"]:
        return untestable(f"releases meet steady held points at {len(heights)} heights", len(used), len(out))
    worst = max(dev, key=lambda d: abs(d[0]))
    return result(abs(worst[0]), within(abs(worst[0]), 0, c["tol"]), len(dev), len(out),
                  f"largest |V_release/V_held − 1| at {len(heights)} heights, {len(releases)} releases "
                  f"({worst[1]} at h/a = {worst[2]:g})")


def _power(a, solver, quantity, pred):
    return [f for f in a["fits"]["power_laws"] if f["solver"] == solver and f["quantity"] == quantity
            and f["type"] == "capsule" and f["law"] == "neo-hookean" and f["lambda"] == 1 and pred(f)]


def _exponent_claim(quantity, pred_key):
    def claim(a, c, solver):
        lo, hi = c.get("eps_min", -1), c.get("eps_max", 1e9)
        fits = [f for f in _power(a, solver, quantity, lambda f: lo - 1e-9 <= f["capillary"] <= hi + 1e-9)
                if f["fit"]["converged"]]
        used, out = held(a, solver, lambda r: nh1(r) and lo - 1e-9 <= r["params"]["capillary"] <= hi + 1e-9)
        if not fits:
            return untestable("fewer than 4 steady heights spanning a factor 2 at every ε", len(used), len(out))
        ex = [f["fit"]["exponent"]["value"] for f in fits]
        ci = max(f["fit"]["exponent"]["ci95"] for f in fits)
        note = ", ".join(f"ε = {f['capillary']:g}: {f['fit']['exponent']['value']:.2f} ± "
                         f"{f['fit']['exponent']['ci95']:.2f}" for f in fits)
        corr = " (box-corrected V)" if any(f.get("box_corrected") for f in fits) else ""
        return result(rng(ex), all_within(ex, c["claimed"], c["tol"]), sum(f["points"] for f in fits),
                      len(out), note + f" (largest 95 % interval ± {ci:.2f}){corr}")
    return claim


STRESSLET_DRIFT = 9.0 / (64.0 * math.pi)  # (4.17): V_lat = −(9/(64π)) S₂₂ (a/h)² (seed's 0.4476: misprint)


def extrapolated_ft(a, h_min):
    """[(ε, h, V_lat, S₂₂)] of the cross-check (a["acceptance"]: results/acceptance.json) where
    the front tracking is grid-extrapolated in both (Δ → 0, box-corrected, inertia-free), h ≥ h_min."""
    pts = {}
    for r in a.get("acceptance") or []:
        if r.get("grid") == "extrapolated" and finite(r.get("ft")) and r["h"] >= h_min - H_TOL:
            pts.setdefault((r["eps"], r["h"]), {})[r["quantity"]] = r["ft"]
    return [(e, h, q["v_lat"], q["S22"]) for (e, h), q in sorted(pts.items()) if "v_lat" in q and "S22" in q]


def stresslet_far(a, c, solver):
    used, out = held(a, solver, nh1)
    pts = [(r, p) for r, p in used if p["h"] >= c["h_min"] - H_TOL and finite(p.get("v_stresslet"))]
    n_out = sum(1 for _, p in out if p["h"] >= c["h_min"] - H_TOL)
    ratios = [v_lat(r, p) / p["v_stresslet"] for r, p in pts]
    ext = extrapolated_ft(a, c["h_min"]) if solver == "ft" else []
    if ext:
        # The suite's grid inflates S₂₂ and V_lat by different factors (issue #11): the FT value is
        # the cross-check's Δ → 0 one where it exists; the suite's grid value is only noted.
        r0 = [v / (-STRESSLET_DRIFT * s / (h * h)) for _, h, v, s in ext]
        grid = f"; at this suite's grid {rng(ratios)} ({len(pts)} points)" if ratios else ""
        return result(rng(r0), all_within(r0, c["claimed"], c["tol"]), len(ext), n_out,
                      "V_lat / V_(4.17) with its own S₂₂, both at Δ → 0 (the cross-check's grid-extrapolated, "
                      "box-corrected, inertia-free values at " + ", ".join(f"ε = {e:g}, h/a = {h:g}" for e, h, _, _ in ext)
                      + ")" + grid)
    if not pts:
        return untestable(f"no steady point at h/a ≥ {c['h_min']:g}", 0, n_out)
    return result(rng(ratios), all_within(ratios, c["claimed"], c["tol"]), len(pts), n_out,
                  "V_lat / V_(4.17) with the point's own S₂₂")


def _eps_cr_fit(a, solver, intercept):
    for f in a["fits"]["critical_capillary"]:
        if f["set"].startswith(solver + " ") and f["heights"] == "all" and f["intercept_fitted"] == intercept:
            return f
    return None


def eps_cr(a, c, solver):
    f = _eps_cr_fit(a, solver, True)
    used, out = held(a, solver, nh1)
    if f is None or not f["fit"]["converged"]:
        return untestable("no (4.18) fit: too few steady heights or ε", len(used), len(out))
    v = f["fit"]["eps_cr"]
    caps = f["capillaries"]
    # ε_cr is measured only when points lie on both sides of it (else the fit is degenerate).
    if not (min(caps) < v["value"] < max(caps)) or not finite(v["ci95"]) or v["ci95"] <= 0:
        return result(v["value"], UNTESTABLE, f["points"], len(out),
                      f"ε_cr not bracketed by the steady points (ε = {', '.join(f'{e:g}' for e in caps)})")
    verdict = HOLDS if c["lo"] <= v["value"] <= c["hi"] else FAILS
    return result(v["value"], verdict, f["points"], len(out),
                  f"± {v['ci95']:.3f} (95 %), intercept fitted, {len(f['capillaries'])} ε")


def intercept(a, c, solver):
    f = _eps_cr_fit(a, solver, True)
    used, out = held(a, solver, nh1)
    if f is None or not f["fit"]["converged"]:
        return untestable("no (4.18) fit", len(used), len(out))
    b = f["fit"]["intercept"]
    note = f"± {b['ci95']:.4f} (95 %)"
    if solver != "bem":  # the claim is tested by the Stokes solver; FT's value is shown
        return result(b["value"], UNTESTABLE, f["points"], len(out), note + "; Re = 0.05: tested by the Stokes BEM")
    verdict = HOLDS if abs(b["value"]) <= b["ci95"] else FAILS
    return result(b["value"], verdict, f["points"], len(out), note)


def correlation_error(a, c, solver):
    used, out = held(a, solver, nh1)
    pts = [(r, p) for r, p in used if finite(p.get("v_correlation_lower"))]
    if not pts:
        return untestable("no steady point", 0, len(out))
    if solver == "bem":  # Stokes: (4.18) without the inertial intercept would be the fair test;
        pass             # the claim is the paper's correlation as printed, intercept included
    err = [v_lat(r, p) / p["v_correlation_lower"] - 1 for r, p in pts]
    worst = max(err, key=abs)
    return result(abs(worst), within(abs(worst), 0, c["tol"]), len(pts), len(out),
                  f"largest |V/V_(4.18) − 1| with ε_cr = 0.125 (signed {worst:+.2f})")


def beta(a, c, solver):
    fits = [f for f in a["fits"]["viscosity_ratio"] if f["solver"] == solver and f["type"] == "capsule"
            and abs(f["h"] - 1.5) < H_TOL and f["fit"]["converged"]]
    used, out = held(a, solver, lambda r: r["params"]["type"] == "capsule" and r["params"]["law"] == "neo-hookean"
                     and any(abs(p["h"] - 1.5) < H_TOL for p in r.get("points", [])))
    if not fits:
        return untestable(f"fewer than {c['min_lambdas']} steady λ at one ε (h/a = 1.5)", len(used), len(out))
    top = max(fits, key=lambda f: f["capillary"])
    b = top["fit"]["beta"]
    note = ", ".join(f"ε = {f['capillary']:g}: {f['fit']['beta']['value']:.3f} ± {f['fit']['beta']['ci95']:.3f}"
                     for f in sorted(fits, key=lambda f: f["capillary"]))
    if top["capillary"] < c["eps_min"] - 1e-9:  # β still rises with ε there: not the claim's regime
        return result(b["value"], UNTESTABLE, len(top["lambda"]), len(out),
                      f"no λ sweep at ε ≥ {c['eps_min']:g} (the claim is about large ε); {note}")
    return result(b["value"], within(b["value"], c["claimed"], c["tol"]), len(top["lambda"]), len(out),
                  f"at the largest ε; {note}")


def _periods(a, solver):
    used, out = held(a, solver, nh1)
    byh = {}
    for r, p in used:
        if finite(p.get("tank_treading_period")):
            byh.setdefault(round(p["h"], 2), []).append((r["params"]["capillary"], p["tank_treading_period"]))
    return byh, used, out


def ttp_linear(a, c, solver):
    byh, used, out = _periods(a, solver)
    lines = {}
    for h, pts in byh.items():
        if len({e for e, _ in pts}) < c["min_eps"]:
            continue
        e = [x for x, _ in pts]
        T = [y for _, y in pts]
        me, mT = sum(e) / len(e), sum(T) / len(T)
        sxx = sum((x - me) ** 2 for x in e)
        slope = sum((x - me) * (y - mT) for x, y in pts) / sxx
        ss = sum((y - mT) ** 2 for y in T)
        res = sum((y - mT - slope * (x - me)) ** 2 for x, y in pts)
        lines[h] = (slope, 1 - res / ss if ss > 0 else 1.0)
    if not lines:
        return untestable(f"fewer than {c['min_eps']} steady ε with a period at every height", len(used), len(out))
    r2 = [v[1] for v in lines.values()]
    verdict = HOLDS if all(s > 0 and q >= c["claimed"] - c["tol"] for s, q in lines.values()) else FAILS
    note = ", ".join(f"h/a = {h:g}: slope {s:.1f}, R² = {q:.3f}" for h, (s, q) in sorted(lines.items()))
    return result(f"R² {rng(r2)}", verdict, sum(len(byh[h]) for h in lines), len(out), note)


def ttp_wall(a, c, solver):
    byh, used, out = _periods(a, solver)
    if len(byh) < 2:
        return untestable("periods at fewer than 2 heights", len(used), len(out))
    lo, hi = min(byh), max(byh)
    near, far = dict(byh[lo]), dict(byh[hi])
    common = sorted(set(near) & set(far))
    if not common:
        return untestable("no ε with a period at both heights", len(used), len(out))
    diff = [near[e] / far[e] - 1 for e in common]
    return result(rng(diff), HOLDS if all(d > 0 for d in diff) else FAILS, 2 * len(common), len(out),
                  f"T(h/a = {lo:g}) / T(h/a = {hi:g}) − 1 at ε = {', '.join(f'{e:g}' for e in common)}")


def _laws_at15(a, solver):
    """{law_label: {ε: (V_lat, V_slip)}} of steady points at h/a = 1.5, λ = 1."""
    used, out = held(a, solver, lambda r: r["params"]["type"] == "capsule" and r["params"]["lambda"] == 1
                     and r["params"].get("wall", True))
    laws = {}
    n_out = sum(1 for _, p in out if abs(p["h"] - 1.5) < H_TOL)
    for r, p in used:
        if abs(p["h"] - 1.5) < H_TOL:
            laws.setdefault(r["params"]["law_label"], {})[r["params"]["capillary"]] = (v_lat(r, p), v_slip(r, p))
    return laws, n_out


def _label(laws, name):
    """The law's label as the registry writes it (common/laws/registry.cpp), if present."""
    return name if name in laws else None


def laws_similar(a, c, solver):
    laws, n_out = _laws_at15(a, solver)
    names = [_label(laws, "NH"), _label(laws, "SK C=1"), _label(laws, "ES A=3")]
    names = [n for n in names if n]
    if len(names) < 3:
        return untestable(f"steady points of {len(names)} of the 3 laws", 0, n_out)
    eps = sorted(set.intersection(*[set(laws[n]) for n in names]))
    if not eps:
        return untestable("no ε where all three laws are steady", 0, n_out)
    spread = []
    for e in eps:
        v = [laws[n][e][0] for n in names]
        spread.append((max(v) - min(v)) / (sum(v) / len(v)))
    return result(max(spread), within(max(spread), 0, c["tol"]), 3 * len(eps), n_out,
                  f"largest (max − min)/mean of V_lat over {', '.join(names)} at ε = {', '.join(f'{e:g}' for e in eps)}")


def laws_stiff(a, c, solver):
    laws, n_out = _laws_at15(a, solver)
    nh, stiff = _label(laws, "NH"), _label(laws, "SK C=10")
    if not nh or not stiff:
        return untestable("no steady NH or SK C = 10 point", 0, n_out)
    eps = sorted(set(laws[nh]) & set(laws[stiff]))
    if not eps:
        return untestable("no ε where both are steady", 0, n_out)
    dv = [laws[stiff][e][0] / laws[nh][e][0] - 1 for e in eps]
    ds = [laws[stiff][e][1] / laws[nh][e][1] - 1 for e in eps]
    verdict = HOLDS if all(x < 0 for x in dv) and all(y > 0 for y in ds) else FAILS
    return result(f"V_lat {rng(dv, 2)}; V_slip {rng(ds, 2)}", verdict, 2 * len(eps), n_out,
                  f"SK C = 10 / NH − 1 at ε = {', '.join(f'{e:g}' for e in eps)}")


def _drop_ratio(num, den, hsel):
    def claim(a, c, solver):
        used, out = held(a, solver, lambda r: nh1(r, "drop") and r["params"]["capillary"] <= c.get("ca_max", 9) + 1e-9)
        pts = [(r, p) for r, p in used if hsel(c, p) and finite(p.get(den))]
        n_out = sum(1 for _, p in out if hsel(c, p))
        if not pts:
            return untestable("no steady drop point", 0, n_out)
        val = {"D": lambda r, p: p["D"], "v_lat": v_lat, "v_slip": v_slip}[num]
        ratios = [val(r, p) / p[den] for r, p in pts]
        return result(rng(ratios), all_within(ratios, c["claimed"], c["tol"]), len(pts), n_out,
                      f"{num} / {den}")
    return claim


CLAIMS = {
    "h_t50": h_t50,
    "slip_ratio": slip_ratio,
    "collapse": collapse,
    "vlat_exponent_small": _exponent_claim("v_lat", "eps_max"),
    "vlat_exponent_large": _exponent_claim("v_lat", "eps_min"),
    "d_exponent": _exponent_claim("D_minus_D_inf", None),
    "vslip_exponent": _exponent_claim("v_slip", "eps_max"),
    "stresslet_far": stresslet_far,
    "eps_cr": eps_cr,
    "intercept": intercept,
    "correlation_error": correlation_error,
    "beta": beta,
    "ttp_linear": ttp_linear,
    "ttp_wall": ttp_wall,
    "laws_similar": laws_similar,
    "laws_stiff": laws_stiff,
    "drop_deformation": _drop_ratio("D", "D_shapira_haber", lambda c, p: True),
    "drop_chan_leal": _drop_ratio("v_lat", "v_chan_leal_own_D", lambda c, p: p["h"] >= c["h_min"] - H_TOL),
    "drop_slip": _drop_ratio("v_slip", "v_slip_shapira_haber", lambda c, p: abs(p["h"] - 1.5) < H_TOL),
}


def judge(a, claims):
    """[(key, claim, {solver: result})] in the order of verdicts.toml."""
    out = []
    for key, c in claims.items():
        fn = CLAIMS.get(key)
        if fn is None:
            raise KeyError(f"verdicts.toml: no rule for claim '{key}'")
        res = {}
        for s in SOLVERS:
            try:
                res[s] = fn(a, c, s)
            except (KeyError, ValueError, ZeroDivisionError, StopIteration) as e:
                res[s] = untestable(f"analysis lacks what the claim needs ({type(e).__name__}: {e})")
        out.append((key, c, res))
    return out


def tolerance_text(c):
    if "tol_text" in c:
        return c["tol_text"]
    if "lo" in c:
        return f"{c['lo']:g} – {c['hi']:g}"
    if c.get("tol", 0) == 0:
        return "sign / interval"
    return f"± {c['tol']:g}"
