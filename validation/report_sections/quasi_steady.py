"""Quasi-steady shapes and velocities: Figs. 5 (against ε), 6 (capsule and drop at h/a = 1.5)
and 7 (scalings with a/h). Held points only: filled when steady, open when not, × from failed
runs (common.draw)."""
import math

import matplotlib.pyplot as plt

from report_sections.common import (COLOR, LABEL, LS, MK, at15, draw, eps, fig_legend, kind, legend,
                                    nh_by_height, pcolor, seed_note)


def unbounded(rep, typ="capsule"):
    """[(run, point)] of the unbounded runs (flow.wall = false) held, NH or drop, λ = 1."""
    out = []
    for r in rep.runs:
        q = r["params"]
        if (not q.get("wall", True) and q.get("mode") == "quasi-steady" and q["type"] == typ
                and (typ == "drop" or q["law"] == "neo-hookean") and q["lambda"] == 1):
            out += [(r, p) for p in r["points"]]
    return sorted(out, key=lambda rp: rp[0]["params"]["capillary"])


def fig05(rep):
    """D, φ and the tank-treading period of NH capsules against ε, one line per height."""
    rep.section("Fig. 5: quasi-steady D, φ and tank-treading period against ε (NH, λ = 1)", "fig05")
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.6))
    groups = nh_by_height(rep)
    hs = [h for (_, h), _ in groups]
    for (k, h), lst in groups:
        sty = dict(color=pcolor(h, hs), marker=MK[(k, "capsule")], ls=LS[k])
        lab = f"{LABEL[k]} h/a = {h:g}"
        draw(ax[0], lst, eps, lambda r, p: p["D"], label=lab, **sty)
        draw(ax[1], lst, eps, lambda r, p: math.degrees(p["phi"]), **sty)
        draw(ax[2], lst, eps, lambda r, p: p["tank_treading_period"], **sty)
    free = unbounded(rep)
    if free:
        draw(ax[0], free, eps, lambda r, p: p["D"], "k", "*", "BEM unbounded (D∞)", ms=8)
        draw(ax[1], free, eps, lambda r, p: math.degrees(p["phi"]), "k", "*", ms=8)
        draw(ax[2], free, eps, lambda r, p: p["tank_treading_period"], "k", "*", ms=8)
    vc = rep.a["theory"]["vs_capillary"]
    ax[0].plot(vc["capillary"], vc["h=1.5"]["capsule_D_small_deformation"], "k--", lw=1,
               label="small deformation, unbounded")
    ax[2].axhline(4 * math.pi, color="k", ls=":", lw=1, label="sphere, 4π/γ̇")
    ax[0].set(xlabel="ε", ylabel="D", ylim=(0, 0.8), title="(a) deformation")
    ax[1].set(xlabel="ε", ylabel="φ (deg)", title="(a) inclination")
    ax[2].set(xlabel="ε", ylabel="period γ̇T", title="(b) tank-treading period, one turn after steadiness")
    ax[2].margins(y=0.35)  # room for the note above the points
    seed_note(ax[2], "seed: period linear in ε,\nhigher near the wall", (0.03, 0.97))
    fig_legend(fig, ax, ncol=6)
    if not ax[2].lines or len(ax[2].lines) <= 1:
        ax[2].text(0.5, 0.5, "no steady point timed a full turn", transform=ax[2].transAxes, ha="center")
    rep.save(fig, "fig05.png", "Fig. 5: D, φ and the tank-treading period of held NH capsules "
             "against ε (periods: the first full turn of a marker node timed from the moment the "
             "steadiness test is met, run.turns = 1; the seed's first, second, third and fifth "
             "periods are those of a release). " + rep.counts(rep.nh1) + ".")


def fig06(rep):
    """D, φ, V_lat and V_slip of NH capsules and drops at h/a = 1.5 against ε or Ca."""
    rep.section("Fig. 6: capsule and drop at h/a = 1.5", "fig06")
    fig, ax = plt.subplots(1, 4, figsize=(16, 4.2))
    for typ in ("capsule", "drop"):
        for k in ("bem", "ft"):
            lst = sorted(rep.points(lambda r: rep.nh1(r, typ) and kind(r) == k, at15),
                         key=lambda rp: eps(*rp))
            if not lst:
                continue
            for i, q in enumerate(("D", "phi", "v_lat", "v_slip")):
                draw(ax[i], lst, eps, lambda r, p, q=q: math.degrees(p[q]) if q == "phi" else p[q],
                     COLOR[k], MK[(k, typ)], f"{LABEL[k]} {typ}" if i == 0 else None, ls=LS[k])
    vc = rep.a["theory"]["vs_capillary"]
    v = vc["h=1.5"]
    ax[0].plot(vc["capillary"], v["drop_D_shapira_haber"], "k--", lw=1, label="drop (4.5)")
    ax[0].plot(vc["capillary"], v["capsule_D_small_deformation"], "k:", lw=1, label="capsule, small def.")
    ax[2].plot(vc["capillary"], v["drop_v_chan_leal"], "k--", lw=1, label="drop (4.6)")
    ax[2].plot(vc["capillary"], v["capsule_v_correlation_0.15"], "k:", lw=1, label="capsule (4.18), intercept 0")
    ax[3].axhline(v["drop_v_slip_shapira_haber"], color="k", ls="--", lw=1, label="drop (4.7)")
    ax[3].plot([0.1], [0.11], "k*", ms=10)
    seed_note(ax[3], "seed: drop V_slip 0.11 (★),\n(4.7) gives 0.0972", (0.35, 0.97))
    for i, (t, yl) in enumerate((("(a)", "D"), ("(b)", "φ (deg)"), ("(c)", "V_lat/γ̇a"), ("(d)", "V_slip/γ̇a"))):
        ax[i].set(xlabel="ε or Ca", ylabel=yl, title=t, xlim=(0, 0.8))
    legend(ax[0], loc="upper left")
    legend(ax[2], loc="upper left")
    ax[0].set_ylim(0, 0.8)
    ax[2].set_ylim(0, 0.1)
    rep.save(fig, "fig06.png", "Fig. 6: D, φ, V_lat and V_slip against capillary number at h/a = 1.5 "
             "(circles: capsules, squares: drops). " + rep.counts(lambda r: r["params"]["lambda"] == 1
                                                                   and r["params"]["law"] in ("neo-hookean", "")
                                                                   or r["params"]["type"] == "drop", at15) + ".")


