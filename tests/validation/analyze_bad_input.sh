#!/usr/bin/env bash
# Command-line contract of caps_analyze: bad input exits 2 with one line on stderr, a run marked
# ok without its diagnostics exits 1, a valid manifest exits 0. Usage: analyze_bad_input.sh BINARY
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
  if [ "$got" -ne "$want" ] || ! grep -q -- "$pattern" "$tmp/err" "$tmp/out" || { [ "$want" -ne 0 ] && [ "$lines" -ne 1 ]; }; then
    echo "FAIL: $* -> status $got (want $want), stderr:"; cat "$tmp/err"; fail=1
  else
    echo "ok: $* -> $got"
  fi
}
printf 'id\tdir\tstatus\n' >"$tmp/empty.tsv"
printf 'id\tstatus\n' >"$tmp/no_dir.tsv"
printf 'id\tdir\tstatus\nrun1\truns/run1\n' >"$tmp/short_row.tsv"
printf 'id\tdir\tstatus\nrun1\truns/run1\tok\n' >"$tmp/missing_ok.tsv"
printf 'id\tdir\tstatus\nrun1\truns/run1\tunsupported\n' >"$tmp/missing_unsupported.tsv"
expect 2 "no manifest given"
expect 2 "cannot open" "$tmp/nonexistent.tsv"
expect 2 "header must name" "$tmp/no_dir.tsv"
expect 2 "short_row.tsv:2: 2 columns" "$tmp/short_row.tsv"
expect 2 "unknown option --bogus" "$tmp/empty.tsv" --bogus
expect 2 "window must be > 0" "$tmp/empty.tsv" --window -1
expect 2 "not a number" "$tmp/empty.tsv" --heights 1.5,x
expect 1 "missing for a run marked ok" "$tmp/missing_ok.tsv" --out "$tmp/a.json"
expect 0 "1 runs, 0 points" "$tmp/missing_unsupported.tsv" --out "$tmp/a.json"
expect 0 "0 runs" "$tmp/empty.tsv" --out "$tmp/a.json"
exit $fail
