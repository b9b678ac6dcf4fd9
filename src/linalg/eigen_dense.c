/* Dense symmetric-definite pencil A x = mu B x by LAPACK: Cholesky of B, dsygst, dsyevr. */
#include "linalg/eigen_internal.h"

#include "core/alloc.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

/* Scatters a full-pattern CSC into a zeroed dense column-major n x n array. */
static void to_dense(const ancf_csc *S, double *d)
{
    const size_t n = (size_t)S->n;
    memset(d, 0, n * n * sizeof *d);
    for (int j = 0; j < S->n; j++)
        for (int p = S->colptr[j]; p < S->colptr[j + 1]; p++)
            d[(size_t)j * n + (size_t)S->rowind[p]] = S->values[p];
}

/* Reduction to a standard problem: with B = L L' (lower Cholesky factor),
   A x = mu B x  <=>  C y = mu y,  C = L^-1 A L^-T,  y = L' x,
   and y'y = x' B x, so orthonormal y give B-orthonormal x = L^-T y. dsyevr (MRRR) returns
   the selected eigenpairs of C with O(eps ||C||) absolute errors in the values and
   orthogonal vectors. Cost O(n^3): tridiagonalisation dominates (4/3 n^3 flops), plus n^3
   for dsygst and n^3/3 for the Cholesky factor. a and b (dense, column major) are
   overwritten; b must not be factorised yet. ANCF_ERR_SINGULAR when dpotrf finds B not
   positive definite (r untouched then). */
static ancf_status dense_solve(int n, double *a, double *b, int k, ancf_eigen_which which, double *w,
                               lapack_int *isuppz, ancf_eigen_result *r)
{
    lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', n, b, n);
    if (info != 0) return info > 0 ? ANCF_ERR_SINGULAR : ANCF_ERR_INVALID;
    info = LAPACKE_dsygst(LAPACK_COL_MAJOR, 1, 'L', n, a, n, b, n);
    if (info != 0) return ANCF_ERR_INVALID;
    ancf_status st = ancf_eigen_result_alloc(r, n, k);
    if (st != ANCF_OK) return st;
    lapack_int found = 0;
    if (which == ANCF_EIGEN_MAGNITUDE) {
        /* both ends: all pairs, then the k of largest |mu| (a window at each end of the
           ascending list, merged by magnitude), kept in ascending order */
        double *z = ancf_malloc((size_t)n * (size_t)n * sizeof *z);
        if (!z) return ANCF_ERR_NOMEM;
        info = LAPACKE_dsyevr(LAPACK_COL_MAJOR, 'V', 'A', 'L', n, a, n, 0.0, 0.0, 0, 0, LAPACKE_dlamch('S'),
                              &found, w, z, n, isuppz);
        if (info != 0 || found != n) {
            ancf_free(z);
            return info < 0 ? ANCF_ERR_INVALID : ANCF_ERR_MAX_ITER;
        }
        int lo = 0, hi = n - 1;
        for (int t = 0; t < k; t++) {
            if (fabs(w[lo]) > fabs(w[hi])) lo++;
            else hi--;
        }
        /* the selection is w[0..lo) and w(hi..n): copy in ascending order */
        int j = 0;
        for (int i = 0; i < n; i++)
            if (i < lo || i > hi) {
                r->values[j] = w[i];
                memcpy(r->vectors + (size_t)j * (size_t)n, z + (size_t)i * (size_t)n, (size_t)n * sizeof *z);
                j++;
            }
        ancf_free(z);
    } else {
        const int largest = which == ANCF_EIGEN_LARGEST;
        const lapack_int il = largest ? n - k + 1 : 1, iu = largest ? n : k;
        info = LAPACKE_dsyevr(LAPACK_COL_MAJOR, 'V', 'I', 'L', n, a, n, 0.0, 0.0, il, iu,
                              LAPACKE_dlamch('S'), &found, w, r->vectors, n, isuppz);
        if (info != 0 || found != k) return info < 0 ? ANCF_ERR_INVALID : ANCF_ERR_MAX_ITER;
        memcpy(r->values, w, (size_t)k * sizeof *w);
    }
    info = LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'L', 'T', 'N', n, k, b, n, r->vectors, n);
    if (info != 0) return ANCF_ERR_SINGULAR;
    r->used = ANCF_EIGEN_DENSE;
    return ANCF_OK;
}

/* Workspace of the dense paths. */
typedef struct {
    double *a, *b, *w;
    lapack_int *isuppz;
} dense_work;

static ancf_status work_alloc(dense_work *d, int n, int k)
{
    const size_t nn = (size_t)n * (size_t)n;
    d->a = ancf_malloc(nn * sizeof *d->a);
    d->b = ancf_malloc(nn * sizeof *d->b);
    d->w = ancf_malloc((size_t)n * sizeof *d->w);
    d->isuppz = ancf_malloc(2 * (size_t)(n > k ? n : k) * sizeof *d->isuppz);
    return d->a && d->b && d->w && d->isuppz ? ANCF_OK : ANCF_ERR_NOMEM;
}

