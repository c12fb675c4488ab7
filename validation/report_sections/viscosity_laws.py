"""Viscosity ratio and β of (4.19) (Figs. 10, 11) and the membrane laws (Fig. 12)."""
import matplotlib.pyplot as plt

from report_sections.common import COLOR, LABEL, at15, draw, eps, fig_legend, kind, legend, seed_note


def _lam(r, p):
    return r["params"]["lambda"]


def _fig10(rep):
    fig, ax = plt.subplots(1, 4, figsize=(17, 4.2))
    for typ, e, axi in (("capsule", 0.3, 0), ("drop", 0.2, 1)):
        for k in ("bem", "ft"):
            lst = list(rep.points(
                lambda r: r["params"]["type"] == typ and r["params"]["capillary"] == e
                and kind(r) == k and (typ == "drop" or r["params"]["law"] == "neo-hookean"), at15))
            if lst:
                draw(ax[axi], lst, _lam, lambda r, p: p["v_lat"], COLOR[k], "o", f"{LABEL[k]} V_lat")
                draw(ax[axi + 2], lst, _lam, lambda r, p: -p["S22"], COLOR[k], "o", f"{LABEL[k]} −S₂₂ total")
                draw(ax[axi + 2], lst, _lam, lambda r, p: -p["S22_mem"], COLOR[k], "s", f"{LABEL[k]} −S₂₂ mem/int", ls="--")
                draw(ax[axi + 2], lst, _lam, lambda r, p: -p["S22_vrat"], COLOR[k], "^", f"{LABEL[k]} −S₂₂ vrat", ls=":")
        ax[axi].set(xlabel="λ", ylabel="V_lat/γ̇a", title=f"({'a' if typ == 'capsule' else 'b'}) {typ} {e:g}, h/a = 1.5")
        ax[axi + 2].set(xlabel="λ", ylabel="−S₂₂", title=f"({'a' if typ == 'capsule' else 'b'}, inset) {typ}")
        legend(ax[axi], loc="upper right")
        legend(ax[axi + 2], loc="upper right")
    seed_note(ax[0], "seed: V_lat falls with λ", (0.03, 0.1))
    rep.save(fig, "fig10.png", "Fig. 10(a), (b): V_lat and the stresslet parts against λ at h/a = 1.5 "
                               "(ε = 0.3 capsule, Ca = 0.2 drop). " + rep.counts(
                                   lambda r: r["params"]["capillary"] in (0.2, 0.3) and r["params"]["law"] in ("neo-hookean", ""), at15) + ".")


def _fig11(rep):
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    rows, beta_pts = [], []
    for i, f in enumerate(rep.a["fits"]["viscosity_ratio"]):
        ft = f["fit"]
        c = f"C{i % 10}"  # one colour per fit; circles BEM, diamonds FT
        ax[0].semilogy(f["lambda"], f["v_lat"], "o" if f["solver"] == "bem" else "D", color=c,
                       label=f"{LABEL[f['solver']]} {f['type']} {f['capillary']:g} h={f['h']:.3g}")
        ax[0].semilogy(f["curve"]["lambda"], f["curve"]["v_lat"], "-", color=c, lw=0.8)
        rows.append([LABEL[f["solver"]], f["type"], f["law"] if f["type"] == "capsule" else "", f["capillary"], f["h"], len(f["lambda"]),
                     ft["beta"]["value"], ft["beta"]["ci95"], ft["v_lat_lambda1"]["value"], ft["sigma"]])
        if f["type"] == "capsule" and abs(f["h"] - 1.5) < 0.02:
            beta_pts.append((f["capillary"], ft["beta"]["value"], ft["beta"]["ci95"], f["solver"]))
    labelled = set()
    for e, b, ci, k in sorted(beta_pts, key=lambda t: (t[0], t[3])):
        ax[1].errorbar([e], [b], yerr=[ci if ci is not None else 0], fmt="o" if k == "bem" else "D",
                       color=COLOR[k], label=None if k in labelled else f"{LABEL[k]} β (95 %)")
        labelled.add(k)
    ax[1].axhline(0.2, color="k", ls=":", lw=1)
    seed_note(ax[1], "seed: β ≈ 0.2 at large ε (dotted)", (0.03, 0.97))
    ax[0].set(xlabel="λ", ylabel="V_lat/γ̇a", title="Fig. 11(a): steady points, lines (4.19) fitted")
    ax[1].set(xlabel="ε", ylabel="β", title="Fig. 11(b): β(ε) at h/a = 1.5, 95 % intervals")
    fig_legend(fig, ax, ncol=4)
    if not rows:
        ax[0].text(0.5, 0.5, "no set of ≥ 5 steady λ", transform=ax[0].transAxes, ha="center")
        ax[1].text(0.5, 0.5, "no β fit", transform=ax[1].transAxes, ha="center")
    rep.save(fig, "fig11.png", "Fig. 11: V_lat against λ with the fitted (4.19), and β against ε "
                               "(fits from at least 5 steady λ at one ε and h).")
    rep.add("table", ["solver", "type", "law", "ε or Ca", "h/a", "λ values", "β", "± 95%",
                      "V_lat at λ = 1", "rms residual"], rows)


