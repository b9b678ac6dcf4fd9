/* Linear-solver registry (find by name, default, list) and helpers shared by the backends. */
#include "linalg/linsolve.h"

#include "linalg/linsolve_internal.h"

#include <SuiteSparse_config.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

/* Default backend: CHOLMOD (simplicial LDL', pre-permuted; see linsolve_cholmod.c).
   Measured with tests/linalg/bench_linsolve (meson test --benchmark), 2-core x86-64,
   Debian 12, SuiteSparse 5.12, reference BLAS/LAPACK 3.11, gcc 12 -O3 release; beam
   matrices (4 dofs/node, 8x8 element blocks, 3 clamped dofs), repeated numeric
   refactorisation with new values of the analysed pattern; best of 5 batch averages;
   microseconds per factor / per solve:

     line       n=61          n=253          n=1021          n=4097
     klu      3.2 / 0.87    13.7 / 3.7     60.3 / 14.6     334 / 59
     cholmod  3.1 / 0.56    13.0 / 2.3     54.8 /  9.3     219 / 37
     umfpack   26 / 1.5      646 / 6.0     2257 / 23       1859 / 94
     dense    6.6 / 2.4      965 / 31     65910 / 498         -

     ring       n=61          n=253          n=1021          n=4097
     klu      4.0 / 0.91    16.1 / 3.8     70.2 / 15.3     386 / 61
     cholmod  3.8 / 0.61    15.7 / 2.4     65.9 /  9.8     279 / 38
     umfpack   29 / 1.4      121 / 6.2      581 / 25       2995 / 129
     dense    6.7 / 2.5      982 / 31     64823 / 512         -

   CHOLMOD is fastest for factor + solve at every size (1.1x KLU at n = 61, 1.4-1.5x at 4097;
   its solve is 1.5x faster throughout) and alone of the fast ones gives the inertia.
   (Up to n = 1021 the factor times of KLU and CHOLMOD are within ~10% and repeated runs on
   the loaded shared machine flipped single entries; n = 4097 and the solve times did not.)
   It needs a symmetric matrix (symmetric_only) and does not pivot: callers with an
   unsymmetric tangent (follower loads) or an indefinite matrix whose LDL' hits a zero
   pivot should use "klu", the next fastest. */
#define ANCF_LINSOLVER_DEFAULT ancf_linsolver_cholmod

static const ancf_linsolver_ops *const g_all[] = {
    &ancf_linsolver_klu,
    &ancf_linsolver_cholmod,
    &ancf_linsolver_umfpack,
    &ancf_linsolver_dense,
    NULL,
};

const ancf_linsolver_ops *ancf_linsolver_find(const char *name)
{
    if (!name) return NULL;
    if (strcmp(name, "default") == 0) return ancf_linsolver_default();
    for (int k = 0; g_all[k]; k++)
        if (strcmp(g_all[k]->name, name) == 0) return g_all[k];
    return NULL;
}

const ancf_linsolver_ops *ancf_linsolver_default(void) { return &ANCF_LINSOLVER_DEFAULT; }

const ancf_linsolver_ops *const *ancf_linsolver_all(void) { return g_all; }

/* ---- SuiteSparse allocation hooks ---- */

static atomic_size_t g_lib_allocs;
static atomic_int g_hooks_installed;

static void *hook_malloc(size_t size)
{
    atomic_fetch_add(&g_lib_allocs, 1);
    return malloc(size);
}

static void *hook_calloc(size_t n, size_t size)
{
    atomic_fetch_add(&g_lib_allocs, 1);
    return calloc(n, size);
}

static void *hook_realloc(void *p, size_t size)
{
    atomic_fetch_add(&g_lib_allocs, 1);
    return realloc(p, size);
}

static void hook_free(void *p) { free(p); }

void ancf_linalg_install_hooks(void)
{
    if (atomic_exchange(&g_hooks_installed, 1)) return;
    /* The hooks wrap the same malloc/free the defaults use, so blocks allocated before the
       switch are still freed correctly. */
    SuiteSparse_config.malloc_func = hook_malloc;
    SuiteSparse_config.calloc_func = hook_calloc;
    SuiteSparse_config.realloc_func = hook_realloc;
    SuiteSparse_config.free_func = hook_free;
    SuiteSparse_config.printf_func = NULL; /* linalg never prints */
}

size_t ancf_linalg_lib_alloc_count(void)
{
    ancf_linalg_install_hooks();
    return atomic_load(&g_lib_allocs);
}

ancf_status ancf_linalg_check_csc(const ancf_csc *A)
{
    if (!A || A->n < 1 || A->nnz < 0 || !A->colptr || (A->nnz > 0 && !A->rowind))
        return ANCF_ERR_INVALID;
    if (A->colptr[0] != 0 || A->colptr[A->n] != A->nnz) return ANCF_ERR_INVALID;
    return ANCF_OK;
}

int ancf_linalg_ratio_singular(double r) { return !(r > ANCF_LINSOLVE_PIVOT_RTOL); }
