#!/usr/bin/env bash
# ftcapsule's run contract end to end on a tiny case: a fresh run never reuses an older run's
# files, --resume accepts only its own run's checkpoint and case (only run.t_end and
# run.threads may change), a signal stops with 130 and a checkpoint, a resumed run equals an
# uninterrupted one, and a failed run (exit 3) leaves only valid rows.
# Usage: ft_run_guards.sh FTCAPSULE CAPS_SUMMARY PYTHON3 (with h5py)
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
same_rows() {  # same_rows DIR_A DIR_B: identical t, yc, D, volume, bit for bit
  "$py" - "$1/diagnostics.h5" "$2/diagnostics.h5" <<'PY'
import h5py, sys, numpy as np
a, b = (h5py.File(f, "r")["diagnostics"] for f in sys.argv[1:])
sys.exit(0 if all(np.array_equal(a[k][:], b[k][:]) for k in ("t", "yc", "D", "volume")) else 1)
PY
}
# expect STATUS PATTERN ARGS...: status, message, and for status 2 a one-line message.
expect() {
  local want=$1 pattern=$2
  shift 2
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$? lines
  lines=$(grep -c . "$tmp/err" || true)
  if [ "$got" -ne "$want" ] || { [ -n "$pattern" ] && ! grep -q -- "$pattern" "$tmp/err"; } || { [ "$want" -eq 2 ] && [ "$lines" -ne 1 ]; }; then
    bad "$* -> status $got (want $want, '$pattern'), stderr:"; cat "$tmp/err"
  else
    ok "$* -> $got"
  fi
}
wait_rows() {  # wait_rows DIR N [PATTERN]: until DIR/diagnostics.h5 has N rows (and its
  # caps_summary shows PATTERN), 30 s at most
  for _ in $(seq 600); do
    "$summary" "$1/diagnostics.h5" >"$tmp/summary" 2>/dev/null
    [ "$(awk '/^samples:/{print $2}' "$tmp/summary")" -ge "$2" ] 2>/dev/null &&
      grep -q -- "${3:-}" "$tmp/summary" && return 0
    sleep 0.05
  done
  return 1
}
cat >"$tmp/case.toml" <<'TOML'
[particle]
capillary = 0.3
mesh_level = 2
h0 = 2.5
[fronttrack]
cells = [16, 16, 8]
[run]
t_end = 1.0
output_interval = 0.25
snapshot_interval = 0.5
TOML
run() { "$bin" run "$tmp/case.toml" --quiet "$@"; }

# Reference: one uninterrupted run to t = 2 (9 rows).
run --out "$tmp/ref" --set run.t_end=2 || bad "reference run"
[ "$(rows "$tmp/ref")" = 9 ] || bad "reference rows: $(rows "$tmp/ref")"

# 1. A run to t = 1, then a second fresh run into the same folder: refused, nothing written.
run --out "$tmp/a" || bad "run a"
id_a=$(attr "$tmp/a/diagnostics.h5" run_id)
[ -n "$id_a" ] && [ "$id_a" = "$(attr "$tmp/a/checkpoint.h5" run_id)" ] || bad "run_id of a: '$id_a'"
expect 2 "already holds" run "$tmp/case.toml" --quiet --out "$tmp/a"

# 2. --resume with a changed case: refused, rows and root attributes untouched.
for ov in particle.capillary=0.4 particle.radius=1.1 particle.viscosity_ratio=2 particle.type=drop \
          flow.reynolds=0.1 "fronttrack.domain=[10.0, 10.0, 6.0]" particle.h0=2.4 flow.shear_rate=2 \
          run.output_interval=0.5 "fronttrack.cells=[16, 16, 16]" particle.law=skalak; do
  expect 2 "another case" run "$tmp/case.toml" --quiet --out "$tmp/a" --resume --set "$ov" --set run.t_end=2
done
[ "$(rows "$tmp/a")" = 5 ] || bad "rows of a after refused resumes: $(rows "$tmp/a")"
[ "$(attr "$tmp/a/diagnostics.h5" particle.capillary)" = 0.3 ] || bad "root attributes rewritten"
[ "$(attr "$tmp/a/diagnostics.h5" run_id)" = "$id_a" ] || bad "run_id rewritten"