def _fig10cd(rep):
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    g = rep.groups(lambda r: r["params"]["type"] == "capsule" and r["params"]["law"] == "neo-hookean"
                   and r["params"]["capillary"] == 0.1, by=("lambda",))
    lams = sorted({lam for (_, lam) in g})
    for (k, lam), rps in g.items():
        m = "o" if k == "bem" else "D"  # colour: λ, the same in both solvers; marker: the solver
        c = f"C{lams.index(lam) % 10}"
        draw(ax[0], rps, lambda r, p: p["h"], lambda r, p: p["v_lat"], c, m, f"{LABEL[k]} λ = {lam:g}")
        draw(ax[0], rps, lambda r, p: p["h"], lambda r, p: p["v_stresslet"], c, m, None, ls="--", lw=0.8, mfc="none")
        draw(ax[1], rps, lambda r, p: p["S22_a_over_h2"], lambda r, p: p["v_lat"], c, m, None, False)
    ax[0].set(xlabel="h/a", ylabel="V_lat/γ̇a", title="Fig. 10(c): ε = 0.1; dashed (4.17)")
    ax[1].set(xlabel="S₂₂(a/h)²", ylabel="V_lat/γ̇a", title="Fig. 10(d): ε = 0.1")
    fig_legend(fig, ax, ncol=6)
    rep.save(fig, "fig10cd.png", "Fig. 10(c), (d): simulated V_lat and the stresslet theory (4.17) "
                                 "at several λ, ε = 0.1.")


def viscosity_ratio(rep):
    """Figs. 10 and 11: V_lat and S₂₂ against λ, the fitted β of (4.19), and (4.17) at several λ."""
    rep.section("Fig. 10: viscosity ratio", "fig10")
    _fig10(rep)
    _fig10cd(rep)
    rep.section("Fig. 11: β of (4.19)", "fig11")
    _fig11(rep)


def membrane_laws(rep):
    """Fig. 12: V_lat and V_slip against ε at h/a = 1.5 for each membrane law."""
    rep.section("Fig. 12: membrane laws at h/a = 1.5, λ = 1", "fig12")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    lawpts = {}
    for r, p in rep.points(lambda r: r["params"]["type"] == "capsule" and r["params"]["lambda"] == 1, at15):
        name = r["params"]["law_label"]  # from the law registry, e.g. "SK C=10"
        lawpts.setdefault((kind(r), name), []).append((r, p))
    names = sorted({n for _, n in lawpts})
    for (k, name), lst in sorted(lawpts.items()):
        i = names.index(name)
        lab = f"{LABEL[k]} {name}"
        draw(ax[0], lst, eps, lambda r, p: p["v_lat"], f"C{i}", "o" if k == "bem" else "D", lab, True,
             ls="-" if k == "bem" else "--")
        draw(ax[1], lst, eps, lambda r, p: p["v_slip"], f"C{i}", "o" if k == "bem" else "D", None, True,
             ls="-" if k == "bem" else "--")
    ax[0].set(xlabel="ε", ylabel="V_lat/γ̇a", title="(a) circles, solid: BEM; diamonds, dashed: FT")
    ax[1].set(xlabel="ε", ylabel="V_slip/γ̇a", title="(b)")
    seed_note(ax[0], "seed: NH ≈ SK C=1 ≈ ES A=3;\nSK C=10 lower", (0.03, 0.97))
    seed_note(ax[1], "seed: SK C=10 higher slip", (0.03, 0.97))
    legend(ax[0], loc="lower right", ncol=2)
    rep.save(fig, "fig12.png", "Fig. 12: V_lat and V_slip against ε for the membrane laws (FT: as "
             "simulated in the paper's box; the verdicts use its box-corrected values). " + rep.counts(
        lambda r: r["params"]["type"] == "capsule" and r["params"]["lambda"] == 1, at15) + ".")
