#!/usr/bin/env python3
"""Scenes sized to a tolerance (the scene's "accuracy" key, issue 9): the mesh (or step) the
program chooses is checked independently of its own error estimates. Cantilever (Table 1 of
Gerstmayr & Irschik 2008) at 1e-6 and 1e-8 on the tip: the chosen mesh's actual error against
the extensible elastica (`ancf reference`) is below the tolerance and the next coarser mesh's
above it (both by `ancf run --set beam.elements=N` of the same scene without the accuracy
key). Flexible pendulum (8 elements, t_end 0.2 s): the chosen dt meets 1e-4 on the tip
against a run with a 256x smaller step, and the next larger step (one step fewer) does not.
An unreachable tolerance fails clearly with exit status 1 without running the study.
Usage: test_accuracy.py ANCF SCENES_DIR"""
import atexit
import json
import math
import os
import shutil
import subprocess
import sys

from verify_checks import check, finish
import tempfile

ANCF, SCENES = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp(prefix="ancf-accuracy-")
atexit.register(shutil.rmtree, tmp, ignore_errors=True)



def ancf(*args, expect=0):
    out = subprocess.run([ANCF, *args], capture_output=True, text=True, timeout=600)
    if out.returncode != expect:
        print(out.stdout[-2000:], out.stderr[-2000:])
        raise SystemExit(f"ancf {' '.join(args)} exited {out.returncode}, expected {expect}")
    return out


def run_json(*args):
    return json.loads(ancf(*args).stdout)


def write_scene(name, scene):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        json.dump(scene, f, indent=2)
    return path


def tip(result):
    return result["end"]["position"]


# --- cantilever: the mesh chosen for 1e-6 and 1e-8 on the tip ------------------------------
accuracy_scene = f"{SCENES}/cantilever-accuracy.json"
with open(accuracy_scene) as f:
    scene = json.load(f)
check("elements" not in scene["beam"] and scene["accuracy"]["quantity"] == "tip",
      "cantilever-accuracy.json leaves beam.elements to the accuracy key on the tip")
fixed = dict(scene)
del fixed["accuracy"]  # the same beam, for runs at a given mesh
fixed_scene = write_scene("cantilever-fixed.json", fixed)
ref = run_json("reference", accuracy_scene, "--json")
check(ref["reference"] == "extensible-elastica", "the reference is the extensible elastica")
ref_tip = ref["end"]["position"]


def actual_error(n):
    return math.dist(tip(run_json("run", fixed_scene, "--set", f"beam.elements={n}", "--json")), ref_tip)


# 1e-8: the finest doubling run needs tolerance / 10 (128 elements) before the choice, so the
# extrapolation is accurate enough to tell 44 from 43 elements (errors 9.2e-9 and 1.02e-8)
for tol in (1e-6, 1e-8):
    d = run_json("run", accuracy_scene, "--set", f"accuracy.tolerance={tol:g}", "--json")
    a = d["accuracy"]
    check(a["reached"] and a["sized"] == "elements", f"tol {tol:g}: reached, elements sized")
    n = a["elements"]
    check(d["elements"] == n, f"tol {tol:g}: the study ran with the chosen {n} elements")
    err_n, err_c = actual_error(n), actual_error(n - 1)
    print(f"     tol {tol:g}: {n} elements, estimate {a['estimated_error']:.4g}, order {a['order']:.3g}, "
          f"{a['n_runs']} runs in {a['time_s']:.3f} s; actual error {err_n:.4g} ({n} elements), "
          f"{err_c:.4g} ({n - 1} elements)")
    check(err_n < tol < err_c, f"tol {tol:g}: actual error of {n} elements {err_n:.4g} < {tol:g} < "
          f"{err_c:.4g} of {n - 1} elements")
    check(math.dist(tip(d), tip(run_json("run", fixed_scene, "--set", f"beam.elements={n}", "--json"))) == 0,
          f"tol {tol:g}: the study's result is that of {n} elements")
    check(a["n_runs"] <= 10, f"tol {tol:g}: {a['n_runs']} sizing runs (at most 10)")
    check(a.get("reference") == "extensible elastica" and abs(a["actual_error"] - err_n) <= 1e-3 * err_n,
          f"tol {tol:g}: the reported check against the elastica agrees ({a['actual_error']:.4g})")

