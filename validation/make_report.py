#!/usr/bin/env python3
"""Validation report from caps_analyze output: index.html, report.md and PNG figures.

usage: make_report.py ANALYSIS.json SUITE.json --out DIR

Every number shown comes from ANALYSIS.json (written by caps_analyze) or SUITE.json (written
by run_suite.py); this script only arranges and draws them.
"""
import argparse
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOR = {"bem": "tab:blue", "ft": "tab:orange"}
LABEL = {"bem": "BEM", "ft": "FT"}
MARKERS = "osD^v<>pP*X"


def legend(ax, **kw):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


def short_res(run):
    p = run["params"]
    nodes = 10 * 4 ** p["mesh_level"] + 2
    return f"{p['cells']}, {nodes} nodes" if kind(run) == "ft" else f"{nodes} nodes"


def kind(run):
    return "ft" if run["params"]["solver"] == "ftcapsule" else "bem"


def fmt(v, digits=4):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "–"
    if isinstance(v, (int,)) and not isinstance(v, bool):
        return str(v)
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


class Report:
    def __init__(self, a, suite, out):
        self.a, self.suite, self.out = a, suite, out
        self.sections = []  # (title, [blocks]); block = ("p", text) | ("table", head, rows) | ("img", file, caption)
        self.runs = [r for r in a["runs"] if r.get("has_data")]

    def section(self, title):
        self.sections.append((title, []))

    def add(self, *block):
        self.sections[-1][1].append(block)

    def save(self, fig, name, caption):
        fig.tight_layout()
        fig.savefig(os.path.join(self.out, name), dpi=90)
        plt.close(fig)
        self.add("img", name, caption)

    # -- selections ------------------------------------------------------------------------
    def points(self, pred=lambda r: True, ptpred=lambda p: True):
        for r in self.runs:
            if pred(r):
                for p in r["points"]:
                    if ptpred(p):
                        yield r, p

    @staticmethod
    def nh1(r, typ="capsule"):
        p = r["params"]
        return p["type"] == typ and (typ == "drop" or p["law"] == "neo-hookean") and p["lambda"] == 1

    def groups(self, pred, ptpred=lambda p: True, by=("capillary",)):
        """{(kind, key...): [points sorted by h]}"""
        g = {}
        for r, p in self.points(pred, ptpred):
            key = (kind(r),) + tuple(r["params"][b] for b in by)
            g.setdefault(key, []).append(p)
        for v in g.values():
            v.sort(key=lambda p: p["h"])
        return dict(sorted(g.items()))

    # -- writing -----------------------------------------------------------------------------
    def write(self):
        md, body = [], []
        title = f"Validation report: suite '{self.suite['suite']}'"
        md.append(f"# {title}\n")
        body.append(f"<h1>{html.escape(title)}</h1>")
        for name, blocks in self.sections:
            md.append(f"\n## {name}\n")
            body.append(f"<h2>{html.escape(name)}</h2>")
            for b in blocks:
                if b[0] == "p":
                    md.append(b[1] + "\n")
                    body.append(f"<p>{html.escape(b[1])}</p>")
                elif b[0] == "img":
                    md.append(f"![{b[2]}]({b[1]})\n\n*{b[2]}*\n")
                    body.append(f'<figure><img src="{b[1]}" alt="{html.escape(b[2])}">'
                                f"<figcaption>{html.escape(b[2])}</figcaption></figure>")
                else:
                    _, head, rows = b
                    if not rows:
                        md.append("(no data)\n")
                        body.append("<p>(no data)</p>")
                        continue
                    md.append("| " + " | ".join(head) + " |")
                    md.append("|" + "---|" * len(head))
                    for row in rows:
                        md.append("| " + " | ".join(fmt(c) for c in row) + " |")
                    md.append("")
                    body.append("<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head)
                                + "</tr>" + "".join("<tr>" + "".join(
                                    f"<td>{html.escape(fmt(c))}</td>" for c in row) + "</tr>"
                                    for row in rows) + "</table>")
        with open(os.path.join(self.out, "report.md"), "w") as f:
            f.write("\n".join(md) + "\n")
        style = ("body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
                 "table{border-collapse:collapse;font-size:85%;margin:0.5em 0}"
                 "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}"
                 "th{background:#eee}img{max-width:100%}figcaption{font-size:90%;color:#444}")
        with open(os.path.join(self.out, "index.html"), "w") as f:
            f.write(f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}"
                    f"</title><style>{style}</style></head><body>\n" + "\n".join(body)
                    + "\n</body></html>\n")


