/* Order of accuracy: the trapezoidal rule and generalized-alpha (rho_inf = 0.8) are second
   order in dt on a smooth problem: the flexible pendulum with 8 elements over its first
   0.5 s. The tip position error at t = 0.5 against a solution with dt / 64 is measured for
   dt = 4e-4, 2e-4, 1e-4, 5e-5; the least-squares slope of log(error) over log(dt) must be
   2 +/- 0.1. */
#include <math.h>
#include <stdio.h>

#include "dyn_util.h"
#include "test_macros.h"

static double tip_error(const dyn_problem *p, const ancf_dynamic_options *o0, double dt, double ref[2], int set)
{
    ancf_dynamic_options o = *o0;
    o.dt = dt;
    o.output_every = o.t_end;
    const double t = o.t_end;
    dyn_probe pr;
    dyn_probe_init(&pr, p->model, 1, &t);
    ancf_dynamic_result r;
    ENSURE(dyn_run(p, &o, &pr, &r, NULL) == ANCF_OK);
    ENSURE(pr.found[0]);
    if (set) {
        ref[0] = pr.ux[0];
        ref[1] = pr.uy[0];
        return 0.0;
    }
    return hypot(pr.ux[0] - ref[0], pr.uy[0] - ref[1]);
}

int main(void)
{
    const char *ov[] = {"beam.elements=8"};
    dyn_problem p;
    if (!dyn_problem_load("flexible-pendulum.json", ov, 1, &p)) return 1;
    const char *names[2] = {"trapezoidal", "generalized-alpha (rho_inf 0.8)"};
    const int integ[2] = {ANCF_DYN_TRAPEZOIDAL, ANCF_DYN_GENERALIZED_ALPHA};
    for (int k = 0; k < 2; k++) {
        ancf_dynamic_options o = p.opt;
        o.integrator = integ[k];
        o.rho_inf = 0.8;
        o.t_end = 0.5;
        o.newton = ANCF_DYN_NEWTON_FULL;
        o.tolerance = 1e-13; /* Newton error far below the smallest time-integration error */
        double ref[2];
        tip_error(&p, &o, 4e-4 / 64, ref, 1);
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        printf("%s, 8 elements, t = 0.5, reference dt = 6.25e-6\n", names[k]);
        for (int i = 0; i < 4; i++) {
            const double dt = 4e-4 / (1 << i), e = tip_error(&p, &o, dt, ref, 0);
            printf("  dt %.3g: tip error %.4e m\n", dt, e);
            const double x = log(dt), y = log(e);
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
        }
        const double slope = (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
        printf("  least-squares order %.4f (2 +/- 0.1)\n", slope);
        ENSURE_CLOSE(slope, 2.0, 0.1);
    }
    dyn_problem_free(&p);
    TEST_EXIT();
}
