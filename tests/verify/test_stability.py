#!/usr/bin/env python3
"""`ancf study stability` against theory and the paper's observation: on the half circle
(Sec. 4.3, 40 elements, tolerance 1e-6, 25 iterations) the proposed formulation takes the full
torque in one Newton solve while Berzeri-Shabana's largest single converging increment is
about 0.75 (the earlier bisection measured 0.754); for the explicit central-difference scheme
on the flexible pendulum (8 elements, 1 s) the largest stable step is 2/omega_max (exactly 1 in
the linear limit; omega_max the largest eigenvalue of K about the reference with M), while the
A-stable implicit schemes are not bound by it. Plus the CSV/PNG outputs and refused options.
Usage: test_stability.py ANCF SCENES_DIR"""
import json
import os
import subprocess
import sys

from verify_checks import check, finish
import tempfile

ANCF, SCENES = sys.argv[1], sys.argv[2]



def stability(*args, expect=0):
    out = subprocess.run([ANCF, "study", "stability", *args, "--json"], capture_output=True, text=True, timeout=300)
    if out.returncode != expect:
        print(out.stderr)
        raise SystemExit(f"ancf study stability {' '.join(args)} exited {out.returncode}, expected {expect}")
    return json.loads(out.stdout) if expect == 0 else out.stderr


# --- statics: the half circle ------------------------------------------------------------------
d = stability(f"{SCENES}/half-circle-torque.json", "--elements", "40", "--formulations", "proposed,berzeri-shabana",
              "--set", "study.tolerance=1e-6")
check(d["kind"] == "static" and d["tolerance"] == 1e-6 and d["max_iterations"] == 25, "half circle: static map, tol 1e-6")
curves = {c["formulation"]: c["runs"][0] for c in d["curves"]}
p, b = curves["proposed"], curves["berzeri-shabana"]
print(f"     proposed: Delta = {p['delta']} ({p['iterations']} iterations); Berzeri-Shabana: Delta = {b['delta']:.6f}, "
      f"fails at {b['delta_fails']:.6f} ({b['failure']}), {b['grid_failures_below']} grid points below fail")
check(p["ok"] and p["delta"] == 1.0, "half circle, proposed: the full load converges in one increment")
check(b["ok"] and 0.70 <= b["delta"] <= 0.80, f"half circle, Berzeri-Shabana: largest single increment {b['delta']:.4f} "
      "in [0.70, 0.80] (earlier bisection: 0.754)")
rel = (b["delta_fails"] - b["delta"]) / b["delta"]
check(0 < rel <= d["bracket_rtol"] * (1 + 1e-9), f"Berzeri-Shabana: bracket relative width {rel:.2e} <= {d['bracket_rtol']}")

# --- dynamics: the flexible pendulum, 8 elements, to t = 1 s ---------------------------------------
with tempfile.TemporaryDirectory() as tmp:
    prefix = os.path.join(tmp, "pendulum")
    d = stability(f"{SCENES}/flexible-pendulum.json", "--elements", "8", "--time", "1", "--out", prefix)
    check(os.path.getsize(prefix + ".csv") > 0 and os.path.getsize(prefix + ".png") > 0, "pendulum: CSV and PNG written")
    with open(prefix + ".csv") as f:
        rows = f.read().splitlines()
    check(rows[0].startswith("row,") and sum(r.startswith("limit,") for r in rows) == 3
          and sum(r.startswith("error,") for r in rows) == 15, "pendulum CSV: 3 limit rows, 15 error rows")
m = d["models"][0]
check(d["kind"] == "dynamic" and m["elements"] == 8 and d["t_end"] == 1, "pendulum: dynamic map, 8 elements, t_end 1 s")
check(abs(m["omega_max"] / m["omega_max_power_iteration"] - 1) < 1e-6,
      f"omega_max {m['omega_max']:.6g} ({m['omega_max_method']}) = power iteration {m['omega_max_power_iteration']:.6g}")
rows = {r["integrator"]: r for r in m["integrators"]}
ex = rows["explicit"]
print(f"     explicit: dt_max = {ex['dt_max']:.6g} s, unstable at {ex['dt_unstable']:.6g} s, 2/omega_max = "
      f"{m['dt_explicit_limit']:.6g} s: ratio {ex['ratio_to_explicit_limit']:.4f} .. {ex['ratio_unstable_to_explicit_limit']:.4f}")
check(ex["limit"] == "bracket" and ex["unstable_run"]["class"] == "explicit blow-up", "explicit: bracketed by a blow-up")
check(0.9 <= ex["ratio_to_explicit_limit"] <= 1.1, f"explicit: dt_max / (2/omega_max) = {ex['ratio_to_explicit_limit']:.4f} "
      "in [0.9, 1.1] (theory: 1)")
check(ex["dt_unstable"] / ex["dt_max"] <= d["bracket_ratio"] * (1 + 1e-12), "explicit: bracket ratio <= 1.02")
for name in ("trapezoidal", "generalized-alpha"):
    r = rows[name]
    print(f"     {name}: dt_max = {r['dt_max']:.6g} s = {r['ratio_to_explicit_limit']:.3f} x 2/omega_max"
          + (f", above: {r['unstable_run']['class']}" if "unstable_run" in r else ""))
    check(r["dt_max"] > 1.5 * m["dt_explicit_limit"], f"{name}: not bound by the explicit limit (A-stable)")
check(m["reference"]["ok"], "a trapezoidal Richardson reference")
for name, r in rows.items():
    e = [x["error"] for x in r["errors"]]
    check(len(e) == 5 and e[4] is not None and e[0] is not None and e[4] < e[0],
          f"{name}: tip error falls from dt_max ({e[0]:.3g} m) to dt_max/16 ({e[4]:.3g} m)")

# --- refused input -------------------------------------------------------------------------------
err = stability(f"{SCENES}/ring-eigen.json", expect=2)
check("static scene" in err, "an eigen scene is refused")
err = stability(f"{SCENES}/flexible-pendulum.json", "--dt", "1e-3", expect=2)
check("--dt" in err, "--dt is refused")

finish()
