#!/usr/bin/env bash
# bemcapsule's run contract end to end on a tiny case: a fresh run never reuses or keeps an
# older run's files (refused, or replaced with --force), a step far above the automatic one or
# an endless run is refused before anything is written, an unstable run stops with exit 3
# before its first bad row, and 1 and 2 threads give the same held points.
# Usage: bem_run_guards.sh BEMCAPSULE CAPS_SUMMARY PYTHON3 (with h5py)
set -u
bin=$1 summary=$2 py=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export HDF5_USE_FILE_LOCKING=FALSE
fail=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; fail=1; }
rows() { "$summary" "$1/diagnostics.h5" 2>/dev/null | awk '/^samples:/{print $2}'; }
attr() { "$py" -c 'import h5py, sys
v = h5py.File(sys.argv[1], "r").attrs.get(sys.argv[2], "")
print(v.decode() if isinstance(v, bytes) else v)' "$1" "$2"; }
expect() {  # expect STATUS PATTERN ARGS...: status, message, one line for status 2
  local want=$1 pattern=$2
  shift 2
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$? lines
  lines=$(grep -c . "$tmp/err" || true)
  if [ "$got" -ne "$want" ] || { [ -n "$pattern" ] && ! grep -q -- "$pattern" "$tmp/err"; } ||
     { [ "$want" -eq 2 ] && [ "$lines" -ne 1 ]; }; then
    bad "$* -> status $got (want $want, '$pattern'), stderr:"; cat "$tmp/err"
  else
    ok "$* -> $got"
  fi
}
cat >"$tmp/case.toml" <<'TOML'
[particle]
capillary = 0.3
mesh_level = 2
h0 = 1.5
[run]
heights = [1.5, 2.0]
t_end = 0.2
output_interval = 0.05
snapshot_interval = 0.1
TOML
c=$tmp/case.toml

# 1. A second fresh run into the same folder is refused; --force replaces the older files.
expect 0 "" run "$c" --quiet --out "$tmp/a"
id=$(attr "$tmp/a/diagnostics.h5" run_id)
[ -n "$id" ] && [ "$(rows "$tmp/a")" = 5 ] || bad "first run: run_id '$id', rows $(rows "$tmp/a")"
expect 2 "already holds" run "$c" --quiet --out "$tmp/a" --set particle.capillary=0.4
[ "$(attr "$tmp/a/diagnostics.h5" particle.capillary)" = 0.3 ] || bad "refused run rewrote the file"
expect 0 "" run "$c" --quiet --out "$tmp/a" --set run.mode=quasi-steady --force
[ -s "$tmp/a/h_1.5/diagnostics.h5" ] && [ ! -e "$tmp/a/snapshots.h5" ] || bad "quasi-steady --force: old snapshots kept"
[ "$(attr "$tmp/a/h_2/diagnostics.h5" run_id)" = "$(attr "$tmp/a/diagnostics.h5" run_id)" ] &&
  [ "$(attr "$tmp/a/diagnostics.h5" run_id)" != "$id" ] || bad "run_id of the quasi-steady run"
expect 2 "already holds" run "$c" --quiet --out "$tmp/a"
expect 0 "" run "$c" --quiet --out "$tmp/a" --force
[ ! -e "$tmp/a/h_1.5" ] && [ "$(rows "$tmp/a")" = 5 ] || bad "transient --force: old heights kept"
expect 2 "not supported" run "$c" --quiet --out "$tmp/a" --resume

# 2. Refused before anything is written: a step 25 x the automatic one, an endless run.
expect 2 "bem.dt" run "$c" --quiet --out "$tmp/r" --set bem.dt=0.5
expect 2 "run.t_end" run "$c" --quiet --out "$tmp/r" --set run.t_end=1e300
expect 2 "run.output_interval" run "$c" --quiet --out "$tmp/r" --set run.output_interval=1e-300
[ ! -e "$tmp/r" ] || bad "a refused run wrote into its folder"

# 3. Unstable at a fixed step of the neo-Hookean explicit limit (Skalak C = 10, ε = 0.1,
#    bem.dt = 0.02 = ε ℓ_min; the adaptive step holds it): exit 3, only valid rows.
expect 3 "unstable" run "$c" --quiet --out "$tmp/u" --set particle.law=skalak --set particle.C=10 \
  --set particle.capillary=0.1 --set run.output_interval=0.02 --set run.snapshot_interval=0 \
  --set bem.dt=0.02
"$py" - "$tmp/u/diagnostics.h5" <<'PY' && ok "rows of the unstable run are valid" || bad "a bad row was written"
import h5py, sys, numpy as np
d = h5py.File(sys.argv[1], "r")["diagnostics"]
v, D = d["volume"][:], d["D"][:]
good = len(v) and np.all(np.isfinite(v)) and np.all(abs(v / v[0] - 1) <= 0.01) and np.all(D < 0.1)
print(f"{len(v)} rows, last t = {d['t'][-1]:.3g}, max |dV/V0| = {np.max(abs(v / v[0] - 1)):.2e}, max D = {D.max():.4f}")
sys.exit(0 if good else 1)
PY

# 4. 1 and 2 threads give the same held points bit for bit, in both quasi-steady paths: heights
#    one per thread (run_quasi_steady.cpp; the path of the paper suite's 2-thread drop) and
#    bem.continuation, one height after another with the inner loops on every thread.
for cont in false true; do
  for t in 1 2; do
    expect 0 "" run "$c" --quiet --out "$tmp/t${t}_$cont" --threads $t --set run.mode=quasi-steady \
      --set bem.continuation=$cont --set run.t_end=1
  done
  "$py" - "$tmp/t1_$cont" "$tmp/t2_$cont" <<'PY' && ok "continuation=$cont: 1 and 2 threads equal" ||
import h5py, sys, numpy as np
a, b = sys.argv[1:]
def same(x, y):
    return all(np.array_equal(x[k][:], y[k][:], equal_nan=True) for k in x.keys()) and x.keys() == y.keys()
q = [h5py.File(f"{d}/diagnostics.h5", "r")["quasi_steady"] for d in (a, b)]
ok = len(q[0]["h"]) == 2 and same(*q)
for h in ("h_1.5", "h_2"):
    ok = ok and same(*(h5py.File(f"{d}/{h}/diagnostics.h5", "r")["diagnostics"] for d in (a, b)))
sys.exit(0 if ok else 1)
PY
    bad "continuation=$cont: 1 and 2 threads differ"
done

# bem_shape_velocity (the diagnostic tool beside bemcapsule): bad arguments and a positions
# file that does not fit the mesh exit 2 with one line; the case's own sphere gives one line of
# six numbers per node.
bembin=$bin
bin=$(dirname "$bembin")/bem_shape_velocity
"$bembin" run "$tmp/case.toml" --out "$tmp/sv_ref" --quiet --set run.mode=transient --set run.t_end=0.05 \
  --set run.snapshot_interval=0.05 >/dev/null 2>&1
"$py" - "$tmp/sv_ref/snapshots.h5" "$tmp/sphere.txt" <<'PY' || bad "bem_shape_velocity: no reference sphere"
import h5py, sys, numpy as np
f = h5py.File(sys.argv[1], "r")
np.savetxt(sys.argv[2], f[sorted(k for k in f if k.startswith("step_"))[0]]["x"][:])
PY
head -n 5 "$tmp/sphere.txt" > "$tmp/short.txt"
awk '{ print $1, $2 - 10, $3 }' "$tmp/sphere.txt" > "$tmp/below.txt"
expect 2 "usage" "$tmp/case.toml"
expect 2 "unexpected argument" "$tmp/case.toml" "$tmp/sphere.txt" "$tmp/sv.txt" --bogus
expect 2 "nodes, the case's mesh has" "$tmp/case.toml" "$tmp/short.txt" "$tmp/sv.txt"
expect 2 "cannot read" "$tmp/case.toml" "$tmp/none.txt" "$tmp/sv.txt"
expect 2 "not above the wall" "$tmp/case.toml" "$tmp/below.txt" "$tmp/sv.txt"
expect 0 "" "$tmp/case.toml" "$tmp/sphere.txt" "$tmp/sv.txt"
if [ "$(wc -l < "$tmp/sv.txt")" -eq "$(wc -l < "$tmp/sphere.txt")" ] &&
   awk 'NF != 6 { exit 1 }' "$tmp/sv.txt"; then
  ok "bem_shape_velocity writes one line of six numbers per node"
else
  bad "bem_shape_velocity output: $(wc -l < "$tmp/sv.txt") lines"
fi
bin=$bembin

[ $fail -eq 0 ] && echo "bem run guards: all passed"
exit $fail
