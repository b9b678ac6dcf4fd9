#!/bin/sh
# Runs the REPL transcript test NAME: `ancf --echo < NAME.ancf` (stdin not a terminal, stdout
# and stderr together) in a fresh directory holding a link to the project's scenes/, appends
# the files that the script's "# files: A B" lines name, and compares the whole with
# NAME.expected by compare_transcript (numbers to a relative 1e-6, "*" matches any token).
# usage: run_transcript.sh ANCF COMPARE SOURCE_ROOT TESTS_DIR NAME
# With ANCF_UPDATE_EXPECTED=1 the output is written to NAME.expected instead, keeping the old
# lines that still agree (and so their "*" wildcards); review the diff.
set -u
if [ $# -ne 5 ]; then
    echo "usage: $0 ANCF COMPARE SOURCE_ROOT TESTS_DIR NAME" >&2
    exit 2
fi
exe=$1 compare=$2 root=$3 dir=$4 name=$5
case $exe in /*) ;; *) exe=$PWD/$exe ;; esac
case $compare in /*) ;; *) compare=$PWD/$compare ;; esac
script="$dir/$name.ancf" expected="$dir/$name.expected"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
ln -s "$root/scenes" "$tmp/scenes"
mkdir "$tmp/home"
(cd "$tmp" && HOME="$tmp/home" "$exe" --echo <"$script" >"$tmp/out" 2>&1)
rc=$?
echo "exit status $rc" >>"$tmp/out"
for f in $(sed -n 's/^# files: *//p' "$script"); do
    echo "==> $f <==" >>"$tmp/out"
    if [ -f "$tmp/$f" ]; then cat "$tmp/$f" >>"$tmp/out"; else echo "(missing)" >>"$tmp/out"; fi
done
if [ "${ANCF_UPDATE_EXPECTED:-0}" = 1 ]; then
    "$compare" --update "$expected" "$tmp/out" && echo "updated $expected"
    exit $?
fi
if ! "$compare" "$expected" "$tmp/out"; then
    echo "--- full output of $name:"
    cat "$tmp/out"
    exit 1
fi
exit 0
