#!/bin/sh
# Runs `ancf run SCENE [ARGS...]` and checks that it exits with status 2 and prints exactly the
# line in EXPECTED on stderr. usage: run_case.sh ANCF SCENE EXPECTED [ARGS...]
# With ANCF_UPDATE_EXPECTED=1 the actual stderr is written to EXPECTED instead (review the diff).
set -u
if [ $# -lt 3 ]; then
    echo "usage: $0 ANCF SCENE EXPECTED [ARGS...]" >&2
    exit 2
fi
exe=$1 scene=$2 expected=$3
shift 3
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
"$exe" run "$scene" "$@" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
rc=$?
if [ "${ANCF_UPDATE_EXPECTED:-0}" = 1 ]; then
    cp "$tmp/stderr" "$expected"
    echo "updated $expected"
    exit 0
fi
status=0
if [ "$rc" -ne 2 ]; then
    echo "ancf run $scene $*: exit status $rc, expected 2"
    status=1
fi
if ! cmp -s "$expected" "$tmp/stderr"; then
    echo "ancf run $scene $*: stderr differs from $expected:"
    diff -u "$expected" "$tmp/stderr"
    status=1
fi
exit $status
