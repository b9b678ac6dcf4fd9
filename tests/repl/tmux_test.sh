#!/bin/sh
# The REPL on a terminal, driven through tmux (send-keys, capture-pane): banner and prompt, Tab
# completion of a command and of a scene key, history recall with the up arrow, Ctrl-C at the
# prompt, Ctrl-C during a long solve returning to the prompt with the state kept, Ctrl-C during
# `run until T`, the history file. Exit 77 (skipped) when tmux is missing. usage: tmux_test.sh ANCF
set -u
exe=$1
case $exe in /*) ;; *) exe=$PWD/$exe ;; esac
command -v tmux >/dev/null 2>&1 || { echo "tmux is missing: skipped"; exit 77; }
tmp=$(mktemp -d) || exit 1
sock="ancf-repl-test-$$"
T() { tmux -L "$sock" -f /dev/null "$@"; }
cleanup() { T kill-server >/dev/null 2>&1; rm -rf "$tmp"; }
trap cleanup EXIT
mkdir "$tmp/home" "$tmp/subdir"
: >"$tmp/my-scene.json"
fails=0

screen() { T capture-pane -p -t repl -S -60; }
# wait_for TEXT SECONDS: until the screen shows TEXT (fixed string)
wait_for() {
    i=0
    while [ "$i" -lt $(($2 * 10)) ]; do
        screen | grep -qF -- "$1" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}
# the line of the cursor (the prompt line being edited)
current_line() { T display -p -t repl '#{cursor_y}' | { read -r y; screen_now | sed -n "$((y + 1))p"; }; }
screen_now() { T capture-pane -p -t repl; }
ok() { echo "ok   $1"; }
fail() { echo "FAIL $1"; echo "---- screen:"; screen; fails=$((fails + 1)); }
expect() { if wait_for "$2" "${3:-10}"; then ok "$1"; else fail "$1 (no '$2' on the screen)"; fi; }
expect_line() { # expect_line NAME TEXT: the cursor's line is exactly TEXT (trailing blanks aside)
    i=0
    while [ "$i" -lt 50 ]; do
        [ "$(current_line | sed 's/ *$//')" = "$2" ] && { ok "$1"; return; }
        sleep 0.1
        i=$((i + 1))
    done
    fail "$1 (the line is '$(current_line)', expected '$2')"
}

T new-session -d -s repl -x 160 -y 50 "cd '$tmp' && HOME='$tmp/home' '$exe'; echo REPL-ENDED status \$?; sleep 30"
expect "banner" "planar ANCF beams (Gerstmayr & Irschik 2008); scene cantilever-tip-load"
expect "hint" "type 'help' for the commands"
expect_line "prompt" "ancf>"

T send-keys -t repl "sol" Tab
expect_line "Tab completes a command" "ancf> solve"
T send-keys -t repl C-u "set beam.el" Tab
expect_line "Tab completes a scene key" "ancf> set beam.elements"
T send-keys -t repl C-u "set beam.sec" Tab
expect_line "Tab completes a key one level at a time" "ancf> set beam.section."
cursor_after() { # cursor_after NAME TEXT: the cursor stands right after TEXT (no space added)
    x=$(T display -p -t repl '#{cursor_x}')
    if [ "$x" -eq "${#2}" ]; then ok "$1"; else fail "$1 (cursor at column $x, expected ${#2})"; fi
}
cursor_after "no space after a key's component" "ancf> set beam.section."
T send-keys -t repl C-u "load my-s" Tab
expect_line "Tab completes a file name" "ancf> load my-scene.json"
cursor_after "a space after a file name" "ancf> load my-scene.json "
T send-keys -t repl C-u "save sub" Tab
expect_line "Tab completes a directory" "ancf> save subdir/"
cursor_after "no space after a directory" "ancf> save subdir/"
T send-keys -t repl C-u "set beam.formulation berz" Tab
expect_line "Tab completes a value" "ancf> set beam.formulation berzeri-shabana"
T send-keys -t repl C-u "set beam.elements 300" Enter
expect "set runs" "beam.elements = 300"
T send-keys -t repl "set study.linear_solver dense" Enter
expect "set a string value" 'study.linear_solver = "dense"'

T send-keys -t repl Up
expect_line "up arrow recalls the last command" "ancf> set study.linear_solver dense"
T send-keys -t repl Up
expect_line "up arrow again recalls the one before" "ancf> set beam.elements 300"
T send-keys -t repl C-u "abc def" C-c
sleep 0.3
expect_line "Ctrl-C at the prompt gives a fresh prompt" "ancf>"

# a long solve (300 elements with the dense LAPACK solver: about 1 s per load step here)
T send-keys -t repl "solve" Enter
expect "progress bar with rate and ETA" "steps/s  ETA" 30
if wait_for "load factor 0.1" 60; then ok "the solve advances"; else fail "the solve does not advance"; fi
T send-keys -t repl C-c
expect "Ctrl-C stops the solve" "solve: interrupted; kept the last converged state at load factor" 60
expect_line "back at the prompt" "ancf>"
T send-keys -t repl "show state" Enter
expect "the state is kept" ", interrupted"
if screen | grep -q "state: static, load factor 0\.[1-9][0-9]*, interrupted"; then ok "kept a converged load factor > 0"; else fail "kept load factor"; fi
T send-keys -t repl "show settings" Enter
expect "the settings are kept" "study.linear_solver=dense"
# a long dynamic run (`run until T` on the scene turned dynamic), Ctrl-C keeps the last step
T send-keys -t repl "set beam.elements 64" Enter
T send-keys -t repl "set loads[0].value [0, -1000]" Enter
T send-keys -t repl 'set study {"type": "dynamic", "dt": 1e-5, "t_end": 1, "output_every": 1}' Enter
expect "the study is dynamic" 'study = {"type": "dynamic"'
T send-keys -t repl "run until 1000" Enter
expect "run shows a progress bar" "steps/s  ETA" 30
T send-keys -t repl C-c
expect "Ctrl-C stops the run" "the series ends at the last completed step" 60
expect_line "back at the prompt after run" "ancf>"
T send-keys -t repl "quit" Enter
expect "quit leaves with status 0" "REPL-ENDED status 0"
if grep -q "show" "$tmp/home/.ancf_history" 2>/dev/null; then ok "history file under HOME"; else fail "no history file"; fi

echo "$fails failed"
[ "$fails" -eq 0 ]
