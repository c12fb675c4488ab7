#!/usr/bin/env python3
"""Validation report from caps_analyze output: index.html, report.md and PNG figures.

usage: make_report.py ANALYSIS.json SUITE.json --out DIR

Every number shown comes from ANALYSIS.json (written by caps_analyze) or SUITE.json (written
by the workflow, validation/workflow/manifest.py), and Fig. 2's shapes from the snapshots of
the runs beside ANALYSIS.json (kept in fig02_shapes.json there once read); this script only
arranges and draws them, and judges the seed's claims against the tolerances of
validation/verdicts.toml (report_sections/verdicts.py). The sections are in report_sections/,
one function each, listed in SECTIONS: the verdicts first, then the figures, then the appendix.
"""
import argparse
import html
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from report_sections import (comparison, cross_check, migration, quasi_steady, runs,  # noqa: E402
                             shapes, verdict_table, viscosity_laws)
from report_sections.common import fmt, kind, point_status  # noqa: E402

DPI = 130
plt.rcParams.update({"font.size": 9, "legend.fontsize": 8, "axes.titlesize": 9,
                     "legend.framealpha": 0.85})


class Report:
    def __init__(self, a, suite, out, results=None):
        self.a, self.suite, self.out, self.results = a, suite, out, results
        # (title, anchor, appendix, [blocks]); block = ("p", text) | ("table", head, rows) |
        # ("img", file, caption) | ("html", markdown, html)
        self.sections = []
        self.runs = [r for r in a["runs"] if r.get("has_data")]
        self.appendix = False

    def section(self, title, anchor=None):
        self.sections.append((title, anchor, self.appendix, []))

    def add(self, *block):
        self.sections[-1][3].append(block)

    def save(self, fig, name, caption):
        if not fig.legends:  # fig_legend has laid the figure out already
            fig.tight_layout()
        fig.savefig(os.path.join(self.out, name), dpi=DPI, bbox_inches="tight")
        plt.close(fig)
        self.add("img", name, caption)

    # -- selections ------------------------------------------------------------------------
    def points(self, pred=lambda r: True, ptpred=lambda p: True, held=True):
        """(run, point) pairs; held: only the held (quasi-steady) rows of wall-bounded runs, the
        points of Figs. 5-12 (release crossings belong to Figs. 3-4, unbounded runs are D∞)."""
        for r in self.runs:
            if pred(r) and (not held or r["params"].get("wall", True)):
                for p in r["points"]:
                    if ptpred(p) and (not held or p["source"] == "quasi-steady"):
                        yield r, p

    def counts(self, pred=lambda r: True, ptpred=lambda p: True):
        """'n steady, m not steady, k failed' of the held points a figure draws."""
        c = {}
        for r, p in self.points(pred, ptpred):
            st = point_status(r, p)
            c[st] = c.get(st, 0) + 1
        return (f"{c.get('steady', 0)} steady points (filled); {c.get('unsteady', 0)} not steady "
                f"(open) and {c.get('failed', 0)} from failed runs (×), drawn but kept out of fits "
                f"and verdicts")

    @staticmethod
    def nh1(r, typ="capsule"):
        p = r["params"]
        return p["type"] == typ and (typ == "drop" or p["law"] == "neo-hookean") and p["lambda"] == 1

    def groups(self, pred, ptpred=lambda p: True, by=("capillary",)):
        """{(kind, key...): [(run, point) sorted by h]}"""
        g = {}
        for r, p in self.points(pred, ptpred):
            key = (kind(r),) + tuple(r["params"][b] for b in by)
            g.setdefault(key, []).append((r, p))
        for v in g.values():
            v.sort(key=lambda rp: rp[1]["h"])
        return dict(sorted(g.items()))

    # -- writing -----------------------------------------------------------------------------
    def write(self):
        md, body, toc = [], [], []
        title = f"Validation report: suite '{self.suite['suite']}'"
        md.append(f"# {title}\n")
        body.append(f"<h1>{html.escape(title)}</h1>")
        in_appendix = False
        for i, (name, anchor, appendix, blocks) in enumerate(self.sections):
            anchor = anchor or f"s{i}"
            if appendix and not in_appendix:
                in_appendix = True
                md.append("\n# Appendix\n")
                body.append('<h1 id="appendix">Appendix</h1>')
            toc.append(f'<a href="#{anchor}">{html.escape(name)}</a>')
            md.append(f"\n## {name}\n")
            body.append(f'<h2 id="{anchor}">{html.escape(name)}</h2>')
            for b in blocks:
                if b[0] == "p":
                    md.append(b[1] + "\n")
                    body.append(f"<p>{html.escape(b[1])}</p>")
                elif b[0] == "html":
                    md.append(b[1] + "\n")
                    body.append(b[2])
                elif b[0] == "img":
                    md.append(f"![{b[2]}]({b[1]})\n\n*{b[2]}*\n")
                    body.append(f'<figure id="{b[1].split(".")[0]}"><img src="{b[1]}" alt="{html.escape(b[2])}">'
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
                        md.append("| " + " | ".join(fmt(c).replace("|", "\\|") for c in row) + " |")
                    md.append("")
                    num = lambda c: isinstance(c, (int, float)) and not isinstance(c, bool)  # noqa: E731
                    body.append('<div class="scroll"><table><tr>' + "".join(f"<th>{html.escape(h)}</th>" for h in head)
                                + "</tr>" + "".join("<tr>" + "".join(
                                    f"<td class='{'num' if num(c) else 'txt'}'>{html.escape(fmt(c))}</td>"
                                    for c in row) + "</tr>" for row in rows) + "</table></div>")
        with open(os.path.join(self.out, "report.md"), "w") as f:
            f.write("\n".join(md) + "\n")
        style = ("body{font-family:sans-serif;max-width:1200px;margin:auto;padding:1em;line-height:1.35}"
                 "table{border-collapse:collapse;font-size:85%;margin:0.5em 0}"
                 "td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}"
                 "td.num{text-align:right}"
                 "th{background:#eee}img{max-width:100%}figcaption{font-size:90%;color:#444}"
                 ".scroll{overflow-x:auto;max-width:100%}"
                 "nav{font-size:85%;margin-bottom:1em}nav a{margin-right:0.8em}"
                 "table.verdicts td{text-align:left}table.verdicts td.num{text-align:right}"
                 ".holds{background:#d8f0d8}.fails{background:#f6d4d4}.untestable{background:#eee;color:#555}")
        nav = "<nav>" + " ".join(toc) + "</nav>"
        with open(os.path.join(self.out, "index.html"), "w") as f:
            f.write(f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}"
                    f"</title><style>{style}</style></head><body>\n" + body[0] + nav + "\n"
                    + "\n".join(body[1:]) + "\n</body></html>\n")


