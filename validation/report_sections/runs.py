"""The suite and its runs; the transient releases of Figs. 3 and 4."""
import math

import matplotlib.pyplot as plt

from report_sections.common import LABEL, draw, fig_legend, fmt, kind, legend, line_theory, seed_note, short_res


def suite(rep):
    """The suite's counts and wall time, and one row per run."""
    a, s = rep.a, rep.suite
    rep.section("Suite and runs", "suite")
    full = s.get("full_wall_s")
    rep.add("p", f"Suite '{s['suite']}': {sum(s['counts'].values())} runs "
                 f"({', '.join(f'{v} {k}' for k, v in sorted(s['counts'].items()))}), "
                 + (f"submitted to a cluster, at most {s['jobs']} jobs at a time, long runs with up to "
                    f"{s['threads_per_run']} OpenMP thread(s). " if s.get("executor") == "cluster" else
                    f"{s['jobs']} at a time with {s['threads_per_run']} OpenMP thread(s) each on a "
                    f"{s['host_cores']}-core machine. ")
                 + "Wall time of the whole suite: "
                 + (f"{fmt(full / 60, 3)} min in one invocation" if full else
                    "not measured in one invocation (runs were skipped, resumed or run in stages)"
                    + (f"; the runs executed during {fmt(s['busy_wall_s'] / 60, 3)} min of wall time "
                       f"(the union of their own intervals, overlaps once) and used "
                       f"{fmt(s['sum_run_cpu_s'] / 60, 3)} CPU-min" if s.get("busy_wall_s") else ""))
                 + f" (estimated beforehand: {fmt(s['estimated_s'] / 60, 3)} min); the runs' "
                 f"own wall times sum to {fmt(s['sum_run_wall_s'] / 60, 3)} min. "
                 f"Finished {s['finished']}. "
                 f"Analysis by caps_analyze {a['version']}: quasi-steady points of released runs "
                 f"are means over ±{a['options']['window'] / 2:g} t' around the crossing of each "
                 f"height after t' = {a['options']['t_min']:g}.")
    rows = []
    for r in a["runs"]:
        p = r.get("params", {})
        cur = {"1": "yes", "0": "no (older result)"}.get(str(r.get("current", "")), "")
        rows.append([r["id"], r.get("figure", ""), r.get("solver") or p.get("solver", ""), r.get("status", ""),
                     p.get("resolution", ""), float(r.get("wall_s") or 0), r.get("finished", ""), cur,
                     len(r.get("points", [])), r.get("message", "") or r.get("error", "")])
    rep.add("table", ["run", "figure", "solver", "status", "resolution", "wall s", "finished (UTC)",
                      "current", "points", "message"], rows)


def _fig03(rep, tr):
    fig, ax = plt.subplots(2, 2, figsize=(11, 7.5))
    ax = ax.ravel()
    for i, r in enumerate(tr):
        sr = r["series"]
        c = f"C{i % 10}"
        lab = f"{LABEL[kind(r)]} {r['id']}"
        ax[0].plot(sr["t"], sr["D"], color=c, label=lab)
        ax[1].plot(sr["t"], [math.degrees(v) for v in sr["phi"]], color=c)
        if r["params"].get("wall", True):
            ax[2].plot(sr["t"], sr["vy"], color=c)
            ax[2].plot(sr["t"], sr["v_slip"], ":", color=c)
            ax[3].plot(sr["t"], sr["yc"], color=c)
    ax[0].set(xlabel="t′", ylabel="D", title="(a) deformation")
    ax[1].set(xlabel="t′", ylabel="φ (deg)", title="(a) inclination")
    ax[2].set(xlabel="t′", ylabel="V/γ̇a", title="(b) V_lat (solid), V_slip (dotted)")
    ax[3].set(xlabel="t′", ylabel="y_c/a", title="(b, inset) y_c")
    ax[3].plot([50], [3.0], "k*", ms=10)
    seed_note(ax[3], "seed: h/a ≈ 3.0 at t′ = 50 (★)", (0.35, 0.12))
    seed_note(ax[2], "seed: V_slip ≈ 2 V_lat", (0.45, 0.95))
    legend(ax[0], loc="lower right")
    rep.save(fig, "fig03.png", "Fig. 3: D, φ, V_lat, V_slip and y_c against time for the releases "
                               "from h0/a = 1.2 ('free': unbounded shear; '_paper': the committed "
                               "96 × 96 × 48 front tracking).")


