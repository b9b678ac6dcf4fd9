/* Sparsity pattern, scatter map and numeric assembly of the reduced system. */
#include "fem/assembly.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "fem/shape.h"

typedef struct {
    int col, row;
} entry;

static int cmp_entry(const void *a, const void *b)
{
    const entry *x = a, *y = b;
    if (x->col != y->col) return x->col < y->col ? -1 : 1;
    return (x->row > y->row) - (x->row < y->row);
}

static int find_in_col(const ancf_system *s, int col, int row)
{
    int lo = s->colptr[col], hi = s->colptr[col + 1] - 1;
    while (lo <= hi) {
        const int mid = (lo + hi) / 2;
        if (s->rowind[mid] == row) return mid;
        if (s->rowind[mid] < row) lo = mid + 1;
        else hi = mid - 1;
    }
    return -1;
}

ancf_status ancf_system_init(const ancf_model *m, ancf_system *s)
{
    memset(s, 0, sizeof *s);
    const int ne = m->n_elements;
    s->n = m->neq;
    s->elem_eq = ancf_malloc((size_t)ne * 8 * sizeof *s->elem_eq);
    s->scatter = ancf_malloc((size_t)ne * 64 * sizeof *s->scatter);
    entry *ent = ancf_malloc((size_t)ne * 64 * sizeof *ent);
    s->colptr = ancf_calloc((size_t)s->n + 1, sizeof *s->colptr);
    if (!s->elem_eq || !s->scatter || !ent || !s->colptr) {
        ancf_free(ent);
        ancf_system_free(s);
        return ANCF_ERR_NOMEM;
    }
    size_t ne_ent = 0;
    for (int e = 0; e < ne; e++) {
        int *eq = s->elem_eq + 8 * e;
        for (int k = 0; k < 8; k++) eq[k] = m->eq[ANCF_NODE_DOFS * m->conn[e][k / 4] + k % 4];
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++)
                if (eq[i] >= 0 && eq[j] >= 0) ent[ne_ent++] = (entry){eq[j], eq[i]};
    }
    qsort(ent, ne_ent, sizeof *ent, cmp_entry);
    size_t nnz = 0;
    for (size_t k = 0; k < ne_ent; k++)
        if (nnz == 0 || ent[k].col != ent[nnz - 1].col || ent[k].row != ent[nnz - 1].row) ent[nnz++] = ent[k];
    s->nnz = (int)nnz;
    s->rowind = ancf_malloc((nnz + 1) * sizeof *s->rowind);
    s->values = ancf_calloc(nnz + 1, sizeof *s->values);
    if (!s->rowind || !s->values) {
        ancf_free(ent);
        ancf_system_free(s);
        return ANCF_ERR_NOMEM;
    }
    for (size_t k = 0; k < nnz; k++) {
        s->rowind[k] = ent[k].row;
        s->colptr[ent[k].col + 1]++;
    }
    for (int c = 0; c < s->n; c++) s->colptr[c + 1] += s->colptr[c];
    ancf_free(ent);
    for (int e = 0; e < ne; e++) {
        const int *eq = s->elem_eq + 8 * e;
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++)
                s->scatter[64 * e + 8 * i + j] = (eq[i] >= 0 && eq[j] >= 0) ? find_in_col(s, eq[j], eq[i]) : -1;
    }
    return ANCF_OK;
}

void ancf_system_free(ancf_system *s)
{
    ancf_free(s->colptr);
    ancf_free(s->rowind);
    ancf_free(s->values);
    ancf_free(s->elem_eq);
    ancf_free(s->scatter);
    memset(s, 0, sizeof *s);
}

/* Expresses an element vector/matrix in the nodal bases: slope rows/columns of a rotated node
   are multiplied by its frame R = [t n]: f_loc = R^T f, K_loc = T^T K T. */
static void to_nodal_basis(const ancf_model *m, int e, double f[8], double *K)
{
    for (int k = 0; k < 2; k++) {
        const int node = m->conn[e][k];
        if (!m->rotated[node]) continue;
        const double *fr = m->frame + 4 * node;
        const int a = 4 * k + 2; /* slope rows a, a+1 */
        if (f) {
            const double fx = f[a], fy = f[a + 1];
            f[a] = fr[0] * fx + fr[1] * fy;
            f[a + 1] = fr[2] * fx + fr[3] * fy;
        }
        if (K) {
            for (int j = 0; j < 8; j++) { /* rows */
                const double kx = K[8 * a + j], ky = K[8 * (a + 1) + j];
                K[8 * a + j] = fr[0] * kx + fr[1] * ky;
                K[8 * (a + 1) + j] = fr[2] * kx + fr[3] * ky;
            }
            for (int i = 0; i < 8; i++) { /* columns */
                const double kx = K[8 * i + a], ky = K[8 * i + a + 1];
                K[8 * i + a] = fr[0] * kx + fr[1] * ky;
                K[8 * i + a + 1] = fr[2] * kx + fr[3] * ky;
            }
        }
    }
}

