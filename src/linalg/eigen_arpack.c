/* Sparse Lanczos (ARPACK): definite pencils in mode 2 and shift-invert in mode 3, over a SuiteSparse factor. */
#include "linalg/eigen_internal.h"

#include "core/alloc.h"

#include <arpack/arpack.h>
#include <string.h>

/* Implicitly restarted Lanczos (ARPACK dsaupd/dseupd, bmat "G"). Mode 2, "regular inverse":
   OP = B^-1 A is symmetric in the B inner product, so Lanczos in that inner product
   converges to the extreme mu with B-orthonormal Ritz vectors; each step needs one product
   with A, one solve with B (the factor made by the caller, reused throughout) and products
   with B for the inner products. Mode 3, shift-invert: OP = (K - sigma B)^-1 B, also
   symmetric in the B inner product, its largest eigenvalues nu = 1 / (lambda - sigma) belong
   to the lambda nearest sigma; one solve per step. Convergence test (ARPACK):
   ||OP x - theta x||_B <= tol max(|theta|, eps^(2/3)) per Ritz pair. The starting vector is a fixed pseudo-random one (splitmix64), so
   results are reproducible run to run; ARPACK's own random start (dlarnv with a SAVEd seed)
   would make them depend on the call history. All workspace is allocated before the
   reverse-communication loop; ARPACK itself allocates nothing (Fortran static storage, which
   is also why it is not thread-safe). */

