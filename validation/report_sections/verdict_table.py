"""The report's first section: the seed's claims with the BEM and FT values, the tolerance and
the verdicts (report_sections/verdicts.py, tolerances from validation/verdicts.toml)."""
import html
import os

from report_sections import cross_check
from report_sections import verdicts as V
from report_sections.common import fmt

CLAIMS_FILE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "verdicts.toml")
CSS = {V.HOLDS: "holds", V.FAILS: "fails", V.UNTESTABLE: "untestable"}


def _value(r):
    v = r["value"]
    return fmt(v, 3) if isinstance(v, (int, float)) else (v or "–")


def verdicts(rep):
    claims = V.load_claims(CLAIMS_FILE)
    # The cross-check's FT values at Δ → 0 (results/acceptance.json), for the claims that can use them.
    judged = V.judge(dict(rep.a, acceptance=cross_check.load()), claims)
    rep.section("Verdicts: the seed's claims, tested one by one", "verdicts")
    tally = {s: {} for s in V.SOLVERS}
    for _, _, res in judged:
        for s in V.SOLVERS:
            tally[s][res[s]["verdict"]] = tally[s].get(res[s]["verdict"], 0) + 1
    # "holds" / "does not hold" are the verdicts of one claim; a count takes the plural
    plural = {V.HOLDS: "hold", V.FAILS: "do not hold"}
    order = (V.HOLDS, V.FAILS, V.UNTESTABLE)
    summary = "; ".join(f"{'BEM' if s == 'bem' else 'FT'}: " + ", ".join(
        f"{tally[s][v]} {plural.get(v, v) if tally[s][v] != 1 else v}" for v in order if v in tally[s])
        for s in V.SOLVERS)
    rep.add("p", f"{len(judged)} claims of Singh, Li & Sarkar (2014). {summary}. BEM: boundary "
                 "elements (Stokes flow, one wall, unbounded in x and z). FT: front tracking "
                 "(Re = 0.05, the paper's box), its held points with the box's share removed "
                 "(v_lat_isolated, v_slip_isolated of /quasi_steady) where the analysis has "
                 "them; the FT values are at this suite's grid, not extrapolated (the extrapolated ones, "
                 "at the points that have a grid sequence, are in the cross-check below), except for (4.17), "
                 "which is judged on the cross-check's Δ → 0 values where they exist. Only held points "
                 "that met the steadiness test enter ('used'); points that did not, and points of "
                 "failed runs, are counted ('left out') and shown open or × in the figures. "
                 "Tolerances: validation/verdicts.toml, fixed before the runs, each with its reason.")
    own = [r for r in rep.a["runs"] if not r["id"].startswith("results_")]
    cur = sum(1 for r in own if str(r.get("current")) == "1")
    old = sum(1 for r in own if str(r.get("current")) == "0")
    miss = sum(1 for r in own if r.get("status") == "missing")
    if old or miss:
        rep.add("p", f"Of the suite's {len(own)} runs, {cur} are current (this suite definition "
                     f"and binary), {old} are older results of the same run id (made with the "
                     f"previous suite's settings, used as they are: the analysis reads each run's "
                     f"own case) and {miss} are missing; the run table in the appendix says which. "
                     "The workflow reruns what is not current.")
    head = ["claim", "paper", "BEM", "FT", "tolerance", "verdict BEM", "verdict FT",
            "used / left out (BEM; FT)", "figure"]
    md = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    rows = []
    for key, c, res in judged:
        b, f = res["bem"], res["ft"]
        paper = c.get("paper") or (f"{c['lo']:g}–{c['hi']:g}" if "lo" in c else fmt(c.get("claimed"), 3))
        counts = f"{b['used']}/{b['left_out']}; {f['used']}/{f['left_out']}"
        cells = [c["text"], paper, _value(b), _value(f), V.tolerance_text(c), b["verdict"], f["verdict"],
                 counts, f"[{c['figure']}]({c['figure']}.png)"]
        md.append("| " + " | ".join(x.replace("|", "\\|") for x in cells) + " |")
        notes = " ".join(x for x in (f"BEM: {b['note']}." if b["note"] else "",
                                     f"FT: {f['note']}." if f["note"] else "") if x)
        rows.append(
            "<tr>"
            f"<td><b>{html.escape(c['text'])}</b><br><small>{html.escape(notes)}</small></td>"
            f"<td class='num'>{html.escape(paper)}</td>"
            f"<td class='num'>{html.escape(_value(b))}</td><td class='num'>{html.escape(_value(f))}</td>"
            f"<td class='num' title='{html.escape(c['reason'], quote=True)}'>{html.escape(V.tolerance_text(c))}</td>"
            f"<td class='{CSS[b['verdict']]}'>{b['verdict']}</td>"
            f"<td class='{CSS[f['verdict']]}'>{f['verdict']}</td>"
            f"<td class='num'>{counts}</td>"
            f"<td><a href='#{c['figure']}'>{c['figure']}</a></td></tr>")
    table = ('<div class="scroll"><table class="verdicts"><tr>' + "".join(f"<th style='text-align:left'>{h}</th>" for h in head)
             + "</tr>" + "".join(rows) + "</table></div>")
    rep.add("html", "\n".join(md), table)
    rep.add("p", "Why each tolerance: appendix, Tolerances.")


def tolerances(rep):
    """The tolerances of verdicts.toml with their reasons (appendix)."""
    claims = V.load_claims(CLAIMS_FILE)
    rep.section("Tolerances of the verdicts (validation/verdicts.toml)", "tolerances")
    rep.add("table", ["claim", "tolerance", "reason"],
            [[c["text"], V.tolerance_text(c), c["reason"]] for c in claims.values()])
