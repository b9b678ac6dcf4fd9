#!/bin/sh
# An explicit run above the stability limit is not rejected, but `ancf run --json` must warn
# before the run, stop cleanly when the energy blows up (exit status 1, the reason on
# stderr), and print no NaN/Inf/null in its JSON. usage: run_unstable.sh ANCF SCENE
set -u
exe=$1 scene=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
"$exe" run "$scene" --json >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
rc=$?
status=0
fail() { echo "$*"; status=1; }
[ "$rc" -eq 1 ] || fail "exit status $rc, expected 1"
head -n 1 "$tmp/stderr" | grep -q '^warning: dt = .* is above the explicit stability limit 2/omega_max = ' ||
    fail "no stability warning before the run"
grep -q '^run: dynamic study stopped: energy grew without bound (unstable time step): ' "$tmp/stderr" ||
    fail "no clean stop with the reason (ANCF_ERR_BLOWUP's text)"
grep -q '"status":"energy blow-up"' "$tmp/stdout" || fail "JSON status is not 'energy blow-up'"
grep -q '"completed":false' "$tmp/stdout" || fail "JSON does not say completed false"
if grep -qi 'nan\|inf\|null' "$tmp/stdout"; then fail "non-finite values in the JSON"; fi
[ $status -eq 0 ] || { echo "--- stderr"; cat "$tmp/stderr"; }
exit $status
