"""The two methods against each other, and each against its own resolution."""
import math

from report_sections.common import kind


def ft_vs_bem(rep):
    """Front tracking − boundary elements at matched physics and h (caps_analyze's differences)."""
    rep.section("Front tracking against boundary elements at matched (type, law, ε, λ, h)", "ftbem")
    rep.add("p", "FT: held point (or, for the Figs. 3-4 releases, the window mean where the capsule "
                 "passes the BEM's held height); BEM: held point at that height. The methods differ "
                 "in more than the numerics: FT has Re = 0.05, a top wall at y = L_y and periodic "
                 "images in x and z (the raw FT values here; the verdicts use the box-corrected ones).")
    rows = []
    for d in rep.a["differences"]:
        rows.append([d["physics"], d["h"], d["bem_run"], d["ft_run"], d["D"]["bem"], d["D"]["ft"],
                     d["D"]["relative"], d["v_lat"]["bem"], d["v_lat"]["ft"], d["v_lat"]["relative"],
                     d["v_slip"]["bem"], d["v_slip"]["ft"], d["v_slip"]["relative"],
                     math.degrees(d["phi"]["ft_minus_bem"]), d["S22"]["relative"]])
    rep.add("table", ["physics", "h/a", "BEM run", "FT run", "D BEM", "D FT", "rel.", "V_lat BEM",
                      "V_lat FT", "rel.", "V_slip BEM", "V_slip FT", "rel.", "Δφ (deg)", "S₂₂ rel."], rows)


def convergence(rep):
    """The BEM mesh study (held points) and the FT grid study (final samples)."""
    rep.section("Mesh and grid convergence", "convergence")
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
