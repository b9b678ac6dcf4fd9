/* Inertia from CHOLMOD and the dense oracle agrees with matrices of known inertia. */
#include "linalg/linsolve.h"
#include "test_macros.h"
#include "testmat.h"

static void check_inertia(const ancf_linsolver_ops *ops, const ancf_csc *A, int neg, int zero,
                          ancf_status expect, const char *what)
{
    void *ctx = NULL;
    ENSURE(ops->analyze(&ctx, A) == ANCF_OK);
    if (!ctx) return;
    const ancf_status fs = ops->factor(ctx, A);
    ENSURE(fs == expect);
    ancf_inertia in = {-1, -1, -1};
    const ancf_status is = ops->inertia(ctx, &in);
    ENSURE(is == ANCF_OK);
    if (is == ANCF_OK && (in.negative != neg || in.zero != zero || in.positive != A->n - neg - zero))
        fprintf(stderr, "  %s %s n=%d: inertia (+%d -%d 0:%d), expected (+%d -%d 0:%d)\n",
                ops->name, what, A->n, in.positive, in.negative, in.zero, A->n - neg - zero, neg,
                zero);
    ENSURE(in.negative == neg);
    ENSURE(in.zero == zero);
    ENSURE(in.positive == A->n - neg - zero);
    ops->free(ctx);
}

int main(void)
{
    const ancf_linsolver_ops *sym[] = {&ancf_linsolver_cholmod, &ancf_linsolver_dense};
    const int fixed[] = {0, 1, 2};
    const int nodes[] = {16, 64, 256};
    for (int s = 0; s < 3; s++)
        for (int ring = 0; ring < 2; ring++) {
            tm_rng rng = {31u + 2u * (unsigned)s + (unsigned)ring};
            ancf_csc A;
            /* SPD: all positive */
            ENSURE(tm_beam(&A, nodes[s], ring, fixed, 3, TM_SPD, 0.1, &rng) == 0);
            for (int k = 0; k < 2; k++) check_inertia(sym[k], &A, 0, 0, ANCF_OK, "spd");
            /* diagonally dominant with every 7th diagonal negative */
            const int neg = tm_diag_dominant(&A, 7, &rng);
            ENSURE(neg == (A.n + 6) / 7);
            for (int k = 0; k < 2; k++) check_inertia(sym[k], &A, neg, 0, ANCF_OK, "diag-dominant");
            ancf_csc_free(&A);
            /* S D S' (not diagonally dominant) */
            const int negc = tm_congruent(&A, nodes[s], 3, &rng);
            ENSURE(negc == (4 * nodes[s] + 2) / 3);
            for (int k = 0; k < 2; k++) check_inertia(sym[k], &A, negc, 0, ANCF_OK, "congruent");
            ancf_csc_free(&A);
        }

    /* small dense Q D Q' with known eigenvalues */
    {
        const double d[12] = {3, -2, 1, -1, 0.5, -0.25, 7, 2, -5, 1.5, 0.75, -0.1};
        tm_rng rng = {5};
        ancf_csc A;
        ENSURE(tm_dense_qdq(&A, 12, d, &rng) == 0);
        for (int k = 0; k < 2; k++) check_inertia(sym[k], &A, 5, 0, ANCF_OK, "QDQ'");
        ancf_csc_free(&A);
        /* one zero eigenvalue: numerically singular, still an inertia with zero = 1 */
        const double dz[12] = {3, -2, 1, -1, 0.5, -0.25, 7, 2, -5, 1.5, 0.75, 0.0};
        ENSURE(tm_dense_qdq(&A, 12, dz, &rng) == 0);
        for (int k = 0; k < 2; k++) check_inertia(sym[k], &A, 4, 1, ANCF_ERR_SINGULAR, "QDQ' singular");
        ancf_csc_free(&A);
    }

    /* [0 1; 1 0]: nonsingular, indefinite, but its LDL' without pivoting meets a zero
       pivot. CHOLMOD (no pivoting) must say ANCF_ERR_SINGULAR rather than return garbage;
       Bunch-Kaufman takes a 2x2 pivot; the LU backends solve it. */
    {
        ancf_csc A;
        ENSURE(ancf_csc_alloc(&A, 2, 2) == ANCF_OK);
        A.colptr[1] = 1;
        A.colptr[2] = 2;
        A.rowind[0] = 1;
        A.rowind[1] = 0;
        A.values[0] = A.values[1] = 1.0;
        check_inertia(&ancf_linsolver_dense, &A, 1, 0, ANCF_OK, "[0 1; 1 0]");
        void *ctx = NULL;
        ancf_inertia in;
        ENSURE(ancf_linsolver_cholmod.analyze(&ctx, &A) == ANCF_OK);
        ENSURE(ancf_linsolver_cholmod.factor(ctx, &A) == ANCF_ERR_SINGULAR);
        ENSURE(ancf_linsolver_cholmod.inertia(ctx, &in) == ANCF_ERR_SINGULAR);
        ancf_linsolver_cholmod.free(ctx);
        const ancf_linsolver_ops *lu[] = {&ancf_linsolver_klu, &ancf_linsolver_umfpack};
        for (int k = 0; k < 2; k++) {
            double x[2], b[2] = {2.0, 3.0};
            ENSURE(lu[k]->analyze(&ctx, &A) == ANCF_OK);
            ENSURE(lu[k]->factor(ctx, &A) == ANCF_OK);
            ENSURE(lu[k]->solve(ctx, b, x) == ANCF_OK);
            ENSURE_CLOSE(x[0], 3.0, 1e-15);
            ENSURE_CLOSE(x[1], 2.0, 1e-15);
            lu[k]->free(ctx);
        }
        ancf_csc_free(&A);
    }

    /* LU backends have no inertia */
    {
        tm_rng rng = {9};
        ancf_csc A;
        ENSURE(tm_beam(&A, 8, 0, fixed, 3, TM_SPD, 0.1, &rng) == 0);
        const ancf_linsolver_ops *lu[] = {&ancf_linsolver_klu, &ancf_linsolver_umfpack};
        for (int k = 0; k < 2; k++) {
            void *ctx = NULL;
            ancf_inertia in;
            ENSURE(lu[k]->analyze(&ctx, &A) == ANCF_OK);
            ENSURE(lu[k]->factor(ctx, &A) == ANCF_OK);
            ENSURE(lu[k]->inertia(ctx, &in) == ANCF_ERR_UNSUPPORTED);
            lu[k]->free(ctx);
        }
        /* inertia before any factorisation */
        for (int k = 0; k < 2; k++) {
            void *ctx = NULL;
            ancf_inertia in;
            ENSURE(sym[k]->analyze(&ctx, &A) == ANCF_OK);
            ENSURE(sym[k]->inertia(ctx, &in) == ANCF_ERR_INVALID);
            sym[k]->free(ctx);
        }
        ancf_csc_free(&A);
    }
    TEST_EXIT();
}
