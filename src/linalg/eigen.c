/* Eigensolver front ends: method choice, definite pencils, lowest eigenpairs by shift-invert. */
#include "linalg/eigen.h"

#include "core/alloc.h"
#include "linalg/eigen_internal.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

void ancf_eigen_options_default(ancf_eigen_options *o)
{
    memset(o, 0, sizeof *o);
    o->method = ANCF_EIGEN_AUTO;
    o->dense_max_n = ANCF_EIGEN_DENSE_MAX_N;
}

void ancf_eigen_result_free(ancf_eigen_result *r)
{
    if (!r) return;
    ancf_free(r->values);
    ancf_free(r->vectors);
    r->values = NULL;
    r->vectors = NULL;
    r->k = 0;
}

ancf_status ancf_eigen_result_alloc(ancf_eigen_result *r, int n, int k)
{
    ancf_eigen_result_free(r);
    r->values = ancf_malloc((size_t)(k > 0 ? k : 1) * sizeof *r->values);
    r->vectors = ancf_malloc((size_t)n * (size_t)(k > 0 ? k : 1) * sizeof *r->vectors);
    if (!r->values || !r->vectors) {
        ancf_eigen_result_free(r);
        return ANCF_ERR_NOMEM;
    }
    r->n = n;
    r->k = k;
    return ANCF_OK;
}

/* DENSE or SPARSE for a problem of order n with k wanted pairs (ARPACK needs k < n - 1). */
static ancf_eigen_method choose(const ancf_eigen_options *o, int n, int k)
{
    const ancf_eigen_method m = o ? o->method : ANCF_EIGEN_AUTO;
    if (m == ANCF_EIGEN_DENSE) return ANCF_EIGEN_DENSE;
    if (m == ANCF_EIGEN_SPARSE) return k < n - 1 ? ANCF_EIGEN_SPARSE : ANCF_EIGEN_DENSE;
    const int cross = o && o->dense_max_n > 0 ? o->dense_max_n : ANCF_EIGEN_DENSE_MAX_N;
    return n <= cross || k >= n - 1 ? ANCF_EIGEN_DENSE : ANCF_EIGEN_SPARSE;
}

static const ancf_linsolver_ops *factor_ops(const ancf_eigen_options *o)
{
    return o && o->factor ? o->factor : &ancf_linsolver_cholmod;
}

static int same_shape(const ancf_csc *A, const ancf_csc *B)
{
    return A && B && A->n == B->n && A->nnz == B->nnz && A->n >= 1 && A->values && B->values;
}

ancf_status ancf_eigen_pencil(const ancf_csc *A, const ancf_csc *B, int k, ancf_eigen_which which,
                              const ancf_eigen_options *o, ancf_eigen_result *r)
{
    memset(r, 0, sizeof *r);
    if (!same_shape(A, B) || k < 1 || k > A->n) return ANCF_ERR_INVALID;
    const ancf_eigen_method m = choose(o, A->n, k);
    if (m == ANCF_EIGEN_DENSE) return ancf_eigen_dense_pencil(A, B, k, which, r);
    const ancf_linsolver_ops *ops = factor_ops(o);
    void *ctx = NULL;
    ancf_status st = ops->analyze(&ctx, B);
    if (st == ANCF_OK) {
        st = ops->factor(ctx, B);
        r->factorizations++;
    }
    if (st == ANCF_OK) {
        ancf_inertia in;
        const ancf_status ist = ops->inertia(ctx, &in);
        if (ist == ANCF_ERR_UNSUPPORTED) st = ANCF_ERR_UNSUPPORTED; /* cannot check B is definite */
        else if (ist != ANCF_OK || in.negative > 0 || in.zero > 0) st = ANCF_ERR_SINGULAR;
    }
    if (st == ANCF_OK) st = ancf_eigen_arpack_pencil(A, B, ops, ctx, k, which, o, r);
    if (ctx) ops->free(ctx);
    return st;
}

/* Shift-invert as a definite pencil. With B = K - sigma M positive definite (sigma below the
   spectrum), K x = lambda M x  <=>  M x = mu B x, mu = 1 / (lambda - sigma) > 0, and the
   lowest lambda are the largest mu. Eigenvalues near sigma (rigid modes at 0, the lowest
   elastic ones) are those that Lanczos on OP = B^-1 M finds first; sigma < 0 makes B regular
   when K is singular (free-free) and lets the LDL' (no pivoting) run on a definite matrix.
   Back: lambda = sigma + 1/mu; the B-normalised x (x'Bx = (lambda - sigma) x'Mx = 1) are
   rescaled by sqrt(lambda - sigma) to M-normalised ones. */
static ancf_status lowest_sparse(const ancf_csc *K, const ancf_csc *M, int k, double shift,
                                 const ancf_eigen_options *o, ancf_eigen_result *r)
{
    const int n = K->n;
    const ancf_linsolver_ops *ops = factor_ops(o);
    ancf_csc B = {n, K->nnz, K->colptr, K->rowind, NULL};
    B.values = ancf_malloc((size_t)(K->nnz > 0 ? K->nnz : 1) * sizeof *B.values);
    if (!B.values) return ANCF_ERR_NOMEM;
    void *ctx = NULL;
    ancf_status st = ops->analyze(&ctx, &B);
    double sigma = shift;
    for (int attempt = 0; st == ANCF_OK; attempt++) {
        for (int p = 0; p < K->nnz; p++) B.values[p] = K->values[p] - sigma * M->values[p];
        st = ops->factor(ctx, &B);
        r->factorizations++;
        ancf_inertia in = {0, 0, 0};
        if (st == ANCF_OK) {
            const ancf_status ist = ops->inertia(ctx, &in);
            if (ist == ANCF_ERR_UNSUPPORTED) {
                st = ANCF_ERR_UNSUPPORTED; /* the shift cannot be validated without inertia */
                break;
            }
        }
        if (st == ANCF_OK && in.negative == 0 && in.zero == 0) break;
        if (st != ANCF_OK && st != ANCF_ERR_SINGULAR) break;
        if (attempt >= 12) {
            st = ANCF_ERR_SINGULAR;
            break;
        }
        st = ANCF_OK;
        sigma *= 10.0;
    }
    if (st == ANCF_OK) st = ancf_eigen_arpack_shift_invert(M, sigma, ops, ctx, k, o, r);
    r->shift = sigma;
    if (ctx) ops->free(ctx);
    ancf_free(B.values);
    return st;
}

