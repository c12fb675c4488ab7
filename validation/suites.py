"""Validation suites: which case file runs with which solver and overrides, per paper figure.

Each suite is a list of Run; the workflow validation/Snakefile makes one job of each. `smoke`
is tiny (CI), `standard` is the reduced-resolution reproduction whose results are committed,
`paper` uses the paper's resolution (hours; defined, not run routinely). The cost model at the
end gives each job its threads, memory and time limit.

`python3 validation/suites.py SUITE` lists the runs with their estimated cost.
"""
import json
import math
import os
import sys
import tomllib
from dataclasses import dataclass, field

import cost_model

CASES = "validation/cases"


@dataclass(frozen=True)
class Resolution:
    bem_level: int           # icosphere level of the boundary-element runs
    ft_level: int            # icosphere level of the front-tracking membrane
    ft_cells: str            # TOML array
    ft_domain: str           # TOML array
    bem_t: float             # quasi-steady: longest run at one height
    bem_period_t: float      # the ε sweep's held heights, timing one tank-treading turn after
                             # steadiness (run.turns = 1): ≥ t_steady + 1 period (≈ 20 at ε = 0.6)
    ft_t: float              # front-tracking release runs
    ft_held_t: float         # front-tracking held heights: longest run at one height
    ft_period_eps: tuple     # ε of the front-tracking held runs at h = 2 that time one turn
    ft_starts: tuple         # release heights h0 of the front-tracking sweeps
    transient_t: float       # the Figs. 2-4 release from h0 = 1.2
    eps: tuple               # capsule ε sweep (Figs. 5-9; must hold 0.6 for Fig. 4)
    ca: tuple                # drop Ca sweep (Figs. 6-8)
    heights: str             # quasi-steady heights, TOML array
    lambdas: tuple           # λ ≠ 1 values (Figs. 10-11); with λ = 1 at least 5 for β
    lambda_heights: str      # heights of the ε = 0.1 λ ≠ 1 runs (Fig. 10(c), (d))
    ft_lambda_runs: tuple    # (λ, h) of the front-tracking λ ≠ 1 held points (None: all pairs)
    ft_drop_heights: str     # heights of the front-tracking held drops
    beta_eps: tuple          # ε of the β(ε) points at h = 1.5 (Fig. 11(b))
    law_eps: tuple           # ε of the membrane-law comparison (Fig. 12)
    conv_bem_levels: tuple   # mesh convergence
    conv_ft_cells: tuple     # grid convergence (TOML arrays, on 10 × 10 × 5)
    t_min: float             # analysis: end of the release transient
    window: float            # analysis: averaging window at a crossing
    # (λ, h0, t_end, cells) of one front-tracking λ ≠ 1 release, or None: the smoke suite's run
    # that lasts long enough (≈ 12 s) for the Slurm test to requeue its job mid-run and resume it
    # from its checkpoint (tests/validation/slurm_smoke.sh)
    ft_lambda_release: tuple = None
    fit_args: str = ""       # analysis: caps_analyze's fit rules (default: steady held points,
                             # 4 heights spanning a factor 2, 5 λ)


