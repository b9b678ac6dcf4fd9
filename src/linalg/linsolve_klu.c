/* KLU backend: sparse LU with partial pivoting; analyse once, refactor with the old pivots. */
#include "linalg/linsolve.h"

#include "core/alloc.h"
#include "linalg/linsolve_internal.h"

#include <klu.h>
#include <string.h>

/* Refactorisation policy.
   klu_refactor keeps the pivot sequence of the last full klu_factor. After each refactor
   rcond = klu_rcond (min |U_kk| / max |U_kk| of the row-scaled factor, O(n)) is compared
   with its value after the last full factorisation. If it dropped below KLU_REFRESH_RATIO
   (1e-2) times that reference (the reused pivots became 100x worse than fresh partial
   pivoting gave: a tiny pivot, or growth that shows up on the diagonal), or refactor hit a
   zero pivot, or rcond fell to the singularity threshold, the matrix is factored again from
   scratch with klu_factor (new pivots; this allocates a new Numeric object, unavoidable with
   KLU, and also resets the reference). The matrix is singular when that fresh factorisation
   reports KLU_SINGULAR or its rcond <= ANCF_LINSOLVE_PIVOT_RTOL.
   klu_rgrowth (the reciprocal pivot growth) is not used: it costs 25% (n = 1021) to 70%
   (n = 4097) of a refactorisation of the beam matrices, while rcond costs 2%; the test of an indefinite matrix with a weak diagonal refactored with the
   pivots of a diagonally dominant one (tests/linalg/test_linsolve_solve.c) shows that the
   rcond test triggers the fallback (without it the residual grows to 1e-8). */
#define KLU_REFRESH_RATIO 1e-2

typedef struct {
    klu_common common;
    klu_symbolic *symbolic;
    klu_numeric *numeric;
    int n, nnz;
    int *colptr, *rowind; /* private copy of the analysed pattern */
    ancf_status state;    /* status of the last factor (ANCF_ERR_INVALID before the first) */
    int need_fresh;       /* next factor must be a full klu_factor */
    double rcond_ref;     /* klu_rcond after the last full factorisation */
} klu_ctx;

static void klu_ctx_free(void *vctx)
{
    klu_ctx *c = vctx;
    if (!c) return;
    if (c->numeric) klu_free_numeric(&c->numeric, &c->common);
    if (c->symbolic) klu_free_symbolic(&c->symbolic, &c->common);
    ancf_free(c->colptr);
    ancf_free(c->rowind);
    ancf_free(c);
}

/* Analyses the pattern of A with BTF + AMD and keeps a private copy of it. */
static ancf_status klu_ctx_analyze(void **out, const ancf_csc *A)
{
    if (!out) return ANCF_ERR_INVALID;
    *out = NULL;
    if (ancf_linalg_check_csc(A) != ANCF_OK) return ANCF_ERR_INVALID;
    ancf_linalg_install_hooks();
    klu_ctx *c = ancf_calloc(1, sizeof *c);
    if (!c) return ANCF_ERR_NOMEM;
    klu_defaults(&c->common);
    c->n = A->n;
    c->nnz = A->nnz;
    c->colptr = ancf_malloc(((size_t)A->n + 1) * sizeof *c->colptr);
    c->rowind = ancf_malloc((A->nnz > 0 ? (size_t)A->nnz : 1) * sizeof *c->rowind);
    if (!c->colptr || !c->rowind) {
        klu_ctx_free(c);
        return ANCF_ERR_NOMEM;
    }
    memcpy(c->colptr, A->colptr, ((size_t)A->n + 1) * sizeof *c->colptr);
    if (A->nnz > 0) memcpy(c->rowind, A->rowind, (size_t)A->nnz * sizeof *c->rowind);
    c->symbolic = klu_analyze(c->n, c->colptr, c->rowind, &c->common);
    if (!c->symbolic) {
        const int st = c->common.status;
        klu_ctx_free(c);
        return st == KLU_OUT_OF_MEMORY ? ANCF_ERR_NOMEM : ANCF_ERR_INVALID;
    }
    c->need_fresh = 1;
    c->state = ANCF_ERR_INVALID;
    *out = c;
    return ANCF_OK;
}

/* Fresh klu_factor with new pivots; sets the reference quality indicators. */
static ancf_status klu_fresh(klu_ctx *c, double *values)
{
    if (c->numeric) klu_free_numeric(&c->numeric, &c->common);
    c->numeric = klu_factor(c->colptr, c->rowind, values, c->symbolic, &c->common);
    if (!c->numeric) {
        c->need_fresh = 1;
        if (c->common.status == KLU_SINGULAR) return ANCF_ERR_SINGULAR;
        return c->common.status == KLU_OUT_OF_MEMORY ? ANCF_ERR_NOMEM : ANCF_ERR_INVALID;
    }
    c->need_fresh = 0;
    if (c->common.status == KLU_SINGULAR) { /* only when halt_if_singular is off */
        c->need_fresh = 1;
        return ANCF_ERR_SINGULAR;
    }
    klu_rcond(c->symbolic, c->numeric, &c->common);
    c->rcond_ref = c->common.rcond;
    if (ancf_linalg_ratio_singular(c->common.rcond)) {
        c->need_fresh = 1;
        return ANCF_ERR_SINGULAR;
    }
    return ANCF_OK;
}

/* Numeric LU of A: refactor with the old pivots when possible, else a fresh factor. */
static ancf_status klu_ctx_factor(void *vctx, const ancf_csc *A)
{
    klu_ctx *c = vctx;
    if (!c || !A || A->n != c->n || A->nnz != c->nnz || !A->values) return ANCF_ERR_INVALID;
    if (!c->need_fresh && c->numeric) {
        const int done =
            klu_refactor(c->colptr, c->rowind, A->values, c->symbolic, c->numeric, &c->common);
        if (done && c->common.status == KLU_OK) {
            klu_rcond(c->symbolic, c->numeric, &c->common);
            const double rc = c->common.rcond;
            if (!ancf_linalg_ratio_singular(rc) && rc >= KLU_REFRESH_RATIO * c->rcond_ref)
                return c->state = ANCF_OK;
        } else if (c->common.status != KLU_SINGULAR) {
            c->need_fresh = 1;
            return c->state = c->common.status == KLU_OUT_OF_MEMORY ? ANCF_ERR_NOMEM
                                                                    : ANCF_ERR_INVALID;
        }
    }
    return c->state = klu_fresh(c, A->values);
}

/* x = A^{-1} b using the last successful factorisation (klu_solve works in place in x). */
static ancf_status klu_ctx_solve(void *vctx, const double *b, double *x)
{
    klu_ctx *c = vctx;
    if (!c || !b || !x) return ANCF_ERR_INVALID;
    if (c->state != ANCF_OK) return c->state;
    if (x != b) memcpy(x, b, (size_t)c->n * sizeof *x);
    if (!klu_solve(c->symbolic, c->numeric, c->n, 1, x, &c->common)) return ANCF_ERR_INVALID;
    return ANCF_OK;
}

/* LU pivots carry no inertia information. */
static ancf_status klu_ctx_inertia(void *vctx, ancf_inertia *out)
{
    (void)vctx;
    (void)out;
    return ANCF_ERR_UNSUPPORTED;
}

const ancf_linsolver_ops ancf_linsolver_klu = {
    .name = "klu",
    .symmetric_only = 0,
    .analyze = klu_ctx_analyze,
    .factor = klu_ctx_factor,
    .solve = klu_ctx_solve,
    .inertia = klu_ctx_inertia,
    .free = klu_ctx_free,
};
