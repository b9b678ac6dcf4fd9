/* Singular matrices (free spring chains, zero or missing rows) give ANCF_ERR_SINGULAR, never a crash. */
#include "linalg/linsolve.h"
#include "test_macros.h"
#include "testmat.h"

#include <string.h>

/* Factor must report singular; solve must refuse; then a regular matrix with the same
   pattern (if given) must factor and solve again on the same context. */
static void check_singular(const ancf_linsolver_ops *ops, const ancf_csc *S, const ancf_csc *R,
                           const char *what)
{
    void *ctx = NULL;
    const ancf_status as = ops->analyze(&ctx, S);
    ENSURE(as == ANCF_OK);
    if (as != ANCF_OK) return;
    const ancf_status fs = ops->factor(ctx, S);
    if (fs != ANCF_ERR_SINGULAR)
        fprintf(stderr, "  %s %s n=%d: factor returned '%s'\n", ops->name, what, S->n,
                ancf_status_str(fs));
    ENSURE(fs == ANCF_ERR_SINGULAR);
    double *b = calloc((size_t)S->n, sizeof *b), *x = calloc((size_t)S->n, sizeof *x);
    for (int i = 0; i < S->n; i++) b[i] = 1.0;
    ENSURE(ops->solve(ctx, b, x) == ANCF_ERR_SINGULAR);
    ENSURE(ops->factor(ctx, S) == ANCF_ERR_SINGULAR); /* again, after a failure */
    if (R) {
        ENSURE(ops->factor(ctx, R) == ANCF_OK);
        ENSURE(ops->solve(ctx, b, x) == ANCF_OK);
        double *r = calloc((size_t)S->n, sizeof *r);
        ENSURE_SMALL(tm_residual(R, x, b, r), 1e-12);
        free(r);
        ENSURE(ops->factor(ctx, S) == ANCF_ERR_SINGULAR); /* and back */
    }
    free(b);
    free(x);
    ops->free(ctx);
}

int main(void)
{
    const ancf_linsolver_ops *const *all = ancf_linsolver_all();
    const int nodes[] = {2, 16, 256, 1025};
    for (int s = 0; s < 4; s++)
        for (int ring = 0; ring < (nodes[s] > 2 ? 2 : 1); ring++) {
            tm_rng rng = {4242u + (unsigned)s + 100u * (unsigned)ring};
            ancf_csc chain, spd, zero, drop;
            /* unsupported spring chain: 4 rigid translations in the null space */
            ENSURE(tm_beam(&chain, nodes[s], ring, NULL, 0, TM_CHAIN, 0.0, &rng) == 0);
            ENSURE(tm_beam(&spd, nodes[s], ring, NULL, 0, TM_SPD, 0.1, &rng) == 0);
            ENSURE(chain.nnz == spd.nnz);
            /* a dof with an all-zero row and column (pattern kept) */
            ENSURE(tm_copy(&zero, &spd) == 0);
            const int k0 = zero.n / 2 + 1;
            for (int j = 0; j < zero.n; j++)
                for (int p = zero.colptr[j]; p < zero.colptr[j + 1]; p++)
                    if (j == k0 || zero.rowind[p] == k0) zero.values[p] = 0.0;
            /* a dof missing from the pattern altogether (empty column) */
            ENSURE(tm_drop_dof(&drop, &spd, k0) == 0);
            for (int k = 0; all[k]; k++) {
                if (all[k] == &ancf_linsolver_dense && nodes[s] > 256) continue;
                check_singular(all[k], &chain, &spd, ring ? "free chain ring" : "free chain");
                check_singular(all[k], &zero, &spd, "zero row/col");
                check_singular(all[k], &drop, NULL, "empty column");
            }
            ancf_csc_free(&chain);
            ancf_csc_free(&spd);
            ancf_csc_free(&zero);
            ancf_csc_free(&drop);
        }
    /* an all-zero matrix and a 1x1 zero */
    {
        ancf_csc Z;
        ENSURE(ancf_csc_alloc(&Z, 1, 1) == ANCF_OK);
        Z.colptr[1] = 1;
        Z.rowind[0] = 0;
        Z.values[0] = 0.0;
        for (int k = 0; all[k]; k++) check_singular(all[k], &Z, NULL, "1x1 zero");
        ancf_csc_free(&Z);
        tm_rng rng = {1};
        ENSURE(tm_beam(&Z, 6, 0, NULL, 0, TM_SPD, 0.1, &rng) == 0);
        memset(Z.values, 0, (size_t)Z.nnz * sizeof *Z.values);
        for (int k = 0; all[k]; k++) check_singular(all[k], &Z, NULL, "all zero");
        ancf_csc_free(&Z);
    }
    TEST_EXIT();
}
