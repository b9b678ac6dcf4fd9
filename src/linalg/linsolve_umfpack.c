/* UMFPACK backend: multifrontal sparse LU; symbolic once, a new Numeric object per factor. */
#include "linalg/linsolve.h"

#include "core/alloc.h"
#include "linalg/linsolve_internal.h"

#include <string.h>
#include <umfpack.h>

/* Settings: UMFPACK defaults (automatic strategy: given only the pattern it picks the
   unsymmetric strategy for the beam matrices, and forcing the symmetric one changed the
   factor time little; row scaling by sums), except no iterative refinement
   (Control[UMFPACK_IRSTEP] = 0), like the other backends: the solve needs neither the matrix
   values nor extra residual products. umfpack_di_numeric allocates a new Numeric object on
   every factor (UMFPACK has no in-place refactorisation; unavoidable); solve uses
   umfpack_di_wsolve with workspace allocated at analyze, so it allocates nothing.
   Speed: the per-factor allocation dominates on these small banded matrices. Some of
   UMFPACK's numeric work blocks exceed glibc's mmap threshold, so every factor maps, faults
   in (zeroes) and unmaps fresh pages: at n = 1021 (line) a factor takes ~2000 us, ~540 us
   with MALLOC_MMAP_THRESHOLD_/MALLOC_TRIM_THRESHOLD_ raised to 256 MB (side experiment),
   still far behind KLU and CHOLMOD (see linsolve.c). The process-wide malloc tuning is the
   application's business, not linalg's.
   Singular when UMFPACK warns UMFPACK_WARNING_singular_matrix (an exactly zero pivot) or
   Info[UMFPACK_RCOND] (min |U_kk| / max |U_kk| of the scaled factor) <=
   ANCF_LINSOLVE_PIVOT_RTOL. */

typedef struct {
    double control[UMFPACK_CONTROL];
    double info[UMFPACK_INFO];
    void *symbolic, *numeric;
    int n, nnz;
    int *colptr, *rowind; /* private copy of the analysed pattern */
    int *wi;              /* n */
    double *w;            /* 5n */
    double *bwork;        /* n, used when x aliases b */
    ancf_status state;
} umf_ctx;

static void umf_ctx_free(void *vctx)
{
    umf_ctx *c = vctx;
    if (!c) return;
    if (c->numeric) umfpack_di_free_numeric(&c->numeric);
    if (c->symbolic) umfpack_di_free_symbolic(&c->symbolic);
    ancf_free(c->colptr);
    ancf_free(c->rowind);
    ancf_free(c->wi);
    ancf_free(c->w);
    ancf_free(c->bwork);
    ancf_free(c);
}

static ancf_status umf_status(int s)
{
    if (s == UMFPACK_OK) return ANCF_OK;
    if (s == UMFPACK_WARNING_singular_matrix) return ANCF_ERR_SINGULAR;
    if (s == UMFPACK_ERROR_out_of_memory) return ANCF_ERR_NOMEM;
    return ANCF_ERR_INVALID;
}

/* umfpack_di_symbolic on the pattern of A (values not used). */
static ancf_status umf_ctx_analyze(void **out, const ancf_csc *A)
{
    if (!out) return ANCF_ERR_INVALID;
    *out = NULL;
    if (ancf_linalg_check_csc(A) != ANCF_OK) return ANCF_ERR_INVALID;
    ancf_linalg_install_hooks();
    umf_ctx *c = ancf_calloc(1, sizeof *c);
    if (!c) return ANCF_ERR_NOMEM;
    umfpack_di_defaults(c->control);
    c->control[UMFPACK_IRSTEP] = 0;
    c->n = A->n;
    c->nnz = A->nnz;
    c->state = ANCF_ERR_INVALID;
    const size_t n = (size_t)A->n;
    c->colptr = ancf_malloc((n + 1) * sizeof *c->colptr);
    c->rowind = ancf_malloc((A->nnz > 0 ? (size_t)A->nnz : 1) * sizeof *c->rowind);
    c->wi = ancf_malloc(n * sizeof *c->wi);
    c->w = ancf_malloc(5 * n * sizeof *c->w);
    c->bwork = ancf_malloc(n * sizeof *c->bwork);
    if (!c->colptr || !c->rowind || !c->wi || !c->w || !c->bwork) {
        umf_ctx_free(c);
        return ANCF_ERR_NOMEM;
    }
    memcpy(c->colptr, A->colptr, (n + 1) * sizeof *c->colptr);
    if (A->nnz > 0) memcpy(c->rowind, A->rowind, (size_t)A->nnz * sizeof *c->rowind);
    const int s = umfpack_di_symbolic(c->n, c->n, c->colptr, c->rowind, NULL, &c->symbolic,
                                      c->control, c->info);
    if (s != UMFPACK_OK) {
        umf_ctx_free(c);
        return s == UMFPACK_ERROR_out_of_memory ? ANCF_ERR_NOMEM : ANCF_ERR_INVALID;
    }
    *out = c;
    return ANCF_OK;
}

/* Frees the previous Numeric object and factors A afresh. */
static ancf_status umf_ctx_factor(void *vctx, const ancf_csc *A)
{
    umf_ctx *c = vctx;
    if (!c || !A || A->n != c->n || A->nnz != c->nnz || !A->values) return ANCF_ERR_INVALID;
    if (c->numeric) umfpack_di_free_numeric(&c->numeric);
    const int s = umfpack_di_numeric(c->colptr, c->rowind, A->values, c->symbolic, &c->numeric,
                                     c->control, c->info);
    ancf_status st = umf_status(s);
    if (st == ANCF_OK && ancf_linalg_ratio_singular(c->info[UMFPACK_RCOND]))
        st = ANCF_ERR_SINGULAR;
    return c->state = st;
}

/* x = A^{-1} b with umfpack_di_wsolve (UMFPACK_A) and the preallocated workspace. */
static ancf_status umf_ctx_solve(void *vctx, const double *b, double *x)
{
    umf_ctx *c = vctx;
    if (!c || !b || !x) return ANCF_ERR_INVALID;
    if (c->state != ANCF_OK) return c->state;
    const double *rhs = b;
    if (x == b) {
        memcpy(c->bwork, b, (size_t)c->n * sizeof *b);
        rhs = c->bwork;
    }
    const int s = umfpack_di_wsolve(UMFPACK_A, NULL, NULL, NULL, x, rhs, c->numeric, c->control,
                                    c->info, c->wi, c->w);
    return umf_status(s);
}

/* LU pivots carry no inertia information. */
static ancf_status umf_ctx_inertia(void *vctx, ancf_inertia *out)
{
    (void)vctx;
    (void)out;
    return ANCF_ERR_UNSUPPORTED;
}

const ancf_linsolver_ops ancf_linsolver_umfpack = {
    .name = "umfpack",
    .symmetric_only = 0,
    .analyze = umf_ctx_analyze,
    .factor = umf_ctx_factor,
    .solve = umf_ctx_solve,
    .inertia = umf_ctx_inertia,
    .free = umf_ctx_free,
};