def _fig04(rep, tr):
    th = rep.a["theory"]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for r in tr:
        sr = r["series"]
        if r["params"]["h0"] and r["params"].get("type") == "capsule" and r["params"].get("wall", True):
            lab = f"{LABEL[kind(r)]} release h0 = {r['params']['h0']:g} ({short_res(r)})"
            ax[0].plot(sr["yc"], sr["vy"], lw=1, label=lab)
            ax[1].plot(sr["yc"], sr["D"], lw=1)
    for k, mk in (("bem", "s"), ("ft", "D")):
        rps = list(rep.points(lambda r: rep.nh1(r) and r["params"]["capillary"] == 0.6 and kind(r) == k))
        col = "k" if k == "bem" else "tab:red"
        draw(ax[0], rps, lambda r, p: p["h"], lambda r, p: p["v_lat"], col, mk, f"{LABEL[k]} held", line=False, ms=6)
        draw(ax[1], rps, lambda r, p: p["h"], lambda r, p: p["D"], col, mk, line=False, ms=6)
    for c in th["vs_h"]:
        if c["type"] == "capsule" and c["capillary"] == 0.6 and c["lambda"] == 1:
            line_theory(ax[0], th["h"], c["v_correlation_0.15"], "(4.18), ε_cr = 0.15, intercept 0")
            break
    ax[0].set(xlabel="h/a", ylabel="V_lat/γ̇a", title="Fig. 4: V_lat(h) of releases and held points")
    ax[1].set(xlabel="h/a", ylabel="D", title="Fig. 4 inset: D(h)")
    seed_note(ax[0], "seed: after the transient all starts\nfollow one curve", (0.45, 0.97))
    fig_legend(fig, ax, ncol=3)
    rep.save(fig, "fig04.png", "Fig. 4: migration velocity and deformation against height for "
                               "several starts, with the held points (filled: steady; open: not "
                               "steady).")


def _releases(rep):
    tr = [r for r in rep.runs if r.get("figure") == "fig03_04" and r["series"].get("t")
          and r["summary"]["samples"] > 1]
    # A committed reference release (results_*) is drawn only where the suite has no release of
    # its own with the same solver, start and resolution (in the paper suite it is the same run).
    own = {(kind(r), r["params"].get("h0"), short_res(r)) for r in tr if not r["id"].startswith("results_")}
    return [r for r in tr if not (r["id"].startswith("results_")
                                  and (kind(r), r["params"].get("h0"), short_res(r)) in own)]


def transient(rep):
    """Figs. 3 and 4: the histories of the releases and V_lat(h), D(h)."""
    rep.section("Fig. 3: release at h0 = 1.2a (NH, ε = 0.6, λ = 1)", "fig03")
    tr = _releases(rep)
    if not tr:
        rep.add("p", "No transient runs in this suite.")
        return
    _fig03(rep, [r for r in tr if abs(r["params"]["h0"] - 1.2) < 1e-9])
    rep.section("Fig. 4: starts at h0/a = 1.2, 1.5, 2.0 and the held points", "fig04")
    _fig04(rep, tr)


def transient_table(rep):
    """The summaries of the releases."""
    tr = _releases(rep)
    rep.section("Releases: summaries", "releases")
    rows = [[r["id"], r["summary"].get("t_end"), r["summary"].get("h_end"),
             r["summary"].get("v_lat_peak"), r["summary"].get("t_peak"),
             r["summary"].get("h_peak"), r["summary"].get("slip_over_lateral_after_t10"),
             r["summary"].get("volume_drift")] for r in tr]
    rep.add("table", ["run", "t_end", "h at t_end", "peak V_lat", "t' of peak", "h of peak",
                      "mean V_slip/V_lat (t' ≥ 10)", "volume drift"], rows)
