/* Linear-solver ops table over SuiteSparse and LAPACK: analyse once, factor many, solve. */
#ifndef ANCF_LINSOLVE_H
#define ANCF_LINSOLVE_H

#include "linalg/sparse.h"

#include <stddef.h>

/* Singularity threshold shared by all backends. A factorisation is reported as
   ANCF_ERR_SINGULAR when an exactly zero pivot occurs or when its pivot ratio
   min |pivot| / max |pivot| is <= ANCF_LINSOLVE_PIVOT_RTOL (~450 machine epsilons), where the
   pivots are |U_kk| of the row-scaled LU (klu_rcond, UMFPACK Info[UMFPACK_RCOND]), |D_kk| of
   CHOLMOD's LDL', or |eigenvalues| of the 1x1/2x2 blocks of the dense Bunch-Kaufman D.
   Measured on the test matrices: an unsupported spring chain (4 rigid translations) gives
   ratios of 2e-17 .. 5e-15 from rounding for n = 64 .. 16000, while regular beam matrices,
   even clamped chains with cond ~ n^2, stay above 1e-5 (the pivot ratio is not 1/cond). The
   ratio is unit dependent for CHOLMOD (no scaling): slope vs position pivots of an ANCF beam
   in SI units differ by ~h^2/12, still far above the threshold for any real section. */
#define ANCF_LINSOLVE_PIVOT_RTOL 1e-13

/* Inertia of a symmetric matrix: counts of positive, negative and zero pivots/eigenvalues. */
typedef struct {
    int positive, negative, zero;
} ancf_inertia;

typedef struct ancf_linsolver ancf_linsolver;

/* One backend. All functions return ANCF_OK or an error; ANCF_ERR_SINGULAR when the matrix
   is (numerically) singular, ANCF_ERR_UNSUPPORTED when a backend cannot do the request
   (e.g. inertia from an LU), ANCF_ERR_INVALID for bad arguments (n < 1, a matrix whose n or
   nnz differ from the analysed one, solve before any factor). A backend keeps its own
   workspace; after the first factorisation, factor and solve allocate nothing except inside
   a library that cannot avoid it: UMFPACK's Numeric object on every factor, and a new KLU
   Numeric when the refactor policy falls back to a full factorisation (see the backend
   files; ancf_linalg_lib_alloc_count measures it). symmetric_only backends read one
   triangle of the full-pattern matrix. After a failed factor, solve returns the same
   error; inertia still answers for the symmetric backends if the factorisation ran to
   completion (with zero = pivots below ANCF_LINSOLVE_PIVOT_RTOL), else ANCF_ERR_SINGULAR.
   A context is not thread-safe; distinct contexts may be used from distinct threads once
   the first analyze of the process has returned. */
typedef struct {
    const char *name;      /* "klu", "cholmod", "umfpack", "dense" */
    int symmetric_only;    /* 1 if the backend requires a symmetric matrix */
    /* Symbolic analysis of the pattern of A (values unused). Creates *ctx. */
    ancf_status (*analyze)(void **ctx, const ancf_csc *A);
    /* Numeric factorisation of A, whose pattern must equal the analysed one (only n and nnz
       are checked). Refactorisations reuse the symbolic analysis. */
    ancf_status (*factor)(void *ctx, const ancf_csc *A);
    /* Solves A x = b with the last factorisation; x and b may alias. */
    ancf_status (*solve)(void *ctx, const double *b, double *x);
    /* Inertia of the last factorised (symmetric) matrix. */
    ancf_status (*inertia)(void *ctx, ancf_inertia *out);
    /* Frees ctx (NULL is ignored). */
    void (*free)(void *ctx);
} ancf_linsolver_ops;

/* Backends compiled in. */
extern const ancf_linsolver_ops ancf_linsolver_klu;
extern const ancf_linsolver_ops ancf_linsolver_cholmod;
extern const ancf_linsolver_ops ancf_linsolver_umfpack;
extern const ancf_linsolver_ops ancf_linsolver_dense;

/* Looks a backend up by name ("klu", "cholmod", "umfpack", "dense", or "default");
   NULL if unknown. */
const ancf_linsolver_ops *ancf_linsolver_find(const char *name);
/* The backend used when none is chosen (the fastest in the benchmark). */
const ancf_linsolver_ops *ancf_linsolver_default(void);
/* NULL-terminated list of all backends, for the benchmark and tests. */
const ancf_linsolver_ops *const *ancf_linsolver_all(void);

/* Number of allocations (malloc/calloc/realloc) SuiteSparse has made in this process since
   linalg installed its counting hooks in SuiteSparse_config (at the first analyze or the
   first call of this function). With ancf_alloc_count it lets tests assert that a Newton
   loop allocates nothing. LAPACK (dense backend) is called only through workspace routines
   and allocates nothing. */
size_t ancf_linalg_lib_alloc_count(void);

#endif