RESOLUTION = {
    "smoke": Resolution(
        bem_level=2, ft_level=2, ft_cells="[32, 20, 16]", ft_domain="[8.0, 5.0, 4.0]",
        bem_t=3.0, bem_period_t=3.0, ft_t=6.0, ft_held_t=2.0, ft_period_eps=(0.6,),
        ft_starts=(1.25,), transient_t=6.0, eps=(0.1, 0.6), ca=(0.1,),
        heights="[1.5, 2.0, 3.0]", lambdas=(2.0, 4.0), lambda_heights="[1.5, 2.0, 3.0]",
        ft_drop_heights="[1.5, 3.0]",
        ft_lambda_runs=((4.0, 1.5),), ft_lambda_release=(4.0, 1.25, 30.0, "[48, 30, 24]"),
        beta_eps=(), law_eps=(0.3,),
        conv_bem_levels=(1, 2), conv_ft_cells=("[16, 16, 8]", "[24, 24, 12]"),
        t_min=2.0, window=1.0,
        # Too short to be steady: the smoke suite checks the plumbing of the fits on every point.
        fit_args="--fit-points all --fit-min-heights 3 --fit-min-lambdas 3"),
    "standard": Resolution(
        bem_level=3, ft_level=3, ft_cells="[64, 64, 32]", ft_domain="[10.0, 10.0, 5.0]",
        bem_t=12.0, bem_period_t=35.0, ft_t=25.0, ft_held_t=12.0, ft_period_eps=(0.05, 0.1, 0.3, 0.6),
        ft_starts=(1.25, 2.25), transient_t=50.0, eps=(0.05, 0.1, 0.2, 0.3, 0.45, 0.6),
        ca=(0.05, 0.1, 0.2, 0.3), heights="[1.5, 2.0, 2.5, 3.0]", lambdas=(0.5, 2.0, 3.0, 5.0),
        lambda_heights="[1.5, 2.0, 3.0]", ft_drop_heights="[1.5, 3.0]",
        ft_lambda_runs=(),  # a λ ≠ 1 step costs ≈ 25 λ = 1 steps: 16 core-minutes a point
        beta_eps=(0.3, 0.6), law_eps=(0.1, 0.3, 0.6),
        conv_bem_levels=(2, 3), conv_ft_cells=("[32, 32, 16]", "[48, 48, 24]", "[64, 64, 32]"),
        t_min=4.0, window=2.5),
    "paper": Resolution(
        bem_level=4, ft_level=5, ft_cells="[96, 96, 48]", ft_domain="[10.0, 10.0, 5.0]",
        bem_t=20.0, bem_period_t=40.0, ft_t=50.0, ft_held_t=20.0,
        ft_period_eps=(0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.8), ft_starts=(1.25, 2.25), transient_t=50.0,
        eps=(0.05, 0.1, 0.15, 0.2, 0.3, 0.45, 0.6, 0.8), ca=(0.05, 0.1, 0.2, 0.3, 0.4),
        heights="[1.5, 1.75, 2.0, 2.5, 3.0, 3.5]", lambdas=(0.5, 2.0, 3.0, 5.0, 10.0),
        lambda_heights="[1.5, 1.75, 2.0, 2.5, 3.0, 3.5]",
        ft_drop_heights="[1.5, 1.75, 2.0, 2.5, 3.0, 3.5]", ft_lambda_runs=None,
        beta_eps=(0.05, 0.2, 0.3, 0.45, 0.6), law_eps=(0.05, 0.1, 0.2, 0.3, 0.45, 0.6),
        conv_bem_levels=(3, 4, 5), conv_ft_cells=("[48, 48, 24]", "[64, 64, 32]", "[96, 96, 48]"),
        t_min=5.0, window=2.5),
}


@dataclass
class Run:
    id: str
    figure: str
    case: str
    solver: str                      # "bemcapsule" | "ftcapsule"
    sets: dict = field(default_factory=dict)

    def overrides(self):
        return [f"{k}={v}" for k, v in sorted(self.sets.items())]


@dataclass
class Committed:
    """A committed result of an earlier run (validation/README.md gives its command and wall
    time), analysed with every suite beside the suite's own runs."""
    id: str
    figure: str
    file: str
    wall_s: float
    note: str


# The paper-resolution front-tracking releases of Figs. 2-4 (96 × 96 × 48, 10242 nodes).
COMMITTED = [
    Committed("results_fig03_ft_h1.2_paper", "fig03_04", "validation/results/fig02_04_ft_h1.2.h5",
              323.0, "ftcapsule run validation/cases/fig02_04_nh_eps0.6_h1.2.toml --threads 1 (5.4 min, implicit base-flow advection, shared machine)"),
    Committed("results_fig04_ft_h1.5_paper", "fig03_04", "validation/results/fig04_ft_h1.5.h5",
              138.0, "same with --set particle.h0=1.5 --set run.t_end=15 (2.3 min)"),
    Committed("results_fig04_ft_h2.0_paper", "fig03_04", "validation/results/fig04_ft_h2.0.h5",
              138.0, "same with --set particle.h0=2.0 --set run.t_end=15 (2.3 min)"),
]


