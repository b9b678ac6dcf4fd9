/* Eigensolvers on matrices with known spectra: dense vs ARPACK pencils (all three ends),
   lowest eigenpairs of a singular (free) and an indefinite stiffness, argument checks, mode
   shape amplitude. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/alloc.h"
#include "eigen_util.h"
#include "linalg/eigen.h"
#include "test_macros.h"
#include "linalg/testmat.h"

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Copy of the pattern of A with the identity as values. */
static int identity_like(ancf_csc *I, const ancf_csc *A)
{
    if (tm_copy(I, A) != 0) return -1;
    for (int j = 0; j < A->n; j++)
        for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++) I->values[p] = A->rowind[p] == j ? 1.0 : 0.0;
    return 0;
}

/* max_j ||A x_j - mu_j B x_j|| / (||A|| estimate) and max |x_i' B x_j - delta_ij|. */
static void residuals(const ancf_csc *A, const ancf_csc *B, const ancf_eigen_result *r, double anorm, double *res,
                      double *orth)
{
    const int n = r->n;
    double *ax = ancf_malloc((size_t)n * sizeof *ax), *bx = ancf_malloc((size_t)n * sizeof *bx);
    *res = *orth = 0.0;
    for (int j = 0; j < r->k; j++) {
        const double *x = r->vectors + (size_t)j * (size_t)n;
        ancf_csc_matvec(A, x, ax);
        ancf_csc_matvec(B, x, bx);
        double s = 0.0;
        for (int i = 0; i < n; i++) s += pow(ax[i] - r->values[j] * bx[i], 2);
        *res = fmax(*res, sqrt(s) / anorm);
        for (int l = 0; l < r->k; l++) {
            const double *y = r->vectors + (size_t)l * (size_t)n;
            double d = 0.0;
            for (int i = 0; i < n; i++) d += y[i] * bx[i];
            *orth = fmax(*orth, fabs(d - (l == j)));
        }
    }
    ancf_free(ax);
    ancf_free(bx);
}

