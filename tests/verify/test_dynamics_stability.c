/* Where the integrators fail. For the flexible pendulum with 8 ... 128 elements:
   - the explicit scheme's critical step, found by bisection on blow-up over 500 steps from
     the release, equals 2 / omega_max within 10 %, omega_max from power iteration on
     M^-1 K at the initial state (2 / omega_max is the linearised stability limit of the
     central difference / Verlet scheme);
   - in the linear regime (the same pendulum with gravity scaled by 1e-6, so that the
     deformation stays ~1e-6 of the length and the equations are linear to that order), the
     explicit scheme blows up at 1.05 x that step, while the trapezoidal rule and
     generalized-alpha (rho_inf 0.8) at 100 x that step stay bounded over 200 steps: the
     trapezoidal energy is conserved to 1e-3 of the largest kinetic energy and the
     generalized-alpha energy never rises above its initial value (1e-9 of it).
   Also printed, not asserted: the bisection over 5000 steps instead of 500, and how far the
   implicit schemes get at 100 x the step on the released pendulum with full gravity, where
   Newton (not stability) limits the step.
   A blow-up must stop the run with ANCF_ERR_BLOWUP (not a Newton status). With ANCF_QUICK=1
   (the valgrind test setup) only 8 and 16 elements are run, with the same assertions, and
   the unasserted 5000-step bisection and full-gravity runs are skipped. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dyn_util.h"
#include "test_macros.h"

static ancf_status run_explicit(const dyn_problem *p, double dt, int steps, ancf_dynamic_result *r)
{
    ancf_dynamic_options o = p->opt;
    o.integrator = ANCF_DYN_EXPLICIT;
    o.dt = dt;
    o.t_end = steps * dt;
    o.output_every = o.t_end;
    return dyn_run(p, &o, NULL, r, NULL);
}

int main(void)
{
    const int ns[5] = {8, 16, 32, 64, 128};
    const char *quick_env = getenv("ANCF_QUICK");
    const int quick = quick_env && strcmp(quick_env, "1") == 0;
    const int n_sizes = quick ? 2 : 5;
    if (quick) printf("ANCF_QUICK=1: 8 and 16 elements only, no 5000-step bisection or full-gravity runs\n");
    printf("%9s %14s %14s %14s %8s\n", "elements", "omega_max", "2/omega_max", "bisection", "ratio");
    for (int k = 0; k < n_sizes; k++) {
        char el[48];
        snprintf(el, sizeof el, "beam.elements=%d", ns[k]);
        const char *ov[] = {el};
        dyn_problem p;
        if (!dyn_problem_load("flexible-pendulum.json", ov, 1, &p)) return 1;
        ancf_dynamic_options o0 = p.opt;
        o0.integrator = ANCF_DYN_EXPLICIT;
        o0.t_end = 0.0;
        ancf_dynamic_result r;
        double w = 0.0;
        dyn_run(&p, &o0, NULL, &r, &w);
        ENSURE(w > 0);
        const double est = 2.0 / w;
        double lo = 0.5 * est, hi = 1.5 * est;
        ENSURE(run_explicit(&p, lo, 500, &r) == ANCF_OK);
        ENSURE(run_explicit(&p, hi, 500, &r) == ANCF_ERR_BLOWUP);
        ENSURE(r.blowup && r.steps > 0 && r.t > 0 && isfinite(r.e_end.total));
        ENSURE(strstr(r.message, ancf_status_str(ANCF_ERR_BLOWUP)) != NULL);
        for (int it = 0; it < 12; it++) {
            const double mid = 0.5 * (lo + hi);
            if (run_explicit(&p, mid, 500, &r) == ANCF_OK) lo = mid;
            else hi = mid;
        }
        const double crit = 0.5 * (lo + hi);
        /* information: over 5000 steps (several swings for few elements) the usable explicit
           step can be smaller than the linear limit (nonlinear instability, not asserted) */
        double lo5 = 0.3 * est, hi5 = 1.5 * est;
        for (int it = 0; it < (quick ? 0 : 12); it++) {
            const double mid = 0.5 * (lo5 + hi5);
            if (run_explicit(&p, mid, 5000, &r) == ANCF_OK) lo5 = mid;
            else hi5 = mid;
        }
        printf("%9d %14.6g %14.6g %14.6g %8.4f   (over 5000 steps: %.6g, ratio %.4f)\n", ns[k], w, est, crit,
               crit / est, 0.5 * (lo5 + hi5), 0.5 * (lo5 + hi5) / est);
        ENSURE_CLOSE(crit / est, 1.0, 0.1);

        /* linear regime: gravity 1e-6 g */
        const char *ovl[] = {el, "loads[0].value=[0, -9.81e-6]"};
        dyn_problem pl;
        if (!dyn_problem_load("flexible-pendulum.json", ovl, 2, &pl)) return 1;
        ENSURE(run_explicit(&pl, 1.05 * est, 500, &r) == ANCF_ERR_BLOWUP);
        ENSURE(run_explicit(&pl, 0.95 * est, 500, &r) == ANCF_OK);
        for (int integ = ANCF_DYN_TRAPEZOIDAL; integ <= ANCF_DYN_GENERALIZED_ALPHA; integ++) {
            ancf_dynamic_options o = pl.opt;
            o.integrator = integ;
            o.rho_inf = 0.8;
            o.dt = 100.0 * est;
            o.t_end = 200 * o.dt;
            o.output_every = o.t_end;
            /* the Newton tolerance is absolute (scaled by the beam length): the motion here is
               ~1e-7 m, so it must be far below the default 1e-10 */
            o.tolerance = 1e-18;
            ENSURE(dyn_run(&pl, &o, NULL, &r, NULL) == ANCF_OK);
            ENSURE(r.completed && r.max_kinetic > 0);
            if (integ == ANCF_DYN_TRAPEZOIDAL) ENSURE(r.max_drift <= 1e-3 * r.max_kinetic);
            else ENSURE(r.max_rise <= 1e-9 * r.max_kinetic);
            printf("  linear regime, %-17s dt = 100 x %.4g: %s, max |E - E0| / max kinetic %.2e, max (E - E0) %.2e%s%s\n",
                   integ == ANCF_DYN_TRAPEZOIDAL ? "trapezoidal," : "generalized-alpha,", est,
                   r.completed ? "bounded" : "FAILED", r.max_drift / r.max_kinetic, r.max_rise / r.max_kinetic,
                   r.completed ? "" : ": ", r.message);
            /* full gravity: how far Newton gets (information for the README) */
            if (quick) continue;
            ancf_dynamic_options og = p.opt;
            og.integrator = integ;
            og.rho_inf = 0.8;
            og.dt = 100.0 * est;
            og.output_every = og.dt;
            dyn_run(&p, &og, NULL, &r, NULL);
            printf("  full gravity,  %-17s dt = 100 x %.4g: %s at t = %.4g s%s%s\n",
                   integ == ANCF_DYN_TRAPEZOIDAL ? "trapezoidal," : "generalized-alpha,", est,
                   r.completed ? "completed" : "stopped", r.t, r.completed ? "" : ": ", r.message);
        }
        dyn_problem_free(&pl);
        dyn_problem_free(&p);
    }
    TEST_EXIT();
}