# The report's sections in order (report_sections/): verdicts, figures, appendix.
SECTIONS = [
    verdict_table.verdicts,          # the seed's claims, judged
    cross_check.extrapolated,        # FT at Δ → 0 against the BEM (committed acceptance)
    shapes.fig02,                    # shapes at the seed's times
    runs.transient,                  # Figs. 3 and 4
    quasi_steady.fig05,              # D, φ, tank treading against ε
    quasi_steady.fig06,              # capsule and drop at h/a = 1.5
    quasi_steady.fig07,              # scalings with a/h
    migration.stresslet,             # Fig. 8: (4.17)
    migration.finite_size,           # (4.17) over the capsule's extent
    migration.correlation,           # Fig. 9: (4.18), ε_cr
    viscosity_laws.viscosity_ratio,  # Figs. 10, 11: λ, β of (4.19)
    viscosity_laws.membrane_laws,    # Fig. 12
    "appendix",
    verdict_table.tolerances,        # why each tolerance
    migration.power_laws,            # fitted exponents
    migration.correlation_table,     # ε_cr fits
    migration.point_table,           # every held point with (4.17)
    comparison.ft_vs_bem,            # FT − BEM at matched physics and h
    comparison.convergence,          # mesh and grid studies
    runs.transient_table,            # release summaries
    runs.suite,                      # suite, runs
]


def build(rep):
    for section in SECTIONS:
        if section == "appendix":
            rep.appendix = True
        else:
            section(rep)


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
    rep = Report(analysis, suite, a.out, os.path.dirname(os.path.abspath(a.analysis)))
    build(rep)
    rep.write()
    return 0


if __name__ == "__main__":
    sys.exit(main())
