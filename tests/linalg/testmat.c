/* Test matrices shaped like ANCF beam stiffnesses (4 dofs/node, 8x8 element blocks). */
#include "testmat.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static unsigned long long splitmix(unsigned long long *s)
{
    unsigned long long z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double tm_uniform(tm_rng *r) { return (double)(splitmix(&r->s) >> 11) * 0x1.0p-52 - 1.0; }

typedef struct {
    int i, j;
    double v;
} triplet;

static int cmp_triplet(const void *a, const void *b)
{
    const triplet *x = a, *y = b;
    if (x->j != y->j) return x->j < y->j ? -1 : 1;
    if (x->i != y->i) return x->i < y->i ? -1 : 1;
    return 0;
}

/* Sorts triplets, sums duplicates and builds A. */
static int from_triplets(ancf_csc *A, int n, triplet *t, int nt)
{
    qsort(t, (size_t)nt, sizeof *t, cmp_triplet);
    int nnz = 0;
    for (int k = 0; k < nt; k++)
        if (k == 0 || t[k].i != t[k - 1].i || t[k].j != t[k - 1].j) nnz++;
    if (ancf_csc_alloc(A, n, nnz) != ANCF_OK) return -1;
    int p = -1;
    for (int k = 0; k < nt; k++) {
        if (k == 0 || t[k].i != t[k - 1].i || t[k].j != t[k - 1].j) {
            p++;
            A->rowind[p] = t[k].i;
            A->values[p] = 0.0;
            A->colptr[t[k].j + 1]++;
        }
        A->values[p] += t[k].v;
    }
    for (int j = 0; j < n; j++) A->colptr[j + 1] += A->colptr[j];
    return 0;
}

int tm_beam(ancf_csc *A, int nodes, int ring, const int *fixed, int nfixed, tm_kind kind,
            double eta, tm_rng *rng)
{
    const int ndof = 4 * nodes;
    const int nel = ring ? nodes : nodes - 1;
    int *map = malloc((size_t)ndof * sizeof *map);
    triplet *t = malloc((size_t)(nel > 0 ? nel : 1) * 64 * sizeof *t);
    if (!map || !t) {
        free(map);
        free(t);
        return -1;
    }
    for (int g = 0; g < ndof; g++) map[g] = 0;
    for (int f = 0; f < nfixed; f++) map[fixed[f]] = -1;
    int n = 0;
    for (int g = 0; g < ndof; g++) map[g] = map[g] < 0 ? -1 : n++;
    int nt = 0;
    for (int e = 0; e < nel; e++) {
        double H[4][4], S[4][4], G[8][8], K[8][8];
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) H[r][c] = tm_uniform(rng);
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) {
                double s = r == c ? 0.5 : 0.0;
                for (int k = 0; k < 4; k++) s += H[r][k] * H[c][k];
                S[r][c] = s;
            }
        for (int r = 0; r < 8; r++)
            for (int c = 0; c < 8; c++) G[r][c] = tm_uniform(rng);
        const double scale = exp(tm_uniform(rng));
        for (int r = 0; r < 8; r++)
            for (int c = 0; c < 8; c++) {
                const double sg = ((r < 4) == (c < 4)) ? 1.0 : -1.0;
                double v = sg * S[r % 4][c % 4];
                if (kind == TM_SPD) {
                    double g = 0.0;
                    for (int k = 0; k < 8; k++) g += G[r][k] * G[c][k];
                    v += eta * g;
                }
                K[r][c] = scale * v;
            }
        int d[8];
        const int a = e, b = (e + 1) % nodes;
        for (int l = 0; l < 4; l++) {
            d[l] = map[4 * a + l];
            d[4 + l] = map[4 * b + l];
        }
        for (int r = 0; r < 8; r++)
            for (int c = 0; c < 8; c++)
                if (d[r] >= 0 && d[c] >= 0) t[nt++] = (triplet){d[r], d[c], K[r][c]};
    }
    const int rc = from_triplets(A, n, t, nt);
    free(map);
    free(t);
    return rc;
}

/* Deterministic symmetric value in [-1, 1) for the unordered pair (i, j). */
static double pair_value(unsigned long long seed, int i, int j)
{
    if (i > j) {
        const int k = i;
        i = j;
        j = k;
    }
    unsigned long long s = seed ^ ((unsigned long long)i * 0x100000001B3ull) ^
                           ((unsigned long long)j << 32);
    return (double)(splitmix(&s) >> 11) * 0x1.0p-52 - 1.0;
}

int tm_diag_dominant(ancf_csc *A, int every, tm_rng *rng)
{
    const unsigned long long seed = splitmix(&rng->s);
    int neg = 0;
    for (int j = 0; j < A->n; j++) {
        double sum = 0.0;
        int pd = -1;
        for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            const int i = A->rowind[p];
            if (i == j) {
                pd = p;
                continue;
            }
            A->values[p] = pair_value(seed, i, j);
            sum += fabs(A->values[p]);
        }
        if (pd >= 0) {
            const int negative = every > 0 && j % every == 0;
            A->values[pd] = (negative ? -1.0 : 1.0) * (sum + 0.5 + fabs(tm_uniform(rng)));
            neg += negative;
        }
    }
    return neg;
}

