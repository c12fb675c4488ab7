#!/usr/bin/env bash
# Interface resolution (issue: cross-method agreement, item 3): front-tracking held points (NH,
# λ = 1, ε = 0.1, h = 2, 2562 nodes, box 10 × 10 × 5) on Δ = a/6.4, a/9.6, a/12.8 (and a/16 with
# FINEST=160) with the default kernel, then validation/ft/grid_sequence.py writes the observed
# orders and Richardson-extrapolated S22, v_lat, v_slip, D to
# validation/results/interface/grid_sequence.json, grid_sequence.md (and kernels.json). Runs already in OUTDIR are reused.
# Usage: validation/ft/grid_sequence.sh OUTDIR
#   env: FINEST=160, BIN=path/to/ftcapsule, CAL=calibration.txt, BEM="bem1.h5 bem2.h5",
#        EPS, HEIGHTS, TOL (another sequence, below),
#        PHASE=kernels (skip the grid runs), KERNELS="peskin4 roma3 bao6",
#        MERGE=1 (add the sequences of OUTDIR to the committed tables instead of replacing them:
#        grid_sequence.py --merge)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/ft_grid_sequence}
bin=${BIN:-./build/fronttrack/ftcapsule}
mkdir -p "$out"
case=validation/cases/fig05_07_08_09_nh_capsule_eps_sweep.toml
grids=(64 96 128)
[[ "${FINEST:-}" == 160 ]] && grids+=(160)
[[ "${PHASE:-all}" == kernels ]] && grids=()  # PHASE=kernels: only the kernel runs and the tables
# The explicit Couette advection: its short step keeps the time error (V_lat +1.3 % at the
# implicit automatic step, validation/results/base_advection/) far below the last grid change.
# EPS=0.3 HEIGHTS="1.5, 2.0, 3.0" TOL=0.001: another sequence, in OUTDIR/eps$EPS/n<N> (the
# acceptance runs' Δ = a/6.4 folder can serve as its n64); the default is ε = 0.1, h = 2 in OUTDIR.
seq=$out
[[ -n "${EPS:-}" ]] && seq=$out/eps$EPS
for n in "${grids[@]}"; do
  dir="$seq/n$n"
  [[ -f "$dir/diagnostics.h5" ]] && continue
  nice -n 10 "$bin" run $case --out "$dir" --set particle.capillary=${EPS:-0.1} \
    --set particle.mesh_level=4 --set "fronttrack.cells=[$n, $n, $((n / 2))]" \
    --set fronttrack.base_advection=\"explicit\" \
    --set run.mode=quasi-steady --set "run.heights=[${HEIGHTS:-2.0}]" --set run.tolerance=${TOL:-0.005} \
    --set run.t_end=40 --set run.output_interval=0.1 --set run.snapshot_interval=0 \
    --quiet --threads 1
done
# Kernels and the calibrated retraction at the paper grid (96 × 96 × 48), same held point.
# CAL: calibration.txt of validation/ft/retraction_calibration.sh ("KERNEL r ..." lines).
if [[ -n "${CAL:-}" ]]; then
  mkdir -p "$out/kernels"
  for k in ${KERNELS:-peskin4 roma3 bao6}; do
    for r in $(awk -v k="$k" '$1 == k {print $2; exit}' "$CAL") 0; do
      dir="$out/kernels/${k}_r$r"
      [[ -f "$dir/diagnostics.h5" ]] && continue
      [[ "$k" == peskin4 && "$r" == 0 && -f "$out/n96/diagnostics.h5" ]] && { cp -r "$out/n96" "$dir"; continue; }
      nice -n 10 "$bin" run $case --out "$dir" --set particle.capillary=0.1 \
        --set particle.mesh_level=4 --set "fronttrack.cells=[96, 96, 48]" \
        --set fronttrack.kernel=\"$k\" --set fronttrack.retraction=$r \
        --set run.mode=quasi-steady --set "run.heights=[2.0]" --set run.tolerance=0.005 \
        --set run.t_end=40 --set run.output_interval=0.1 --set run.snapshot_interval=0 \
        --quiet --threads 1
    done
  done
  # The default kernel's calibrated r with the velocity interpolated at the nodes instead.
  r=$(awk '$1 == "peskin4" {print $2; exit}' "$CAL")
  dir="$out/kernels/peskin4_r${r}_spread"
  [[ -f "$dir/diagnostics.h5" ]] || nice -n 10 "$bin" run $case --out "$dir" \
    --set particle.capillary=0.1 --set particle.mesh_level=4 --set "fronttrack.cells=[96, 96, 48]" \
    --set fronttrack.retraction=$r --set fronttrack.retraction_mode=\"spread\" \
    --set run.mode=quasi-steady --set "run.heights=[2.0]" --set run.tolerance=0.005 \
    --set run.t_end=40 --set run.output_interval=0.1 --set run.snapshot_interval=0 \
    --quiet --threads 1
fi
# BEM: the boundary-element held point(s) at the same h, ε (diagnostics.h5 files, /quasi_steady).
[[ -n "${CAL:-}" ]] && cp "$CAL" validation/results/interface/retraction_calibration.txt
/usr/bin/python3 validation/ft/grid_sequence.py ${MERGE:+--merge} "$out" validation/results/interface ${BEM:-}
