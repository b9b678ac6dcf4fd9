/* CHOLMOD backend: simplicial LDL' of the upper triangle, pre-permuted so factor/solve never copy. */
#include "linalg/linsolve.h"

#include "core/alloc.h"
#include "linalg/linsolve_internal.h"

#include <cholmod.h>
#include <math.h>
#include <string.h>

/* Mode: simplicial LDL' (Common->supernodal = CHOLMOD_SIMPLICIAL, final_ll = FALSE).
   Measured on this project's block-banded beam matrices (tests/linalg/bench_linsolve.c
   generator, 2-core x86-64, Debian 12 CHOLMOD 3.0.14 with reference BLAS), factor time per
   call, standard cholmod_analyze + cholmod_factorize:

       n       supernodal LL'   simplicial LL'   simplicial LDL'
       61          31 us            5.2 us           4.9 us
       253        169 us             22 us            21 us
       1021       608 us             89 us            85 us
       4097      2274 us            353 us           334 us      (ring: 3093 / 415 / 390 us)

   The factors of these matrices have tiny supernodes (a band of ~8), so the supernodal
   BLAS path is pure overhead; LDL' also avoids the square roots and gives the inertia
   directly from D. Hence simplicial LDL'.

   Zero-copy layout: analyze runs cholmod_analyze once on the pattern of triu(A) to get the
   fill-reducing ordering P (AMD/METIS as CHOLMOD chooses, postordered), then builds the
   upper triangle of C = P A P' in private arrays with a scatter map from A's entries, and
   analyses C again with the natural ordering. With a natural ordering and stype > 0,
   cholmod_factorize passes C straight to cholmod_rowfac (no transposed copies), and the
   simplicial factor keeps its exactly-sized columns, so after the first factorisation
   neither factor nor solve (cholmod_solve2 with reused X/Y/E, see the note in solve)
   allocates. Avoiding the two per-factor transposes also makes the factorisation ~1.6x
   faster than the standard calls above (n = 1021: 55 vs 95 us, n = 4097: 219 vs 343 us).

   No pivoting: LDL' of an indefinite matrix exists only if no leading principal minor of
   P A P' vanishes. An exact zero pivot (CHOLMOD_NOT_POSDEF in LDL' mode) is reported as
   ANCF_ERR_SINGULAR even for a nonsingular indefinite matrix (use klu/umfpack/dense to
   solve such systems); the inertia is only available when the factorisation completed. */

typedef struct {
    cholmod_common common;
    cholmod_factor *L;
    cholmod_sparse C;   /* header over c_colptr/c_rowind/c_values (not owned by CHOLMOD) */
    cholmod_dense B;    /* header over bwork */
    cholmod_dense *X, *Y, *E; /* cholmod_solve2 workspaces, reused */
    int n, nnz;
    int *perm;          /* C(k, l) = A(perm[k], perm[l]) */
    int *c_colptr, *c_rowind;
    double *c_values;
    int *map;           /* A entry p -> C entry, or -1 if it lies in C's strict lower part */
    double *bwork;
    ancf_status state;  /* status of the last factor (ANCF_ERR_INVALID before the first) */
    int d_complete;     /* D defined for all columns (no exact zero pivot) */
    ancf_inertia inertia;
} chm_ctx;

static void chm_ctx_free(void *vctx)
{
    chm_ctx *c = vctx;
    if (!c) return;
    cholmod_free_factor(&c->L, &c->common);
    cholmod_free_dense(&c->X, &c->common);
    cholmod_free_dense(&c->Y, &c->common);
    cholmod_free_dense(&c->E, &c->common);
    cholmod_finish(&c->common);
    ancf_free(c->perm);
    ancf_free(c->c_colptr);
    ancf_free(c->c_rowind);
    ancf_free(c->c_values);
    ancf_free(c->map);
    ancf_free(c->bwork);
    ancf_free(c);
}

static ancf_status chm_status(const cholmod_common *cm)
{
    return cm->status == CHOLMOD_OUT_OF_MEMORY ? ANCF_ERR_NOMEM : ANCF_ERR_INVALID;
}

/* Fills a cholmod_sparse header for an upper-stored symmetric CSC (no copy). */
static void chm_wrap(cholmod_sparse *S, int n, int *colptr, int *rowind, double *values)
{
    memset(S, 0, sizeof *S);
    S->nrow = (size_t)n;
    S->ncol = (size_t)n;
    S->nzmax = (size_t)colptr[n];
    S->p = colptr;
    S->i = rowind;
    S->nz = NULL;
    S->x = values;
    S->z = NULL;
    S->stype = 1;
    S->itype = CHOLMOD_INT;
    S->xtype = values ? CHOLMOD_REAL : CHOLMOD_PATTERN;
    S->dtype = CHOLMOD_DOUBLE;
    S->sorted = 1;
    S->packed = 1;
}

