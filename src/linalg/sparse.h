/* Compressed sparse column matrix: the one sparse type shared by assembly and the solvers. */
#ifndef ANCF_SPARSE_H
#define ANCF_SPARSE_H

#include "core/status.h"

/* Square n x n matrix in CSC form with sorted row indices in each column.
   Symmetric matrices are stored with BOTH triangles (the full pattern), so every backend
   can read it; backends that need only one triangle pick it themselves. */
typedef struct {
    int n;
    int nnz;
    int *colptr; /* n+1 */
    int *rowind; /* nnz */
    double *values; /* nnz */
} ancf_csc;

/* Allocates an n x n CSC with room for nnz entries (colptr zeroed). */
ancf_status ancf_csc_alloc(ancf_csc *A, int n, int nnz);
/* Frees the arrays of A and zeroes it. */
void ancf_csc_free(ancf_csc *A);
/* y = A x (x and y must not overlap). */
void ancf_csc_matvec(const ancf_csc *A, const double *x, double *y);
/* Index of entry (i, j) in values, or -1 if it is not in the pattern. */
int ancf_csc_find(const ancf_csc *A, int i, int j);

#endif
