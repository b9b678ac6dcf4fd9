#!/usr/bin/env bash
# Sets up a Debian 12 machine for ancf, builds it and runs it: `./build.sh run` (the default
# scene) or `./build.sh test` (all test suites, plus unit and verify under ASan/UBSan).
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential meson ninja-build pkg-config clang libclang-rt-14-dev
          libcjson-dev libsuitesparse-dev
          liblapack-dev libblas-dev liblapacke-dev libarpack2-dev
          libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev libpng-dev libfreetype-dev
          libedit-dev tmux)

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

# A bounded libFuzzer run of the scene loader (clang, ASan/UBSan), seeded with the shipped and
# bad-input scenes; the corpus lives in the build directory. A crash fails the test run.
fuzz() {
    CC=clang build build-fuzz -Dfuzz=true -Db_sanitize=address,undefined -Db_lundef=false \
        -Dbuildtype=debugoptimized -Dtests=false
    local corpus=build-fuzz/corpus-scene
    mkdir -p "$corpus"
    cp scenes/*.json tests/bad-input/cases/*.json "$corpus"/
    if ./build-fuzz/tests/fuzz/fuzz_scene -max_total_time="${FUZZ_SECONDS:-60}" -timeout=10 \
        -rss_limit_mb=2048 -print_final_stats=1 "$corpus" > build-fuzz/fuzz-scene.log 2>&1; then
        echo "fuzz_scene: $(grep -E 'stat::number_of_executed_units' build-fuzz/fuzz-scene.log | awk '{print $2}') runs, no crash"
        PASSED=$((PASSED + 1))
    else
        tail -40 build-fuzz/fuzz-scene.log
        FAILED=$((FAILED + 1))
    fi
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
    fuzz
    echo "$PASSED passed, $FAILED failed"
    [ "$FAILED" -eq 0 ]
    ;;
*)
    echo "usage: ./build.sh run | test" >&2
    exit 2
    ;;
esac