/* Builds triu(P A P') and the scatter map; rows sorted within each column. */
static ancf_status chm_build_permuted(chm_ctx *c, const ancf_csc *A)
{
    const int n = A->n;
    int *pinv = ancf_malloc(((size_t)n + 1) * sizeof *pinv);
    int *next = ancf_calloc((size_t)n + 1, sizeof *next);
    int *src = ancf_malloc((A->nnz > 0 ? (size_t)A->nnz : 1) * sizeof *src);
    c->c_colptr = ancf_calloc((size_t)n + 1, sizeof *c->c_colptr);
    c->map = ancf_malloc((A->nnz > 0 ? (size_t)A->nnz : 1) * sizeof *c->map);
    ancf_status st = ANCF_OK;
    if (!pinv || !next || !src || !c->c_colptr || !c->map) {
        st = ANCF_ERR_NOMEM;
        goto done;
    }
    for (int k = 0; k < n; k++) pinv[c->perm[k]] = k;
    for (int j = 0; j < n; j++)
        for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            const int ci = pinv[A->rowind[p]], cj = pinv[j];
            if (ci <= cj) c->c_colptr[cj + 1]++;
        }
    for (int k = 0; k < n; k++) c->c_colptr[k + 1] += c->c_colptr[k];
    const int cnz = c->c_colptr[n];
    c->c_rowind = ancf_malloc((cnz > 0 ? (size_t)cnz : 1) * sizeof *c->c_rowind);
    c->c_values = ancf_calloc(cnz > 0 ? (size_t)cnz : 1, sizeof *c->c_values);
    if (!c->c_rowind || !c->c_values) {
        st = ANCF_ERR_NOMEM;
        goto done;
    }
    for (int k = 0; k < n; k++) next[k] = c->c_colptr[k];
    for (int j = 0; j < n; j++)
        for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            const int ci = pinv[A->rowind[p]], cj = pinv[j];
            if (ci <= cj) {
                const int q = next[cj]++;
                c->c_rowind[q] = ci;
                src[q] = p;
            } else {
                c->map[p] = -1;
            }
        }
    /* insertion sort of each (short) column, carrying the source index */
    for (int k = 0; k < n; k++)
        for (int q = c->c_colptr[k] + 1; q < c->c_colptr[k + 1]; q++) {
            const int r = c->c_rowind[q], s = src[q];
            int t = q - 1;
            while (t >= c->c_colptr[k] && c->c_rowind[t] > r) {
                c->c_rowind[t + 1] = c->c_rowind[t];
                src[t + 1] = src[t];
                t--;
            }
            c->c_rowind[t + 1] = r;
            src[t + 1] = s;
        }
    for (int q = 0; q < cnz; q++) c->map[src[q]] = q;
done:
    ancf_free(pinv);
    ancf_free(next);
    ancf_free(src);
    return st;
}

/* Orders A (upper triangle of its pattern), builds P A P' and analyses it. */
static ancf_status chm_ctx_analyze(void **out, const ancf_csc *A)
{
    if (!out) return ANCF_ERR_INVALID;
    *out = NULL;
    if (ancf_linalg_check_csc(A) != ANCF_OK) return ANCF_ERR_INVALID;
    ancf_linalg_install_hooks();
    chm_ctx *c = ancf_calloc(1, sizeof *c);
    if (!c) return ANCF_ERR_NOMEM;
    if (!cholmod_start(&c->common)) {
        ancf_free(c);
        return ANCF_ERR_NOMEM;
    }
    cholmod_common *cm = &c->common;
    cm->print = 0;
    cm->supernodal = CHOLMOD_SIMPLICIAL;
    cm->final_ll = 0;
    cm->final_asis = 1;
    c->n = A->n;
    c->nnz = A->nnz;
    c->state = ANCF_ERR_INVALID;
    ancf_status st = ANCF_OK;

    c->perm = ancf_malloc(((size_t)A->n + 1) * sizeof *c->perm);
    c->bwork = ancf_calloc((size_t)A->n + 1, sizeof *c->bwork);
    if (!c->perm || !c->bwork) {
        st = ANCF_ERR_NOMEM;
        goto fail;
    }
    /* 1. fill-reducing ordering of the original pattern */
    cholmod_sparse Aw;
    chm_wrap(&Aw, A->n, A->colptr, A->rowind, NULL);
    cholmod_factor *L0 = cholmod_analyze(&Aw, cm);
    if (!L0) {
        st = chm_status(cm);
        goto fail;
    }
    memcpy(c->perm, L0->Perm, (size_t)A->n * sizeof *c->perm);
    cholmod_free_factor(&L0, cm);
    /* 2. permuted upper triangle and scatter map */
    st = chm_build_permuted(c, A);
    if (st != ANCF_OK) goto fail;
    chm_wrap(&c->C, A->n, c->c_colptr, c->c_rowind, c->c_values);
    /* 3. symbolic factor of C in its natural order */
    cm->nmethods = 1;
    cm->method[0].ordering = CHOLMOD_NATURAL;
    cm->postorder = 0;
    c->L = cholmod_analyze(&c->C, cm);
    if (!c->L) {
        st = chm_status(cm);
        goto fail;
    }
    memset(&c->B, 0, sizeof c->B);
    c->B.nrow = (size_t)A->n;
    c->B.ncol = 1;
    c->B.nzmax = (size_t)A->n;
    c->B.d = (size_t)A->n;
    c->B.x = c->bwork;
    c->B.xtype = CHOLMOD_REAL;
    c->B.dtype = CHOLMOD_DOUBLE;
    *out = c;
    return ANCF_OK;
fail:
    chm_ctx_free(c);
    return st;
}

