#!/bin/sh
# Bad input to the drawing commands: `ancf ARGS...` (with OUT in them replaced by a fresh
# empty directory) must exit with status 2, print a line containing EXPECTED on stderr and
# leave the output directory empty (no partial or temporary files).
# usage: run_bad.sh ANCF EXPECTED ARGS...
set -u
exe=$1 expected=$2
shift 2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/out"
args=""
for a in "$@"; do
    a=$(printf '%s' "$a" | sed "s|OUT|$tmp/out|g")
    args="$args '$a'"
done
eval "\"$exe\" $args" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
rc=$?
status=0
if [ "$rc" -ne 2 ]; then
    echo "ancf $*: exit status $rc, expected 2"
    status=1
fi
if ! grep -qF -- "$expected" "$tmp/stderr"; then
    echo "ancf $*: stderr lacks '$expected':"
    cat "$tmp/stderr"
    status=1
fi
if [ -n "$(ls -A "$tmp/out")" ]; then
    echo "ancf $*: left files behind:"
    ls -la "$tmp/out"
    status=1
fi
[ "$status" -eq 0 ] && echo "ok: $(head -n1 "$tmp/stderr")"
exit $status