/* A = Q diag(d) Q' with B = I and B = an SPD Q2 diag(b) Q2': dense and sparse, each end. */
static void check_pencils(void)
{
    enum { N = 60, K = 6 };
    tm_rng rng = {42};
    double d[N], b[N], ds[N];
    for (int i = 0; i < N; i++) {
        d[i] = (i % 3 == 0 ? -1.0 : 1.0) * (1.0 + i); /* spread, both signs */
        b[i] = 0.5 + 0.05 * i;
        ds[i] = d[i];
    }
    qsort(ds, N, sizeof *ds, cmp_double);
    ancf_csc A, I, B;
    ENSURE(tm_dense_qdq(&A, N, d, &rng) == 0);
    ENSURE(tm_dense_qdq(&B, N, b, &rng) == 0);
    ENSURE(identity_like(&I, &A) == 0);
    ancf_eigen_options o;
    ancf_eigen_options_default(&o);
    const ancf_eigen_which whiches[3] = {ANCF_EIGEN_SMALLEST, ANCF_EIGEN_LARGEST, ANCF_EIGEN_MAGNITUDE};
    const char *names[3] = {"smallest", "largest", "magnitude"};
    for (int w = 0; w < 3; w++) {
        /* known values against B = I: ends of the sorted d; magnitude: |d| up to 60 on both sides */
        ancf_eigen_result rd, rs;
        o.method = ANCF_EIGEN_DENSE;
        ENSURE(ancf_eigen_pencil(&A, &I, K, whiches[w], &o, &rd) == ANCF_OK);
        o.method = ANCF_EIGEN_SPARSE;
        ENSURE(ancf_eigen_pencil(&A, &I, K, whiches[w], &o, &rs) == ANCF_OK);
        ENSURE(rd.used == ANCF_EIGEN_DENSE && rs.used == ANCF_EIGEN_SPARSE && rd.k == K && rs.k == K);
        double want[K];
        if (whiches[w] == ANCF_EIGEN_SMALLEST) memcpy(want, ds, sizeof want);
        else if (whiches[w] == ANCF_EIGEN_LARGEST) memcpy(want, ds + N - K, sizeof want);
        else {
            int lo = 0, hi = N - 1, t = 0;
            for (int s = 0; s < K; s++) {
                if (fabs(ds[lo]) > fabs(ds[hi])) lo++;
                else hi--;
            }
            for (int i = 0; i < N; i++)
                if (i < lo || i > hi) want[t++] = ds[i];
        }
        double err = 0.0;
        for (int i = 0; i < K && i < rd.k && i < rs.k; i++)
            err = fmax(err, fmax(fabs(rd.values[i] - want[i]), fabs(rs.values[i] - want[i])) / 60.0);
        double res_d, orth_d, res_s, orth_s;
        residuals(&A, &I, &rd, 60.0, &res_d, &orth_d);
        residuals(&A, &I, &rs, 60.0, &res_s, &orth_s);
        printf("B = I, %-9s: max |mu - exact| / ||A|| %.2e, residual dense %.1e sparse %.1e, orthonormality %.1e %.1e\n",
               names[w], err, res_d, res_s, orth_d, orth_s);
        ENSURE_SMALL(err, 1e-12);
        ENSURE_SMALL(res_d, 1e-12);
        ENSURE_SMALL(res_s, 1e-12);
        ENSURE_SMALL(orth_d, 1e-12);
        ENSURE_SMALL(orth_s, 1e-12);
        ancf_eigen_result_free(&rd);
        ancf_eigen_result_free(&rs);

        /* general SPD B: dense and sparse agree, residuals small, B-orthonormal */
        o.method = ANCF_EIGEN_DENSE;
        ENSURE(ancf_eigen_pencil(&A, &B, K, whiches[w], &o, &rd) == ANCF_OK);
        o.method = ANCF_EIGEN_SPARSE;
        ENSURE(ancf_eigen_pencil(&A, &B, K, whiches[w], &o, &rs) == ANCF_OK);
        double diff = 0.0;
        for (int i = 0; i < K && i < rd.k && i < rs.k; i++)
            diff = fmax(diff, fabs(rd.values[i] - rs.values[i]) / fabs(rd.values[i]));
        residuals(&A, &B, &rd, 60.0, &res_d, &orth_d);
        residuals(&A, &B, &rs, 60.0, &res_s, &orth_s);
        printf("B SPD, %-9s: dense vs sparse %.2e, residual %.1e %.1e, B-orthonormality %.1e %.1e\n", names[w], diff,
               res_d, res_s, orth_d, orth_s);
        ENSURE_SMALL(diff, 1e-11);
        ENSURE_SMALL(res_d, 1e-11);
        ENSURE_SMALL(res_s, 1e-11);
        ENSURE_SMALL(orth_d, 1e-11);
        ENSURE_SMALL(orth_s, 1e-11);
        ancf_eigen_result_free(&rd);
        ancf_eigen_result_free(&rs);
    }
    /* B indefinite (A itself): not a definite pencil */
    o.method = ANCF_EIGEN_DENSE;
    ancf_eigen_result r;
    ENSURE(ancf_eigen_pencil(&I, &A, K, ANCF_EIGEN_LARGEST, &o, &r) == ANCF_ERR_SINGULAR);
    o.method = ANCF_EIGEN_SPARSE;
    ENSURE(ancf_eigen_pencil(&I, &A, K, ANCF_EIGEN_LARGEST, &o, &r) == ANCF_ERR_SINGULAR);
    ancf_csc_free(&A);
    ancf_csc_free(&B);
    ancf_csc_free(&I);
}

/* Free spring chain: K has the 4-dimensional null space of the nodal translations. The
   lowest eigenpairs (M an SPD beam-shaped matrix of the same pattern): 4 zeros, then the
   same values from both solvers; the shift must be negative. */
static void check_singular(void)
{
    tm_rng rng = {7};
    ancf_csc K, M;
    ENSURE(tm_beam(&K, 50, 0, NULL, 0, TM_CHAIN, 0.0, &rng) == 0);
    ENSURE(tm_beam(&M, 50, 0, NULL, 0, TM_SPD, 0.5, &rng) == 0);
    ancf_eigen_options o;
    ancf_eigen_options_default(&o);
    ancf_eigen_result rd, rs;
    o.method = ANCF_EIGEN_DENSE;
    ENSURE(ancf_eigen_lowest(&K, &M, 10, -1e-3, &o, &rd) == ANCF_OK);
    o.method = ANCF_EIGEN_SPARSE;
    ENSURE(ancf_eigen_lowest(&K, &M, 10, -1e-3, &o, &rs) == ANCF_OK);
    double zero = 0.0, diff = 0.0;
    for (int i = 0; i < 4; i++) zero = fmax(zero, fmax(fabs(rd.values[i]), fabs(rs.values[i])));
    for (int i = 4; i < 10; i++) diff = fmax(diff, fabs(rd.values[i] - rs.values[i]) / rd.values[i]);
    printf("free chain: 4 zero eigenvalues within %.1e (lowest non-zero %.3g), dense vs sparse %.2e\n", zero,
           rd.values[4], diff);
    ENSURE_SMALL(zero / rd.values[4], 1e-10);
    ENSURE(rd.values[4] > 1e-6);
    ENSURE_SMALL(diff, 1e-10);
    ancf_eigen_result_free(&rd);
    ancf_eigen_result_free(&rs);
    ENSURE(ancf_eigen_lowest(&K, &M, 10, 0.0, &o, &rs) == ANCF_ERR_INVALID);
    ancf_csc_free(&K);
    ancf_csc_free(&M);
}