def _num(x):
    return f"{x:g}"


def runs(suite):
    """All runs of a suite, in execution order (the longest first is left to the runner)."""
    if suite not in RESOLUTION:
        raise KeyError(suite)
    r = RESOLUTION[suite]
    bem = {"particle.mesh_level": r.bem_level, "run.t_end": _num(r.bem_t),
           "run.heights": r.heights}
    # Front-tracking releases (run.mode = "transient", Figs. 3-4 only: the analysis reads them
    # where they pass the held heights) and held heights (run.mode = "quasi-steady", the same
    # hold and steadiness test as the BEM's, everywhere else).
    ft = {"particle.mesh_level": r.ft_level, "fronttrack.cells": r.ft_cells,
          "fronttrack.domain": r.ft_domain, "run.t_end": _num(r.ft_t), "run.mode": "transient"}
    ft_held = {**ft, "run.mode": "quasi-steady", "run.t_end": _num(r.ft_held_t),
               "run.heights": r.heights}
    out = []

    # Figs. 2-4: NH capsule, ε = 0.6, released at h0 = 1.2 (and 1.5, 2.0 for Fig. 4). Snapshots
    # every t' for Fig. 2's shapes (not committed: the report keeps their cross-sections).
    case = f"{CASES}/fig02_04_nh_eps0.6_h1.2.toml"
    out.append(Run("fig03_ft_h1.2", "fig03_04", case, "ftcapsule",
                   {**ft, "run.t_end": _num(r.transient_t), "run.snapshot_interval": 1}))
    for h0 in (1.5, 2.0):
        out.append(Run(f"fig04_ft_h{h0}", "fig03_04", case, "ftcapsule",
                       {**ft, "particle.h0": h0, "run.t_end": _num(r.transient_t / 2),
                        "run.snapshot_interval": 0}))
    for wall in ("true", "false"):
        out.append(Run(f"fig03_bem_{'wall' if wall == 'true' else 'free'}", "fig03_04", case,
                       "bemcapsule", {"particle.mesh_level": r.bem_level, "flow.wall": wall,
                                      "run.t_end": _num(r.transient_t),
                                      "run.snapshot_interval": 1 if wall == "true" else 0}))
    # (Fig. 4's held BEM points at ε = 0.6 come from the ε sweep below.)

    # Figs. 5, 7, 8, 9: NH capsule ε sweep at λ = 1. The BEM heights run on after steadiness
    # for one tank-treading turn (Fig. 5(b)); the unbounded run of the same physics gives D∞
    # of D − D∞ ∝ (a/h)³ (Fig. 7(a)) and the unbounded period.
    case = f"{CASES}/fig05_07_08_09_nh_capsule_eps_sweep.toml"
    period = {"run.turns": 1, "run.t_end": _num(r.bem_period_t)}
    for e in r.eps:
        out.append(Run(f"fig05_bem_eps{_num(e)}", "fig05_07_08_09", case, "bemcapsule",
                       {**bem, **period, "particle.capillary": e}))
        out.append(Run(f"fig05_bem_free_eps{_num(e)}", "fig05_07_08_09", case, "bemcapsule",
                       {**bem, **period, "particle.capillary": e, "flow.wall": "false",
                        "run.heights": "[10.0]"}))
        out.append(Run(f"fig05_ft_eps{_num(e)}", "fig05_07_08_09", case, "ftcapsule",
                       {**ft_held, "particle.capillary": e}))
    for e in r.ft_period_eps:
        out.append(Run(f"fig05_ft_period_eps{_num(e)}", "fig05_07_08_09", case, "ftcapsule",
                       {**ft_held, **period, "particle.capillary": e, "run.heights": "[2.0]"}))

    # Figs. 6, 7(c) inset, 8(c): drop Ca sweep at λ = 1.
    case = f"{CASES}/fig06_07_08_drop_ca_sweep.toml"
    for c in r.ca:
        out.append(Run(f"fig06_bem_drop_ca{_num(c)}", "fig06_07_08", case, "bemcapsule",
                       {**bem, "particle.capillary": c}))
        out.append(Run(f"fig06_ft_drop_ca{_num(c)}", "fig06_07_08", case, "ftcapsule",
                       {**ft_held, "particle.capillary": c, "run.heights": r.ft_drop_heights}))

    # Figs. 10, 11: viscosity ratio. ε = 0.1 at the λ heights (Fig. 10(c), (d)); ε = 0.3 and the
    # β(ε) points at h = 1.5 (Figs. 10(a), 11); a drop at Ca = 0.2, h = 1.5 (Fig. 10(b)).
    case = f"{CASES}/fig10_11_viscosity_ratio.toml"
    for lam in r.lambdas:
        L = _num(lam)
        out.append(Run(f"fig10_bem_eps0.1_lam{L}", "fig10_11", case, "bemcapsule",
                       {**bem, "run.heights": r.lambda_heights, "particle.capillary": 0.1,
                        "particle.viscosity_ratio": lam}))
        for h in _parse_array(r.lambda_heights):
            if r.ft_lambda_runs is not None and (lam, h) not in r.ft_lambda_runs:
                continue
            out.append(Run(f"fig10_ft_eps0.1_lam{L}_h{_num(h)}", "fig10_11", case, "ftcapsule",
                           {**ft_held, "particle.capillary": 0.1, "particle.viscosity_ratio": lam,
                            "run.heights": f"[{h}]"}))
        if r.ft_lambda_release and r.ft_lambda_release[0] == lam:
            _, h0, t, cells = r.ft_lambda_release
            out.append(Run(f"fig10_ft_eps0.1_lam{L}_h{_num(h0)}", "fig10_11", case, "ftcapsule",
                           {**ft, "particle.capillary": 0.1, "particle.viscosity_ratio": lam,
                            "particle.h0": h0, "run.t_end": _num(t), "fronttrack.cells": cells}))
        for e in sorted(set((0.3,) + tuple(r.beta_eps)) - {0.1}):
            out.append(Run(f"fig10_bem_eps{_num(e)}_lam{L}_h1.5", "fig10_11", case, "bemcapsule",
                           {**bem, "run.heights": "[1.5]", "particle.capillary": e,
                            "particle.viscosity_ratio": lam}))
        out.append(Run(f"fig10_bem_drop_ca0.2_lam{L}", "fig10_11", case, "bemcapsule",
                       {**bem, "run.heights": "[1.5]", "particle.type": "drop",
                        "particle.capillary": 0.2, "particle.viscosity_ratio": lam}))
    # λ = 1 partners at h = 1.5 that the ε sweep does not already hold.
    for e in sorted(set((0.3,) + tuple(r.beta_eps)) - set(r.eps)):
        out.append(Run(f"fig10_bem_eps{_num(e)}_lam1_h1.5", "fig10_11", case, "bemcapsule",
                       {**bem, "run.heights": "[1.5]", "particle.capillary": e,
                        "particle.viscosity_ratio": 1.0}))
    if 0.2 not in r.ca:
        out.append(Run("fig10_bem_drop_ca0.2_lam1", "fig10_11", case, "bemcapsule",
                       {**bem, "run.heights": "[1.5]", "particle.type": "drop",
                        "particle.capillary": 0.2, "particle.viscosity_ratio": 1.0}))

    # Fig. 12: membrane laws at h = 1.5 (NH comes from the ε sweep).
    case = f"{CASES}/fig12_membrane_laws.toml"
    laws = {"sk_c1": {"particle.law": "skalak", "particle.C": 1.0},
            "sk_c10": {"particle.law": "skalak", "particle.C": 10.0},
            "es_a3": {"particle.law": "evans-skalak", "particle.A": 3.0}}
    for name, law in laws.items():
        for e in r.law_eps:
            # The BEM's adaptive step takes the stiff Skalak C = 10 membrane in its stride.
            out.append(Run(f"fig12_bem_{name}_eps{_num(e)}", "fig12", case, "bemcapsule",
                           {**bem, **law, "run.heights": "[1.5]",
                            "particle.capillary": e}))
            out.append(Run(f"fig12_ft_{name}_eps{_num(e)}", "fig12", case, "ftcapsule",
                           {**ft_held, **law, "run.heights": "[1.5]", "particle.capillary": e}))

    # Mesh and grid convergence.
    case = f"{CASES}/convergence_nh_eps0.1.toml"
    for lv in r.conv_bem_levels:
        out.append(Run(f"conv_bem_level{lv}", "convergence", case, "bemcapsule",
                       {"particle.mesh_level": lv, "run.t_end": _num(max(r.bem_t, 4.0))}))
    for cells in r.conv_ft_cells:
        n = cells.strip("[]").split(",")[0].strip()
        out.append(Run(f"conv_ft_grid{n}", "convergence", case, "ftcapsule",
                       {"particle.capillary": 0.3, "particle.mesh_level": r.ft_level,
                        "fronttrack.cells": cells, "run.t_end": 4, "run.mode": "transient"}))
    return out


