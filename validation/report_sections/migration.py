"""Migration against theory: the stresslet (4.17) (Fig. 8) and at finite size, the correlation
(4.18) with ε_cr (Fig. 9), and the fitted power laws in a/h (appendix)."""
import matplotlib.pyplot as plt

from report_sections.common import (COLOR, LABEL, LS, MK, at15, draw, eps, kind, legend,
                                    nh_by_height, pcolor, point_status, seed_note)


def stresslet(rep):
    """Simulated V_lat against (4.17) from each point's own S₂₂."""
    rep.section("Fig. 8: stresslet theory (4.17) from each run's own S₂₂", "fig08")
    fig, ax = plt.subplots(1, 4, figsize=(17, 4.4))
    coef = rep.a["options"]["stresslet_coefficient"]
    allx = []
    for typ, axi in (("capsule", 1), ("drop", 2)):
        g = rep.groups(lambda r: r["params"]["type"] == typ and (typ == "drop" or r["params"]["law"] == "neo-hookean"),
                       by=("capillary", "lambda"))
        es = [e for (_, e, _) in g]
        for (k, e, lam), rps in g.items():
            allx += [p["S22_a_over_h2"] for _, p in rps if p["S22_a_over_h2"] is not None]
            c = pcolor(e, es)
            draw(ax[axi], rps, lambda r, p: p["S22_a_over_h2"], lambda r, p: p["v_lat"], c, MK[(k, typ)],
                 f"{LABEL[k]} {e:g}" if lam == 1 else None, False)
            if typ == "capsule" and lam == 1:
                draw(ax[0], rps, lambda r, p: p["h"], lambda r, p: p["v_lat"], c, MK[(k, typ)],
                     f"{LABEL[k]} ε = {e:g}", ls=LS[k])
                if k == "bem":
                    draw(ax[0], rps, lambda r, p: p["h"], lambda r, p: p["v_stresslet"], c, "", None,
                         lw=0.8, ls=":")
    for axi, typ in ((1, "capsule"), (2, "drop")):
        if not ax[axi].lines:
            ax[axi].text(0.5, 0.5, f"no held {typ} points", transform=ax[axi].transAxes, ha="center")
    if allx:
        lo = min(allx + [0])
        for axi in (1, 2):
            ax[axi].plot([lo, 0], [-coef * lo, 0], "k--", lw=1, label=f"(4.17): −{coef:.5f} S₂₂(a/h)²")
    for r, p in rep.points(lambda r: r["params"]["lambda"] == 1 and r["params"]["law"] in ("neo-hookean", ""), at15):
        mk = "o" if r["params"]["type"] == "capsule" else "s"
        st = point_status(r, p)
        ax[3].plot(r["params"]["capillary"], p["S22"], mk, color=COLOR[kind(r)],
                   mfc=COLOR[kind(r)] if st == "steady" else "none")
    ax[0].axvline(2.5, color="k", lw=0.6, ls=":")
    ax[0].set(xlabel="h/a", ylabel="V_lat/γ̇a", title="(a) BEM solid, FT dashed; dotted: (4.17) of the BEM")
    ax[1].set(xlabel="S₂₂(a/h)²", ylabel="V_lat/γ̇a", title="(b) NH capsules, every λ")
    ax[2].set(xlabel="S₂₂(a/h)²", ylabel="V_lat/γ̇a", title="(c) drops")
    ax[3].set(xlabel="ε or Ca", ylabel="S₂₂ at h/a = 1.5", title="(d) circles: capsules, squares: drops")
    seed_note(ax[0], "seed: (4.17) matches\nfor h/a ≥ 2.5", (0.55, 0.97))
    legend(ax[0], loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=3)
    legend(ax[1], loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=3)
    legend(ax[2], loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=3)
    rep.save(fig, "fig08.png", "Fig. 8 (and 10(d) for λ ≠ 1 in (b)): simulated V_lat against the "
             "stresslet theory (4.17). " + rep.counts(lambda r: r["params"]["law"] in ("neo-hookean", "")) + ".")