/* Rayleigh-Ritz refinement of the computed pairs: with X the n x k vectors, the projected
   pencil (X'KX) y = lambda (X'MX) y (k x k, dsygv) gives the best approximations from span X
   and new vectors X y. Both solvers compute nu = 1 / (lambda - sigma) to an absolute
   accuracy of ~eps nu_max = eps / (lambda_1 - sigma) (ARPACK's orthogonalisation and dsyevr
   work relative to the largest nu), so lambda far above |sigma| loses relative accuracy
   (eps lambda / |sigma|: measured 5e-10 on the 40-element free ring, sigma = -2.2, lambda up
   to 1.3e7). Their vectors are much better (angle ~ eps nu_max / gap in nu), and the Ritz
   values from them are accurate to the square of that plus the round-off of K itself
   (eps |x|'|K||x|), whatever the shift: after refinement dense and sparse agree to ~1e-13
   there. Cost: 2k sparse products and O(k^2 n). */
static ancf_status rayleigh_ritz(const ancf_csc *K, const ancf_csc *M, ancf_eigen_result *r)
{
    const int n = r->n, k = r->k;
    if (k < 1) return ANCF_OK;
    const size_t nk = (size_t)n * (size_t)k, kk = (size_t)k * (size_t)k;
    double *kx = ancf_malloc(nk * sizeof *kx), *mx = ancf_malloc(nk * sizeof *mx);
    double *a = ancf_malloc(kk * sizeof *a), *b = ancf_malloc(kk * sizeof *b);
    double *w = ancf_malloc((size_t)k * sizeof *w);
    ancf_status st = ANCF_OK;
    if (!kx || !mx || !a || !b || !w) {
        st = ANCF_ERR_NOMEM;
        goto done;
    }
    for (int j = 0; j < k; j++) {
        ancf_csc_matvec(K, r->vectors + (size_t)j * (size_t)n, kx + (size_t)j * (size_t)n);
        ancf_csc_matvec(M, r->vectors + (size_t)j * (size_t)n, mx + (size_t)j * (size_t)n);
    }
    for (int i = 0; i < k; i++)
        for (int j = 0; j <= i; j++) {
            const double *xi = r->vectors + (size_t)i * (size_t)n;
            const double *kj = kx + (size_t)j * (size_t)n, *mj = mx + (size_t)j * (size_t)n;
            const double *ki = kx + (size_t)i * (size_t)n, *mi = mx + (size_t)i * (size_t)n;
            const double *xj = r->vectors + (size_t)j * (size_t)n;
            double sa = 0.0, sb = 0.0;
            for (int t = 0; t < n; t++) {
                sa += xi[t] * kj[t] + xj[t] * ki[t];
                sb += xi[t] * mj[t] + xj[t] * mi[t];
            }
            a[(size_t)j * (size_t)k + (size_t)i] = a[(size_t)i * (size_t)k + (size_t)j] = 0.5 * sa;
            b[(size_t)j * (size_t)k + (size_t)i] = b[(size_t)i * (size_t)k + (size_t)j] = 0.5 * sb;
        }
    const lapack_int info = LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'V', 'L', k, a, k, b, k, w);
    if (info != 0) goto done; /* keep the unrefined pairs (X'MX not definite: cannot happen for M SPD) */
    /* X <- X Y, column by column through kx as scratch */
    memset(kx, 0, nk * sizeof *kx);
    for (int j = 0; j < k; j++)
        for (int i = 0; i < k; i++) {
            const double y = a[(size_t)j * (size_t)k + (size_t)i];
            const double *xi = r->vectors + (size_t)i * (size_t)n;
            double *out = kx + (size_t)j * (size_t)n;
            for (int t = 0; t < n; t++) out[t] += y * xi[t];
        }
    memcpy(r->vectors, kx, nk * sizeof *kx);
    memcpy(r->values, w, (size_t)k * sizeof *w);
done:
    ancf_free(kx);
    ancf_free(mx);
    ancf_free(a);
    ancf_free(b);
    ancf_free(w);
    return st;
}

ancf_status ancf_eigen_lowest(const ancf_csc *K, const ancf_csc *M, int k, double shift,
                              const ancf_eigen_options *o, ancf_eigen_result *r)
{
    memset(r, 0, sizeof *r);
    if (!same_shape(K, M) || k < 1 || k > K->n || !(shift < 0)) return ANCF_ERR_INVALID;
    ancf_status st = choose(o, K->n, k) == ANCF_EIGEN_DENSE ? ancf_eigen_dense_lowest(K, M, k, shift, r)
                                                             : lowest_sparse(K, M, k, shift, o, r);
    if ((st == ANCF_OK || st == ANCF_ERR_MAX_ITER) && r->k > 0) {
        const ancf_status rs = rayleigh_ritz(K, M, r);
        if (rs != ANCF_OK) st = rs;
    }
    return st;
}
