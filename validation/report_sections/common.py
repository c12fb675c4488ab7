"""Colours, labels, number format and point selections shared by the report's sections."""
import math

COLOR = {"bem": "tab:blue", "ft": "tab:orange"}
LABEL = {"bem": "BEM", "ft": "FT"}
MARKERS = "osD^v<>pP*X"
# Marker by (solver, particle), line style by solver; colours by the swept parameter (pcolor).
MK = {("bem", "capsule"): "o", ("ft", "capsule"): "D", ("bem", "drop"): "s", ("ft", "drop"): "P"}
LS = {"bem": "-", "ft": "--"}


def pcolor(value, values):
    """The colour of one value of a swept parameter (ε, Ca, h, λ) among all its values."""
    vals = sorted(set(values))
    return f"C{vals.index(value) % 10}" if value in vals else "k"


def legend(ax, **kw):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


def fig_legend(fig, axes, ncol=4):
    """One legend for the figure, below its axes, from the labelled lines of axes (no repeats)."""
    seen, hs, ls = set(), [], []
    for ax in axes:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in seen:
                seen.add(l)
                hs.append(h)
                ls.append(l)
    if hs:
        fig.tight_layout()
        fig.legend(hs, ls, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=ncol)


def line_theory(ax, x, y, label, style="k--"):
    ax.plot(x, y, style, lw=1, label=label)


def kind(run):
    return "ft" if run["params"]["solver"].startswith("ftcapsule") else "bem"


def point_status(r, p):
    """'steady' (a held row that met the steadiness test, run ok), 'unsteady', 'failed' (a run
    that did not end ok) or 'release' (a window mean of a released run, Figs. 3-4)."""
    if r.get("status", "ok") != "ok":
        return "failed"
    if p["source"] != "quasi-steady":
        return "release"
    return "steady" if p["converged"] == 1 else "unsteady"


def draw(ax, rps, x, y, color, marker, label=None, line=True, ms=5, **kw):
    """Held points (run, point): steady ones filled and joined by a line, not steady open,
    from failed runs ×; one legend entry per call. x, y: functions of (run, point)."""
    groups = {"steady": [], "unsteady": [], "failed": [], "release": []}
    for r, p in rps:
        try:
            xv, yv = x(r, p), y(r, p)
        except ZeroDivisionError:  # a failed run's empty row (h = 0): nothing to draw
            continue
        if xv is None or yv is None or not (math.isfinite(xv) and math.isfinite(yv)):
            continue
        groups[point_status(r, p)].append((xv, yv))
    first = True
    ls = kw.pop("ls", "-")
    mfc = kw.pop("mfc", None)
    for st, pts in groups.items():
        if not pts:
            continue
        pts.sort()
        xs, ys = [q[0] for q in pts], [q[1] for q in pts]
        lab = label if first else None
        first = False
        if st in ("steady", "release"):
            ax.plot(xs, ys, marker=marker, color=color, ls=ls if line else "none", ms=ms,
                    label=lab, mfc=mfc, **kw)
        elif st == "unsteady":
            ax.plot(xs, ys, marker=marker, color=color, ls="none", mfc="none", ms=ms, label=lab, **kw)
        else:
            ax.plot(xs, ys, marker="x", color=color, ls="none", ms=ms + 1, label=lab, **kw)


def short_res(run):
    p = run["params"]
    nodes = 10 * 4 ** p["mesh_level"] + 2
    return f"{p['cells']}, {nodes} nodes" if kind(run) == "ft" else f"{nodes} nodes"


def fmt(v, digits=4):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "–"
    if isinstance(v, (int,)) and not isinstance(v, bool):
        return str(v)
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def at15(p):
    """A point at h/a = 1.5."""
    return abs(p["h"] - 1.5) < 0.02


def nh_by_height(rep):
    """NH capsule held points at λ = 1 as [((kind, h), [(run, point) sorted by ε])], sorted."""
    byh = {}
    for r, p in rep.points(rep.nh1):
        byh.setdefault((kind(r), round(p["h"], 3)), []).append((r, p))
    for lst in byh.values():
        lst.sort(key=lambda t: t[0]["params"]["capillary"])
    return sorted(byh.items())


def eps(r, p):
    return r["params"]["capillary"]


def field(name, scale=1.0):
    return lambda r, p: None if p.get(name) is None else p[name] * scale


def seed_note(ax, text, xy=(0.02, 0.97)):
    """The seed's stated number on a figure."""
    ax.text(*xy, text, transform=ax.transAxes, va="top", fontsize=8,
            bbox=dict(boxstyle="round", fc="#fff6d5", ec="#c9a227", lw=0.6))
