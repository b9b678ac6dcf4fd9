#!/bin/sh
# OSMesa and EGL (surfaceless, llvmpipe) must give identical pixels: renders the same
# command with both backends and compares exactly. Skips (77) when either backend is missing
# or cannot create a context.
# usage: run_backends.sh TOOL ANCF OUT_DIR NAME ARGS...
set -u
tool=$1 exe=$2 out_dir=$3 name=$4
shift 4
for b in osmesa egl; do
    "$tool" probe "$b" >/dev/null
    rc=$?
    [ "$rc" -eq 77 ] && { echo "backend $b unavailable: skipped"; exit 77; }
    [ "$rc" -ne 0 ] && exit "$rc"
done
mkdir -p "$out_dir" || exit 1
for b in osmesa egl; do
    "$exe" "$@" --backend "$b" --out "$out_dir/$name.$b.png" >/dev/null || { echo "ancf $* --backend $b failed"; exit 1; }
done
exec "$tool" identical "$out_dir/$name.osmesa.png" "$out_dir/$name.egl.png"
