/* Benchmark: the flexible pendulum (128 elements, t_end 2.25, dt 1e-4, trapezoidal), full vs
   modified Newton: wall time, time per step, Newton iterations and factorisations per step.
   usage: bench_pendulum [--repeat N] [--elements N] [--dt DT] [--t-end T] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dyn_util.h"

int main(int argc, char **argv)
{
    int repeat = 3, elements = 128;
    double dt = 1e-4, t_end = 2.25;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (strcmp(argv[i], "--repeat") == 0) repeat = atoi(argv[i + 1]);
        else if (strcmp(argv[i], "--elements") == 0) elements = atoi(argv[i + 1]);
        else if (strcmp(argv[i], "--dt") == 0) dt = atof(argv[i + 1]);
        else if (strcmp(argv[i], "--t-end") == 0) t_end = atof(argv[i + 1]);
        else {
            fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
    char el[64];
    snprintf(el, sizeof el, "beam.elements=%d", elements);
    const char *ov[] = {el};
    dyn_problem p;
    if (!dyn_problem_load("flexible-pendulum.json", ov, 1, &p)) return 1;
    printf("flexible pendulum, %d elements, trapezoidal, dt %g, t_end %g, tolerance %g, best of %d\n", elements, dt,
           t_end, p.opt.tolerance, repeat);
    printf("%-9s %8s %9s %8s %8s %8s %8s %9s %9s %9s %12s\n", "newton", "wall s", "us/step", "it/step", "fact/st",
           "asm/st", "tang/st", "asm s", "factor s", "solve s", "tip uy(t_end)");
    int rc = 0;
    for (int mode = 0; mode < 2; mode++) {
        ancf_dynamic_options o = p.opt;
        o.dt = dt;
        o.t_end = t_end;
        o.output_every = t_end;
        o.newton = mode == 0 ? ANCF_DYN_NEWTON_MODIFIED : ANCF_DYN_NEWTON_FULL;
        ancf_dynamic_result best;
        memset(&best, 0, sizeof best);
        double best_t = 1e300, uy = 0;
        for (int r = 0; r < repeat; r++) {
            ancf_dynamic_result res;
            dyn_probe pr;
            dyn_probe_init(&pr, p.model, 0, NULL);
            if (dyn_run(&p, &o, &pr, &res, NULL) != ANCF_OK) {
                fprintf(stderr, "run failed: %s\n", res.message);
                rc = 1;
                break;
            }
            if (res.time_s < best_t) {
                best_t = res.time_s;
                best = res;
                uy = pr.last_uy;
            }
        }
        if (rc) break;
        const double ns = (double)best.steps;
        printf("%-9s %8.3f %9.2f %8.3f %8.3f %8.3f %8.3f %9.3f %9.3f %9.3f %12.6f\n",
               mode == 0 ? "modified" : "full", best.time_s, 1e6 * best.time_s / ns, best.iterations / ns,
               best.factorizations / ns, best.assemblies / ns, best.tangent_assemblies / ns, best.time_assembly,
               best.time_factor, best.time_solve, uy);
    }
    dyn_problem_free(&p);
    return rc;
}
