#!/usr/bin/env bash
# The held points behind the acceptance table (issue: cross-method agreement, item 6): NH,
# λ = 1, ε = 0.1, 0.3, 0.6, h/a = 1.5, 2, 3. Front tracking in the paper's box (10 × 10 × 5) at
# Re = 0.05 and 0.005 (the inertial split); the BEM (Stokes flow) at the mesh levels asked for.
# Runs one after another and skips a folder that already holds diagnostics.h5.
# Usage: validation/ft/acceptance_runs.sh OUTDIR [FT_CELLS] [BEM_LEVELS] [EPS] [RES]
#   defaults "64, 64, 32", "3" (642 nodes; "3 4" adds 2562), "0.1 0.3 0.6", "0.05 0.005";
#   RES = none: BEM only.
# Then: validation/ft/acceptance.py OUTDIR
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/acceptance}
cells=${2:-64, 64, 32}
levels=${3:-3}
eps_list=${4:-0.1 0.3 0.6}
re_list=${5:-0.05 0.005}
[ "$re_list" = none ] && re_list=""
case=validation/cases/fig05_07_08_09_nh_capsule_eps_sweep.toml
held=(--set run.mode=quasi-steady --set "run.heights=[1.5, 2.0, 3.0]" --set run.tolerance=0.001
      --set run.output_interval=0.1 --set run.snapshot_interval=0 --quiet --threads 1)
mkdir -p "$out"
for eps in $eps_list; do
  for level in $levels; do
    d="$out/bem_eps${eps}_level$level"
    [ -f "$d/diagnostics.h5" ] || /usr/bin/time -f "$d: %U s user" ./build/bem/bemcapsule run $case \
      --out "$d" --set particle.capillary=$eps --set particle.mesh_level=$level --set run.t_end=30 "${held[@]}"
  done
  for re in $re_list; do
    d="$out/ft_eps${eps}_Re${re}_n${cells//[, ]/}"
    [ -f "$d/diagnostics.h5" ] || /usr/bin/time -f "$d: %U s user" ./build/fronttrack/ftcapsule run $case \
      --out "$d" --set particle.capillary=$eps --set particle.mesh_level=4 --set flow.reynolds=$re \
      --set "fronttrack.domain=[10.0, 10.0, 5.0]" --set "fronttrack.cells=[$cells]" --set run.t_end=40 "${held[@]}"
  done
done
