/* Symmetric generalized eigensolvers: dense LAPACK and sparse Lanczos (ARPACK) on a SuiteSparse factor. */
#ifndef ANCF_EIGEN_H
#define ANCF_EIGEN_H

#include "linalg/linsolve.h"
#include "linalg/sparse.h"

/* Which end of the spectrum a pencil solve returns: the k algebraically smallest, largest,
   or largest in magnitude (both ends). */
typedef enum { ANCF_EIGEN_SMALLEST, ANCF_EIGEN_LARGEST, ANCF_EIGEN_MAGNITUDE } ancf_eigen_which;

/* Method choice. AUTO picks DENSE when n <= ancf_eigen_options.dense_max_n, else SPARSE. */
typedef enum { ANCF_EIGEN_AUTO, ANCF_EIGEN_DENSE, ANCF_EIGEN_SPARSE } ancf_eigen_method;

/* Default AUTO crossover (matrix order n). Measured with the eigen benchmark (README, "Eigen
   analysis"; tests/verify/bench_eigen.c): first 6 elastic frequencies (16 pairs) of the free
   ring, reference BLAS/LAPACK, best of 20, dense vs sparse total ms: n = 40: 0.28 / 0.28,
   48: 0.36 / 0.62, 64: 0.54 / 0.83, 80: 0.84 / 0.62, 120: 1.9 / 1.3, 320: 18 / 3.5. (Up to
   n = 40 the Lanczos basis of 40 vectors is the whole space and ARPACK is a dense solve.)
   Dense is chosen up to n = 64. */
#define ANCF_EIGEN_DENSE_MAX_N 64

typedef struct {
    ancf_eigen_method method;
    int dense_max_n;     /* AUTO crossover; <= 0 means ANCF_EIGEN_DENSE_MAX_N */
    double tol;          /* ARPACK relative residual tolerance; <= 0 means machine epsilon */
    int ncv;             /* Lanczos basis size; <= 0 means min(n, max(2 k + 1, k + 24)) */
    int max_restarts;    /* ARPACK implicit restarts; <= 0 means 500 */
    const ancf_linsolver_ops *factor; /* factorisation of B; NULL means CHOLMOD */
} ancf_eigen_options;

/* Fills o with the defaults (AUTO, crossover ANCF_EIGEN_DENSE_MAX_N, tol eps, CHOLMOD). */
void ancf_eigen_options_default(ancf_eigen_options *o);

/* Eigenpairs returned by the solvers. values[0..k) in ascending order; vectors column major,
   n x k, column j belongs to values[j]. */
typedef struct {
    int n, k;
    double *values;
    double *vectors;
    ancf_eigen_method used; /* DENSE or SPARSE */
    int restarts;           /* ARPACK: implicit restarts taken; dense: 0 */
    int operator_applies;   /* ARPACK: applications of OP (= solves with B); dense: 0 */
    int factorizations;     /* numeric factorisations of B (sparse shifts tried) */
    double shift;           /* ancf_eigen_lowest: the shift sigma used */
} ancf_eigen_result;

/* Frees the arrays of r and zeroes it (r may be zeroed-and-unused). */
void ancf_eigen_result_free(ancf_eigen_result *r);

/* The pencil A x = mu B x with A symmetric and B symmetric positive definite, both n x n
   with the same full (both triangles) pattern. Computes the k mu selected by which with
   B-orthonormal vectors (x_i' B x_j = delta_ij), in ascending order of mu. DENSE: Cholesky
   B = L L' (dpotrf), C = L^-1 A L^-T (dsygst), the wanted eigenpairs of C (dsyevr, MRRR; all
   of them for MAGNITUDE), x = L^-T y; absolute errors O(eps ||C||). SPARSE: ARPACK
   dsaupd/dseupd in regular inverse mode 2 (OP = B^-1 A, B inner product; "SA", "LA", "LM")
   with B factorised once by o->factor (which must report the inertia, to check that B is
   definite); k must be < n - 1 (else the dense path is taken). Returns ANCF_ERR_SINGULAR when
   B is not positive definite (or its factorisation fails), ANCF_ERR_MAX_ITER when ARPACK
   does not converge within o->max_restarts (converged pairs are still returned, r->k < k),
   ANCF_ERR_INVALID for bad sizes. Not thread-safe in SPARSE mode (ARPACK keeps internal
   state in Fortran SAVE variables). */
ancf_status ancf_eigen_pencil(const ancf_csc *A, const ancf_csc *B, int k, ancf_eigen_which which,
                              const ancf_eigen_options *o, ancf_eigen_result *r);

/* The k lowest eigenpairs of K x = lambda M x, K symmetric (singular or indefinite allowed),
   M symmetric positive definite, same full pattern; ascending, M-orthonormal vectors.
   Shift-invert as a definite pencil, M x = nu (K - sigma M) x with nu = 1 / (lambda - sigma),
   the k largest nu: DENSE by Cholesky of K - sigma M (dpotrf/dsygst/dsyevr), SPARSE by ARPACK
   mode 3 on the factor of K - sigma M (o->factor, which must report the inertia: CHOLMOD or
   dense). The shift must be negative: K - sigma M is then positive definite for a positive
   semi-definite K, also a singular free-free one. Give a value of the order of (or below) the
   lowest non-zero eigenvalue: convergence is fastest when |sigma| is not much larger than the
   wanted eigenvalues, and any size below them is fine. While K - sigma M is not positive
   definite (eigenvalues below sigma: negative pivots, dpotrf failure) or numerically
   singular, sigma is moved 10 times further down, up to 12 times (then ANCF_ERR_SINGULAR).
   r->shift is the sigma used. Both paths give the lowest eigenvalues to O(eps) relative to
   their distance from sigma plus the round-off of K itself (eps |x|'|K||x| per pair), which
   dominates for fine meshes. ANCF_ERR_INVALID for shift >= 0 or bad sizes. */
ancf_status ancf_eigen_lowest(const ancf_csc *K, const ancf_csc *M, int k, double shift,
                              const ancf_eigen_options *o, ancf_eigen_result *r);

#endif
