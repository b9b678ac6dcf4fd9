/* Cores shared by the eigensolver front ends (not part of the public linalg interface). */
#ifndef ANCF_EIGEN_INTERNAL_H
#define ANCF_EIGEN_INTERNAL_H

#include "linalg/eigen.h"

/* Dense A x = mu B x (B SPD): the k mu selected by which, ascending, B-orthonormal vectors
   into r (allocated here). ANCF_ERR_SINGULAR if B is not positive definite. */
ancf_status ancf_eigen_dense_pencil(const ancf_csc *A, const ancf_csc *B, int k, ancf_eigen_which which,
                                    ancf_eigen_result *r);

/* Dense shift-invert for the k lowest eigenpairs of K x = lambda M x (M SPD) with a shift
   sigma < 0 moved down until K - sigma M is positive definite; ascending, M-orthonormal. */
ancf_status ancf_eigen_dense_lowest(const ancf_csc *K, const ancf_csc *M, int k, double sigma,
                                    ancf_eigen_result *r);

/* ARPACK mode 2 on A x = mu B x with B already factorised (ops, bctx): the k mu selected by
   which, ascending, B-orthonormal vectors into r (allocated here). 1 <= k < n - 1. */
ancf_status ancf_eigen_arpack_pencil(const ancf_csc *A, const ancf_csc *B, const ancf_linsolver_ops *ops,
                                     void *bctx, int k, ancf_eigen_which which,
                                     const ancf_eigen_options *o, ancf_eigen_result *r);

/* ARPACK mode 3 (shift-invert) on K x = lambda B x (B SPD) with F = K - sigma B already
   factorised (ops, fctx): the k eigenvalues nearest sigma from above when sigma lies below
   the spectrum, ascending lambda, B-orthonormal vectors into r. 1 <= k < n - 1. */
ancf_status ancf_eigen_arpack_shift_invert(const ancf_csc *B, double sigma,
                                           const ancf_linsolver_ops *ops, void *fctx, int k,
                                           const ancf_eigen_options *o, ancf_eigen_result *r);

/* Allocates r->values (k) and r->vectors (n x k), sets n and k; ANCF_ERR_NOMEM. */
ancf_status ancf_eigen_result_alloc(ancf_eigen_result *r, int n, int k);

#endif
