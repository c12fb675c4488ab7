#!/usr/bin/env bash
# Box correction against larger boxes (issue: cross-method agreement, item 2). The same held
# point (NH, λ = 1, ε = 0.3 by default, 2562 nodes, Re = 0.05) at the same Δ = a/6.4 in boxes
# [L_x, L_y, L_z] = 10 × 10 × 5, 10 × 10 × 10 and 20 × 10 × 10 (y wall-normal). Between two
# boxes A, B the measured change V_A − V_B of V_slip and V_lat is set beside the change the
# correction predicts, ΔV_A(S_A) − ΔV_B(S_B) (common/theory/box_correction.hpp, each run's own
# measured stresslet). Criterion, fixed before the runs: |predicted − measured| ≤ 0.2 |measured|.
# Usage: validation/ft/box_check.sh OUTDIR [HEIGHTS] [EPS] [RE] [BOXES] [TOL] [T_END]
#   HEIGHTS: "2.0" (a list: "2.0, 3.0"); BOXES: "LX,LY,LZ:NX,NY,NZ ..." (default the three above);
#   TOL: run.tolerance, default 0.001 (V_lat changes by ≈ 1e-3 between boxes: the points must be
#   steady to well below that; 0.005 leaves a drift of ≈ 2e-4 in V_lat at ε = 0.3).
#   T_END: run.t_end, default 40; a point that is not steady by then enters with its means over
#   the second half of the series (box_table.py), so a longer series narrows their errors.
# Writes OUTDIR/box_check.md and OUTDIR/box_check.json; runs the boxes one after another.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/ft_box}
heights=${2:-2.0}
eps=${3:-0.3}
re=${4:-0.05}
boxes=${5:-"10,10,5:64,64,32 10,10,10:64,64,64 20,10,10:128,64,64"}
tol=${6:-0.001}
t_end=${7:-40}
mkdir -p "$out"
case=validation/cases/fig05_07_08_09_nh_capsule_eps_sweep.toml
names=()
for b in $boxes; do
  L=${b%%:*}; N=${b##*:}
  name="box_${L//,/x}_Re$re"
  names+=("$name")
  [ -f "$out/$name/diagnostics.h5" ] && continue  # already run
  /usr/bin/time -f "$name: %U s user" ./build/fronttrack/ftcapsule run $case --out "$out/$name" \
    --set particle.capillary=$eps --set particle.mesh_level=4 --set flow.reynolds=$re \
    --set "fronttrack.domain=[$L]" --set "fronttrack.cells=[$N]" --set run.mode=quasi-steady \
    --set "run.heights=[$heights]" --set run.tolerance=$tol --set run.t_end=$t_end \
    --set run.output_interval=0.1 --set run.snapshot_interval=0 --quiet --threads 1
done
/usr/bin/python3 validation/ft/box_table.py "$out" "${names[@]}"
