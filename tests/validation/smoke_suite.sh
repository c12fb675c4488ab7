#!/usr/bin/env bash
# End to end: the smoke validation suite (validation/Snakefile) from scratch, its analysis and
# report, then a second invocation that must find every run current.
# Usage: smoke_suite.sh PYTHON BUILD_DIR [SNAKEMAKE]
set -euo pipefail
py=$1
build=$(cd "$2" && pwd)
snakemake=${3:-snakemake}
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$build/validation_suites      # the workflow's folder (.snakemake) and its results
out=$work/smoke
rm -rf "$work"
mkdir -p "$work"
sm() { "$snakemake" -s "$root/validation/Snakefile" -d "$work" --cores 2 smoke \
         --config results="$work" build="$build"; }
sm
for f in manifest.tsv suite.json analysis.json report/index.html report/report.md report/fig04.png report/fig08.png report/fig11.png; do
  [ -s "$out/$f" ] || { echo "FAIL: $out/$f missing"; exit 1; }
done
second=$(sm 2>&1)
runs=$(grep -c $'\truns/' "$out/manifest.tsv")  # the suite's own runs (not committed results)
rerun=$(grep -c "^rule " <<<"$second" || true)  # jobs other than the local target rule
[ "$runs" -gt 0 ] && [ "$rerun" -eq 0 ] || { echo "FAIL: second invocation ran $rerun jobs:"; echo "$second"; exit 1; }
echo "second invocation: all $runs runs current"
"$py" - "$out/analysis.json" <<'PY'
import json, math, sys
a = json.load(open(sys.argv[1]))
fail = []
runs = {r["id"]: r for r in a["runs"]}
for r in a["runs"]:
    if r["status"] != "ok":
        fail.append(f"{r['id']}: status {r['status']}")
if abs(a["options"]["stresslet_coefficient"] - 9 / (64 * math.pi)) > 1e-9:  # written with 10 digits
    fail.append("stresslet coefficient")
# Boundary elements: a capsule or drop held above the wall migrates away from it, more slowly
# the higher it is held; at λ = 1 the viscosity-ratio stresslet vanishes identically. (Not the
# unbounded runs, nor the front tracking: on the smoke grid its box is 5a tall.)
for r in a["runs"]:
    pts = [p for p in r.get("points", []) if p["source"] == "quasi-steady"]
    if not pts or r["params"]["solver"] != "bemcapsule" or not r["params"].get("wall", True):
        continue
    if any(not p["v_lat"] > 0 for p in pts):
        fail.append(f"{r['id']}: V_lat <= 0")
    v = [p["v_lat"] for p in sorted(pts, key=lambda p: p["h"])]
    if any(b >= c for b, c in zip(v[1:], v)):
        fail.append(f"{r['id']}: V_lat does not fall with h: {v}")
    if r["params"]["lambda"] == 1 and any(p["S22_vrat"] != 0 for p in pts):
        fail.append(f"{r['id']}: S22_vrat != 0 at lambda = 1")
if not a["differences"]:
    fail.append("no FT-vs-BEM differences")
if not a["fits"]["power_laws"] or not a["fits"]["critical_capillary"]:
    fail.append("missing fits")
# (4.19): a more viscous capsule migrates more slowly, so β > 0 for the BEM capsule at ε = 0.1.
betas = [f for f in a["fits"]["viscosity_ratio"]
         if f["solver"] == "bem" and f["type"] == "capsule" and f["capillary"] == 0.1]
if not betas:
    fail.append("no beta fit for the BEM capsule at eps = 0.1")
for f in betas:
    if not f["fit"]["beta"]["value"] > 0:
        fail.append(f"beta <= 0: {f['set']}")
print("\n".join("FAIL: " + f for f in fail) or "smoke suite: analysis checks passed")
sys.exit(1 if fail else 0)
PY
