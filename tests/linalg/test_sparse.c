/* Unit tests of the CSC type: allocation, entry lookup, matrix-vector product. */
#include "linalg/sparse.h"
#include "test_macros.h"

int main(void)
{
    /* A = [4 1 0; 1 3 2; 0 2 5] */
    ancf_csc A;
    ENSURE(ancf_csc_alloc(&A, 3, 7) == ANCF_OK);
    for (int j = 0; j <= 3; j++) ENSURE(A.colptr[j] == 0);
    const int cp[] = {0, 2, 5, 7}, ri[] = {0, 1, 0, 1, 2, 1, 2};
    const double v[] = {4, 1, 1, 3, 2, 2, 5};
    for (int j = 0; j <= 3; j++) A.colptr[j] = cp[j];
    for (int k = 0; k < 7; k++) {
        A.rowind[k] = ri[k];
        A.values[k] = v[k];
    }
    ENSURE(ancf_csc_find(&A, 0, 0) == 0);
    ENSURE(ancf_csc_find(&A, 1, 0) == 1);
    ENSURE(ancf_csc_find(&A, 2, 0) == -1);
    ENSURE(ancf_csc_find(&A, 2, 1) == 4);
    ENSURE(ancf_csc_find(&A, 0, 2) == -1);
    ENSURE(ancf_csc_find(&A, 2, 2) == 6);
    ENSURE(ancf_csc_find(&A, 3, 0) == -1);
    ENSURE(ancf_csc_find(&A, 0, -1) == -1);
    const double x[] = {1, -2, 3};
    double y[3];
    ancf_csc_matvec(&A, x, y);
    ENSURE_CLOSE(y[0], 2.0, 0.0);
    ENSURE_CLOSE(y[1], 1.0, 0.0);
    ENSURE_CLOSE(y[2], 11.0, 0.0);
    ancf_csc_free(&A);
    ENSURE(A.n == 0 && A.colptr == NULL && A.rowind == NULL && A.values == NULL);
    ancf_csc_free(&A); /* twice is harmless */
    ENSURE(ancf_csc_alloc(&A, -1, 0) == ANCF_ERR_INVALID);
    ENSURE(ancf_csc_alloc(&A, 2, 0) == ANCF_OK);
    ENSURE(ancf_csc_find(&A, 0, 0) == -1);
    ancf_csc_free(&A);
    TEST_EXIT();
}
