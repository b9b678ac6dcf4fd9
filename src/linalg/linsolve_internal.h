/* Helpers shared by the linear-solver backends (not part of the public linalg interface). */
#ifndef ANCF_LINSOLVE_INTERNAL_H
#define ANCF_LINSOLVE_INTERNAL_H

#include "linalg/linsolve.h"

/* Installs, once per process, counting allocation hooks and a NULL printf in
   SuiteSparse_config (so SuiteSparse never prints and its allocations can be counted by
   ancf_linalg_lib_alloc_count). Every SuiteSparse backend calls it before its first library
   call. Not thread-safe on the very first call. */
void ancf_linalg_install_hooks(void);

/* ANCF_OK if A is a square CSC with non-negative size and consistent colptr, else
   ANCF_ERR_INVALID. Checks only the header and colptr[0], colptr[n] (O(1)). */
ancf_status ancf_linalg_check_csc(const ancf_csc *A);

/* True when the pivot ratio r = min|pivot| / max|pivot| marks the matrix as numerically
   singular (r <= ANCF_LINSOLVE_PIVOT_RTOL, or r is NaN). */
int ancf_linalg_ratio_singular(double r);

#endif
