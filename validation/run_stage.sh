#!/usr/bin/env bash
# One stage of a long suite: only the run jobs of SUITE whose id starts with one of the prefixes,
# with no manifest, analysis or report (a `paper --config only=...` invocation would write a
# manifest and a report of the subset, over the full suite's report). The finished runs stay
# current for the full invocation later, at any commit that changes no solver code (the binary
# hash masks the provenance stamp: README, "A run is current").
# Usage: validation/run_stage.sh SUITE RESULTS PREFIX... [-- SNAKEMAKE_ARGS...]
#   e.g. validation/run_stage.sh paper validation/results fig05_bem fig12_bem -- --cores 2
#   env BUILD: the CMake build folder of the solvers (default build)
# Then, when every stage has run: snakemake -s validation/Snakefile --cores 2 SUITE --config results=RESULTS
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 3 ] || { echo "usage: validation/run_stage.sh SUITE RESULTS PREFIX... [-- SNAKEMAKE_ARGS...]" >&2; exit 2; }
suite=$1 results=$(mkdir -p "$2" && cd "$2" && pwd)
shift 2
prefixes=() extra=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do prefixes+=("$1"); shift; done
[ $# -gt 0 ] && shift && extra=("$@")
mapfile -t targets < <(/usr/bin/python3 - "$suite" "$results" "${prefixes[@]}" <<'EOF'
import os
import sys
sys.path.insert(0, "validation")
import suites
suite, results, prefixes = sys.argv[1], sys.argv[2], sys.argv[3:]
if suite not in suites.RESOLUTION:
    sys.exit(f"run_stage.sh: no suite '{suite}' (one of {', '.join(sorted(suites.RESOLUTION))})")
for r in suites.runs(suite):
    if any(r.id.startswith(p) for p in prefixes):
        print(os.path.join(results, suite, "runs", r.id, "run.json"))
EOF
)
[ ${#targets[@]} -gt 0 ] || { echo "run_stage.sh: no run of '$suite' starts with ${prefixes[*]}" >&2; exit 2; }
echo "run_stage.sh: $suite, ${#targets[@]} runs (${prefixes[*]})"
exec snakemake -s validation/Snakefile --keep-going "${extra[@]:---cores=2}" "${targets[@]}" \
  --config results="$results" ${BUILD:+build="$BUILD"}
