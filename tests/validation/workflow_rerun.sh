#!/usr/bin/env bash
# The workflow reruns exactly the runs whose case file, overrides or solver binary changed, and
# nothing for a touched file whose content is the same or a binary of another commit whose
# code is the same. Works on a copy of validation/ and of
# the binaries, three runs of the smoke suite (two cases, both solvers), up to the analysis.
# Usage: workflow_rerun.sh BUILD_DIR [SNAKEMAKE]
set -euo pipefail
build=$(cd "$1" && pwd)
snakemake=${2:-snakemake}
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/repo/validation/results" "$tmp/build/bem" "$tmp/build/fronttrack" "$tmp/build/validation/analysis"
cp -r "$root/validation/Snakefile" "$root/validation/run_stage.sh" "$root/validation/workflow" "$root/validation/suites.py" "$root/validation/cost_model.py" \
      "$root/validation/cases" "$root/validation/report_sections" "$root/validation/make_report.py" \
      "$tmp/repo/validation/"
cp "$root"/validation/results/*.h5 "$tmp/repo/validation/results/"
cp "$build/bem/bemcapsule" "$tmp/build/bem/"
cp "$build/fronttrack/ftcapsule" "$tmp/build/fronttrack/"
cp "$build/validation/analysis/caps_analyze" "$tmp/build/validation/analysis/"
out=$tmp/out
sm() { "$snakemake" -s "$tmp/repo/validation/Snakefile" -d "$tmp/work" --cores 2 "$@" \
         "$out/smoke/analysis.json" \
         --config results="$out" build="$tmp/build" only=fig12_bem_sk_c1_eps0.3,fig05_bem_eps0.1,fig05_ft_eps0.1; }
fail=0
expect() {  # expect "WHAT" RUN_ID... : the dry run lists exactly these run jobs
  local what=$1
  shift
  local got want
  got=$(sm -n 2>&1 | sed -n 's/^    wildcards: suite=smoke, id=//p' | sort | tr '\n' ' ')
  want=$(printf '%s\n' "$@" | sed '/^$/d' | sort | tr '\n' ' ')
  if [ "$got" = "$want" ]; then echo "ok: $what -> ${got:-nothing}"
  else echo "FAIL: $what -> runs '${got}', want '${want}'"; fail=1; fi
}
run_all() {  # run_all NAME: run what is due, then nothing must be left
  sm >"$tmp/$1.log" 2>&1 || { cat "$tmp/$1.log"; exit 1; }
  expect "after the $1 invocation"
}
run_all first
# Runs new to a params folder that already holds files, asked for by their run.json (the next
# stage of a long suite): both planned, none "missing" (Snakemake's folder inventory).
new_runs="fig05_bem_eps0.6 fig05_bem_free_eps0.6"
"$snakemake" -s "$tmp/repo/validation/Snakefile" -d "$tmp/work" --cores 2 -n \
  $(for i in $new_runs; do echo "$out/smoke/runs/$i/run.json"; done) \
  --config results="$out" build="$tmp/build" >"$tmp/new_run.log" 2>&1 &&
  [ "$(grep -c -E "id=fig05_bem_(free_)?eps0.6$" "$tmp/new_run.log")" = 2 ] &&
  echo "ok: runs new to the params folder are planned" ||
  { echo "FAIL: runs new to the params folder:"; grep -m3 -E "Missing|Error" "$tmp/new_run.log"; fail=1; }
for i in $new_runs; do rm -f "$out/smoke/params/$i.json"; done
# validation/run_stage.sh plans exactly the runs of its prefixes, and no manifest or report.
got=$(BUILD="$tmp/build" "$tmp/repo/validation/run_stage.sh" smoke "$out" fig12_bem fig03_bem -- --cores 2 -n \
        -d "$tmp/work" 2>&1 | sed -n 's/^    wildcards: suite=smoke, id=//p' | sort | tr '\n' ' ')
want="fig03_bem_free fig03_bem_wall fig12_bem_es_a3_eps0.3 fig12_bem_sk_c10_eps0.3 "
[ "$got" = "$want" ] && echo "ok: run_stage.sh fig12_bem fig03_bem -> $got" ||
  { echo "FAIL: run_stage.sh fig12_bem fig03_bem -> '$got', want '$want'"; fail=1; }
rm -f "$out"/smoke/params/fig03_bem_*.json "$out"/smoke/params/fig12_bem_{es_a3,sk_c10}_eps0.3.json
touch "$tmp/repo/validation/cases/"*.toml "$tmp/build/bem/bemcapsule" "$tmp/build/fronttrack/ftcapsule"
expect "case files and binaries touched, content unchanged"
sed -i 's/"particle.law": "skalak", "particle.C": 1.0}/"particle.law": "skalak", "particle.C": 1.5}/' \
    "$tmp/repo/validation/suites.py"
expect "Skalak C = 1 override changed" fig12_bem_sk_c1_eps0.3
run_all second
echo "# a comment" >>"$tmp/repo/validation/cases/fig05_07_08_09_nh_capsule_eps_sweep.toml"
expect "fig05 case file changed" fig05_bem_eps0.1 fig05_ft_eps0.1
run_all third
printf '\0' >>"$tmp/build/fronttrack/ftcapsule"  # another binary (trailing bytes still run)
expect "ftcapsule binary changed" fig05_ft_eps0.1
run_all fourth
grep -q '"status": "ok"' "$out/smoke/runs/fig05_ft_eps0.1/run.json" || { echo "FAIL: rerun not ok"; fail=1; }
# The same code built at another commit differs only inside the provenance stamp
# (common/build_info.hpp.in) and the linker's build id, which the binary hash masks: nothing reruns, and the binary reports
# the new commit, so it reads the commit from the stamp and nowhere else.
bem=$tmp/build/bem/bemcapsule
commit=$("$bem" --version | sed -n 's/^  git_commit: //p')
n=$(grep -a -o "$commit" "$bem" | wc -l)
[[ ! "$commit" =~ ^[0-9a-f]{40}$ ]] && n=1  # built outside git: "unknown", nothing to count
[ "$n" = 1 ] && echo "ok: the commit $commit appears once in bemcapsule" ||
  { echo "FAIL: the commit appears $n times in bemcapsule, want once (in the stamp)"; fail=1; }
/usr/bin/python3 - "$bem" <<'EOF'
import sys
b = bytearray(open(sys.argv[1], "rb").read())
i = b.find(b"CAPS-PROVENANCE[")
assert i >= 0 and b[i + 56:i + 57] == b"|" and b[i + 64:i + 65] == b"]", "no provenance stamp"
b[i + 16:i + 64] = b"0123456789abcdef0123456789abcdef01234567|true   "
# a real build at another commit also has another linker build id (the GNU note after "GNU\0")
j = b.find((3).to_bytes(4, "little") + b"GNU\0")
assert j >= 8, "no build id note"
b[j + 8:j + 8 + 20] = bytes(20)
open(sys.argv[1], "wb").write(b)
EOF
"$bem" --version | grep -q "git_commit: 0123456789abcdef0123456789abcdef01234567" &&
  echo "ok: the rewritten stamp is the reported commit" || { echo "FAIL: --version ignores the stamp"; fail=1; }
expect "bemcapsule of another commit, same code (stamp only)"
exit $fail
