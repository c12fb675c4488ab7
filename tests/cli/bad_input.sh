#!/usr/bin/env bash
# Command-line contract of a solver: each class of bad input exits with status 2 and a one-line
# error naming the problem; a valid tiny run exits 0. Usage: bad_input.sh SOLVER_BINARY
set -u
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # expect STATUS PATTERN ARGS...
  local want=$1 pattern=$2
  shift 2
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  local lines
  lines=$(grep -c . "$tmp/err" || true)
  if [ "$got" -ne "$want" ] || { [ -n "$pattern" ] && ! grep -q -- "$pattern" "$tmp/err"; } || { [ "$want" -eq 2 ] && [ "$lines" -ne 1 ]; }; then
    echo "FAIL: $* -> status $got (want $want), stderr:"; cat "$tmp/err"; fail=1
  else
    echo "ok: $* -> $got"
  fi
}
cat >"$tmp/good.toml" <<'TOML'
[particle]
capillary = 0.3
mesh_level = 1
h0 = 2.5
[fronttrack]
domain = [6.0, 5.0, 4.0]
cells = [12, 10, 8]
[run]
t_end = 0.05
output_interval = 0.025
snapshot_interval = 0.0
TOML
printf '[particle]\ncapilary = 0.3\n' >"$tmp/unknown_key.toml"
printf '[partikel]\ncapillary = 0.3\n' >"$tmp/unknown_table.toml"
printf '[particle]\ncapillary = "big"\n' >"$tmp/wrong_type.toml"
printf '[particle]\ncapillary = -1.0\n' >"$tmp/negative_ca.toml"
printf '[particle]\nradius = -1.0\n' >"$tmp/negative_radius.toml"
printf '[particle]\nh0 = 0.9\n' >"$tmp/touching.toml"
printf '[particle]\nmesh_level = 9\n' >"$tmp/level.toml"
printf '[particle\ncapillary = 0.3\n' >"$tmp/malformed.toml"
expect 2 "particle.capilary" run "$tmp/unknown_key.toml" --out "$tmp/o"
expect 2 "partikel" run "$tmp/unknown_table.toml" --out "$tmp/o"
expect 2 "particle.capillary" run "$tmp/wrong_type.toml" --out "$tmp/o"
expect 2 "particle.capillary" run "$tmp/negative_ca.toml" --out "$tmp/o"
expect 2 "particle.radius" run "$tmp/negative_radius.toml" --out "$tmp/o"
expect 2 "particle.h0" run "$tmp/touching.toml" --out "$tmp/o"
expect 2 "particle.mesh_level" run "$tmp/level.toml" --out "$tmp/o"
expect 2 "parse error" run "$tmp/malformed.toml" --out "$tmp/o"
expect 2 "no such file\|cannot open\|not found" run "$tmp/missing.toml" --out "$tmp/o"
expect 2 "particle.capillary" run "$tmp/good.toml" --out "$tmp/o" --set particle.capillary=-2
expect 2 "unknown option" run "$tmp/good.toml" --bogus
expect 0 "" run "$tmp/good.toml" --out "$tmp/run" --quiet
[ -s "$tmp/run/diagnostics.h5" ] || { echo "FAIL: no diagnostics.h5"; fail=1; }
[ $fail -eq 0 ] && echo "cli: all passed"
exit $fail