def finite_size(rep):
    """(4.17) evaluated over the capsule's extent: the image flow's mean over the equivalent
    ellipsoid (caps_analyze's v_image_volume) against its value at the centre (= (4.17))."""
    rep.section("(4.17) at finite size: the image flow over the capsule's volume", "fig08b")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    rows = []
    groups = [g for g in nh_by_height(rep) if g[0][0] == "bem"]
    hs = [h for (_, h), _ in groups]
    for (k, h), lst in groups:
        c = pcolor(h, hs)
        draw(ax[0], lst, eps, lambda r, p: p["v_lat"] / p["v_image_centre"], c, "o",
             f"h/a = {h:g}: V_lat / (4.17)", ls=":")
        draw(ax[0], lst, eps, lambda r, p: p["v_lat"] / p["v_image_volume"], c, "s",
             f"h/a = {h:g}: V_lat / volume mean")
        draw(ax[1], lst, eps, lambda r, p: p["v_image_volume"] / p["v_image_centre"], c, "s", f"h/a = {h:g}")
        for r, p in lst:
            if point_status(r, p) == "steady":
                rows.append([h, r["params"]["capillary"], p["D"], p["L"], p["B"], p["W"], p["v_lat"],
                             p["v_image_centre"], p["v_image_volume"], p["v_lat"] / p["v_image_centre"],
                             p["v_lat"] / p["v_image_volume"]])
    if not groups:
        for x in ax:
            x.text(0.5, 0.5, "no held BEM points of NH capsules", transform=x.transAxes, ha="center")
    ax[0].axhline(1, color="k", lw=0.6)
    ax[0].axhspan(0.8, 1.2, color="0.92", zorder=0)
    ax[0].set(xlabel="ε", ylabel="ratio", title="(a) BEM V_lat / image drift: dotted at the centre (4.17), solid over the volume")
    ax[1].axhline(1, color="k", lw=0.6)
    ax[1].set(xlabel="ε", ylabel="volume mean / centre", title="(b) the finite-size factor of the image drift")
    legend(ax[0], loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2)
    legend(ax[1], loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=4)
    rep.save(fig, "fig08b.png", "(4.17) at finite size. The centroid moves with the mean velocity "
             "inside the membrane, so the wall's share of V_lat is the mean of the image flow over "
             "the capsule's volume, of which (4.17) is the value at the centre. Here: the image "
             "flow of the point stresslet S (the run's own S_mem + S_vrat, full tensor) averaged "
             "over the equivalent ellipsoid L, B, W inclined at φ (validation/analysis/finite_size). "
             "If the BEM's gap below (4.17) were this finite-size effect, the dashed ratios would "
             "sit at 1 (grey band: the verdict's ± 20 %). " + rep.counts(lambda r: rep.nh1(r) and kind(r) == "bem") + ".")
    far = [row for row in rows if row[0] >= 2.5 - 1e-6]
    if far:
        g0 = [1 - row[9] for row in far]
        g1 = [1 - row[10] for row in far]
        share = [(a - b) / a for a, b in zip(g0, g1) if a > 0.02]
        rep.add("p", f"At h/a ≥ 2.5 ({len(far)} steady BEM points) V_lat is {100 * min(g0):.0f}–"
                     f"{100 * max(g0):.0f} % below (4.17) and {100 * min(g1):.0f}–{100 * max(g1):.0f} % "
                     f"below the volume mean of the image flow"
                     + (f": the capsule's finite extent accounts for {100 * min(share):.0f}–"
                        f"{100 * max(share):.0f} % of the gap" if share else "")
                     + ". The correction keeps the point stresslet as the source: the higher "
                       "moments of the membrane's force distribution are not in it.")
    else:
        rep.add("p", "No steady BEM point at h/a ≥ 2.5 in this suite.")
    rep.add("table", ["h/a", "ε", "D", "L", "B", "W", "V_lat", "(4.17)", "volume mean",
                      "V_lat/(4.17)", "V_lat/volume mean"], sorted(rows))


def correlation(rep):
    """Fig. 9: V_lat of NH capsules against ε with (4.18), and the fitted ε_cr."""
    rep.section("Fig. 9: correlation (4.18) and ε_cr", "fig09")
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.4))
    groups = nh_by_height(rep)
    hs = [h for (_, h), _ in groups]
    for (k, h), lst in groups:
        sty = dict(color=pcolor(h, hs), marker=MK[(k, "capsule")], ls=LS[k])
        lab = f"{LABEL[k]} h/a = {h:g}"
        draw(ax[0], lst, eps, lambda r, p: p["v_lat"] * p["h"] ** 1.35, label=lab, **sty)
        draw(ax[1], lst, eps, lambda r, p: p["v_lat"] * p["h"] ** 2, **sty)
        draw(ax[2], lst, eps, lambda r, p: p["v_lat"], **sty)
    vc = rep.a["theory"]["vs_capillary"]
    first = True
    for key in ("h=1.5", "h=3"):
        if key in vc:
            ax[2].plot(vc["capillary"], vc[key]["capsule_v_correlation_0.125"], "k:", lw=0.8,
                       label="(4.18), ε_cr = 0.125 / 0.175" if first else None)
            ax[2].plot(vc["capillary"], vc[key]["capsule_v_correlation_0.175"], "k-.", lw=0.8)
            first = False
    first = {"bem": True, "ft": True}
    for f in rep.a["fits"]["critical_capillary"]:
        if f["heights"] == "all" and f["intercept_fitted"] and f["fit"]["converged"]:
            k = "ft" if f["set"].startswith("ft") else "bem"
            for key, curve in f["curve"].items():
                if key.startswith("h="):
                    ax[2].plot(f["curve"]["capillary"], curve, ls="-." if k == "bem" else (0, (1, 2)), lw=1,
                               color=pcolor(round(float(key[2:]), 3), hs),
                               label=f"{LABEL[k]} fit, ε_cr = {f['fit']['eps_cr']['value']:.3f}" if first[k] else None)
                    first[k] = False
    ax[0].set(xlabel="ε", ylabel="V_lat (h/a)^1.35", title="(a)")
    ax[1].set(xlabel="ε", ylabel="V_lat (h/a)²", title="(a, inset)")
    ax[2].set(xlabel="ε", ylabel="V_lat/γ̇a", title="(b, c) (4.18) fitted (dashed) and the paper's bounds",
              xlim=(0, 0.8))
    seed_note(ax[0], "seed: V_lat ∝ (a/h)^1.35 at large ε:\ncurves collapse here", (0.03, 0.97))
    seed_note(ax[2], "seed: 0.125 < ε_cr < 0.175,\nintercept 0.021", (0.03, 0.97))
    legend(ax[0], loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=4)
    legend(ax[2], loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2)
    rep.save(fig, "fig09.png", "Fig. 9: V_lat(h/a)^1.35 and V_lat(h/a)² against ε; (4.18) fitted to "
             "the steady points (intercept fitted) and with the paper's bounds. " + rep.counts(rep.nh1) + ".")