# Single-thread cost per unit time t' (seconds), measured on the project's 2-core machine with
# other jobs running (the committed `standard` suite of 12 Dec, 2 jobs: run.json wall times):
# boundary elements per held height (or per transient run) by mesh level, at ε ≥ BEM_EPS_STEP
# (level 3: 36 s for the 4 heights of fig05_bem_eps0.6 ... 0.3, ≈ 1.1 s per t'; level 4 from
# validation/README.md; level 5 extrapolated). Below BEM_EPS_STEP the automatic step
# (∝ ε ℓ_min, capped at 0.02/γ̇) shrinks with ε: fig05_bem_eps0.05 took 2.4 s per t'. Front
# tracking on the 48 × 48 × 24 grid, scaled as cells^(4/3) (cells times steps): the 64 × 64 × 32
# releases took 40-55 s for 25 t'. λ ≠ 1: fig10_bem_eps0.3_lam2_h1.5 7.6 s per t' (× 7);
# fig10_ft_eps0.1_lam5_h1.25 1036 s for 25 t' (× 25).
BEM_COST = {0: 0.005, 1: 0.02, 2: 0.13, 3: 1.1, 4: 44.0, 5: 1200.0}
BEM_EPS_STEP = 0.11
BEM_VISCOUS_FACTOR = 7.0   # λ ≠ 1: GMRES on the second-kind equation
FT_COST_48 = 1.0
FT_VISCOUS_FACTOR = 25.0   # λ ≠ 1: ≈ 20 conjugate-gradient iterations, three FFT solves each