# 3. --resume with a longer t_end (and other threads): allowed, equals the uninterrupted run.
expect 0 "" run "$tmp/case.toml" --quiet --out "$tmp/a" --resume --set run.t_end=2 --threads 2
[ "$(rows "$tmp/a")" = 9 ] && same_rows "$tmp/a" "$tmp/ref" && ok "extended run = uninterrupted" ||
  bad "extended run differs from the uninterrupted one (rows $(rows "$tmp/a"))"
[ "$(attr "$tmp/a/diagnostics.h5" run.t_end)" = 2.0 ] || bad "run.t_end attribute not updated"
expect 2 "before the checkpoint" run "$tmp/case.toml" --quiet --out "$tmp/a" --resume --set run.t_end=1.5

# 4. SIGTERM: exit 130 with a checkpoint; --resume finishes and equals the uninterrupted run.
#    Both run to t_end = 100 (about 5 s here) so that the signal always comes first.
expect 0 "" run "$tmp/case.toml" --quiet --out "$tmp/ref100" --set run.t_end=100
"$bin" run "$tmp/case.toml" --quiet --out "$tmp/sig" --set run.t_end=100 2>"$tmp/sig.err" &
pid=$!
wait_rows "$tmp/sig" 1 || bad "no row before the signal"
kill -TERM "$pid"
wait "$pid"
rc=$?
if [ "$rc" -eq 130 ] && [ -s "$tmp/sig/checkpoint.h5" ] && grep -q "stopped by signal" "$tmp/sig.err"; then
  ok "SIGTERM -> 130 at row $(rows "$tmp/sig") with a checkpoint"
else
  bad "SIGTERM -> status $rc (want 130 and a checkpoint)"; cat "$tmp/sig.err"
fi
expect 0 "" run "$tmp/case.toml" --quiet --out "$tmp/sig" --set run.t_end=100 --resume
[ "$(rows "$tmp/sig")" = 401 ] && same_rows "$tmp/sig" "$tmp/ref100" && ok "resumed run = uninterrupted" ||
  bad "resumed run differs from the uninterrupted one (rows $(rows "$tmp/sig"))"

# 5. A fresh run into an older run's folder, killed before its first checkpoint: --force
#    removed the older checkpoint, so --resume refuses instead of continuing the older run.
cp -r "$tmp/ref" "$tmp/old"
expect 2 "already holds" run "$tmp/case.toml" --quiet --out "$tmp/old" --set particle.capillary=0.4
"$bin" run "$tmp/case.toml" --quiet --out "$tmp/old" --set particle.capillary=0.4 --set run.t_end=20 --force &
pid=$!
wait_rows "$tmp/old" 1 "capillary 0.4" || bad "the forced run did not start"
kill -KILL "$pid"
wait "$pid" 2>/dev/null
n=$(rows "$tmp/old")
[ "$n" -lt 81 ] || bad "the killed run was not killed"
[ ! -e "$tmp/old/checkpoint.h5" ] || bad "the older run's checkpoint survived --force"
expect 2 "no checkpoint to resume" run "$tmp/case.toml" --quiet --out "$tmp/old" --set particle.capillary=0.4 --set run.t_end=20 --resume
[ "$(rows "$tmp/old")" = "$n" ] || bad "refused resume changed the rows ($n -> $(rows "$tmp/old"))"

# 6. A checkpoint of another run of the same case next to these diagnostics: refused.
run --out "$tmp/b" || bad "run b"
cp "$tmp/ref/checkpoint.h5" "$tmp/b/checkpoint.h5"
expect 2 "belongs to another run" run "$tmp/case.toml" --quiet --out "$tmp/b" --set run.t_end=2 --resume
[ "$(rows "$tmp/b")" = 5 ] || bad "rows of b changed"

# 7. --resume --quiet into an empty folder starts from t = 0 and says so.
expect 0 "starting from t = 0" run "$tmp/case.toml" --quiet --out "$tmp/empty" --resume
[ "$(rows "$tmp/empty")" = 5 ] || bad "rows of the run started by --resume: $(rows "$tmp/empty")"

