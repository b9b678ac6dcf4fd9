#!/usr/bin/env python3
"""`ancf study convergence` / `work-precision` against published and analytic results:
Table 1's errors against the elastica and order >= 4 (cantilever), the half circle
(proposed converges at order 4, Berzeri-Shabana levels off: Figs. 9-10), Richardson
extrapolation of a dynamic time-step sweep (two integrators, one limit), the work-precision
targets. Usage: test_studies.py ANCF SCENES_DIR"""
import json
import math
import subprocess
import sys

from verify_checks import check, finish

ANCF, SCENES = sys.argv[1], sys.argv[2]



def study(*args):
    out = subprocess.run([ANCF, "study", *args, "--json"], capture_output=True, text=True, timeout=600)
    if out.returncode != 0:
        print(out.stderr)
        raise SystemExit(f"ancf study {' '.join(args)} exited {out.returncode}")
    return json.loads(out.stdout)


def runs(curve):
    return {r.get("elements", r.get("dt")): r for r in curve["runs"]}


# --- Table 1: the error of every mesh against the extensible elastica -----------------------
# Gerstmayr & Irschik 2008, Table 1 (u_x shortening, u_y downward deflection) and its last row,
# the extensible elastica
T1_ROWS = [[1, 0.362244729891, 0.994144758725], [2, 0.488926308341, 1.175222865055],
           [4, 0.507428715119, 1.205533702233], [8, 0.508509236497, 1.20719775602],
           [16, 0.508536579844, 1.207238894935], [32, 0.508537277691, 1.207239826397],
           [64, 0.50853730297, 1.207239853336], [128, 0.508537304246, 1.207239854483],
           [256, 0.508537304321, 1.207239854546]]
ux_el, uy_el = 0.5085373043258772, 1.207239854549824
d = study("convergence", f"{SCENES}/cantilever-tip-load.json", "--quantity", "tip",
          "--elements", "1,2,4,8,16,32,64,128,256")
check(d["reference"] == "extensible elastica", "cantilever: reference is the extensible elastica")
c = d["curves"][0]
r = runs(c)
for n, ux, uy in T1_ROWS:
    if n not in r:
        continue
    paper = math.hypot(ux - ux_el, uy - uy_el)  # Table 1's error (its rows have 12 decimals)
    ours = r[n]["error"]
    # tolerance: the 12 printed decimals (5e-13 per component) plus our 5e-13 agreement with Table 1
    check(abs(ours - paper) <= 2e-12, f"Table 1, {n} elements: error {ours:.6e} vs paper {paper:.6e}")
check(c.get("order", 0) >= 4.0, f"cantilever: fitted order {c.get('order')} >= 4")

# --- half circle, Figs. 9-10 ---------------------------------------------------------------
d = study("convergence", f"{SCENES}/half-circle-torque.json", "--formulations", "proposed,berzeri-shabana",
          "--elements", "3,6,12,24,48,96,192")
check(d["reference"] == "exact circular arc", "half circle: reference is the exact circular arc")
prop, bs = d["curves"]
check(3.8 <= prop.get("order", 0) <= 4.2, f"half circle, proposed: order {prop.get('order')} in [3.8, 4.2]")
check(runs(prop)[192]["error"] < 1e-7, f"half circle, proposed: 192 elements error {runs(prop)[192]['error']:.3e} < 1e-7")
e96, e192 = runs(bs)[96]["error"], runs(bs)[192]["error"]
check("order" not in bs, "half circle, Berzeri-Shabana: no order fitted (no asymptotic range)")
# levels off: the spurious stretch of Eq. 30 (checked against Eq. 30 itself in test_half_circle)
check(e192 > 1e-3 and abs(e96 - e192) <= 1e-3 * e192,
      f"half circle, Berzeri-Shabana levels off: {e96:.6e}, {e192:.6e} (within 0.1 %, above 1e-3 m)")

# --- Richardson: a time-step sweep of the pendulum, two integrators -------------------------
d = study("convergence", f"{SCENES}/flexible-pendulum.json", "--set", "beam.elements=4", "--time", "0.3",
          "--integrators", "trapezoidal,explicit", "--dt", "1e-3,5e-4,2.5e-4,1.25e-4,6.25e-5")
check(d["reference"] == "richardson", "pendulum: no built-in reference, Richardson")
tr, ex = d["curves"]
for cv in (tr, ex):
    check(1.9 <= cv.get("order", 0) <= 2.1, f"pendulum, {cv['label']}: order {cv.get('order')} in [1.9, 2.1]")
# both integrators converge to the same semi-discrete solution: their extrapolations agree to
# well below the finest run's error (~1e-6)
gap = math.hypot(tr["reference_value"][0] - ex["reference_value"][0],
                 tr["reference_value"][1] - ex["reference_value"][1])
fin = min(runs(tr)[6.25e-5]["error"], runs(ex)[6.25e-5]["error"])
check(gap < 0.05 * fin, f"pendulum: Richardson limits of trapezoidal and explicit agree ({gap:.2e} < 5 % of {fin:.2e})")

# --- work-precision: time to reach the targets ----------------------------------------------
d = study("work-precision", f"{SCENES}/cantilever-tip-load.json", "--formulations", "proposed,berzeri-shabana",
          "--elements", "2,4,8,16,32", "--targets", "1e-4,1e-6", "--repeat", "1", "--min-time", "0.001")
prop, bs = d["curves"]
reach = {t["error"]: t for t in prop["time_to_reach"]}
# Table 1: 8 elements are 5.1e-5 m off, 16 elements 1.2e-6 m, 32 elements 3.9e-8 m
# the cheapest run reaching a target is picked by its (noisy) time: any run at or above the
# coarsest mesh that reaches it (8 resp. 32 elements) qualifies
check(reach[1e-4]["reached"] and reach[1e-4]["elements"] >= 8, "work-precision: proposed reaches 1e-4 m (8+ elements)")
check(reach[1e-6]["reached"] and reach[1e-6]["elements"] >= 32, "work-precision: proposed reaches 1e-6 m (32+ elements)")
for t, n in ((1e-4, 8), (1e-6, 32)):
    run = runs(prop)[reach[t]["elements"]]
    check(run["error"] <= t and abs(run["time_s"] - reach[t]["time_s"]) == 0,
          f"work-precision: the {t:g} run's own error {run['error']:.2e} is below it, its time is the one reported")
check(all(r["time_s"] > 0 and r["repeats"] >= 1 for r in prop["runs"]), "work-precision: every run timed")
check(not any(t["reached"] for t in bs["time_to_reach"]),
      "work-precision: Berzeri-Shabana reaches neither (levels off at 1.2e-3 m)")

finish()
