/* After the first factorisation, refactor + solve allocate nothing (KLU, CHOLMOD, dense). */
#include "core/alloc.h"
#include "linalg/linsolve.h"
#include "test_macros.h"
#include "testmat.h"

int main(void)
{
    const int fixed[] = {0, 1, 2};
    const int nodes[] = {16, 256};
    for (int s = 0; s < 2; s++)
        for (int ring = 0; ring < 2; ring++) {
            tm_rng rng = {11u + (unsigned)s + 10u * (unsigned)ring};
            ancf_csc A[3];
            for (int k = 0; k < 3; k++)
                ENSURE(tm_beam(&A[k], nodes[s], ring, fixed, 3, TM_SPD, 0.1, &rng) == 0);
            const int n = A[0].n;
            double *b = calloc((size_t)n, sizeof *b), *x = calloc((size_t)n, sizeof *x);
            for (int i = 0; i < n; i++) b[i] = tm_uniform(&rng);
            const ancf_linsolver_ops *const *all = ancf_linsolver_all();
            for (int k = 0; all[k]; k++) {
                const ancf_linsolver_ops *ops = all[k];
                void *ctx = NULL;
                ENSURE(ops->analyze(&ctx, &A[0]) == ANCF_OK);
                ENSURE(ops->factor(ctx, &A[0]) == ANCF_OK);
                ENSURE(ops->solve(ctx, b, x) == ANCF_OK);
                const size_t a0 = ancf_alloc_count(), l0 = ancf_linalg_lib_alloc_count();
                for (int it = 0; it < 6; it++) {
                    ENSURE(ops->factor(ctx, &A[it % 3]) == ANCF_OK);
                    ENSURE(ops->solve(ctx, b, x) == ANCF_OK);
                    ENSURE(ops->solve(ctx, x, x) == ANCF_OK);
                }
                const size_t da = ancf_alloc_count() - a0, dl = ancf_linalg_lib_alloc_count() - l0;
                printf("%-8s n=%5d%s: ancf allocations %zu, SuiteSparse allocations %zu "
                       "in 6 factor + 12 solve\n",
                       ops->name, n, ring ? " ring" : "     ", da, dl);
                ENSURE(da == 0);
                if (ops != &ancf_linsolver_umfpack) ENSURE(dl == 0); /* UMFPACK: new Numeric */
                ops->free(ctx);
            }
            free(b);
            free(x);
            for (int k = 0; k < 3; k++) ancf_csc_free(&A[k]);
        }
    TEST_EXIT();
}
