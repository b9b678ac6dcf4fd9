#!/usr/bin/env bash
# Sets up a Debian 12 machine for ancf, builds it and runs it: `./build.sh run` (the default
# scene), `./build.sh test` (all test suites, plus unit and verify under ASan/UBSan and under
# valgrind memcheck, and a bounded run of each fuzz target) or `./build.sh bench` (every
# benchmark, recorded per machine in benchmark/results/).
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential meson ninja-build pkg-config clang libclang-rt-14-dev
          libcjson-dev libsuitesparse-dev
          liblapack-dev libblas-dev liblapacke-dev libarpack2-dev
          libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev libpng-dev libfreetype-dev
          libedit-dev tmux valgrind)

install_packages() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    echo "installing: ${missing[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() { # build DIR [meson options...]
    local dir=$1; shift
    if [ ! -f "$dir/build.ninja" ]; then
        meson setup "$dir" -Dwerror=true "$@"
    fi
    ninja -C "$dir"
}

# Runs meson test and adds its Ok/Fail counts to the totals.
PASSED=0 FAILED=0
run_tests() { # run_tests DIR [meson test args...]
    local dir=$1; shift
    local log rc=0
    log=$(mktemp)
    meson test -C "$dir" --print-errorlogs "$@" 2>&1 | tee "$log" || rc=$?
    local ok fail
    ok=$(awk '/^Ok:/ {print $2}' "$log" | tail -n1)
    fail=$(awk '/^(Fail|Timeout|Unexpected Pass):/ {s += $NF} END {print s + 0}' "$log")
    PASSED=$((PASSED + ${ok:-0}))
    FAILED=$((FAILED + ${fail:-0}))
    rm -f "$log"
    [ "$rc" -eq 0 ] || FAILED=$((FAILED > 0 ? FAILED : 1))
}

# fuzz_target NAME TIMEOUT SEED...: a bounded libFuzzer run (FUZZ_SECONDS, default 60) of
# build-fuzz/tests/fuzz/fuzz_NAME on the corpus build-fuzz/corpus-NAME, seeded with the given
# files. A crash, leak, sanitizer report or an input slower than TIMEOUT s fails the test run;
# the input is saved as build-fuzz/crash-NAME-* (README, Tests: reproduce and add it as a case).
fuzz_target() {
    local name=$1 timeout=$2
    shift 2
    local corpus=build-fuzz/corpus-$name log=build-fuzz/fuzz-$name.log
    mkdir -p "$corpus"
    cp "$@" "$corpus"/
    if ./build-fuzz/tests/fuzz/fuzz_"$name" -max_total_time="${FUZZ_SECONDS:-60}" -timeout="$timeout" \
        -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/crash-"$name"- \
        "$corpus" > "$log" 2>&1; then
        echo "fuzz_$name: $(awk '/stat::number_of_executed_units/ {print $2}' "$log") runs," \
             "corpus $(find "$corpus" -type f | wc -l) inputs, no crash"
        PASSED=$((PASSED + 1))
    else
        tail -40 "$log"
        FAILED=$((FAILED + 1))
    fi
}

# The fuzz targets (clang, libFuzzer, ASan/UBSan): the scene loader seeded with the shipped and
# bad-input scenes, the REPL (tokenizer and dispatcher on a session) with the transcripts.
fuzz() {
    CC=clang build build-fuzz -Dfuzz=true -Db_sanitize=address,undefined -Db_lundef=false \
        -Dbuildtype=debugoptimized -Dtests=false
    fuzz_target scene 10 scenes/*.json tests/bad-input/cases/*.json
    fuzz_target repl 60 tests/repl/*.ancf tests/fuzz/repl-seeds/*.ancf
}

# Unit and verify suites under valgrind memcheck (meson test setup 'valgrind', tests/meson.build):
# the compiled test programs only (a wrapped script would run its interpreter under valgrind),
# without the ones README (Tests) names as too slow under valgrind or needing 80-bit long double.
VALGRIND_SKIP="linsolve_solve table5_proposed table5_berzeri_shabana dynamics_energy elastica-analytic"
valgrind_tests() {
    local names
    names=$(meson introspect build --tests | python3 -c '
import json, os, sys
skip, build = set(sys.argv[1].split()), os.path.realpath(sys.argv[2])
for t in json.load(sys.stdin):
    if {"ancf:unit", "ancf:verify"} & set(t["suite"]) and t["name"] not in skip \
            and os.path.realpath(t["cmd"][0]).startswith(build + os.sep):
        print(t["name"])' "$VALGRIND_SKIP" build)
    # shellcheck disable=SC2086 # one test name per word
    run_tests build --setup valgrind --no-rebuild $names
}

case "${1:-}" in
run)
    install_packages
    build build
    ./build/src/app/ancf run scenes/cantilever-tip-load.json
    ./build/src/app/ancf render scenes/cantilever-tip-load.json --field M --out build/cantilever.png
    ;;
test)
    install_packages
    build build
    run_tests build
    build build-sanitize -Db_sanitize=address,undefined -Dbuildtype=debugoptimized -Db_lundef=false
    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
        run_tests build-sanitize --suite unit --suite verify --timeout-multiplier 4
    valgrind_tests
    fuzz
    echo "$PASSED passed, $FAILED failed"
    [ "$FAILED" -eq 0 ]
    ;;
bench)
    # every benchmark, one at a time, recorded in benchmark/results/MACHINE.md (run it on an
    # otherwise idle machine)
    install_packages
    build build
    ./benchmark/run.py build
    ;;
*)
    echo "usage: ./build.sh run | test | bench" >&2
    exit 2
    ;;
esac