# 8. A step far above the stability limit is refused before anything is written.
expect 2 "fronttrack.dt" run "$tmp/case.toml" --quiet --out "$tmp/dt" --set fronttrack.dt=0.25
[ ! -e "$tmp/dt" ] || bad "the refused run wrote into its folder"

# 9. A run that fails (λ = 1e5: the viscous solve cannot converge) exits 3; its rows are valid.
# The conjugate-gradient scheme of such a contrast needs the explicit base-flow advection; with the
# implicit one (the default) the case is refused at the start.
expect 2 "fronttrack.base_advection" run "$tmp/case.toml" --quiet --out "$tmp/refused" --set particle.viscosity_ratio=1e5
[ ! -e "$tmp/refused" ] || bad "the refused run wrote into its folder"
expect 3 "run failed" run "$tmp/case.toml" --quiet --out "$tmp/fail" --set particle.viscosity_ratio=1e5 \
  --set 'fronttrack.base_advection="explicit"'
"$py" - "$tmp/fail/diagnostics.h5" <<'PY' && ok "rows of the failed run are valid" || bad "a bad row was written"
import h5py, sys, numpy as np
d = h5py.File(sys.argv[1], "r")["diagnostics"]
v = d["volume"][:]
sys.exit(0 if len(v) and np.all(np.isfinite(v)) and np.all(abs(v / v[0] - 1) <= 0.10) else 1)
PY

# ft_held_front (the diagnostic tool beside ftcapsule): bad arguments exit 2 with one line, and
# no two output times share a file.
ftbin=$bin
bin=$(dirname "$ftbin")/ft_held_front
expect 2 "positive numbers" "$tmp/case.toml" "$tmp/h" abc
expect 2 "times must increase" "$tmp/case.toml" "$tmp/h" 0.05 0.02
expect 2 "needs TABLE.KEY=V" "$tmp/case.toml" "$tmp/h" 0.05 --set
expect 2 "capillary" "$tmp/case.toml" "$tmp/h" 0.05 --set particle.capillary=-1
expect 0 "" "$tmp/case.toml" "$tmp/h" 0.02 0.05
if [ -s "$tmp/h_t0.02.txt" ] && [ -s "$tmp/h_t0.05.txt" ] && [ -s "$tmp/h_t0.txt" ]; then
  ok "ft_held_front writes one file per time"
else
  bad "ft_held_front output files: $(ls "$tmp" | grep '^h_' | tr '\n' ' ')"
fi
# Per time also the interpolated velocities (one line per node) and one diagnostics line; the
# slip correction runs and moves the front (a different front from the same start).
if [ "$(wc -l < "$tmp/h_t0.05_u.txt")" -eq "$(wc -l < "$tmp/h_t0.txt")" ] &&
   [ "$(grep -vc '^#' "$tmp/h_diag.txt")" -eq 2 ] && awk '!/^#/ && NF != 16 { exit 1 }' "$tmp/h_diag.txt"; then
  ok "ft_held_front writes velocities and diagnostics per time"
else
  bad "ft_held_front velocity or diagnostics files"
fi
expect 2 "needs cubic cells" "$tmp/case.toml" "$tmp/hx" 0.05 --slip-correction --set "fronttrack.cells=[16, 16, 16]"
expect 2 "not drops" "$tmp/case.toml" "$tmp/hx" 0.05 --slip-correction --set 'particle.type="drop"'
expect 2 "retraction = 0" "$tmp/case.toml" "$tmp/hx" 0.05 --slip-correction --set fronttrack.retraction=0.5
[ ! -e "$tmp/hx_tri.txt" ] || bad "a refused ft_held_front wrote output"
expect 0 "" "$tmp/case.toml" "$tmp/hs" 0.02 0.05 --slip-correction
if [ -s "$tmp/hs_t0.05.txt" ] && ! cmp -s "$tmp/hs_t0.05.txt" "$tmp/h_t0.05.txt"; then
  ok "ft_held_front --slip-correction moves the front"
else
  bad "ft_held_front --slip-correction: no output or the uncorrected front"
fi
bin=$ftbin

[ $fail -eq 0 ] && echo "ft run guards: all passed"
exit $fail
