#!/usr/bin/env python3
"""Runs every benchmark of the project (the meson benchmark() targets, one at a time on an
otherwise idle machine) and records their output with the machine, compiler and commit in
benchmark/results/MACHINE.md. Usage: benchmark/run.py [BUILD_DIR] (default build; it must be
configured and built, e.g. by ./build.sh bench, which runs this script)."""
import datetime
import json
import os
import platform
import re
import subprocess
import sys
import time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build"))


def sh(*cmd):
    return subprocess.run(cmd, capture_output=True, text=True, cwd=root).stdout.strip()


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


cpus = os.cpu_count() or 1
model = cpu_model()
slug = re.sub(r"[^a-z0-9]+", "-", f"{model} {cpus}cpu".lower()).strip("-")
benches = json.loads(sh("meson", "introspect", "--benchmarks", build) or "[]")
options = json.loads(sh("meson", "introspect", "--buildoptions", build) or "[]")
buildtype = next((o["value"] for o in options if o["name"] == "buildtype"), "?")
if not benches:
    sys.exit(f"no benchmarks in {build} (configure with tests enabled and build first)")

lines = [f"# Benchmarks on {model}, {cpus} CPUs",
         "",
         f"- date: {datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}",
         f"- commit: {sh('git', 'rev-parse', '--short', 'HEAD')} {sh('git', 'log', '-1', '--format=%s')[:80]}",
         f"- system: {platform.system()} {platform.release()}, {platform.libc_ver()[0]} {platform.libc_ver()[1]}",
         f"- compiler: {sh('cc', '--version').splitlines()[0] if sh('cc', '--version') else 'unknown'}",
         f"- build: {os.path.relpath(build, root)}, meson buildtype {buildtype}",
         f"- regenerate: `./build.sh bench` (or `benchmark/run.py BUILD_DIR`); each benchmark runs alone, in order",
         ""]
failed = 0
for b in benches:
    cmd = b["cmd"]
    env = dict(os.environ)
    env.update(b.get("env") or {})
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=b.get("workdir") or build, env=env,
                           timeout=b.get("timeout") or 900)
        rc, out = p.returncode, p.stdout + (p.stderr if p.returncode else "")
    except subprocess.TimeoutExpired as e:
        rc, out = "timeout", (e.stdout or b"").decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
    wall = time.monotonic() - t0
    shown = " ".join(os.path.relpath(c, root) if os.path.isabs(c) and c.startswith(root) else c for c in cmd)
    lines += [f"## {b['name']}", "", f"`{shown}` — exit {rc}, {wall:.1f} s wall", "", "```", out.rstrip(), "```", ""]
    print(f"{b['name']}: exit {rc}, {wall:.1f} s", flush=True)
    failed += rc != 0

path = os.path.join(root, "benchmark", "results", slug + ".md")
tmp = path + ".tmp"
with open(tmp, "w") as f:
    f.write("\n".join(lines))
os.replace(tmp, path)
print(f"wrote {os.path.relpath(path, root)}")
sys.exit(1 if failed else 0)