# Peak resident memory of ftcapsule per grid cell, measured on 96 × 96 × 48 (136 MB at λ = 1,
# 271 MB at λ = 5, one thread) and 64 × 64 × 32 (51 MB, 92 MB); bemcapsule stays near 20 MB up
# to 2562 nodes (the Krylov basis and the node arrays are O(nodes)).
FT_BYTES_PER_CELL = 300
FT_VISCOUS_BYTES_PER_CELL = 600
BEM_MB = 20
BEM_BYTES_PER_NODE = 2000
JOB_OVERHEAD_MB = 400    # the job's own Python processes (the workflow engine, run_case.py)
LONG_RUN_S = 300         # single-thread seconds above which a run gets more than one thread


def case_values(root, case):
    """The case file's entries as flat 'table.key' -> text (for the cost estimate)."""
    with open(os.path.join(root, case), "rb") as f:
        data = tomllib.load(f)
    out = {}
    for table, entries in data.items():
        for k, v in entries.items():
            out[f"{table}.{k}"] = (json.dumps(v) if isinstance(v, list) else str(v))
    return out


def _parse_array(text):
    return [float(v) for v in text.strip("[]").split(",")]


def estimate_seconds(run, case_values):
    """Estimated single-thread seconds of a run; case_values: the case file's defaults that a
    run's overrides do not replace (mode, heights, t_end, mesh level, cells, λ)."""
    v = {**case_values, **{k: str(x) for k, x in run.sets.items()}}
    calibrated = cost_model.estimate(run.solver, v)
    if calibrated is not None:
        return calibrated
    t_end = float(v.get("run.t_end", 50))
    level = int(v.get("particle.mesh_level", 5))
    lam = float(v.get("particle.viscosity_ratio", 1))
    held = v.get("run.mode") == "quasi-steady"
    n = len(_parse_array(v.get("run.heights", "[1.5]"))) if held else 1
    if run.solver == "bemcapsule":
        eps = float(v.get("particle.capillary", 0.3))
        step = max(1.0, BEM_EPS_STEP / eps) if "bem.dt" not in v else 1.0
        return (n * t_end * BEM_COST[level] * step
                * (BEM_VISCOUS_FACTOR if lam != 1 else 1))
    cells = _parse_array(v.get("fronttrack.cells", "[96, 96, 48]"))
    ncell = cells[0] * cells[1] * cells[2]
    return (n * t_end * FT_COST_48 * (ncell / (48 * 48 * 24)) ** (4 / 3)
            * (FT_VISCOUS_FACTOR if lam != 1 else 1))


