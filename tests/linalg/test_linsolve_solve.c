/* Every backend solves beam-shaped SPD and symmetric indefinite systems to ||Ax-b||/||b|| <= 1e-12. */
#include "linalg/linsolve.h"
#include "test_macros.h"
#include "testmat.h"

#include <string.h>

#define RES_TOL 1e-12

typedef struct {
    double *x, *xt, *b, *r;
} vecs;

static vecs vecs_new(int n)
{
    vecs v;
    v.x = calloc((size_t)n, sizeof(double));
    v.xt = calloc((size_t)n, sizeof(double));
    v.b = calloc((size_t)n, sizeof(double));
    v.r = calloc((size_t)n, sizeof(double));
    return v;
}

static void vecs_free(vecs *v)
{
    free(v->x);
    free(v->xt);
    free(v->b);
    free(v->r);
}

/* b = A xt with a random xt; factor, solve, return the relative residual (1 on failure). */
static double solve_once(const ancf_linsolver_ops *ops, void *ctx, const ancf_csc *A, vecs *v,
                         tm_rng *rng, int in_place)
{
    for (int i = 0; i < A->n; i++) v->xt[i] = tm_uniform(rng);
    ancf_csc_matvec(A, v->xt, v->b);
    const ancf_status fs = ops->factor(ctx, A);
    if (fs != ANCF_OK) {
        fprintf(stderr, "  %s: factor n=%d: %s\n", ops->name, A->n, ancf_status_str(fs));
        return 1.0;
    }
    ancf_status ss;
    if (in_place) {
        memcpy(v->x, v->b, (size_t)A->n * sizeof(double));
        ss = ops->solve(ctx, v->x, v->x);
    } else {
        ss = ops->solve(ctx, v->b, v->x);
    }
    if (ss != ANCF_OK) {
        fprintf(stderr, "  %s: solve n=%d: %s\n", ops->name, A->n, ancf_status_str(ss));
        return 1.0;
    }
    return tm_residual(A, v->x, v->b, v->r);
}

/* Analyse A1's pattern, factor+solve A1, then refactor+solve A2 (same pattern), twice each. */
static void check_pair(const ancf_linsolver_ops *ops, const ancf_csc *A1, const ancf_csc *A2,
                       const char *what)
{
    tm_rng rng = {7};
    vecs v = vecs_new(A1->n);
    void *ctx = NULL;
    ENSURE(ops->analyze(&ctx, A1) == ANCF_OK);
    if (!ctx) {
        vecs_free(&v);
        return;
    }
    const ancf_csc *seq[4] = {A1, A2, A1, A2};
    for (int k = 0; k < 4; k++) {
        const double res = solve_once(ops, ctx, seq[k], &v, &rng, k == 3);
        if (!(res <= RES_TOL))
            fprintf(stderr, "  %s: %s step %d n=%d residual %.3g\n", ops->name, what, k,
                    seq[k]->n, res);
        ENSURE_SMALL(res, RES_TOL);
    }
    ops->free(ctx);
    vecs_free(&v);
}

/* Solutions agree with the dense oracle (relative difference, loose: depends on cond). */
static void check_against_dense(const ancf_linsolver_ops *ops, const ancf_csc *A, double tol)
{
    tm_rng rng = {99};
    const int n = A->n;
    double *b = malloc((size_t)n * sizeof *b), *x = malloc((size_t)n * sizeof *x),
           *xd = malloc((size_t)n * sizeof *xd);
    for (int i = 0; i < n; i++) b[i] = tm_uniform(&rng);
    void *c1 = NULL, *c2 = NULL;
    ENSURE(ops->analyze(&c1, A) == ANCF_OK && ops->factor(c1, A) == ANCF_OK &&
           ops->solve(c1, b, x) == ANCF_OK);
    ENSURE(ancf_linsolver_dense.analyze(&c2, A) == ANCF_OK &&
           ancf_linsolver_dense.factor(c2, A) == ANCF_OK &&
           ancf_linsolver_dense.solve(c2, b, xd) == ANCF_OK);
    double dd = 0.0, nn = 0.0;
    for (int i = 0; i < n; i++) {
        dd += (x[i] - xd[i]) * (x[i] - xd[i]);
        nn += xd[i] * xd[i];
    }
    ENSURE_SMALL(sqrt(dd / nn), tol);
    ops->free(c1);
    ancf_linsolver_dense.free(c2);
    free(b);
    free(x);
    free(xd);
}

