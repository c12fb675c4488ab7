#!/usr/bin/env bash
# Calibration of fronttrack.retraction (issue: cross-method agreement, item 3) on a problem with
# an exact answer, independent of the boundary elements: a very stiff NH capsule (ε → 0) held at
# mid-channel (h = 5 in L_y = 10) in shear is a rigid sphere, whose stresslet is
# S₁₂ = (10/3)π μ γ̇ a³ (S_mem of common/diagnostics/stresslet.hpp has this normalisation:
# units μ_m γ̇ a³). For each kernel, held points at ε = 0.02 and 0.01 (Re = 0.005, where the
# inertial correction 1.34 Re^{3/2} of the rigid stresslet is 5e-4) give S₁₂(ε → 0) by linear
# extrapolation; the fluid sees a sphere of radius a_e = a (S₁₂(0)/S₁₂,exact)^{1/3} = a + cΔ,
# and the retraction r = c moves the transfer points so that a_e = a. The box's own share (the
# images' and walls' strain at the capsule) is estimated by validation/ft/retraction_calibration.py
# from the point-stresslet theory and removed. With VERIFY=1 the calibrated r is run again.
# Usage: validation/ft/retraction_calibration.sh OUTDIR [CELLS]   (default 64: Δ = a/6.4)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/ft_retraction}
n=${2:-64}
bin=${BIN:-./build/fronttrack/ftcapsule}
mkdir -p "$out"
case=validation/cases/fig05_07_08_09_nh_capsule_eps_sweep.toml
run() {  # kernel eps r
  local dir="$out/n${n}_$1_eps$2_r$3"
  [[ -f "$dir/diagnostics.h5" ]] && return
  nice -n 10 "$bin" run $case --out "$dir" --set particle.capillary=$2 --set particle.mesh_level=4 \
    --set "fronttrack.cells=[$n, $n, $((n / 2))]" --set fronttrack.kernel=\"$1\" \
    --set fronttrack.retraction=$3 --set flow.reynolds=0.005 --set run.mode=quasi-steady \
    --set "run.heights=[5.0]" --set run.t_end=2.5 --set run.output_interval=0.05 \
    --set run.snapshot_interval=0 --quiet --threads 1 || true
}
for k in ${KERNELS:-peskin4 roma3 bao6}; do
  for e in 0.02 0.01; do run "$k" "$e" 0; done
done
/usr/bin/python3 validation/ft/retraction_calibration.py "$out" "$n" > "$out/calibration.txt"
if [[ "${VERIFY:-0}" == 1 ]]; then
  for k in ${KERNELS:-peskin4 roma3 bao6}; do
    r=$(awk -v k="$k" '$1 == k {print $2}' "$out/calibration.txt")
    for e in 0.02 0.01; do run "$k" "$e" "$r"; done
  done
  /usr/bin/python3 validation/ft/retraction_calibration.py "$out" "$n" > "$out/calibration.txt"
fi
cat "$out/calibration.txt"