def build(rep):
    a, s = rep.a, rep.suite
    th = a["theory"]

    # ---- suite and runs ---------------------------------------------------------------------
    rep.section("Suite")
    full = s.get("full_wall_s")
    rep.add("p", f"Suite '{s['suite']}': {sum(s['counts'].values())} runs "
                 f"({', '.join(f'{v} {k}' for k, v in sorted(s['counts'].items()))}), "
                 f"{s['jobs']} at a time with {s['threads_per_run']} OpenMP thread(s) each on a "
                 f"{s['host_cores']}-core machine. Wall time of the whole suite: "
                 + (f"{fmt(full / 60, 3)} min in one invocation" if full else
                    "not measured in one invocation (runs were skipped or resumed)")
                 + f" (estimated beforehand: {fmt(s['estimated_s'] / 60, 3)} min); the runs' "
                 f"own wall times sum to {fmt(s['sum_run_wall_s'] / 60, 3)} min. "
                 f"Finished {s['finished']}. "
                 f"Analysis by caps_analyze {a['version']}: quasi-steady points of released runs "
                 f"are means over ±{a['options']['window'] / 2:g} t' around the crossing of each "
                 f"height after t' = {a['options']['t_min']:g}.")
    rows = []
    for r in a["runs"]:
        p = r.get("params", {})
        rows.append([r["id"], r.get("figure", ""), r.get("solver") or p.get("solver", ""), r.get("status", ""),
                     p.get("resolution", ""), p.get("version", ""), float(r.get("wall_s") or 0),
                     len(r.get("points", [])), r.get("message", "") or r.get("error", "")])
    rep.add("table", ["run", "figure", "solver", "status", "resolution", "version", "wall s",
                      "points", "message"], rows)

    def line_theory(ax, x, y, label, style="k--"):
        ax.plot(x, y, style, lw=1, label=label)

    # ---- Figs. 3 and 4 ----------------------------------------------------------------------
    rep.section("Figs. 3 and 4: release at h0 = 1.2a (NH, ε = 0.6, λ = 1)")
    tr = [r for r in rep.runs if r.get("figure") == "fig03_04" and r["series"].get("t")
          and r["summary"]["samples"] > 1]
    if tr:
        fig, ax = plt.subplots(1, 5, figsize=(20, 4))
        for i, r in enumerate(tr):
            sr = r["series"]
            c = f"C{i % 10}"
            lab = f"{LABEL[kind(r)]} {r['id']}"
            ax[0].plot(sr["t"], sr["D"], color=c, label=lab)
            ax[1].plot(sr["t"], [math.degrees(v) for v in sr["phi"]], color=c, label=lab)
            ax[2].plot(sr["t"], sr["vy"], color=c, label="V_lat " + lab)
            ax[2].plot(sr["t"], sr["v_slip"], ":", color=c, label="V_slip " + lab)
            ax[3].plot(sr["t"], sr["xc"], color=c, label=lab)
            ax[4].plot(sr["t"], sr["yc"], color=c, label=lab)
        ax[0].set(xlabel="t'", ylabel="D", title="(a) deformation")
        ax[1].set(xlabel="t'", ylabel="φ (deg)", title="(a) inclination")
        ax[2].set(xlabel="t'", ylabel="V/γ̇a", title="(b) V_lat (solid), V_slip (dotted)")
        ax[3].set(xlabel="t'", ylabel="x_c/a", title="(b, inset) x_c")
        ax[4].set(xlabel="t'", ylabel="y_c/a", title="(b, inset) y_c")
        legend(ax[0], fontsize=6)
        rep.save(fig, "fig03.png", "Fig. 3: D, V_lat, V_slip and y_c against time (BEM 'free': "
                                   "unbounded shear).")
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for r in tr:
            sr = r["series"]
            if r["params"]["h0"] and r["params"].get("type") == "capsule" and "free" not in r["id"]:
                lab = f"{LABEL[kind(r)]} h0 = {r['params']['h0']:g} ({short_res(r)})"
                ax[0].plot(sr["yc"], sr["vy"], label=lab)
                ax[1].plot(sr["yc"], sr["D"], label=lab)
        for r, p in rep.points(lambda r: rep.nh1(r) and r["params"]["capillary"] == 0.6 and kind(r) == "bem",
                               lambda p: p["source"] == "quasi-steady"):
            ax[0].plot(p["h"], p["v_lat"], "ks", ms=5)
            ax[1].plot(p["h"], p["D"], "ks", ms=5)
        for c in th["vs_h"]:
            if c["type"] == "capsule" and c["capillary"] == 0.6 and c["lambda"] == 1:
                line_theory(ax[0], th["h"], c["v_correlation_0.15"], "(4.18), ε_cr = 0.15, intercept 0")
        ax[0].set(xlabel="h/a", ylabel="V_lat/γ̇a", title="Fig. 4: V_lat(h); squares: BEM held")
        ax[1].set(xlabel="h/a", ylabel="D", title="Fig. 4 inset: D(h)")
        legend(ax[0], fontsize=7)
        legend(ax[1], fontsize=7)
        rep.save(fig, "fig04.png", "Fig. 4: migration velocity and deformation against height "
                                   "for several starts.")
        rows = [[r["id"], r["summary"].get("t_end"), r["summary"].get("h_end"),
                 r["summary"].get("v_lat_peak"), r["summary"].get("t_peak"),
                 r["summary"].get("h_peak"), r["summary"].get("slip_over_lateral_after_t10"),
                 r["summary"].get("volume_drift")] for r in tr]
        rep.add("table", ["run", "t_end", "h at t_end", "peak V_lat", "t' of peak", "h of peak",
                          "mean V_slip/V_lat (t' ≥ 10)", "volume drift"], rows)
    else:
        rep.add("p", "No transient runs in this suite.")

    # ---- Fig. 5 -------------------------------------------------------------------------------
    rep.section("Fig. 5: quasi-steady D, φ and tank-treading period against ε (NH, λ = 1)")
    g = rep.groups(lambda r: rep.nh1(r), by=())
    byh = {}
    for (k,), pts in g.items():
        for r, p in rep.points(lambda r: rep.nh1(r) and kind(r) == k):
            byh.setdefault((k, round(p["h"], 3)), []).append((r["params"]["capillary"], p))
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    for i, ((k, h), lst) in enumerate(sorted(byh.items())):
        lst.sort(key=lambda t: t[0])
        e = [t[0] for t in lst]
        sty = dict(color=COLOR[k], marker=MARKERS[i % len(MARKERS)], ls="-" if k == "bem" else "none")
        ax[0].plot(e, [t[1]["D"] for t in lst], label=f"{LABEL[k]} h/a = {h:g}", **sty)
        ax[1].plot(e, [math.degrees(t[1]["phi"]) for t in lst], **sty)
        if k == "bem":
            ax[2].plot(e, [t[1]["tank_treading_period"] for t in lst], label=f"BEM h/a = {h:g}", **sty)
    vc = th["vs_capillary"]
    ax[0].plot(vc["capillary"], vc["h=1.5"]["capsule_D_small_deformation"], "k--", lw=1,
               label="small deformation, unbounded")
    ax[0].set(xlabel="ε", ylabel="D", ylim=(0, 0.8))
    ax[1].set(xlabel="ε", ylabel="φ (deg)")
    ax[2].set(xlabel="ε", ylabel="tank-treading period (last full turn)")
    legend(ax[0], fontsize=6)
    legend(ax[2], fontsize=6)
    rep.save(fig, "fig05.png", "Fig. 5: D, φ and tank-treading period (BEM only) against ε.")

    # ---- Fig. 6 -------------------------------------------------------------------------------
    rep.section("Fig. 6: capsule and drop at h/a = 1.5")
    at15 = lambda p: abs(p["h"] - 1.5) < 0.02  # noqa: E731
    fig, ax = plt.subplots(1, 4, figsize=(16, 4))
    for typ, mk in (("capsule", "o"), ("drop", "s")):
        for k in ("bem", "ft"):
            lst = sorted(((r["params"]["capillary"], p) for r, p in rep.points(
                lambda r: rep.nh1(r, typ) and kind(r) == k, at15)), key=lambda t: t[0])
            if not lst:
                continue
            e = [t[0] for t in lst]
            sty = dict(color=COLOR[k], marker=mk, ls="-" if k == "bem" else "none",
                       label=f"{LABEL[k]} {typ}")
            for i, q in enumerate(("D", "phi", "v_lat", "v_slip")):
                ax[i].plot(e, [math.degrees(t[1][q]) if q == "phi" else t[1][q] for t in lst], **sty)
    v = vc["h=1.5"]
    ax[0].plot(vc["capillary"], v["drop_D_shapira_haber"], "k--", lw=1, label="drop (4.5)")
    ax[0].plot(vc["capillary"], v["capsule_D_small_deformation"], "k:", lw=1, label="capsule, small def.")
    ax[2].plot(vc["capillary"], v["drop_v_chan_leal"], "k--", lw=1, label="drop (4.6)")
    ax[2].plot(vc["capillary"], v["capsule_v_correlation_0.15"], "k:", lw=1, label="capsule (4.18), intercept 0")
    ax[3].axhline(v["drop_v_slip_shapira_haber"], color="k", ls="--", lw=1, label="drop (4.7)")
    for i, (t, yl) in enumerate((("(a)", "D"), ("(b)", "φ (deg)"), ("(c)", "V_lat/γ̇a"), ("(d)", "V_slip/γ̇a"))):
        ax[i].set(xlabel="ε or Ca", ylabel=yl, title=t, xlim=(0, 0.8))
        legend(ax[i], fontsize=6)
    ax[0].set_ylim(0, 0.8)
    ax[2].set_ylim(0, 0.1)
    rep.save(fig, "fig06.png", "Fig. 6: D, φ, V_lat and V_slip against capillary number at h/a = 1.5.")

    # ---- Fig. 7 -------------------------------------------------------------------------------
    rep.section("Fig. 7: scalings with a/h")
    fig, ax = plt.subplots(1, 4, figsize=(16, 4))
    for typ in ("capsule", "drop"):
        g = rep.groups(lambda r: rep.nh1(r, typ))
        for i, ((k, e), pts) in enumerate(g.items()):
            x = [1 / p["h"] for p in pts]
            sty = dict(color=COLOR[k], marker=MARKERS[i % len(MARKERS)], ls="-" if k == "bem" else "none",
                       mfc="none" if typ == "drop" else None, label=f"{LABEL[k]} {typ} {e:g}")
            ax[0].plot([xx ** 3 for xx in x], [p["D"] for p in pts], **sty)
            ax[1].plot([xx ** 2 for xx in x], [p["v_lat"] for p in pts], **sty)
            ax[2].plot([p["D"] * xx ** 2 for p, xx in zip(pts, x)], [p["v_lat"] for p in pts], **sty)
            ax[3].plot([xx ** 2 for xx in x], [p["v_slip"] for p in pts], **sty)
            if typ == "drop":
                ax[2].plot([p["D"] * xx ** 2 for p, xx in zip(pts, x)], [p["v_chan_leal_own_D"] for p in pts],
                           "k--", lw=1)
    for c in th["vs_h"]:
        if c["type"] == "drop" and c["lambda"] == 1:
            ax[3].plot([1 / h ** 2 for h in th["h"]], c["v_slip_shapira_haber"], "k--", lw=1, label="(4.7), λ = 1")
            break
    for i, (t, xl, yl) in enumerate((("(a)", "(a/h)³", "D"), ("(b)", "(a/h)²", "V_lat"),
                                     ("(c) dashed: (4.6) with own D", "D(a/h)²", "V_lat"),
                                     ("(d)", "(a/h)²", "V_slip"))):
        ax[i].set(title=t, xlabel=xl, ylabel=yl)
    legend(ax[0], fontsize=5)
    legend(ax[3], fontsize=5)
    rep.save(fig, "fig07.png", "Fig. 7: D against (a/h)³, V_lat against (a/h)² and D(a/h)², V_slip "
                               "against (a/h)² (open markers: drops).")

    # ---- Fig. 8 / 10(c)-(d): stresslet theory -----------------------------------------------
    rep.section("Figs. 8 and 10(c)–(d): stresslet theory (4.17) from each run's own S₂₂")
    fig, ax = plt.subplots(1, 4, figsize=(16, 4))
    coef = a["options"]["stresslet_coefficient"]
    allx = []
    for typ, axi in (("capsule", 1), ("drop", 2)):
        g = rep.groups(lambda r: r["params"]["type"] == typ and (typ == "drop" or r["params"]["law"] == "neo-hookean"),
                       by=("capillary", "lambda"))
        for i, ((k, e, lam), pts) in enumerate(g.items()):
            sty = dict(color=COLOR[k], marker=MARKERS[i % len(MARKERS)], ls="none")
            xs = [p["S22_a_over_h2"] for p in pts]
            allx += xs
            ax[axi].plot(xs, [p["v_lat"] for p in pts], label=f"{LABEL[k]} {e:g} λ={lam:g}", **sty)
            if typ == "capsule" and lam == 1:
                ax[0].plot([p["h"] for p in pts], [p["v_lat"] for p in pts], ls="-" if k == "bem" else "none",
                           marker=MARKERS[i % len(MARKERS)], color=COLOR[k], label=f"{LABEL[k]} ε={e:g}")
                ax[0].plot([p["h"] for p in pts], [p["v_stresslet"] for p in pts], "--",
                           marker=MARKERS[i % len(MARKERS)], color=COLOR[k], mfc="none", lw=0.8)
    if allx:
        lo = min(allx + [0])
        for axi in (1, 2):
            ax[axi].plot([lo, 0], [-coef * lo, 0], "k--", lw=1, label=f"(4.17): −{coef:.5f} S₂₂(a/h)²")
    for r, p in rep.points(lambda r: r["params"]["lambda"] == 1 and r["params"]["law"] in ("neo-hookean", "") , at15):
        mk = "o" if r["params"]["type"] == "capsule" else "s"
        ax[3].plot(r["params"]["capillary"], p["S22"], mk, color=COLOR[kind(r)])
    ax[0].set(xlabel="h/a", ylabel="V_lat", title="(a) solid: simulated, dashed: (4.17)")
    ax[1].set(xlabel="S₂₂(a/h)²", ylabel="V_lat", title="(b) capsules (NH, all λ)")
    ax[2].set(xlabel="S₂₂(a/h)²", ylabel="V_lat", title="(c) drops")
    ax[3].set(xlabel="ε or Ca", ylabel="S₂₂ at h/a = 1.5", title="(d) circles capsule, squares drop")
    for x in ax[:3]:
        legend(x, fontsize=5)
    rep.save(fig, "fig08.png", "Fig. 8 (and 10(d) for λ ≠ 1 in (b)): simulated V_lat against the "
                               "stresslet theory (4.17).")
    rows = []
    for r, p in rep.points(lambda r: True):
        pr = r["params"]
        rows.append([LABEL[kind(r)], pr["type"], pr["law"] if pr["type"] == "capsule" else "",
                     pr["capillary"], pr["lambda"], p["h"], p["S22_mem"], p["S22_vrat"],
                     p["v_lat"], p["v_stresslet"], p["v_lat_over_stresslet"]])
    rows.sort(key=lambda x: tuple(str(c) for c in x[:5]) + (x[5] or 0,))
    rep.add("table", ["solver", "type", "law", "ε or Ca", "λ", "h/a", "S₂₂ mem", "S₂₂ vrat",
                      "V_lat", "V_lat (4.17)", "V_lat / (4.17)"], rows)

    # ---- Fig. 9 and ε_cr ----------------------------------------------------------------------
    rep.section("Fig. 9: correlation (4.18) and ε_cr")
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    for i, ((k, h), lst) in enumerate(sorted(byh.items())):
        lst.sort(key=lambda t: t[0])
        e = [t[0] for t in lst]
        sty = dict(color=COLOR[k], marker=MARKERS[i % len(MARKERS)], ls="-" if k == "bem" else "none",
                   label=f"{LABEL[k]} h/a = {h:g}")
        ax[0].plot(e, [t[1]["v_lat"] * t[1]["h"] ** 1.35 for t in lst], **sty)
        ax[1].plot(e, [t[1]["v_lat"] * t[1]["h"] ** 2 for t in lst], **sty)
        ax[2].plot(e, [t[1]["v_lat"] for t in lst], **sty)
    for hh in ("1.5", "2", "3"):
        key = "h=" + ("1.5" if hh == "1.5" else hh)
        if key in vc:
            ax[2].plot(vc["capillary"], vc[key]["capsule_v_correlation_0.125"], "k:", lw=0.8)
            ax[2].plot(vc["capillary"], vc[key]["capsule_v_correlation_0.175"], "k-.", lw=0.8)
    rows = []
    for f in a["fits"]["critical_capillary"]:
        ft = f["fit"]
        rows.append([f["set"], f["heights"], f["points"], "yes" if f["intercept_fitted"] else "0",
                     ft["eps_cr"]["value"], ft["eps_cr"]["ci95"],
                     ft.get("intercept", {}).get("value"), ft.get("intercept", {}).get("ci95"),
                     ft["sigma"], "yes" if ft["converged"] else ft["message"]])
        if f["heights"] == "all" and not f["intercept_fitted"]:
            for key, curve in f["curve"].items():
                if key.startswith("h="):
                    ax[2].plot(f["curve"]["capillary"], curve, "--", lw=0.8,
                               color=COLOR["ft" if f["set"].startswith("ft") else "bem"])
    ax[0].set(xlabel="ε", ylabel="V_lat (h/a)^1.35", title="(a)")
    ax[1].set(xlabel="ε", ylabel="V_lat (h/a)²", title="(a, inset)")
    ax[2].set(xlabel="ε", ylabel="V_lat", title="(b, c) (4.18): fitted ε_cr (dashed), 0.125 / 0.175",
              xlim=(0, 0.8))
    legend(ax[0], fontsize=6)
    rep.save(fig, "fig09.png", "Fig. 9: V_lat(h/a)^1.35 and V_lat(h/a)² against ε; (4.18) with the "
                               "fitted ε_cr (intercept 0) and with the paper's bounds.")
    rep.add("p", "ε_cr of (4.18) by GSL nonlinear least squares over the NH, λ = 1 points of each "
                 "solver (95% intervals from the residual scatter; the paper: 0.125 < ε_cr < 0.175, "
                 "intercept 0.021 for its Re = 0.05 runs).")
    rep.add("table", ["set", "heights", "points", "intercept", "ε_cr", "± 95%", "intercept",
                      "± 95%", "rms residual", "converged"], rows)

    # ---- Power laws ---------------------------------------------------------------------------
    rep.section("Power laws V_lat ∝ (a/h)ⁿ and D ∝ (a/h)ᵐ")
    rep.add("p", "GSL nonlinear least squares of y = c (a/h)^n per solver, physics and resolution; "
                 "95% intervals t(0.975, dof) × standard error from the residual scatter. The paper: "
                 "n ≈ 2 at small ε, n ≈ 1.35 at large ε (Fig. 9(a)); D − D∞ ∝ (a/h)³ (Fig. 7(a)).")
    rows = []
    for f in a["fits"]["power_laws"]:
        ft = f["fit"]
        rows.append([f["solver"].upper(), f["physics"], f["resolution"], f["quantity"], f["points"],
                     f"{f['h_min']:.3g}–{f['h_max']:.3g}", ft["exponent"]["value"],
                     ft["exponent"]["ci95"], ft["prefactor"]["value"], ft["prefactor"]["ci95"]])
    rep.add("table", ["solver", "physics", "resolution", "quantity", "points", "h/a", "exponent",
                      "± 95%", "prefactor", "± 95%"], rows)

    # ---- Fig. 10 / 11 -------------------------------------------------------------------------
    rep.section("Figs. 10 and 11: viscosity ratio and β of (4.19)")
    fig, ax = plt.subplots(1, 4, figsize=(16, 4))
    for typ, e, axi in (("capsule", 0.3, 0), ("drop", 0.2, 1)):
        for k in ("bem", "ft"):
            lst = sorted(((r["params"]["lambda"], p) for r, p in rep.points(
                lambda r: r["params"]["type"] == typ and r["params"]["capillary"] == e
                and kind(r) == k and (typ == "drop" or r["params"]["law"] == "neo-hookean"), at15)),
                key=lambda t: t[0])
            if lst:
                lam = [t[0] for t in lst]
                ax[axi].plot(lam, [t[1]["v_lat"] for t in lst], "o-", color=COLOR[k], label=f"{LABEL[k]} V_lat")
                ax[axi + 2].plot(lam, [-t[1]["S22"] for t in lst], "o-", color=COLOR[k], label=f"{LABEL[k]} −S₂₂ tot")
                ax[axi + 2].plot(lam, [-t[1]["S22_mem"] for t in lst], "s--", color=COLOR[k], label=f"{LABEL[k]} −S₂₂ mem/int")
                ax[axi + 2].plot(lam, [-t[1]["S22_vrat"] for t in lst], "^:", color=COLOR[k], label=f"{LABEL[k]} −S₂₂ vrat")
        ax[axi].set(xlabel="λ", ylabel="V_lat", title=f"({'a' if typ == 'capsule' else 'b'}) {typ} {e:g}, h/a = 1.5")
        ax[axi + 2].set(xlabel="λ", ylabel="−S₂₂", title=f"({'a' if typ == 'capsule' else 'b'}, inset) {typ}")
        legend(ax[axi], fontsize=6)
        legend(ax[axi + 2], fontsize=6)
    rep.save(fig, "fig10.png", "Fig. 10(a), (b): V_lat and the stresslet parts against λ at h/a = 1.5 "
                               "(ε = 0.3 capsule, Ca = 0.2 drop).")
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    rows, beta_pts = [], []
    for i, f in enumerate(a["fits"]["viscosity_ratio"]):
        ft = f["fit"]
        c = COLOR[f["solver"]]
        ax[0].semilogy(f["lambda"], f["v_lat"], MARKERS[i % len(MARKERS)], color=c,
                       label=f"{LABEL[f['solver']]} {f['type']} {f['capillary']:g} h={f['h']:.3g}")
        ax[0].semilogy(f["curve"]["lambda"], f["curve"]["v_lat"], "-", color=c, lw=0.8)
        rows.append([LABEL[f["solver"]], f["type"], f["law"], f["capillary"], f["h"], len(f["lambda"]),
                     ft["beta"]["value"], ft["beta"]["ci95"], ft["v_lat_lambda1"]["value"], ft["sigma"]])
        if f["type"] == "capsule" and abs(f["h"] - 1.5) < 0.02:
            beta_pts.append((f["capillary"], ft["beta"]["value"], ft["beta"]["ci95"], f["solver"]))
    for e, b, ci, k in sorted(beta_pts, key=lambda t: (t[0], t[3])):
        ax[1].errorbar([e], [b], yerr=[ci if ci is not None else 0], fmt="o", color=COLOR[k])
    ax[0].set(xlabel="λ", ylabel="V_lat", title="Fig. 11(a): lines (4.19) fitted")
    ax[1].set(xlabel="ε", ylabel="β", title="Fig. 11(b): β(ε) at h/a = 1.5, 95% intervals")
    legend(ax[0], fontsize=6)
    rep.save(fig, "fig11.png", "Fig. 11: V_lat against λ with the fitted (4.19), and β against ε.")
    rep.add("table", ["solver", "type", "law", "ε or Ca", "h/a", "λ values", "β", "± 95%",
                      "V_lat at λ = 1", "rms residual"], rows)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    g = rep.groups(lambda r: r["params"]["type"] == "capsule" and r["params"]["law"] == "neo-hookean"
                   and r["params"]["capillary"] == 0.1, by=("lambda",))
    for i, ((k, lam), pts) in enumerate(g.items()):
        m = MARKERS[i % len(MARKERS)]
        ax[0].plot([p["h"] for p in pts], [p["v_lat"] for p in pts], m + "-", color=COLOR[k], label=f"{LABEL[k]} λ = {lam:g}")
        ax[0].plot([p["h"] for p in pts], [p["v_stresslet"] for p in pts], m + "--", color=COLOR[k], mfc="none", lw=0.8)
        ax[1].plot([p["S22_a_over_h2"] for p in pts], [p["v_lat"] for p in pts], m, color=COLOR[k], label=f"{LABEL[k]} λ = {lam:g}")
    ax[0].set(xlabel="h/a", ylabel="V_lat", title="Fig. 10(c): ε = 0.1; dashed (4.17)")
    ax[1].set(xlabel="S₂₂(a/h)²", ylabel="V_lat", title="Fig. 10(d): ε = 0.1")
    legend(ax[0], fontsize=6)
    rep.save(fig, "fig10cd.png", "Fig. 10(c), (d): simulated V_lat and the stresslet theory (4.17) "
                                 "at several λ, ε = 0.1.")

    # ---- Fig. 12 ------------------------------------------------------------------------------
    rep.section("Fig. 12: membrane laws at h/a = 1.5, λ = 1")
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    g = rep.groups(lambda r: r["params"]["type"] == "capsule" and r["params"]["lambda"] == 1,
                   at15, by=("law", "C", "A"))
    lawpts = {}
    for r, p in rep.points(lambda r: r["params"]["type"] == "capsule" and r["params"]["lambda"] == 1, at15):
        pr = r["params"]
        name = {"neo-hookean": "NH", "skalak": f"SK C={pr['C']:g}", "evans-skalak": f"ES A={pr['A']:g}"}[pr["law"]]
        lawpts.setdefault((kind(r), name), []).append((pr["capillary"], p))
    for i, ((k, name), lst) in enumerate(sorted(lawpts.items())):
        lst.sort(key=lambda t: t[0])
        sty = dict(color=COLOR[k], marker=MARKERS[i % len(MARKERS)], ls="-" if k == "bem" else "none",
                   label=f"{LABEL[k]} {name}")
        ax[0].plot([t[0] for t in lst], [t[1]["v_lat"] for t in lst], **sty)
        ax[1].plot([t[0] for t in lst], [t[1]["v_slip"] for t in lst], **sty)
    ax[0].set(xlabel="ε", ylabel="V_lat")
    ax[1].set(xlabel="ε", ylabel="V_slip")
    legend(ax[0], fontsize=6)
    rep.save(fig, "fig12.png", "Fig. 12: V_lat and V_slip against ε for the membrane laws.")

    # ---- FT vs BEM ---------------------------------------------------------------------------
    rep.section("Front tracking against boundary elements at matched (type, law, ε, λ, h)")
    rep.add("p", "FT: window mean where the released capsule passes the BEM's held height; BEM: "
                 "quasi-steady value at that height. The methods differ in more than the numerics: "
                 "FT has Re = 0.05, a top wall at y = L_y and periodic images in x and z.")
    rows = []
    for d in a["differences"]:
        rows.append([d["physics"], d["h"], d["bem_run"], d["ft_run"], d["D"]["bem"], d["D"]["ft"],
                     d["D"]["relative"], d["v_lat"]["bem"], d["v_lat"]["ft"], d["v_lat"]["relative"],
                     d["v_slip"]["bem"], d["v_slip"]["ft"], d["v_slip"]["relative"],
                     math.degrees(d["phi"]["ft_minus_bem"]), d["S22"]["relative"]])
    rep.add("table", ["physics", "h/a", "BEM run", "FT run", "D BEM", "D FT", "rel.", "V_lat BEM",
                      "V_lat FT", "rel.", "V_slip BEM", "V_slip FT", "rel.", "Δφ (deg)", "S₂₂ rel."], rows)

    # ---- Convergence ------------------------------------------------------------------------
    rep.section("Mesh and grid convergence")
    rows = []
    for r, p in rep.points(lambda r: r.get("figure") == "convergence" and kind(r) == "bem"):
        rows.append([r["params"]["resolution"], p["h"], p["D"], p["v_lat"], p["v_slip"],
                     p["v_stresslet"], "yes" if p["converged"] == 1 else "no"])
    rep.add("p", "Boundary elements, NH capsule ε = 0.1 held at h (quasi-steady):")
    rep.add("table", ["mesh", "h/a", "D", "V_lat", "V_slip", "V_lat (4.17)", "steady"], rows)
    rows = []
    for r in rep.runs:
        if r.get("figure") == "convergence" and kind(r) == "ft" and r["summary"]["samples"]:
            fin = r["summary"]["final"]
            rows.append([r["params"]["resolution"], r["summary"]["t_end"], fin["yc"], fin["D"],
                         fin["vy"], fin["v_slip"]])
    rep.add("p", "Front tracking, NH capsule ε = 0.3 released at h0 = 2, final sample:")
    rep.add("table", ["grid", "t'", "h/a", "D", "V_lat", "V_slip"], rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("analysis")
    ap.add_argument("suite")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    try:
        with open(a.analysis) as f:
            analysis = json.load(f)
        with open(a.suite) as f:
            suite = json.load(f)
    except (OSError, ValueError) as e:
        print(f"make_report: {e}", file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    rep = Report(analysis, suite, a.out)
    build(rep)
    rep.write()
    return 0


if __name__ == "__main__":
    sys.exit(main())