int main(void)
{
    const int sizes[] = {16, 64, 256, 1025}; /* nodes: n = 4*nodes - 3 (61 .. 4097) */
    const int fixed[] = {0, 1, 2};           /* clamp: position + one slope component */
    const ancf_linsolver_ops *const *all = ancf_linsolver_all();

    for (int ring = 0; ring < 2; ring++)
        for (int s = 0; s < 4; s++) {
            ancf_csc A1, A2, C1, C2, I1, I2;
            tm_rng rng = {1000u + 10u * (unsigned)s + (unsigned)ring};
            /* (a) SPD: random elements, and a clamped spring chain (cond ~ nodes^2) */
            ENSURE(tm_beam(&A1, sizes[s], ring, fixed, 3, TM_SPD, 0.1, &rng) == 0);
            ENSURE(tm_beam(&A2, sizes[s], ring, fixed, 3, TM_SPD, 0.1, &rng) == 0);
            ENSURE(A1.nnz == A2.nnz);
            const int fixed_node0[] = {0, 1, 2, 3};
            ENSURE(tm_beam(&C1, sizes[s], ring, fixed_node0, 4, TM_CHAIN, 0.0, &rng) == 0);
            ENSURE(tm_beam(&C2, sizes[s], ring, fixed_node0, 4, TM_CHAIN, 0.0, &rng) == 0);
            /* (b) symmetric indefinite with the same pattern (diagonally dominant) */
            ENSURE(tm_copy(&I1, &A1) == 0 && tm_copy(&I2, &A1) == 0);
            const int neg = tm_diag_dominant(&I1, 7, &rng);
            tm_diag_dominant(&I2, 5, &rng);
            ENSURE(neg > 0);
            for (int k = 0; all[k]; k++) {
                if (all[k] == &ancf_linsolver_dense && sizes[s] > 256) continue;
                check_pair(all[k], &A1, &A2, ring ? "spd ring" : "spd line");
                check_pair(all[k], &C1, &C2, ring ? "chain ring" : "chain line");
                check_pair(all[k], &I1, &I2, ring ? "indefinite ring" : "indefinite line");
                /* SPD then indefinite values on one analysis */
                check_pair(all[k], &A1, &I1, "spd->indefinite");
                if (sizes[s] <= 256) {
                    check_against_dense(all[k], &A1, 1e-10);
                    check_against_dense(all[k], &I1, 1e-10);
                }
            }
            ancf_csc_free(&A1);
            ancf_csc_free(&A2);
            ancf_csc_free(&C1);
            ancf_csc_free(&C2);
            ancf_csc_free(&I1);
            ancf_csc_free(&I2);
        }

    /* general symmetric indefinite, not diagonally dominant: S D S' block tridiagonal */
    for (int s = 0; s < 3; s++) {
        ancf_csc A1, A2;
        tm_rng rng = {77u + (unsigned)s};
        ENSURE(tm_congruent(&A1, sizes[s], 5, &rng) > 0);
        ENSURE(tm_congruent(&A2, sizes[s], 3, &rng) > 0);
        for (int k = 0; all[k]; k++) check_pair(all[k], &A1, &A2, "congruent indefinite");
        ancf_csc_free(&A1);
        ancf_csc_free(&A2);
    }

    /* indefinite with a weak diagonal: needs off-diagonal pivots. LU and Bunch-Kaufman
       must cope; for KLU this also exercises the refactor -> fresh factor fallback (the
       pivots of the first, diagonally dominant matrix are useless for the second). */
    for (int s = 0; s < 3; s++) {
        ancf_csc A1, A2;
        tm_rng rng = {555u + (unsigned)s};
        ENSURE(tm_beam(&A1, sizes[s], 0, fixed, 3, TM_SPD, 0.1, &rng) == 0);
        ENSURE(tm_copy(&A2, &A1) == 0);
        tm_diag_dominant(&A1, 0, &rng);
        tm_weak_diagonal(&A2, 1e-8, &rng);
        check_pair(&ancf_linsolver_klu, &A1, &A2, "weak diagonal");
        check_pair(&ancf_linsolver_umfpack, &A1, &A2, "weak diagonal");
        check_pair(&ancf_linsolver_dense, &A1, &A2, "weak diagonal");
        ancf_csc_free(&A1);
        ancf_csc_free(&A2);
    }

    /* registry */
    ENSURE(ancf_linsolver_find("klu") == &ancf_linsolver_klu);
    ENSURE(ancf_linsolver_find("cholmod") == &ancf_linsolver_cholmod);
    ENSURE(ancf_linsolver_find("umfpack") == &ancf_linsolver_umfpack);
    ENSURE(ancf_linsolver_find("dense") == &ancf_linsolver_dense);
    ENSURE(ancf_linsolver_find("default") == ancf_linsolver_default());
    ENSURE(ancf_linsolver_default() != NULL);
    ENSURE(ancf_linsolver_find("mumps") == NULL);
    ENSURE(ancf_linsolver_find(NULL) == NULL);
    int count = 0;
    for (int k = 0; all[k]; k++) count++;
    ENSURE(count == 4);

    /* bad input is rejected, not crashed on */
    for (int k = 0; all[k]; k++) {
        void *ctx = (void *)&count;
        ancf_csc bad = {0, 0, NULL, NULL, NULL};
        ENSURE(all[k]->analyze(&ctx, &bad) == ANCF_ERR_INVALID);
        ENSURE(ctx == NULL);
        all[k]->free(NULL);
        ancf_csc A;
        tm_rng rng = {3};
        ENSURE(tm_beam(&A, 8, 0, fixed, 3, TM_SPD, 0.1, &rng) == 0);
        ENSURE(all[k]->analyze(&ctx, &A) == ANCF_OK);
        double b[64] = {0}, x[64];
        ENSURE(all[k]->solve(ctx, b, x) == ANCF_ERR_INVALID); /* no factorisation yet */
        ancf_csc small = A;
        small.nnz = A.nnz - 1;
        ENSURE(all[k]->factor(ctx, &small) == ANCF_ERR_INVALID);
        all[k]->free(ctx);
        ancf_csc_free(&A);
    }
    TEST_EXIT();
}