# text report
out = ancf("run", accuracy_scene).stdout
check("accuracy: tip within 1e-06 m: 17 elements" in out and "actual error against the extensible elastica" in out,
      "text report names the choice and the check against the elastica")

# --- the pendulum: dt chosen for 1e-4 on the tip at t = 0.2 s -------------------------------
with open(f"{SCENES}/flexible-pendulum.json") as f:
    pend = json.load(f)
pend["beam"]["elements"] = 8
pend["study"]["t_end"] = 0.2
del pend["study"]["dt"]
pend["accuracy"] = {"quantity": "tip", "tolerance": 1e-4}
pend_acc = write_scene("pendulum-accuracy.json", pend)
fixed_pend = dict(pend)
del fixed_pend["accuracy"]
fixed_pend["study"] = dict(pend["study"], dt=0.2, output_every=0.2)
pend_fixed = write_scene("pendulum-fixed.json", fixed_pend)


def pendulum_tip(steps):
    return tip(run_json("run", pend_fixed, "--set", f"study.dt={0.2 / steps!r}", "--json"))


d = run_json("run", pend_acc, "--json")
a = d["accuracy"]
check(a["reached"] and a["sized"] == "dt", "pendulum: reached, dt sized")
steps, dt = a["steps"], a["dt"]
check(abs(dt * steps - 0.2) < 1e-12 and d["dt"] == dt and d["completed"], f"pendulum: the study ran with dt {dt:.6g} s")
fine = pendulum_tip(256 * steps)
finer = pendulum_tip(512 * steps)
check(math.dist(fine, finer) < 1e-3 * 1e-4, f"pendulum: the fine reference has converged ({math.dist(fine, finer):.2g})")
err_n, err_c = math.dist(pendulum_tip(steps), fine), math.dist(pendulum_tip(steps - 1), fine)
print(f"     pendulum: dt {dt:.6g} s ({steps} steps), estimate {a['estimated_error']:.5g}, order {a['order']:.3g}, "
      f"{a['n_runs']} runs; actual error {err_n:.5g}, with {steps - 1} steps {err_c:.5g}")
# one step more or fewer changes the error by about 2 / steps (4 % here): the estimate must be
# right to about that, which the check below shows
check(err_n < 1e-4 < err_c, f"pendulum: actual error {err_n:.5g} < 1e-4 < {err_c:.5g} with one step fewer")
check(abs(a["estimated_error"] - err_n) < 0.01 * 1e-4, "pendulum: the estimate agrees with the actual error to 1 %")

# --- unreachable: 1e-14 with at most 64 elements -------------------------------------------
out = ancf("run", accuracy_scene, "--set", "accuracy.tolerance=1e-14", "--set", "accuracy.max_elements=64",
           "--json", expect=1)
a = json.loads(out.stdout)["accuracy"]
check(not a["reached"] and "1e-14" in a["why"] and "64 elements" in a["why"] and "best estimate" in a["why"],
      "unreachable 1e-14 / 64 elements: reported with the limit and the best estimate")
check("(the study was not run)" in out.stderr and "scene" not in json.loads(out.stdout),
      "unreachable: exit status 1, the study not run")
print("     " + out.stderr.strip())

# --- overrides of the key --------------------------------------------------------------------
out = ancf("run", accuracy_scene, "--set", "accuracy.tolerance=-1", expect=2)
check(out.stderr.strip() == "--set accuracy.tolerance: expected a positive number, got -1",
      "--set accuracy.tolerance=-1 is rejected as --set")

finish()
