/* Benchmark: time to the first 6 elastic frequencies of the free ring (scenes/ring-eigen.json)
   per element count, dense LAPACK vs sparse ARPACK shift-invert; best of N runs. Prints
   figures, asserts nothing. usage: bench_eigen [--repeat N] [--dense-max ELEMENTS] [ELEMENTS...] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/timer.h"
#include "eigen_util.h"

static void run(int elements, ancf_eigen_method method, int repeat)
{
    char el[64];
    snprintf(el, sizeof el, "beam.elements=%d", elements);
    const char *ov[1] = {el};
    ancf_model *m = eigen_load("ring-eigen.json", NULL, ov, 1);
    if (!m) return;
    ancf_modal_options o;
    eigen_options(m, &o);
    o.modes = 6;
    o.eig.method = method;
    double best = 1e300, best_eig = 0.0, best_asm = 0.0;
    ancf_modal_result keep;
    memset(&keep, 0, sizeof keep);
    int ok = 1;
    for (int r = 0; r < repeat && ok; r++) {
        ancf_modal_result res;
        const double t0 = ancf_now();
        const ancf_status st = ancf_modal_solve(m, NULL, 0.0, &o, &res);
        const double t = ancf_now() - t0;
        if (st != ANCF_OK) {
            printf("%8d %7d %-7s failed: %s\n", elements, m->neq, method == ANCF_EIGEN_DENSE ? "dense" : "sparse",
                   ancf_status_str(st));
            ok = 0;
            break;
        }
        if (t < best) {
            best = t;
            best_eig = res.time_eigen;
            best_asm = res.time_assembly;
            ancf_modal_result_free(&keep);
            keep = res;
        } else {
            ancf_modal_result_free(&res);
        }
    }
    if (ok)
        printf("%8d %7d %-7s %10.3f %10.3f %10.3f %6d %6d %8d %6d %12.6f %12.6f\n", elements, m->neq,
               method == ANCF_EIGEN_DENSE ? "dense" : "sparse", 1e3 * best, 1e3 * best_asm, 1e3 * best_eig,
               keep.n_pairs, keep.n_rigid, keep.operator_applies, keep.restarts,
               keep.n_modes > 0 ? keep.modes[0].frequency_hz : 0.0,
               keep.n_modes > 5 ? keep.modes[5].frequency_hz : 0.0);
    fflush(stdout);
    ancf_modal_result_free(&keep);
    ancf_model_free(m);
}

int main(int argc, char **argv)
{
    int list[32] = {10, 20, 40, 80, 160, 320, 1000, 10000}, n = 8, repeat = 3, dense_max = 320, given = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = atoi(argv[++i]);
        else if (strcmp(argv[i], "--dense-max") == 0 && i + 1 < argc) dense_max = atoi(argv[++i]);
        else if (atoi(argv[i]) >= 3) {
            if (!given) n = 0; /* an explicit list replaces the default one */
            given = 1;
            if (n < 32) list[n++] = atoi(argv[i]);
        }
    }
    if (repeat < 1) repeat = 1;
    printf("free ring (Table 4 data), first 6 elastic frequencies (12 pairs + 3 rigid + 1), best of %d runs;\n"
           "dense up to %d elements; times in ms (total = assembly + eigen)\n", repeat, dense_max);
    printf("%8s %7s %-7s %10s %10s %10s %6s %6s %8s %6s %12s %12s\n", "elements", "n", "solver", "total", "assembly",
           "eigen", "pairs", "rigid", "OP", "restrt", "f1 [Hz]", "f6 [Hz]");
    for (int i = 0; i < n; i++) {
        if (list[i] <= dense_max) run(list[i], ANCF_EIGEN_DENSE, repeat);
        run(list[i], ANCF_EIGEN_SPARSE, list[i] >= 10000 && repeat > 1 ? 2 : repeat);
    }
    return 0;
}
