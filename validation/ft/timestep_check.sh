#!/usr/bin/env bash
# The FT time-step error of the stiff Skalak C = 10 held points of the paper suite's Fig. 12
# (h/a = 1.5, 96 × 96 × 48, 10242 nodes, t′ ≤ 20, the suite's overrides): each point at the
# automatic step (fronttrack.safety = 0.5, as the suite) and at half and a quarter of it, then
# V_lat, V_slip, D and whether the hold met the steadiness test. ≈ 8 CPU-min, one thread a run.
#   validation/ft/timestep_check.sh OUT [JOBS]      env BUILD: the build folder (default build)
#   env EPS: the capillary numbers (default "0.05 0.1")
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -ge 1 ] || { echo "usage: validation/ft/timestep_check.sh OUT [JOBS]" >&2; exit 2; }
out=$1 jobs=${2:-2} bin=${BUILD:-build}/fronttrack/ftcapsule
[ -x "$bin" ] || { echo "timestep_check.sh: no $bin (build the ftcapsule target)" >&2; exit 2; }
mkdir -p "$out"
list=()
for eps in ${EPS:-0.05 0.1}; do for s in 0.5 0.25 0.125; do list+=("$eps:$s"); done; done
printf '%s\n' "${list[@]}" | xargs -P "$jobs" -I{} bash -c '
  IFS=: read -r eps s <<< "{}"
  "$0" run validation/cases/fig12_membrane_laws.toml --quiet --threads 1 --force \
    --out "$1/sk_c10_eps${eps}_safety$s" --set "fronttrack.cells=[96, 96, 48]" \
    --set "fronttrack.domain=[10.0, 10.0, 5.0]" --set particle.C=10.0 --set particle.capillary=$eps \
    --set particle.law=skalak --set particle.mesh_level=5 --set "run.heights=[1.5]" \
    --set run.mode=quasi-steady --set run.t_end=20 --set fronttrack.safety=$s \
    > "$1/sk_c10_eps${eps}_safety$s.log" 2>&1 || { echo "failed: {} ($1/sk_c10_eps${eps}_safety$s.log)" >&2; exit 255; }
' "$bin" "$out"
/usr/bin/python3 - "$out" <<'PY'
import glob, os, re, sys
import h5py
print("| ε | safety | V_lat | V_slip | D | steady |")
print("|---|---|---|---|---|---|")
rows = []
for d in glob.glob(os.path.join(sys.argv[1], "sk_c10_eps*_safety*")):
    if not os.path.isdir(d):
        continue
    eps, s = re.fullmatch(r"sk_c10_eps([0-9.]+)_safety([0-9.]+)", os.path.basename(d)).groups()
    q = h5py.File(os.path.join(d, "diagnostics.h5"), "r")["quasi_steady"]
    rows.append((float(eps), -float(s), eps, s, q["v_lat"][0], q["v_slip"][0], q["D"][0], int(q["converged"][0])))
for *_, eps, s, vl, vs, D, c in sorted(rows):
    print(f"| {eps} | {s} | {vl:.5f} | {vs:.5f} | {D:.5f} | {'yes' if c else 'no'} |")
PY