/* Numeric LDL' of A; counts the signs of D. */
static ancf_status chm_ctx_factor(void *vctx, const ancf_csc *A)
{
    chm_ctx *c = vctx;
    if (!c || !A || A->n != c->n || A->nnz != c->nnz || !A->values) return ANCF_ERR_INVALID;
    cholmod_common *cm = &c->common;
    for (int p = 0; p < c->nnz; p++) {
        const int q = c->map[p];
        if (q >= 0) c->c_values[q] = A->values[p];
    }
    c->d_complete = 0;
    if (!cholmod_factorize(&c->C, c->L, cm)) return c->state = chm_status(cm);
    if (cm->status == CHOLMOD_NOT_POSDEF || c->L->minor < (size_t)c->n)
        return c->state = ANCF_ERR_SINGULAR; /* exact zero pivot: D incomplete */
    const int *Lp = c->L->p;
    const double *Lx = c->L->x;
    double dmax = 0.0;
    int nonfinite = 0;
    for (int j = 0; j < c->n; j++) {
        const double d = Lx[Lp[j]];
        if (!isfinite(d)) nonfinite = 1;
        if (fabs(d) > dmax) dmax = fabs(d);
    }
    if (nonfinite) return c->state = ANCF_ERR_SINGULAR;
    /* A pivot is numerically zero when it kept no significant digit of its own diagonal
       entry: |d_j| <= RTOL |C_jj| (d_j = C_jj - sum l^2 d is a cancellation), or, for a zero
       diagonal, |d_j| <= RTOL max|d|. Judging each pivot against its own row keeps fine,
       well-posed meshes (pivot ratios ~ 1/n^3) from being called singular, while a
       rigid-body mode still cancels to round-off. */
    ancf_inertia in = {0, 0, 0};
    for (int j = 0; j < c->n; j++) {
        const double d = Lx[Lp[j]];
        const int last = c->c_colptr[j + 1] - 1; /* upper triangle: diagonal is last */
        const double cjj = (last >= c->c_colptr[j] && c->c_rowind[last] == j) ? fabs(c->c_values[last]) : 0.0;
        const double scale = cjj > 0.0 ? cjj : dmax;
        if (fabs(d) <= ANCF_LINSOLVE_PIVOT_RTOL * scale)
            in.zero++;
        else if (d > 0.0)
            in.positive++;
        else
            in.negative++;
    }
    c->inertia = in;
    c->d_complete = 1;
    if (in.zero > 0 || (c->n > 0 && !(dmax > 0.0))) return c->state = ANCF_ERR_SINGULAR;
    return c->state = ANCF_OK;
}

/* x = A^{-1} b: permute b into B, cholmod_solve2 (LDL')^{-1}, permute back. */
static ancf_status chm_ctx_solve(void *vctx, const double *b, double *x)
{
    chm_ctx *c = vctx;
    if (!c || !b || !x) return ANCF_ERR_INVALID;
    if (c->state != ANCF_OK) return c->state;
    for (int k = 0; k < c->n; k++) c->bwork[k] = b[c->perm[k]];
    /* CHOLMOD 3.0.x quirk: for a simplicial factor, cholmod_solve2 ensures Y is a 4 x n
       workspace (4 right-hand sides at a time) but leaves it reshaped to 1 x n, so the next
       call's cholmod_ensure_dense sees a different shape and reallocates Y (two
       allocations per solve). Restoring the shape of the still-large-enough buffer makes
       the reuse work; if a CHOLMOD version wants another shape it simply reallocates. */
    if (c->Y && c->Y->ncol == (size_t)c->n && c->Y->nzmax >= 4 * (size_t)c->n && c->Y->nrow < 4) {
        c->Y->nrow = 4;
        c->Y->d = 4;
    }
    if (!cholmod_solve2(CHOLMOD_A, c->L, &c->B, NULL, &c->X, NULL, &c->Y, &c->E, &c->common))
        return chm_status(&c->common);
    const double *y = c->X->x;
    for (int k = 0; k < c->n; k++) x[c->perm[k]] = y[k];
    return ANCF_OK;
}

/* Signs of D (Sylvester's law of inertia); zero counts pivots below the threshold. */
static ancf_status chm_ctx_inertia(void *vctx, ancf_inertia *out)
{
    chm_ctx *c = vctx;
    if (!c || !out) return ANCF_ERR_INVALID;
    if (!c->d_complete) return c->state == ANCF_OK ? ANCF_ERR_INVALID : c->state;
    *out = c->inertia;
    return ANCF_OK;
}

const ancf_linsolver_ops ancf_linsolver_cholmod = {
    .name = "cholmod",
    .symmetric_only = 1,
    .analyze = chm_ctx_analyze,
    .factor = chm_ctx_factor,
    .solve = chm_ctx_solve,
    .inertia = chm_ctx_inertia,
    .free = chm_ctx_free,
};
