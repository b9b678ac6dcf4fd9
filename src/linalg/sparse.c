/* Compressed sparse column matrix: allocation, product and entry lookup. */
#include "linalg/sparse.h"

#include "core/alloc.h"

#include <stddef.h>

ancf_status ancf_csc_alloc(ancf_csc *A, int n, int nnz)
{
    if (!A) return ANCF_ERR_INVALID;
    A->n = 0;
    A->nnz = 0;
    A->colptr = NULL;
    A->rowind = NULL;
    A->values = NULL;
    if (n < 0 || nnz < 0) return ANCF_ERR_INVALID;
    A->colptr = ancf_calloc((size_t)n + 1, sizeof *A->colptr);
    A->rowind = ancf_calloc(nnz > 0 ? (size_t)nnz : 1, sizeof *A->rowind);
    A->values = ancf_calloc(nnz > 0 ? (size_t)nnz : 1, sizeof *A->values);
    if (!A->colptr || !A->rowind || !A->values) {
        ancf_csc_free(A);
        return ANCF_ERR_NOMEM;
    }
    A->n = n;
    A->nnz = nnz;
    return ANCF_OK;
}

void ancf_csc_free(ancf_csc *A)
{
    if (!A) return;
    ancf_free(A->colptr);
    ancf_free(A->rowind);
    ancf_free(A->values);
    A->n = 0;
    A->nnz = 0;
    A->colptr = NULL;
    A->rowind = NULL;
    A->values = NULL;
}

void ancf_csc_matvec(const ancf_csc *A, const double *x, double *y)
{
    const int n = A->n;
    for (int i = 0; i < n; i++) y[i] = 0.0;
    for (int j = 0; j < n; j++) {
        const double xj = x[j];
        for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++) y[A->rowind[p]] += A->values[p] * xj;
    }
}

int ancf_csc_find(const ancf_csc *A, int i, int j)
{
    if (!A || j < 0 || j >= A->n || i < 0 || i >= A->n) return -1;
    int lo = A->colptr[j], hi = A->colptr[j + 1] - 1;
    while (lo <= hi) {
        const int mid = lo + (hi - lo) / 2;
        const int r = A->rowind[mid];
        if (r == i) return mid;
        if (r < i)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}