def _d_inf(rep, r):
    """D∞ of the run's physics from the unbounded runs (same solver kind), or None."""
    for u, p in unbounded(rep, r["params"]["type"]):
        if u["params"]["capillary"] == r["params"]["capillary"] and p["converged"] == 1:
            return p["D"]
    return None


def fig07(rep):
    """D − D∞ against (a/h)³, V_lat against (a/h)² and D(a/h)², V_slip against (a/h)²."""
    rep.section("Fig. 7: scalings with a/h", "fig07")
    th = rep.a["theory"]
    fig, ax = plt.subplots(1, 4, figsize=(17, 4.6))
    have_dinf = False
    for typ in ("capsule", "drop"):
        g = rep.groups(lambda r: rep.nh1(r, typ))
        es = [e for (_, e) in g]
        for (k, e), rps in g.items():
            sty = dict(color=pcolor(e, es), marker=MK[(k, typ)], ls=LS[k])
            lab = f"{LABEL[k]} {'Ca' if typ == 'drop' else 'ε'} = {e:g}"
            dinf = _d_inf(rep, rps[0][0]) if typ == "capsule" and k == "bem" else None
            if dinf is not None:
                have_dinf = True
                draw(ax[0], rps, lambda r, p: p["h"] ** -3, lambda r, p, d=dinf: p["D"] - d, label=lab, **sty)
            draw(ax[1], rps, lambda r, p: p["h"] ** -2, lambda r, p: p["v_lat"],
                 label=lab if typ == "capsule" else None, **sty)
            draw(ax[2], rps, lambda r, p: p["D"] * p["h"] ** -2, lambda r, p: p["v_lat"], **sty)
            draw(ax[3], rps, lambda r, p: p["h"] ** -2, lambda r, p: p["v_slip"],
                 label=lab if typ == "drop" else None, **sty)
            if typ == "drop" and k == "bem":
                draw(ax[2], rps, lambda r, p: p["D"] * p["h"] ** -2, lambda r, p: p.get("v_chan_leal_own_D"),
                     "k", "", None, lw=0.8, ls=":")
    if not have_dinf:
        ax[0].text(0.5, 0.5, "no steady unbounded run: D∞ unknown", transform=ax[0].transAxes, ha="center")
    for c in th["vs_h"]:
        if c["type"] == "drop" and c["lambda"] == 1:
            ax[3].plot([1 / h ** 2 for h in th["h"]], c["v_slip_shapira_haber"], "k:", lw=1, label="drop (4.7), λ = 1")
            break
    for i, (t, xl, yl) in enumerate((("(a) D − D∞ (BEM; D∞ unbounded)", "(a/h)³", "D − D∞"),
                                     ("(b) circles BEM, diamonds FT", "(a/h)²", "V_lat/γ̇a"),
                                     ("(c) dotted: drop (4.6) with own D", "D(a/h)²", "V_lat/γ̇a"),
                                     ("(d) squares: drops", "(a/h)²", "V_slip/γ̇a"))):
        ax[i].set(title=t, xlabel=xl, ylabel=yl)
    seed_note(ax[0], "seed: D ∝ (a/h)³", (0.03, 0.97))
    seed_note(ax[1], "seed: V_lat ∝ (a/h)² at small ε", (0.03, 0.97))
    seed_note(ax[3], "seed: V_slip ∝ (a/h)²", (0.03, 0.97))
    legend(ax[1], loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=3)
    legend(ax[3], loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=3)
    rep.save(fig, "fig07.png", "Fig. 7: D − D∞ against (a/h)³, V_lat against (a/h)² and D(a/h)², "
             "V_slip against (a/h)² (circles: BEM capsules, diamonds: FT capsules, squares/plus: "
             "BEM/FT drops). " + rep.counts(lambda r: rep.nh1(r) or rep.nh1(r, "drop")) + ".")
