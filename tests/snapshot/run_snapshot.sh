#!/bin/sh
# One golden-image test: runs `ancf ARGS... --out OUTDIR/NAME.png` and compares the image with
# snapshots/NAME.png by decoded pixels (snapshot_tool compare). Skips (77) only when no
# OpenGL context can be created. Regenerate the goldens with
#   ANCF_UPDATE_SNAPSHOTS=1 meson test -C build --suite snapshot     (then look at every image)
# usage: run_snapshot.sh TOOL ANCF GOLDEN_DIR OUT_DIR NAME ARGS...
set -u
tool=$1 exe=$2 golden_dir=$3 out_dir=$4 name=$5
shift 5
"$tool" probe >/dev/null
rc=$?
[ "$rc" -eq 77 ] && { echo "no OpenGL context: skipped"; exit 77; }
[ "$rc" -ne 0 ] && exit "$rc"
mkdir -p "$out_dir" || exit 1
actual="$out_dir/$name.png"
rm -f "$actual" "$out_dir/$name.diff.png"
"$exe" "$@" --out "$actual" || { echo "ancf $*: exit status $?"; exit 1; }
exec "$tool" compare "$golden_dir/$name.png" "$actual" "$out_dir/$name.diff.png"
