/* Test matrices shaped like ANCF beam stiffnesses (4 dofs/node, 8x8 element blocks). */
#ifndef ANCF_TESTMAT_H
#define ANCF_TESTMAT_H

#include "linalg/sparse.h"

/* Small deterministic generator (splitmix64). */
typedef struct {
    unsigned long long s;
} tm_rng;

/* Uniform in [-1, 1). */
double tm_uniform(tm_rng *r);

typedef enum {
    TM_SPD,   /* element K = T'ST + eta*GG' (T = [-I I], S 4x4 SPD, G 8x8 random): SPD */
    TM_CHAIN  /* element K = T'ST only: an unsupported spring chain, null space = translations */
} tm_kind;

/* Assembles the full-pattern CSC of a beam with `nodes` nodes and nodes-1 elements
   (ring != 0: nodes elements, the last coupling the last node to node 0). Global dofs
   fixed[0..nfixed-1] (node*4 + local) are eliminated (rows and columns removed). Values
   depend on rng; the pattern only on (nodes, ring, fixed). Returns 0 on success. */
int tm_beam(ancf_csc *A, int nodes, int ring, const int *fixed, int nfixed, tm_kind kind,
            double eta, tm_rng *rng);

/* Overwrites the values of A (keeping its pattern) with a strictly diagonally dominant
   symmetric matrix whose diagonal is negative exactly at the dofs i with i % every == 0
   (every <= 0: none). Returns the number of negative diagonal entries, which is the number
   of negative eigenvalues (inertia is constant along D + t(A - D), t in [0, 1]). */
int tm_diag_dominant(ancf_csc *A, int every, tm_rng *rng);

/* Overwrites the values of A (keeping its pattern): off-diagonal entries random in [-1, 1),
   diagonal entries random of magnitude <= scale. For scale << 1 a symmetric indefinite
   matrix that needs off-diagonal pivots (LDL' without pivoting or LU with diagonal pivots
   are unstable on it). */
void tm_weak_diagonal(ancf_csc *A, double scale, tm_rng *rng);

/* Block tridiagonal A = S D S' over `nodes` nodes of 4 dofs, S = I + N with N random 4x4
   blocks (scale 0.25) on the block sub-diagonal, D diagonal of magnitude in [0.5, 1.5],
   negative at dofs i % every == 0. Sylvester: A has exactly that many negative eigenvalues.
   Returns the count, or -1 on allocation failure. */
int tm_congruent(ancf_csc *A, int nodes, int every, tm_rng *rng);

/* Dense n x n A = Q diag(d) Q' (Q random orthogonal), stored as a full CSC. */
int tm_dense_qdq(ancf_csc *A, int n, const double *d, tm_rng *rng);

/* Copy of A with row and column k removed from the pattern (an empty column). */
int tm_drop_dof(ancf_csc *out, const ancf_csc *A, int k);

/* Relative residual ||A x - b||_2 / ||b||_2 (scratch r of length n). */
double tm_residual(const ancf_csc *A, const double *x, const double *b, double *r);

/* Deep copy. Returns 0 on success. */
int tm_copy(ancf_csc *out, const ancf_csc *A);

#endif
