#!/bin/sh
# The dynamic study's CSV (study.csv) when it cannot be written: the run itself completes, but
# `ancf run` exits with status 1, says exactly "run: cannot write FILE: REASON" on stderr, leaves
# no partial or temporary file, and keeps the previous good file. Checked for a directory
# without write permission (as root: run as the user nobody via setpriv, else that part is
# skipped) and for a path through a regular file (any user). usage: run_csv_unwritable.sh ANCF SCENE
set -u
exe=$1 scene=$2
case $exe in /*) ;; *) exe=$PWD/$exe ;; esac
tmp=$(mktemp -d) || exit 1
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
chmod 755 "$tmp"
cp "$scene" "$tmp/scene.json" && chmod 644 "$tmp/scene.json" || exit 1
status=0
fail() { echo "$*"; status=1; }

# expect_failure LABEL CSV REASON [RUNNER...]: a run whose CSV write fails
expect_failure() {
    label=$1 csv=$2 reason=$3
    shift 3
    "$@" "$exe" run "$tmp/scene.json" --set "study.csv=$csv" --set study.t_end=0.05 \
        >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
    rc=$?
    [ "$rc" -eq 1 ] || fail "$label: exit status $rc, expected 1"
    grep -q '^dynamic: reached t = 0.05 s' "$tmp/stdout" || fail "$label: the run did not complete"
    printf 'run: cannot write %s: %s\n' "$csv" "$reason" >"$tmp/expected"
    if ! cmp -s "$tmp/expected" "$tmp/stderr"; then
        fail "$label: stderr differs:"
        diff -u "$tmp/expected" "$tmp/stderr"
    fi
}

# a good file first
mkdir "$tmp/out"
"$exe" run "$tmp/scene.json" --set "study.csv=$tmp/out/series.csv" >/dev/null 2>"$tmp/stderr" </dev/null ||
    fail "the first run (writable directory) failed: $(cat "$tmp/stderr")"
head -n 1 "$tmp/out/series.csv" 2>/dev/null | grep -q '^t,kinetic,strain,gravity,work,total,drift' ||
    fail "the first run wrote no CSV"
cp "$tmp/out/series.csv" "$tmp/good.csv" 2>/dev/null

# 1. a path through a regular file: nothing can be created there, whoever runs it
: >"$tmp/plain"
expect_failure "through a file" "$tmp/plain/series.csv" "Not a directory"
[ ! -e "$tmp/plain/series.csv" ] || fail "through a file: a file was created"

# 2. a directory without write permission: the previous file stays, nothing else appears
chmod 555 "$tmp/out"
as=
if [ "$(id -u)" -eq 0 ]; then
    as="setpriv --reuid=65534 --regid=65534 --clear-groups --"
    if ! command -v setpriv >/dev/null 2>&1 || ! $as "$exe" --version >/dev/null 2>&1; then
        echo "unwritable directory: skipped (running as root, and the user nobody cannot run $exe)"
        as=skip
    fi
fi
if [ "$as" != skip ]; then
    # shellcheck disable=SC2086 # $as: the setpriv command words, or nothing
    expect_failure "unwritable directory" "$tmp/out/series.csv" "Permission denied" $as
    cmp -s "$tmp/good.csv" "$tmp/out/series.csv" || fail "unwritable directory: the previous file changed"
    [ "$(ls -A "$tmp/out")" = "series.csv" ] || fail "unwritable directory: left behind: $(ls -A "$tmp/out")"
fi
[ $status -eq 0 ] || { echo "--- stdout"; cat "$tmp/stdout"; }
exit $status