static void work_free(dense_work *d)
{
    ancf_free(d->a);
    ancf_free(d->b);
    ancf_free(d->w);
    ancf_free(d->isuppz);
}

ancf_status ancf_eigen_dense_pencil(const ancf_csc *A, const ancf_csc *B, int k, ancf_eigen_which which,
                                    ancf_eigen_result *r)
{
    const int n = A->n;
    if (n < 1 || B->n != n || k < 1 || k > n) return ANCF_ERR_INVALID;
    dense_work d;
    ancf_status st = work_alloc(&d, n, k);
    if (st == ANCF_OK) {
        to_dense(A, d.a);
        to_dense(B, d.b);
        st = dense_solve(n, d.a, d.b, k, which, d.w, d.isuppz, r);
    }
    if (st != ANCF_OK) ancf_eigen_result_free(r);
    work_free(&d);
    return st;
}

/* Dense shift-invert: M x = nu (K - sigma M) x, nu = 1 / (lambda - sigma), the k largest nu,
   with sigma moved 10 times further down while K - sigma M is not positive definite (dpotrf
   fails), up to 12 times. As in the sparse path, the reduction then works on C with
   ||C|| = 1 / (lambda_1 - sigma), so the wanted lowest lambda get errors of O(eps) relative
   to lambda - sigma (plus the backward error of the Cholesky factor of K - sigma M), instead
   of the O(eps lambda_max) absolute errors of the reduction with the Cholesky factor of M. */
/* One dense shift-invert solve at sigma (moved down while K - sigma M is not positive
   definite); values ascending lambda, vectors M-normalised. */
static ancf_status dense_shifted(const ancf_csc *K, const ancf_csc *M, int k, double *sigma, dense_work *d,
                                 ancf_eigen_result *r)
{
    const int n = K->n;
    ancf_status st = ANCF_OK;
    for (int attempt = 0;; attempt++) {
        to_dense(K, d->b);
        to_dense(M, d->a);
        const size_t nn = (size_t)n * (size_t)n;
        for (size_t i = 0; i < nn; i++) d->b[i] -= *sigma * d->a[i];
        r->factorizations++;
        st = dense_solve(n, d->a, d->b, k, ANCF_EIGEN_LARGEST, d->w, d->isuppz, r);
        if (st != ANCF_ERR_SINGULAR || attempt >= 12) break;
        *sigma *= 10.0;
    }
    if (st != ANCF_OK) return st;
    /* nu ascending -> lambda descending; reverse, map back, M-normalise */
    for (int a = 0, b = k - 1; a < b; a++, b--) {
        const double t = r->values[a];
        r->values[a] = r->values[b];
        r->values[b] = t;
        double *va = r->vectors + (size_t)a * (size_t)n, *vb = r->vectors + (size_t)b * (size_t)n;
        for (int i = 0; i < n; i++) {
            const double tv = va[i];
            va[i] = vb[i];
            vb[i] = tv;
        }
    }
    for (int j = 0; j < k; j++) {
        const double nu = r->values[j];
        r->values[j] = *sigma + 1.0 / nu; /* x'(K - sigma M)x = 1 -> x'Mx = nu */
        const double sc = 1.0 / sqrt(nu);
        double *x = r->vectors + (size_t)j * (size_t)n;
        for (int i = 0; i < n; i++) x[i] *= sc;
    }
    return ANCF_OK;
}

/* Dense shift-invert: M x = nu (K - sigma M) x, nu = 1 / (lambda - sigma), the k largest nu.
   The reduction works on C with ||C|| = nu_max = 1 / (lambda_1 - sigma), so nu gets absolute
   errors ~eps nu_max: relative errors of lambda = sigma + 1/nu of about eps |sigma| / lambda
   for lambda << |sigma| and eps lambda / |sigma| for lambda >> |sigma| (rigid modes:
   lambda_1 = 0), much better for the lowest modes than the absolute eps lambda_max of the
   reduction with the Cholesky factor of M. The top of a wide window is repaired by the
   Rayleigh-Ritz refinement that ancf_eigen_lowest applies to both paths (eigen.c). */
ancf_status ancf_eigen_dense_lowest(const ancf_csc *K, const ancf_csc *M, int k, double sigma,
                                    ancf_eigen_result *r)
{
    const int n = K->n;
    if (n < 1 || M->n != n || k < 1 || k > n || !(sigma < 0)) return ANCF_ERR_INVALID;
    dense_work d;
    ancf_status st = work_alloc(&d, n, k);
    if (st == ANCF_OK) st = dense_shifted(K, M, k, &sigma, &d, r);
    if (st == ANCF_OK) r->shift = sigma;
    else ancf_eigen_result_free(r);
    work_free(&d);
    return st;
}
