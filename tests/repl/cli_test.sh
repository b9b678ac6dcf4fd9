#!/bin/sh
# The REPL's command-line forms: ancf -c "CMD; CMD", ancf SCRIPT.ancf (stop at the first
# failing command with its line and a non-zero status), ancf SCENE.json, piped stdin, and REPL
# commands given as batch commands. usage: cli_test.sh ANCF SOURCE_ROOT
set -u
exe=$1 root=$2
case $exe in /*) ;; *) exe=$PWD/$exe ;; esac
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
ln -s "$root/scenes" scenes
export HOME="$tmp"
fails=0

# check NAME EXPECTED_STATUS PATTERN_FILE_OR_EMPTY -- runs "$@" after the marker
check() {
    name=$1 want=$2 stream=$3 pattern=$4
    shift 4
    "$@" >out 2>err </dev/null
    rc=$?
    if [ "$rc" -ne "$want" ]; then
        echo "FAIL $name: exit status $rc, expected $want"; cat out err; fails=$((fails + 1)); return
    fi
    if [ -n "$pattern" ] && ! grep -qF -- "$pattern" "$stream"; then
        echo "FAIL $name: $stream lacks: $pattern"; cat out err; fails=$((fails + 1)); return
    fi
    echo "ok   $name"
}

check "help lists the REPL commands" 0 out "  probe      position, displacement, rotation, N, M at points" "$exe" -c help
check "help in the REPL has no 'ancf ' prefix" 0 out "usage: set KEY VALUE" "$exe" -c "help set"
check "help on the command line has it" 0 out "usage: ancf run [SCENE]" "$exe" help run
check "-c runs commands" 0 out "end (s = 2 m):" "$exe" -c "solve; probe end"
check "-c stops at the first failure" 2 err "-c:1: stopped at 'sovle' (exit status 2)" "$exe" -c "show state; sovle; probe end"
if grep -q "end (s = 2 m)" out; then echo "FAIL -c ran a command after the failure"; fails=$((fails + 1)); fi
check "-c reports the line" 2 err "-c:3: stopped at 'set beam.elements 0'" "$exe" -c "show state
reset
set beam.elements 0"

cat >fail.ancf <<'X'
# a script whose 4th line fails
set beam.elements 4
solve
set beam.elements 0
probe end
X
check "script stops at its failing line" 2 err "fail.ancf:4: stopped at 'set beam.elements 0' (exit status 2)" "$exe" fail.ancf
check "script's message first" 2 err "set beam.elements: expected an integer >= 1, got 0" "$exe" fail.ancf
printf 'set supports []\nsolve\nshow state\n' >unstable.ancf
check "script: a solver failure is status 1" 1 err "unstable.ancf:2: stopped at 'solve' (exit status 1)" "$exe" unstable.ancf
printf 'show state\nquit\nsovle\n' >quit.ancf
check "script: quit ends it with status 0" 0 out "state: reference" "$exe" quit.ancf
printf 'solve\nprobe end\n' >noext
check "a script without the .ancf extension" 0 out "end (s = 2 m):" "$exe" noext

check "ancf SCENE.json with stdin not a terminal" 0 "" "" "$exe" scenes/cantilever-tip-load.json
if [ -s out ]; then echo "FAIL no banner or prompt expected without a terminal"; cat out; fails=$((fails + 1)); fi
check "ancf SCENE.json -c" 0 out "scene cantilever-tip-load from scenes/cantilever-tip-load.json, 0 settings" \
    "$exe" scenes/cantilever-tip-load.json -c show
printf '{"beam": {"elements": 4}}\n' >bad.json
check "ancf BAD.json" 2 err "bad.json:1: beam: missing required key 'geometry'" "$exe" bad.json
check "ancf MISSING.json" 2 err "missing.json: cannot open: No such file or directory" "$exe" missing.json
check "ancf alone, stdin at its end" 0 "" "" "$exe"
check "a REPL command given as a batch command" 2 err "set: a REPL command" "$exe" set beam.elements 4
check "batch did-you-mean" 2 err "unknown command 'sovle' (did you mean 'solve'?)" "$exe" sovle
check "an unknown option" 2 err "unknown command '--frobnicate'" "$exe" --frobnicate
check "-c without commands" 2 err "-c needs the commands" "$exe" -c

# piped stdin: the REPL goes on after errors; the status is that of the last failure
printf 'sovle\nshow state\n' | "$exe" >out 2>err
rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "state: reference" out || ! grep -q "did you mean 'solve'" err; then
    echo "FAIL piped REPL: status $rc"; cat out err; fails=$((fails + 1))
else
    echo "ok   piped REPL goes on after an error"
fi
printf 'show state\n' | "$exe" >out 2>err
if [ $? -ne 0 ] || [ "$(cat out)" != "state: reference" ]; then
    echo "FAIL piped REPL output is not clean:"; cat out err; fails=$((fails + 1))
else
    echo "ok   piped REPL prints no prompt or banner"
fi

echo "$fails failed"
[ "$fails" -eq 0 ]