/* Indefinite K = S D S' with a known number of negative eigenvalues (Sylvester): the lowest
   pairs include them; the sparse shift is moved below them (inertia of K - sigma M). */
static void check_indefinite(void)
{
    tm_rng rng = {11};
    ancf_csc K, M;
    const int neg = tm_congruent(&K, 40, 37, &rng); /* 160 dofs, 5 negative */
    ENSURE(neg == 5);
    ENSURE(identity_like(&M, &K) == 0);
    ancf_eigen_options o;
    ancf_eigen_options_default(&o);
    ancf_eigen_result rd, rs;
    o.method = ANCF_EIGEN_DENSE;
    ENSURE(ancf_eigen_lowest(&K, &M, neg + 3, -1e-6, &o, &rd) == ANCF_OK);
    o.method = ANCF_EIGEN_SPARSE;
    ENSURE(ancf_eigen_lowest(&K, &M, neg + 3, -1e-6, &o, &rs) == ANCF_OK);
    int nd = 0, ns = 0;
    double diff = 0.0;
    for (int i = 0; i < neg + 3; i++) {
        nd += rd.values[i] < 0;
        ns += rs.values[i] < 0;
        diff = fmax(diff, fabs(rd.values[i] - rs.values[i]) / fabs(rd.values[i]));
    }
    printf("indefinite: %d and %d negative eigenvalues (expected %d), shifts %.3g %.3g, dense vs sparse %.2e\n", nd, ns,
           neg, rd.shift, rs.shift, diff);
    ENSURE(nd == neg && ns == neg);
    ENSURE(rs.shift < rd.values[0] && rd.shift < rd.values[0]);
    ENSURE_SMALL(diff, 1e-10);
    ancf_eigen_result_free(&rd);
    ancf_eigen_result_free(&rs);
    ancf_csc_free(&K);
    ancf_csc_free(&M);
}

/* Mode shapes: amplitude-scaled configuration; a massless model is refused for vibration. */
static void check_modal_api(void)
{
    const char *ov[1] = {"beam.elements=12"};
    ancf_model *m = eigen_load("ring-eigen.json", NULL, ov, 1);
    if (!m) {
        ENSURE(0);
        return;
    }
    ancf_modal_options o;
    eigen_options(m, &o);
    o.modes = 2;
    ancf_modal_result r;
    ENSURE(ancf_modal_solve(m, NULL, 0.0, &o, &r) == ANCF_OK);
    double *work = ancf_calloc((size_t)m->neq, sizeof *work), *q = ancf_calloc((size_t)m->ndof, sizeof *q);
    const int j = r.modes[0].first;
    const double a = ancf_modal_shape(m, NULL, r.vectors + (size_t)j * (size_t)m->neq, 0.05, work, q);
    double dmax = 0.0;
    for (int nd = 0; nd < m->n_nodes; nd++)
        dmax = fmax(dmax, hypot(q[4 * nd] - m->q0[4 * nd], q[4 * nd + 1] - m->q0[4 * nd + 1]));
    printf("mode shape: scale %.4g, largest nodal displacement %.6g (asked 0.05)\n", a, dmax);
    ENSURE(a > 0);
    ENSURE_CLOSE(dmax, 0.05, 1e-12);
    ancf_free(work);
    ancf_free(q);
    ancf_modal_result_free(&r);
    m->rhoA = 0.0;
    ENSURE(ancf_modal_solve(m, NULL, 0.0, &o, &r) == ANCF_ERR_INVALID);
    ancf_model_free(m);
}

int main(void)
{
    check_pencils();
    check_singular();
    check_indefinite();
    check_modal_api();
    TEST_EXIT();
}
