#!/bin/sh
# Runs `ancf -c COMMAND` (default scene, in an empty directory) and checks that it exits with
# status 2 and prints exactly the lines of EXPECTED on stderr (the command's message, then the
# "-c:1: stopped at ..." line). usage: run_bad.sh ANCF EXPECTED COMMAND
# With ANCF_UPDATE_EXPECTED=1 the actual stderr is written to EXPECTED instead (review it).
set -u
exe=$1 expected=$2 command=$3
case $exe in /*) ;; *) exe=$PWD/$exe ;; esac
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && HOME="$tmp" "$exe" -c "$command" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null)
rc=$?
if [ "${ANCF_UPDATE_EXPECTED:-0}" = 1 ]; then
    mkdir -p "$(dirname "$expected")"
    cp "$tmp/stderr" "$expected"
    echo "updated $expected"
    exit 0
fi
status=0
if [ "$rc" -ne 2 ]; then
    echo "ancf -c '$command': exit status $rc, expected 2"
    status=1
fi
if ! cmp -s "$expected" "$tmp/stderr"; then
    echo "ancf -c '$command': stderr differs from $expected:"
    diff -u "$expected" "$tmp/stderr"
    status=1
fi
exit $status