def estimate_mb(run, case_values):
    """Estimated peak memory of the solver in MB."""
    v = {**case_values, **{k: str(x) for k, x in run.sets.items()}}
    lam = float(v.get("particle.viscosity_ratio", 1))
    if run.solver == "bemcapsule":
        nodes = 10 * 4 ** int(v.get("particle.mesh_level", 5)) + 2
        return BEM_MB + nodes * BEM_BYTES_PER_NODE / 1e6
    cells = _parse_array(v.get("fronttrack.cells", "[96, 96, 48]"))
    per_cell = FT_VISCOUS_BYTES_PER_CELL if lam != 1 else FT_BYTES_PER_CELL
    return 20 + cells[0] * cells[1] * cells[2] * per_cell / 1e6


def job_resources(run, case_values, max_threads=1, attempt=1):
    """Threads, memory (MB) and time limit (minutes) of a run's job: one thread unless the run
    is long; twice the estimated memory plus the job's own processes; three times the estimated
    time at the thread count (an upper estimate already) plus 5 minutes, longer on each retry."""
    seconds = estimate_seconds(run, case_values)
    threads = 1 if seconds < LONG_RUN_S else max(1, max_threads)
    mem_mb = math.ceil(JOB_OVERHEAD_MB + 2 * estimate_mb(run, case_values))
    runtime = math.ceil(attempt * (3 * seconds / threads / 60 + 5))
    return threads, mem_mb, runtime


def _list(suite, root):
    total, guessed = 0.0, 0
    print(f"{'run':<36} {'solver':<11} {'est. s':>8} {'threads':>7} {'MB':>6} {'min':>5}  overrides")
    for r in runs(suite):
        cv = case_values(root, r.case)
        s = estimate_seconds(r, cv)
        threads, mem, minutes = job_resources(r, cv)
        total += s
        v = {**cv, **{k: str(x) for k, x in r.sets.items()}}
        basis = "" if cost_model.estimate(r.solver, v) is not None else "  [guessed]"
        guessed += bool(basis)
        print(f"{r.id:<36} {r.solver:<11} {s:8.0f} {threads:7d} {mem:6d} {minutes:5d}  "
              f"{' '.join(r.overrides())}{basis}")
    print(f"{len(runs(suite))} runs, estimated {total / 60:.1f} core-minutes; "
          f"{guessed} from the guessed model (classes never measured: "
          f"python3 validation/cost_model.py calibrate ... --measure {suite})")


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in RESOLUTION:
        sys.exit(f"usage: suites.py {{{','.join(sorted(RESOLUTION))}}}")
    _list(sys.argv[1], os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
