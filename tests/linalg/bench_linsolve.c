/* Benchmark: microseconds per factor (refactorisation, same pattern) and per solve, per backend and size. */
#include "core/timer.h"
#include "linalg/linsolve.h"
#include "testmat.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NVAL 4   /* distinct value sets cycled through, all with the same pattern */
#define NBATCH 5 /* timings are the best batch average of NBATCH batches */

int main(int argc, char **argv)
{
    const double budget = argc > 1 ? atof(argv[1]) : 0.5; /* seconds per measurement */
    const int nodes[] = {16, 64, 256, 1025};               /* n = 61, 253, 1021, 4097 */
    const int fixed[] = {0, 1, 2};
    const ancf_linsolver_ops *const *all = ancf_linsolver_all();
    printf("linsolve benchmark: beam matrices, 4 dofs/node, 8x8 element blocks, 3 clamped dofs;\n"
           "factor = numeric refactorisation with new values of the analysed pattern;\n"
           "factor and solve: best of %d batch averages (argv[1] = seconds per measurement).\n"
           "default backend: %s\n\n",
           NBATCH, ancf_linsolver_default()->name);
    printf("%-5s %-8s %6s %7s %12s %12s %12s %12s %14s\n", "shape", "backend", "n", "nnz",
           "analyze[us]", "1st fac[us]", "factor[us]", "solve[us]", "fac+solve[us]");
    for (int ring = 0; ring < 2; ring++)
        for (int s = 0; s < 4; s++) {
            ancf_csc A[NVAL];
            tm_rng rng = {2024u + (unsigned)s};
            for (int v = 0; v < NVAL; v++)
                if (tm_beam(&A[v], nodes[s], ring, fixed, 3, TM_SPD, 0.1, &rng) != 0) return 1;
            const int n = A[0].n;
            double *b = malloc((size_t)n * sizeof *b), *x = malloc((size_t)n * sizeof *x);
            for (int i = 0; i < n; i++) b[i] = tm_uniform(&rng);
            for (int k = 0; all[k]; k++) {
                const ancf_linsolver_ops *ops = all[k];
                if (ops == &ancf_linsolver_dense && n > 1100) {
                    printf("%-5s %-8s %6d %7d %12s\n", ring ? "ring" : "line", ops->name, n,
                           A[0].nnz, "(skipped: O(n^3))");
                    continue;
                }
                void *ctx = NULL;
                double t0 = ancf_now();
                if (ops->analyze(&ctx, &A[0]) != ANCF_OK) return 1;
                const double t_an = ancf_now() - t0;
                t0 = ancf_now();
                if (ops->factor(ctx, &A[0]) != ANCF_OK) return 1;
                const double t_f1 = ancf_now() - t0;
                /* best of NBATCH batches: robust against other load on the machine */
                double t_f = 1e30, t_s = 1e30;
                for (int batch = 0; batch < NBATCH; batch++) {
                    long nf = 0;
                    double t;
                    t0 = ancf_now();
                    do {
                        if (ops->factor(ctx, &A[(nf + 1) % NVAL]) != ANCF_OK) return 1;
                        nf++;
                    } while ((t = ancf_now() - t0) < budget / NBATCH && nf < 1000000);
                    if (t / (double)nf < t_f) t_f = t / (double)nf;
                    long ns = 0;
                    t0 = ancf_now();
                    do {
                        if (ops->solve(ctx, b, x) != ANCF_OK) return 1;
                        ns++;
                    } while ((t = ancf_now() - t0) < budget / NBATCH && ns < 1000000);
                    if (t / (double)ns < t_s) t_s = t / (double)ns;
                }
                printf("%-5s %-8s %6d %7d %12.1f %12.1f %12.2f %12.2f %14.2f\n",
                       ring ? "ring" : "line", ops->name, n, A[0].nnz, 1e6 * t_an, 1e6 * t_f1,
                       1e6 * t_f, 1e6 * t_s, 1e6 * (t_f + t_s));
                ops->free(ctx);
            }
            free(b);
            free(x);
            for (int v = 0; v < NVAL; v++) ancf_csc_free(&A[v]);
        }
    return 0;
}