def correlation_table(rep):
    rep.section("ε_cr of (4.18): fits", "epscr")
    rep.add("p", "GSL nonlinear least squares of (4.18) over the steady NH, λ = 1 held points of each "
                 "solver (95 % intervals from the residual scatter; all heights together when they "
                 "span a factor 2, and per height with at least 5 ε). The paper: 0.125 < ε_cr < 0.175, "
                 "intercept 0.021 for its Re = 0.05 runs.")
    rows = []
    for f in rep.a["fits"]["critical_capillary"]:
        ft = f["fit"]
        rows.append([f["set"], f["heights"], f["points"], "fitted" if f["intercept_fitted"] else "0",
                     ft["eps_cr"]["value"], ft["eps_cr"]["ci95"],
                     ft.get("intercept", {}).get("value"), ft.get("intercept", {}).get("ci95"),
                     ft["sigma"], "yes" if ft["converged"] else ft["message"]])
    rep.add("table", ["set", "heights", "points", "intercept", "ε_cr", "± 95%", "intercept",
                      "± 95%", "rms residual", "converged"], rows)


def power_laws(rep):
    """The fitted exponents of V_lat, V_slip, D and D − D∞ in a/h."""
    rep.section("Power laws in a/h: fits", "powerlaws")
    rep.add("p", "GSL nonlinear least squares of y = c (a/h)^n per solver, physics and resolution over "
                 "the steady held points (at least 4 heights spanning a factor 2); 95 % intervals "
                 "t(0.975, dof) × standard error from the residual scatter. D − D∞: D∞ from the "
                 "unbounded held run of the same physics. The paper: n ≈ 2 at small ε, ≈ 1.35 at "
                 "large ε (Fig. 9(a)); D − D∞ ∝ (a/h)³ (Fig. 7(a)); V_slip ∝ (a/h)² (Fig. 7(d)).")
    rows = []
    for f in rep.a["fits"]["power_laws"]:
        ft = f["fit"]
        rows.append([f["solver"].upper(), f["physics"], f["quantity"], f["points"],
                     f"{f['h_min']:.3g}–{f['h_max']:.3g}", ft["exponent"]["value"],
                     ft["exponent"]["ci95"], ft["prefactor"]["value"], ft["prefactor"]["ci95"]])
    rep.add("table", ["solver", "physics", "quantity", "points", "h/a", "exponent",
                      "± 95%", "prefactor", "± 95%"], rows)


def point_table(rep):
    """Every held point with (4.17)."""
    rep.section("Held points with (4.17)", "points")
    rows = []
    for r, p in rep.points():
        pr = r["params"]
        rows.append([LABEL[kind(r)], pr["type"], pr["law"] if pr["type"] == "capsule" else "",
                     pr["capillary"], pr["lambda"], p["h"], point_status(r, p), p["S22_mem"], p["S22_vrat"],
                     p["v_lat"], p.get("v_lat_isolated"), p["v_stresslet"], p["v_lat_over_stresslet"]])
    rows.sort(key=lambda x: tuple(str(c) for c in x[:5]) + (x[5] or 0,))
    rep.add("table", ["solver", "type", "law", "ε or Ca", "λ", "h/a", "status", "S₂₂ mem", "S₂₂ vrat",
                      "V_lat", "V_lat isolated", "V_lat (4.17)", "V_lat / (4.17)"], rows)
