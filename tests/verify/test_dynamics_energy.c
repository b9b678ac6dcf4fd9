/* Energy of the flexible pendulum (Fig. 18) under generalized-alpha: with rho_inf < 1 the
   total energy T + U + V_gravity never rises above its initial value (to round-off, 1e-9 of
   the largest kinetic energy), and the numerical dissipation grows as rho_inf falls.
   128 elements, dt = 1e-4, t_end = 2.25 (the trapezoidal drift is in test_table5). */
#include <math.h>
#include <stdio.h>

#include "dyn_util.h"
#include "test_macros.h"

int main(void)
{
    dyn_problem p;
    if (!dyn_problem_load("flexible-pendulum.json", NULL, 0, &p)) return 1;
    const double rhos[3] = {0.8, 0.5, 0.0};
    double final[3] = {0, 0, 0};
    printf("flexible pendulum, %d elements, generalized-alpha, dt 1e-4, t_end 2.25\n", p.model->n_elements);
    for (int k = 0; k < 3; k++) {
        ancf_dynamic_options o = p.opt;
        o.integrator = ANCF_DYN_GENERALIZED_ALPHA;
        o.rho_inf = rhos[k];
        o.dt = 1e-4;
        o.t_end = 2.25;
        o.output_every = 2.25;
        ancf_dynamic_result r;
        ENSURE(dyn_run(&p, &o, NULL, &r, NULL) == ANCF_OK);
        final[k] = r.e_end.drift;
        printf("  rho_inf %.1f: max (E - E0) = %.3e J, E(2.25) - E0 = %.6f J, max kinetic %.4f J (%.2e of it)\n", rhos[k],
               r.max_rise, r.e_end.drift, r.max_kinetic, -r.e_end.drift / r.max_kinetic);
        ENSURE(r.max_rise <= 1e-9 * r.max_kinetic);
        ENSURE(r.e_end.drift < 0.0);
    }
    ENSURE(final[0] > final[1] && final[1] > final[2]);
    dyn_problem_free(&p);
    TEST_EXIT();
}