void tm_weak_diagonal(ancf_csc *A, double scale, tm_rng *rng)
{
    const unsigned long long seed = splitmix(&rng->s);
    for (int j = 0; j < A->n; j++)
        for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            const int i = A->rowind[p];
            A->values[p] = i == j ? scale * pair_value(seed, i, i) : pair_value(seed, i, j);
        }
}

int tm_congruent(ancf_csc *A, int nodes, int every, tm_rng *rng)
{
    const int n = 4 * nodes;
    double *D = malloc((size_t)n * sizeof *D);
    double(*N)[4][4] = malloc((size_t)nodes * sizeof *N);
    triplet *t = malloc((size_t)nodes * 48 * sizeof *t);
    if (!D || !N || !t) {
        free(D);
        free(N);
        free(t);
        return -1;
    }
    int neg = 0;
    for (int i = 0; i < n; i++) {
        const int negative = every > 0 && i % every == 0;
        D[i] = (negative ? -1.0 : 1.0) * (1.0 + 0.5 * tm_uniform(rng));
        neg += negative;
    }
    for (int a = 0; a < nodes; a++)
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) N[a][r][c] = 0.25 * tm_uniform(rng);
    int nt = 0;
    for (int a = 0; a < nodes; a++) {
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) {
                double v = r == c ? D[4 * a + r] : 0.0;
                if (a > 0)
                    for (int k = 0; k < 4; k++) v += N[a][r][k] * D[4 * (a - 1) + k] * N[a][c][k];
                t[nt++] = (triplet){4 * a + r, 4 * a + c, v};
            }
        if (a > 0)
            for (int r = 0; r < 4; r++)
                for (int c = 0; c < 4; c++) {
                    const double v = N[a][r][c] * D[4 * (a - 1) + c]; /* A(a, a-1) */
                    t[nt++] = (triplet){4 * a + r, 4 * (a - 1) + c, v};
                    t[nt++] = (triplet){4 * (a - 1) + c, 4 * a + r, v};
                }
    }
    const int rc = from_triplets(A, n, t, nt);
    free(D);
    free(N);
    free(t);
    return rc ? -1 : neg;
}

int tm_dense_qdq(ancf_csc *A, int n, const double *d, tm_rng *rng)
{
    double *Q = malloc((size_t)n * (size_t)n * sizeof *Q);
    if (!Q) return -1;
    for (int k = 0; k < n * n; k++) Q[k] = tm_uniform(rng);
    /* modified Gram-Schmidt on the columns Q[:, j] = Q[j*n ...] */
    for (int j = 0; j < n; j++) {
        double *q = Q + (size_t)j * n;
        for (int k = 0; k < j; k++) {
            const double *qk = Q + (size_t)k * n;
            double s = 0.0;
            for (int i = 0; i < n; i++) s += qk[i] * q[i];
            for (int i = 0; i < n; i++) q[i] -= s * qk[i];
        }
        double nrm = 0.0;
        for (int i = 0; i < n; i++) nrm += q[i] * q[i];
        nrm = sqrt(nrm);
        for (int i = 0; i < n; i++) q[i] /= nrm;
    }
    if (ancf_csc_alloc(A, n, n * n) != ANCF_OK) {
        free(Q);
        return -1;
    }
    for (int j = 0; j < n; j++) {
        A->colptr[j + 1] = (j + 1) * n;
        for (int i = 0; i < n; i++) {
            double s = 0.0;
            for (int k = 0; k < n; k++) s += Q[(size_t)k * n + i] * d[k] * Q[(size_t)k * n + j];
            A->rowind[j * n + i] = i;
            A->values[j * n + i] = s;
        }
    }
    /* exact symmetry */
    for (int j = 0; j < n; j++)
        for (int i = j + 1; i < n; i++) A->values[j * n + i] = A->values[i * n + j];
    free(Q);
    return 0;
}

int tm_drop_dof(ancf_csc *out, const ancf_csc *A, int k)
{
    int nnz = 0;
    for (int j = 0; j < A->n; j++)
        for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++)
            if (j != k && A->rowind[p] != k) nnz++;
    if (ancf_csc_alloc(out, A->n, nnz) != ANCF_OK) return -1;
    int q = 0;
    for (int j = 0; j < A->n; j++) {
        for (int p = A->colptr[j]; p < A->colptr[j + 1]; p++)
            if (j != k && A->rowind[p] != k) {
                out->rowind[q] = A->rowind[p];
                out->values[q] = A->values[p];
                q++;
            }
        out->colptr[j + 1] = q;
    }
    return 0;
}

double tm_residual(const ancf_csc *A, const double *x, const double *b, double *r)
{
    ancf_csc_matvec(A, x, r);
    double rr = 0.0, bb = 0.0;
    for (int i = 0; i < A->n; i++) {
        rr += (r[i] - b[i]) * (r[i] - b[i]);
        bb += b[i] * b[i];
    }
    return bb > 0.0 ? sqrt(rr / bb) : sqrt(rr);
}

int tm_copy(ancf_csc *out, const ancf_csc *A)
{
    if (ancf_csc_alloc(out, A->n, A->nnz) != ANCF_OK) return -1;
    memcpy(out->colptr, A->colptr, ((size_t)A->n + 1) * sizeof *A->colptr);
    memcpy(out->rowind, A->rowind, (size_t)A->nnz * sizeof *A->rowind);
    memcpy(out->values, A->values, (size_t)A->nnz * sizeof *A->values);
    return 0;
}
