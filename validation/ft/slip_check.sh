#!/usr/bin/env bash
# Held FT points with and without the slip correction (fronttrack/slip_correction.hpp), for
# validation/ft/slip_check.py: NH, λ = 1, 2562 nodes, the paper's box, Re = 0.05, held for t′ = 40
# with samples every t′ = 1. ε = 0.6 at h/a = 1.5, ε = 0.1 and 0.3 at h/a = 2, Δ = a/6.4 and a/9.6
# both ways; a/12.8 with the correction (and without at ε = 0.3). ≈ 75 CPU-min, one thread a run.
# With ALL=1 instead: the other six points of the acceptance table (ε = 0.1, 0.3, 0.6 at the
# remaining heights of 1.5, 2, 3), with the correction at a/9.6, and ε = 0.1 at h/a = 1.5 and 3
# at a/12.8 (≈ 60 CPU-min).
#   validation/ft/slip_check.sh OUT [JOBS]      env BUILD: the build folder (default build)
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -ge 1 ] || { echo "usage: validation/ft/slip_check.sh OUT [JOBS]" >&2; exit 2; }
out=$1 jobs=${2:-2} bin=${BUILD:-build}/fronttrack/ft_held_front
[ -x "$bin" ] || { echo "slip_check.sh: no $bin (build the ft_held_front target)" >&2; exit 2; }
mkdir -p "$out"
case_file=validation/cases/fig05_07_08_09_nh_capsule_eps_sweep.toml
times=$(seq -s' ' 1 1 40)
list=()
if [ "${ALL:-0}" = 1 ]; then
  for p in 0.1:1.5 0.1:3 0.3:1.5 0.3:3 0.6:2 0.6:3; do list+=("96:$p:slip"); done
  list+=(128:0.1:1.5:slip 128:0.1:3:slip)
else
  for n in 64 96; do for p in 0.6:1.5 0.1:2 0.3:2; do for m in plain slip; do list+=("$n:$p:$m"); done; done; done
  list+=(128:0.3:2:plain 128:0.3:2:slip 128:0.1:2:slip 128:0.6:1.5:slip)
fi
printf '%s\n' "${list[@]}" | xargs -P "$jobs" -I{} bash -c '
  IFS=: read -r n eps h m <<< "{}"
  flag=""; [ "$m" = slip ] && flag=--slip-correction
  OMP_NUM_THREADS=1 "$0" "$1" "$2/n${n}_${eps}_${h}_${m}" $3 --set particle.capillary=$eps \
    --set particle.mesh_level=4 --set "fronttrack.cells=[$n, $n, $((n / 2))]" --set particle.h0=$h \
    --set run.threads=1 $flag > "$2/n${n}_${eps}_${h}_${m}.log" 2>&1 || { echo "failed: {} ($2/n${n}_${eps}_${h}_${m}.log)" >&2; exit 255; }
' "$bin" "$case_file" "$out" "$times"
echo "slip_check.sh: done; now /usr/bin/python3 validation/ft/slip_check.py $out"
