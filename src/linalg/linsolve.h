/* Linear-solver ops table over SuiteSparse and LAPACK: analyse once, factor many, solve. */
#ifndef ANCF_LINSOLVE_H
#define ANCF_LINSOLVE_H

#include "linalg/sparse.h"

#include <stddef.h>

/* Singularity threshold shared by all backends. A factorisation is reported as
   ANCF_ERR_SINGULAR when an exactly zero pivot occurs or when its pivot ratio
   min |pivot| / max |pivot| is <= ANCF_LINSOLVE_PIVOT_RTOL (~45 machine epsilons), where the
   pivots are |U_kk| of the row-scaled LU (klu_rcond, UMFPACK Info[UMFPACK_RCOND]), |D_kk| of
   CHOLMOD's LDL', or |eigenvalues| of the 1x1/2x2 blocks of the dense Bunch-Kaufman D.
   A structurally or exactly singular matrix gives a ratio of 0, one with a rigid-body null
   space a ratio of O(eps) from rounding; a regular ANCF tangent, even of a thin beam with
   thousands of dofs, stays many orders above the threshold. */
#define ANCF_LINSOLVE_PIVOT_RTOL 1e-14

/* Inertia of a symmetric matrix: counts of positive, negative and zero pivots/eigenvalues. */
typedef struct {
    int positive, negative, zero;
} ancf_inertia;

typedef struct ancf_linsolver ancf_linsolver;

/* One backend. All functions return ANCF_OK or an error; ANCF_ERR_SINGULAR when the matrix
   is (numerically) singular, ANCF_ERR_UNSUPPORTED when a backend cannot do the request
   (e.g. inertia from an LU). A backend keeps its own workspace; factor and solve allocate
   nothing after analyze (except inside the libraries where they cannot avoid it: UMFPACK's
   Numeric object per factor, and a fresh KLU factorisation when the refactor policy falls
   back; see the backend files). After a failed factor, solve returns the same error;
   inertia still answers for the symmetric backends if the factorisation ran to completion
   (with zero = pivots below ANCF_LINSOLVE_PIVOT_RTOL), else ANCF_ERR_SINGULAR.
   A context is not thread-safe; distinct contexts may be used from distinct threads once
   the first analyze of the process has returned. */
typedef struct {
    const char *name;      /* "klu", "cholmod", "umfpack", "dense" */
    int symmetric_only;    /* 1 if the backend requires a symmetric matrix */
    /* Symbolic analysis of the pattern of A (values unused). Creates *ctx. */
    ancf_status (*analyze)(void **ctx, const ancf_csc *A);
    /* Numeric factorisation of A, whose pattern must equal the analysed one. */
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