/* Torque load: work M theta, theta = atan2(r'_y, r'_x); with a = r', g = |a|^2:
   d theta/da = (-a_y, a_x)/g; d2 theta/da2 = [[2 a_x a_y, a_y^2 - a_x^2], [., -2 a_x a_y]]/g^2.
   Generalised force M S'^T dtheta/da; its tangent contribution -lambda M S'^T H S'. */
static void torque_terms(const ancf_model *m, const ancf_torque_load *t, const double *q, double fe[8], double Ke[64])
{
    double qe[8], dS[4], a[2];
    ancf_model_gather(m, t->elem, q, qe);
    ancf_shape(m->refs[t->elem].L, t->x, NULL, dS, NULL);
    ancf_shape_eval(m->refs[t->elem].L, t->x, qe, NULL, a, NULL);
    const double g = a[0] * a[0] + a[1] * a[1];
    const double d[2] = {-a[1] / g, a[0] / g};
    const double H[2][2] = {{2 * a[0] * a[1] / (g * g), (a[1] * a[1] - a[0] * a[0]) / (g * g)},
                            {(a[1] * a[1] - a[0] * a[0]) / (g * g), -2 * a[0] * a[1] / (g * g)}};
    for (int i = 0; i < 8; i++) fe[i] = t->value * dS[i / 2] * d[i % 2];
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) Ke[8 * i + j] = t->value * dS[i / 2] * dS[j / 2] * H[i % 2][j % 2];
}

double ancf_system_assemble(const ancf_model *m, ancf_system *s, const double *q, double lambda,
                            double *r, double *rabs, int want_tangent)
{
    double U = 0.0;
    const int n = s->n;
    for (int i = 0; i < n; i++) r[i] = -lambda * m->fext[i];
    if (rabs)
        for (int i = 0; i < n; i++) rabs[i] = fabs(lambda * m->fext[i]);
    if (want_tangent) memset(s->values, 0, (size_t)s->nnz * sizeof *s->values);
    for (int e = 0; e < m->n_elements; e++) {
        double qe[8], fe[8], Ke[64];
        ancf_model_gather(m, e, q, qe);
        U += ancf_element_internal(&m->params, &m->refs[e], qe, fe, want_tangent ? Ke : NULL);
        to_nodal_basis(m, e, fe, want_tangent ? Ke : NULL);
        const int *eq = s->elem_eq + 8 * e;
        for (int i = 0; i < 8; i++)
            if (eq[i] >= 0) {
                r[eq[i]] += fe[i];
                if (rabs) rabs[eq[i]] += fabs(fe[i]);
            }
        if (want_tangent) {
            const int *sc = s->scatter + 64 * e;
            for (int k = 0; k < 64; k++)
                if (sc[k] >= 0) s->values[sc[k]] += Ke[k];
        }
    }
    for (int k = 0; k < m->n_torques; k++) {
        const ancf_torque_load *t = &m->torques[k];
        double fe[8], Ke[64];
        torque_terms(m, t, q, fe, Ke);
        to_nodal_basis(m, t->elem, fe, Ke);
        const int *eq = s->elem_eq + 8 * t->elem;
        for (int i = 0; i < 8; i++)
            if (eq[i] >= 0) {
                r[eq[i]] -= lambda * fe[i];
                if (rabs) rabs[eq[i]] += fabs(lambda * fe[i]);
            }
        if (want_tangent) {
            const int *sc = s->scatter + 64 * t->elem;
            for (int k2 = 0; k2 < 64; k2++)
                if (sc[k2] >= 0) s->values[sc[k2]] -= lambda * Ke[k2];
        }
    }
    return U;
}

void ancf_system_load(const ancf_model *m, const ancf_system *s, const double *q, double *p)
{
    memcpy(p, m->fext, (size_t)s->n * sizeof *p);
    for (int k = 0; k < m->n_torques; k++) {
        const ancf_torque_load *t = &m->torques[k];
        double fe[8], Ke[64];
        torque_terms(m, t, q, fe, Ke);
        to_nodal_basis(m, t->elem, fe, NULL);
        const int *eq = s->elem_eq + 8 * t->elem;
        for (int i = 0; i < 8; i++)
            if (eq[i] >= 0) p[eq[i]] += fe[i];
    }
}

void ancf_system_assemble_mass(const ancf_model *m, const ancf_system *s, double *values)
{
    memset(values, 0, (size_t)s->nnz * sizeof *values);
    for (int e = 0; e < m->n_elements; e++) {
        double Me[64];
        ancf_element_mass(m->rhoA, m->refs[e].L, Me);
        to_nodal_basis(m, e, NULL, Me);
        const int *sc = s->scatter + 64 * e;
        for (int k = 0; k < 64; k++)
            if (sc[k] >= 0) values[sc[k]] += Me[k];
    }
}
