/* Dense LAPACK backend (test oracle): Bunch-Kaufman L D L' (dsytrf/dsytrs) on a dense copy. */
#include "linalg/linsolve.h"

#include "core/alloc.h"
#include "linalg/linsolve_internal.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

/* A dense column-major copy of the lower triangle is factored with LAPACKE_dsytrf_work
   (uplo 'L', workspace sized by a query at analyze, so factor/solve allocate nothing).
   D is block diagonal with 1x1 and 2x2 blocks; the eigenvalues of the blocks give the
   inertia (Sylvester). Singular rule: dsytrf reports INFO > 0 (a D(k,k) exactly zero), or
   min |lambda| <= ANCF_LINSOLVE_PIVOT_RTOL * max |lambda| over the eigenvalues lambda of
   all blocks of D (zero counts those eigenvalues), or a non-finite entry in D.
   Memory and time are O(n^2) and O(n^3): meant for tests and small systems only. */

typedef struct {
    int n, nnz;
    double *a;     /* n*n, column major */
    lapack_int *ipiv;
    double *work;
    lapack_int lwork;
    ancf_status state;
    int d_complete;
    ancf_inertia inertia;
} dense_ctx;

static void dense_ctx_free(void *vctx)
{
    dense_ctx *c = vctx;
    if (!c) return;
    ancf_free(c->a);
    ancf_free(c->ipiv);
    ancf_free(c->work);
    ancf_free(c);
}

/* Allocates the dense copy and the dsytrf workspace (size from a workspace query). */
static ancf_status dense_ctx_analyze(void **out, const ancf_csc *A)
{
    if (!out) return ANCF_ERR_INVALID;
    *out = NULL;
    if (ancf_linalg_check_csc(A) != ANCF_OK) return ANCF_ERR_INVALID;
    dense_ctx *c = ancf_calloc(1, sizeof *c);
    if (!c) return ANCF_ERR_NOMEM;
    c->n = A->n;
    c->nnz = A->nnz;
    c->state = ANCF_ERR_INVALID;
    c->a = ancf_calloc((size_t)A->n * (size_t)A->n, sizeof *c->a);
    c->ipiv = ancf_calloc((size_t)A->n, sizeof *c->ipiv);
    if (!c->a || !c->ipiv) {
        dense_ctx_free(c);
        return ANCF_ERR_NOMEM;
    }
    double wq = 0.0;
    const lapack_int info =
        LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'L', c->n, c->a, c->n, c->ipiv, &wq, -1);
    c->lwork = info == 0 && wq >= 1.0 ? (lapack_int)wq : 1;
    if (c->lwork < c->n) c->lwork = c->n > 0 ? c->n : 1;
    c->work = ancf_malloc((size_t)c->lwork * sizeof *c->work);
    if (!c->work) {
        dense_ctx_free(c);
        return ANCF_ERR_NOMEM;
    }
    *out = c;
    return ANCF_OK;
}

/* Eigenvalues of the symmetric 2x2 block [p q; q r], larger magnitude first. */
static void eig2(double p, double q, double r, double *l1, double *l2)
{
    const double m = 0.5 * (p + r);
    const double h = hypot(0.5 * (p - r), q);
    *l1 = m >= 0.0 ? m + h : m - h;
    const double det = p * r - q * q;
    *l2 = *l1 != 0.0 ? det / *l1 : 0.0;
}

/* Scatters the lower triangle of A into the dense copy and runs dsytrf. */
static ancf_status dense_ctx_factor(void *vctx, const ancf_csc *A)
{
    dense_ctx *c = vctx;
    if (!c || !A || A->n != c->n || A->nnz != c->nnz || !A->values) return ANCF_ERR_INVALID;
    const size_t n = (size_t)c->n;
    memset(c->a, 0, n * n * sizeof *c->a);
    for (int j = 0; j < c->n; j++)
        for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            const int i = A->rowind[p];
            if (i >= j) c->a[(size_t)j * n + (size_t)i] = A->values[p];
        }
    c->d_complete = 0;
    const lapack_int info = LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'L', c->n, c->a, c->n, c->ipiv,
                                                c->work, c->lwork);
    if (info < 0) return c->state = ANCF_ERR_INVALID;
    /* INFO > 0: D(info, info) is exactly zero, but the factorisation was completed. */
    double lmax = 0.0;
    int nonfinite = 0;
    for (int pass = 0; pass < 2; pass++) {
        ancf_inertia in = {0, 0, 0};
        double lmin = INFINITY;
        for (int k = 0; k < c->n;) {
            double l[2];
            int nb = 1;
            const double dkk = c->a[(size_t)k * n + (size_t)k];
            if (c->ipiv[k] > 0 || k + 1 >= c->n) {
                l[0] = dkk;
            } else {
                const double off = c->a[(size_t)k * n + (size_t)k + 1];
                const double dk1 = c->a[(size_t)(k + 1) * n + (size_t)k + 1];
                eig2(dkk, off, dk1, &l[0], &l[1]);
                nb = 2;
            }
            for (int t = 0; t < nb; t++) {
                const double al = fabs(l[t]);
                if (pass == 0) {
                    if (!isfinite(l[t])) nonfinite = 1;
                    if (al > lmax) lmax = al;
                    continue;
                }
                if (al < lmin) lmin = al;
                if (al <= ANCF_LINSOLVE_PIVOT_RTOL * lmax)
                    in.zero++;
                else if (l[t] > 0.0)
                    in.positive++;
                else
                    in.negative++;
            }
            k += nb;
        }
        if (pass == 0 && nonfinite) return c->state = ANCF_ERR_SINGULAR;
        if (pass == 1) {
            c->inertia = in;
            c->d_complete = 1;
            if (info > 0 || lmax == 0.0 || ancf_linalg_ratio_singular(lmin / lmax))
                return c->state = ANCF_ERR_SINGULAR;
        }
    }
    return c->state = ANCF_OK;
}

/* x = A^{-1} b with dsytrs (x may alias b). */
static ancf_status dense_ctx_solve(void *vctx, const double *b, double *x)
{
    dense_ctx *c = vctx;
    if (!c || !b || !x) return ANCF_ERR_INVALID;
    if (c->state != ANCF_OK) return c->state;
    if (x != b) memcpy(x, b, (size_t)c->n * sizeof *x);
    const lapack_int info =
        LAPACKE_dsytrs_work(LAPACK_COL_MAJOR, 'L', c->n, 1, c->a, c->n, c->ipiv, x, c->n);
    return info == 0 ? ANCF_OK : ANCF_ERR_INVALID;
}

/* Inertia from the eigenvalues of the 1x1 and 2x2 blocks of D. */
static ancf_status dense_ctx_inertia(void *vctx, ancf_inertia *out)
{
    dense_ctx *c = vctx;
    if (!c || !out) return ANCF_ERR_INVALID;
    if (!c->d_complete) return c->state == ANCF_OK ? ANCF_ERR_INVALID : c->state;
    *out = c->inertia;
    return ANCF_OK;
}

const ancf_linsolver_ops ancf_linsolver_dense = {
    .name = "dense",
    .symmetric_only = 1,
    .analyze = dense_ctx_analyze,
    .factor = dense_ctx_factor,
    .solve = dense_ctx_solve,
    .inertia = dense_ctx_inertia,
    .free = dense_ctx_free,
};
