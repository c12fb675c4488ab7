#!/usr/bin/env bash
# The paper's Figs. 2–4 case (NH ε = 0.6, released at h0 = 1.2, 96 × 96 × 48, 10242 nodes,
# t' = 50) with the Couette advection implicit and explicit (fronttrack.base_advection), then
# validation/ft/base_advection_table.py compares h(t'), D, V_lat, V_slip and the cost
# (validation/results/base_advection/). Runs already in OUTDIR are reused.
# Usage: validation/ft/base_advection_check.sh OUTDIR     env: BIN=path/to/ftcapsule, THREADS=2
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/base_advection}
bin=${BIN:-./build/fronttrack/ftcapsule}
mkdir -p "$out"
for m in implicit explicit; do
  [[ -f "$out/$m/diagnostics.h5" ]] && continue
  /usr/bin/time -f "%e %U %S" -o "$out/$m.time" "$bin" run validation/cases/fig02_04_nh_eps0.6_h1.2.toml \
    --out "$out/$m" --force --quiet --threads "${THREADS:-2}" \
    --set "fronttrack.base_advection=\"$m\"" --set run.snapshot_interval=10.0
done
# The time error at a held point (NH ε = 0.1, h = 2, Δ = a/6.4, 2562 nodes, steady to 1e-3): the
# explicit automatic step (0.0047 here), the implicit automatic one and fixed implicit steps.
case=validation/cases/fig05_07_08_09_nh_capsule_eps_sweep.toml
for v in explicit:0 implicit:0 implicit:0.003125 implicit:0.0078125; do
  m=${v%%:*} dt=${v#*:} d="$out/held_${m}_dt$dt"
  [[ -f "$d/diagnostics.h5" ]] && continue
  "$bin" run $case --out "$d" --force --quiet --threads 1 --set particle.capillary=0.1 \
    --set particle.mesh_level=4 --set "fronttrack.cells=[64, 64, 32]" --set run.mode=\"quasi-steady\" \
    --set "run.heights=[2.0]" --set run.tolerance=0.001 --set run.t_end=40 --set run.output_interval=0.1 \
    --set run.snapshot_interval=0 --set "fronttrack.base_advection=\"$m\"" --set fronttrack.dt=$dt
done
/usr/bin/python3 validation/ft/base_advection_table.py "$out" validation/results/base_advection
