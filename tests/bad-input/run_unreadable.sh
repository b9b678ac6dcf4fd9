#!/bin/sh
# A scene file that cannot be read (chmod 000) must be rejected by `ancf run` with exit status 2
# and exactly "FILE: cannot open: Permission denied" on stderr. Root reads any file, so as root
# the check runs as the user nobody (setpriv) when nobody can run the program; otherwise it is
# skipped (exit 77). usage: run_unreadable.sh ANCF GOOD_SCENE
set -u
exe=$1 good=$2
case $exe in /*) ;; *) exe=$PWD/$exe ;; esac
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
chmod 755 "$tmp"
scene=$tmp/unreadable.json
cp "$good" "$scene" && chmod 000 "$scene" || exit 1
as=
if [ "$(id -u)" -eq 0 ]; then
    as="setpriv --reuid=65534 --regid=65534 --clear-groups --"
    if ! command -v setpriv >/dev/null 2>&1 || ! $as "$exe" --version >/dev/null 2>&1; then
        echo "skipped: running as root (which can read a chmod 000 file) and the user nobody cannot run $exe"
        exit 77
    fi
fi
$as "$exe" run "$scene" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
rc=$?
status=0
[ "$rc" -eq 2 ] || { echo "exit status $rc, expected 2"; status=1; }
printf '%s: cannot open: Permission denied\n' "$scene" >"$tmp/expected"
if ! cmp -s "$tmp/expected" "$tmp/stderr"; then
    echo "stderr differs:"
    diff -u "$tmp/expected" "$tmp/stderr"
    status=1
fi
exit $status
