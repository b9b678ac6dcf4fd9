/* Table 5 (Sec. 4.6): vertical tip displacement of the flexible pendulum, 128 elements,
   trapezoidal rule, at t = 0.528, 1.210, 2.100, 2.250; with the energy drift of Fig. 18.
   usage: test_table5 proposed | berzeri-shabana

   Time step. The paper chose "steps such that the error of the time integration is not
   reflected in the results"; we test at dt = 5e-5 and justify it by a step study here: the
   change of the two early values from dt = 1e-4 to 5e-5, divided by 3 (Richardson, second
   order), estimates their time-integration error at 5e-5, which must be below half the
   tolerance 2e-5 (measured: 2.4e-7 at t = 0.528, 5.3e-6 at t = 1.21). After the whip near t = 1.6-1.8 s the late values are very sensitive
   to the step (1e-4 gives -0.153 at t = 2.1, 5e-5 gives -0.268): the paper's late values
   match dt = 5e-5 and not a step-converged solution (README, Verification, has the
   step-converged values with their error estimate), so at 5e-5 they are compared with the
   paper's digits with the looser tolerance 2e-4.

   The Berzeri-Shabana column is reproduced with the Biot axial strain and the geometric
   curvature (beam.strain = biot + geometric), not with the Green strain of Eq. 17: the test
   also checks that the Green strain misses the paper's value at t = 0.528 by more than 0.01. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dyn_util.h"
#include "test_macros.h"

static const double k_times[4] = {0.528, 1.210, 2.100, 2.250};
/* Table 5 (paper-tables.json): 128 elements, proposed (PA) and Berzeri-Shabana (BS) */
static const double k_pa[4] = {-1.37389, 0.15065, -0.26818, -0.03613};
static const double k_bs[4] = {-1.37414, 0.15393, -0.17696, 0.02181};
static const double k_tol[4] = {2e-5, 2e-5, 2e-4, 2e-4};

/* Runs the pendulum with the overrides plus dt, t_end; fills uy at the four times. */
static int run(const char *const *ov, int n, double dt, double t_end, double uy[4], ancf_dynamic_result *res)
{
    dyn_problem p;
    if (!dyn_problem_load("flexible-pendulum.json", ov, n, &p)) return 0;
    ENSURE(p.model->n_elements == 128);
    ancf_dynamic_options o = p.opt;
    o.dt = dt;
    o.t_end = t_end;
    o.output_every = 1e-3; /* the four times are multiples of 1e-3 and of dt */
    dyn_probe pr;
    dyn_probe_init(&pr, p.model, 4, k_times);
    const ancf_status st = dyn_run(&p, &o, &pr, res, NULL);
    ENSURE(st == ANCF_OK);
    for (int i = 0; i < 4; i++) {
        if (k_times[i] <= t_end + 1e-12) ENSURE(pr.found[i]);
        uy[i] = pr.uy[i];
    }
    printf("  dt %.3g: %ld steps, %.3f Newton iterations and %.3f factorizations per step, %.2f s\n", dt,
           res->steps, (double)res->iterations / (double)res->steps, (double)res->factorizations / (double)res->steps,
           res->time_s);
    dyn_problem_free(&p);
    return st == ANCF_OK;
}

static void proposed(void)
{
    const char *ov[] = {"beam.formulation=proposed"};
    double uy[4], uy2[4];
    ancf_dynamic_result r5, r10;
    printf("proposed (Biot strain, material curvature), 128 elements, trapezoidal rule\n");
    if (!run(ov, 1, 5e-5, 2.25, uy, &r5)) return;
    for (int i = 0; i < 4; i++) {
        printf("  t = %.3f: u_y = %.6f (paper %.5f, |diff| %.2e, tolerance %.0e)\n", k_times[i], uy[i], k_pa[i],
               fabs(uy[i] - k_pa[i]), k_tol[i]);
        ENSURE_CLOSE(uy[i], k_pa[i], k_tol[i]);
    }
    /* Fig. 18: the total energy is conserved; its drift over the run below 1e-4 of the
       largest kinetic energy (second order: it falls ~4x per halving of dt) */
    const double rel5 = r5.max_drift / r5.max_kinetic;
    printf("  energy: max |E - E0| = %.3e J, max kinetic %.4f J, ratio %.3e (tolerance 1e-4)\n", r5.max_drift,
           r5.max_kinetic, rel5);
    ENSURE(rel5 < 1e-4);

    /* step study: the same at dt = 1e-4 */
    if (!run(ov, 1, 1e-4, 2.25, uy2, &r10)) return;
    for (int i = 0; i < 4; i++)
        printf("  t = %.3f: u_y(1e-4) = %.6f, u_y(5e-5) - u_y(1e-4) = %.2e\n", k_times[i], uy2[i], uy[i] - uy2[i]);
    for (int i = 0; i < 2; i++) {
        const double richardson = fabs(uy[i] - uy2[i]) / 3.0; /* error of the 5e-5 value, order 2 */
        ENSURE(richardson < 0.5 * k_tol[i]);
    }
    const double rel10 = r10.max_drift / r10.max_kinetic;
    printf("  energy drift ratio at dt 1e-4: %.3e, %.2f times that at 5e-5 (4 for second order)\n", rel10,
           rel10 / rel5);
    ENSURE(rel10 / rel5 > 2.0 && rel10 / rel5 < 8.0);
}

static void berzeri_shabana(void)
{
    const char *ov[] = {"beam.formulation=proposed", "beam.strain={\"axial\": \"biot\", \"bending\": \"geometric\"}"};
    double uy[4];
    ancf_dynamic_result res;
    printf("Berzeri-Shabana column with Biot strain + geometric curvature, 128 elements, trapezoidal rule\n");
    if (!run(ov, 2, 5e-5, 2.25, uy, &res)) return;
    for (int i = 0; i < 4; i++) {
        printf("  t = %.3f: u_y = %.6f (paper %.5f, |diff| %.2e, tolerance %.0e)\n", k_times[i], uy[i], k_bs[i],
               fabs(uy[i] - k_bs[i]), k_tol[i]);
        ENSURE_CLOSE(uy[i], k_bs[i], k_tol[i]);
    }
    /* the Berzeri-Shabana formulation proper (Green strain, Eq. 17) does not give the column */
    const char *ovg[] = {"beam.formulation=berzeri-shabana"};
    if (!run(ovg, 1, 5e-5, 0.528, uy, &res)) return;
    printf("  Green strain + geometric curvature (Eq. 16-18): u_y(0.528) = %.6f, paper's BS column %.5f\n", uy[0],
           k_bs[0]);
    ENSURE(fabs(uy[0] - k_bs[0]) > 0.01);
}

int main(int argc, char **argv)
{
    if (argc != 2 || (strcmp(argv[1], "proposed") && strcmp(argv[1], "berzeri-shabana"))) {
        fprintf(stderr, "usage: %s proposed | berzeri-shabana\n", argv[0]);
        return 2;
    }
    if (strcmp(argv[1], "proposed") == 0) proposed();
    else berzeri_shabana();
    TEST_EXIT();
}