static double splitmix_uniform(unsigned long long *s)
{
    unsigned long long z = (*s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double)(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* Mode 2 (shift_invert == 0): OP = F^-1 A with F = B factorised, inner product B.
   Mode 3 (shift_invert != 0): K x = lambda B x with F = K - sigma B factorised,
   OP = F^-1 B, inner product B; the largest nu = 1 / (lambda - sigma) are wanted and dseupd
   returns lambda = sigma + 1 / nu (A unused). */
static ancf_status arpack_run(int shift_invert, double sigma, const ancf_csc *A, const ancf_csc *B,
                              const ancf_linsolver_ops *ops, void *bctx, int k, const char *which,
                              const ancf_eigen_options *o, ancf_eigen_result *r)
{
    const int n = B->n;
    if (n < 3 || k < 1 || k >= n - 1) return ANCF_ERR_INVALID;
    int ncv = o && o->ncv > 0 ? o->ncv : (2 * k + 1 > k + 24 ? 2 * k + 1 : k + 24);
    if (ncv > n) ncv = n;
    if (ncv <= k) ncv = k + 1;
    const double tol = o && o->tol > 0 ? o->tol : 0.0; /* 0: ARPACK uses machine epsilon */
    const int maxit = o && o->max_restarts > 0 ? o->max_restarts : 500;
    const int lworkl = ncv * (ncv + 8);
    double *resid = ancf_malloc((size_t)n * sizeof *resid);
    double *v = ancf_malloc((size_t)n * (size_t)ncv * sizeof *v);
    double *workd = ancf_malloc(3 * (size_t)n * sizeof *workd);
    double *workl = ancf_malloc((size_t)lworkl * sizeof *workl);
    a_int *select = ancf_calloc((size_t)ncv, sizeof *select);
    double *d = ancf_malloc((size_t)ncv * sizeof *d);
    ancf_status st = ANCF_OK;
    if (!resid || !v || !workd || !workl || !select || !d) {
        st = ANCF_ERR_NOMEM;
        goto done;
    }
    unsigned long long seed = 0x2545f4914f6cdd1dULL;
    for (int i = 0; i < n; i++) resid[i] = splitmix_uniform(&seed);
    a_int iparam[11] = {0}, ipntr[11] = {0};
    iparam[0] = 1;     /* exact shifts */
    iparam[2] = maxit; /* restarts */
    iparam[3] = 1;
    iparam[6] = shift_invert ? 3 : 2;
    a_int ido = 0, info = 1; /* info = 1: resid holds the starting vector */
    int applies = 0;
    for (;;) {
        dsaupd_c(&ido, "G", n, which, k, tol, resid, ncv, v, n, iparam, ipntr, workd, workl,
                 lworkl, &info);
        if (shift_invert && (ido == -1 || ido == 1)) {
            double *x = workd + ipntr[0] - 1, *y = workd + ipntr[1] - 1;
            /* mode 3: y = F^-1 B x; for ido = 1, B x is already in workd(ipntr(3)) */
            if (ido == -1) ancf_csc_matvec(B, x, y);
            else memcpy(y, workd + ipntr[2] - 1, (size_t)n * sizeof *y);
            st = ops->solve(bctx, y, y);
            applies++;
            if (st != ANCF_OK) goto done;
        } else if (ido == -1 || ido == 1) {
            double *x = workd + ipntr[0] - 1, *y = workd + ipntr[1] - 1;
            /* mode 2 contract: y = B^-1 A x, and x is overwritten with A x */
            ancf_csc_matvec(A, x, y);
            memcpy(x, y, (size_t)n * sizeof *x);
            st = ops->solve(bctx, y, y);
            applies++;
            if (st != ANCF_OK) goto done;
        } else if (ido == 2) {
            ancf_csc_matvec(B, workd + ipntr[0] - 1, workd + ipntr[1] - 1);
        } else {
            break;
        }
    }
    r->operator_applies += applies;
    r->restarts += (int)iparam[2];
    if (info < 0) {
        st = ANCF_ERR_INVALID;
        goto done;
    }
    int nconv = (int)iparam[4];
    if (info == 1 || info == 3) st = ANCF_ERR_MAX_ITER; /* keep the converged pairs */
    if (nconv > k) nconv = k;
    if (nconv < 1) {
        st = ANCF_ERR_MAX_ITER;
        goto done;
    }
    /* Ritz vectors of the converged pairs, written into the first columns of v (allowed by
       dseupd: "Z may be the first NEV columns of V"). */
    a_int einfo = 0;
    dseupd_c(1, "A", select, d, v, n, sigma, "G", n, which, k, tol, resid, ncv, v, n, iparam,
             ipntr, workd, workl, lworkl, &einfo);
    if (einfo != 0) {
        st = ANCF_ERR_INVALID;
        goto done;
    }
    nconv = (int)iparam[4] < k ? (int)iparam[4] : k;
    ancf_status ast = ancf_eigen_result_alloc(r, n, nconv);
    if (ast != ANCF_OK) {
        st = ast;
        goto done;
    }
    /* dseupd returns the values in ascending order with the vectors alongside (mode 3:
       lambda, ascending; mode 2: mu, ascending). */
    memcpy(r->values, d, (size_t)nconv * sizeof *d);
    memcpy(r->vectors, v, (size_t)n * (size_t)nconv * sizeof *v);
    r->used = ANCF_EIGEN_SPARSE;
done:
    ancf_free(resid);
    ancf_free(v);
    ancf_free(workd);
    ancf_free(workl);
    ancf_free(select);
    ancf_free(d);
    return st;
}

ancf_status ancf_eigen_arpack_pencil(const ancf_csc *A, const ancf_csc *B, const ancf_linsolver_ops *ops,
                                     void *bctx, int k, ancf_eigen_which which,
                                     const ancf_eigen_options *o, ancf_eigen_result *r)
{
    if (A->n != B->n) return ANCF_ERR_INVALID;
    const char *w = which == ANCF_EIGEN_SMALLEST ? "SA" : which == ANCF_EIGEN_MAGNITUDE ? "LM" : "LA";
    return arpack_run(0, 0.0, A, B, ops, bctx, k, w, o, r);
}

ancf_status ancf_eigen_arpack_shift_invert(const ancf_csc *B, double sigma,
                                           const ancf_linsolver_ops *ops, void *fctx, int k,
                                           const ancf_eigen_options *o, ancf_eigen_result *r)
{
    return arpack_run(1, sigma, NULL, B, ops, fctx, k, "LA", o, r);
}
