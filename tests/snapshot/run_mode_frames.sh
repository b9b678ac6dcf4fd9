#!/bin/sh
# Eigenmode animation: `ancf render EIGEN_SCENE --frames` writes one period as 24 frames
# PREFIX_000001.png .. PREFIX_000024.png, each a valid PNG of the requested size.
# usage: run_mode_frames.sh TOOL ANCF OUT_DIR SCENE
set -u
tool=$1 exe=$2 out=$3 scene=$4
"$tool" probe >/dev/null
rc=$?
[ "$rc" -eq 77 ] && { echo "no OpenGL context: skipped"; exit 77; }
[ "$rc" -ne 0 ] && exit "$rc"
rm -rf "$out" && mkdir -p "$out" || exit 1
"$exe" render "$scene" --frames --size 320x180 --out "$out" || exit 1
n=$(ls "$out" | grep -c '_0000[0-9][0-9]\.png$')
[ "$n" -eq 24 ] || { echo "expected 24 frames, found $n"; ls "$out"; exit 1; }
for f in "$out"/*_000001.png "$out"/*_000024.png; do
    head -c 8 "$f" | od -An -c | grep -q 'P   N   G' || { echo "$f is not a PNG"; exit 1; }
done
echo "24 frames written"
