/* Buckling estimates: linearised buckling (K_0 + lambda K_sigma) phi = 0 and the lowest tangent eigenvalues along a load path. */
#include "solve/modal.h"

#include <math.h>
#include <string.h>

#include "core/alloc.h"
#include "core/timer.h"
#include "fem/assembly.h"

void ancf_buckling_result_free(ancf_buckling_result *r)
{
    if (!r) return;
    ancf_free(r->load_factors);
    ancf_free(r->reversed_load_factors);
    ancf_free(r->vectors);
    memset(r, 0, sizeof *r);
}

void ancf_load_path_result_free(ancf_load_path_result *r)
{
    if (!r) return;
    ancf_free(r->load_factor);
    ancf_free(r->lowest);
    memset(r, 0, sizeof *r);
}

/* Relative size of the central-difference step for K_sigma: t u1 moves no coordinate by more
   than this fraction of its scale (beam length for positions, 1 for slopes). The difference
   quotient (K_T(q0 + t u1, t) - K_T(q0 - t u1, -t)) / 2t has a truncation error of order
   (t |u1|)^2 (K_T is smooth in q and exactly linear in the load factor) and a rounding error
   of order eps |K_T| / (t |dK_T/dt|). Measured on the 64-element Euler column
   (EA L^2 / EI = 1e6), first buckling load factor / Euler load - 1: 3.9354e-6 (step 1e-3),
   4.9254e-6 (1e-4), 4.93523e-6 (1e-5), 4.93460e-6 (1e-6): truncation ~1e-8 at 1e-4,
   ~1e-10 at 1e-5, where rounding (~6e-11) starts to show; hence 1e-5. */
#define BUCKLING_FD_REL 1e-5

/* |mu| below this fraction of the largest |mu| found counts as zero (no buckling). */
#define BUCKLING_MU_RTOL 1e-8

/* Linearised buckling. Along the linear pre-buckling path q(t) = q0 + t u1 with
   K_0 u1 = f(q0) (the load pattern at load factor 1, including torque loads at the
   reference), the tangent is K_T(q(t), t) = K_0 + t K_sigma + O(t^2), with
   K_sigma = dK_int/dq [u1] - K_load(q0): the initial stress (geometric) stiffness of the
   linear pre-stress, the initial-displacement terms, and the load stiffness of
   configuration-dependent loads. The critical load factor makes K_0 + t K_sigma singular:
   K_0 phi = -t K_sigma phi, i.e. the definite pencil
       (-K_sigma) phi = mu K_0 phi,   t = 1 / mu,
   whose largest positive mu give the smallest positive load factors (K_0 positive definite
   for a supported structure) and whose most negative mu give buckling under the reversed
   load (reported apart). For the Euler column the O(t^2) terms and the extensibility shift
   t_cr by O(P/EA) (measured 2 P/EA). */
ancf_status ancf_modal_buckling(const ancf_model *m, int modes, const ancf_eigen_options *eo,
                                ancf_buckling_result *r)
{
    memset(r, 0, sizeof *r);
    if (!m || m->neq < 1 || modes < 1) return ANCF_ERR_INVALID;
    const double t_start = ancf_now();
    const int n = m->neq, ndof = m->ndof;
    ancf_system s;
    ancf_status st = ancf_system_init(m, &s);
    if (st != ANCF_OK) return st;
    const size_t nz = (size_t)s.nnz + 1;
    double *k0 = ancf_malloc(nz * sizeof *k0), *ks = ancf_malloc(nz * sizeof *ks);
    double *f = ancf_malloc(((size_t)n + 1) * sizeof *f), *rv = ancf_malloc(((size_t)n + 1) * sizeof *rv);
    double *u1 = ancf_malloc(((size_t)n + 1) * sizeof *u1), *q = ancf_malloc((size_t)ndof * sizeof *q);
    double *scale = ancf_malloc(((size_t)n + 1) * sizeof *scale);
    void *lctx = NULL;
    const ancf_linsolver_ops *ops = &ancf_linsolver_cholmod;
    ancf_eigen_result er;
    memset(&er, 0, sizeof er);
    if (!k0 || !ks || !f || !rv || !u1 || !q || !scale) {
        st = ANCF_ERR_NOMEM;
        goto done;
    }
    /* K_0 and f(q0) = r(q0, 0) - r(q0, 1) */
    ancf_system_assemble(m, &s, m->q0, 0.0, f, NULL, 1);
    memcpy(k0, s.values, (size_t)s.nnz * sizeof *k0);
    ancf_system_assemble(m, &s, m->q0, 1.0, rv, NULL, 0);
    double fn = 0.0;
    for (int i = 0; i < n; i++) {
        f[i] -= rv[i];
        fn += f[i] * f[i];
    }
    if (!(fn > 0)) {
        st = ANCF_ERR_INVALID;
        goto done;
    }
    const ancf_csc K0 = {s.n, s.nnz, s.colptr, s.rowind, k0};
    st = ops->analyze(&lctx, &K0);
    if (st == ANCF_OK) st = ops->factor(lctx, &K0);
    if (st == ANCF_OK) {
        ancf_inertia in;
        if (ops->inertia(lctx, &in) == ANCF_OK && (in.negative > 0 || in.zero > 0)) st = ANCF_ERR_SINGULAR;
    }
    if (st == ANCF_OK) st = ops->solve(lctx, f, u1);
    if (st != ANCF_OK) goto done;
    for (int c = 0; c < ndof; c++)
        if (m->eq[c] >= 0) scale[m->eq[c]] = (c % ANCF_NODE_DOFS) < 2 ? m->length : 1.0;
    double umax = 0.0;
    for (int i = 0; i < n; i++) umax = fmax(umax, fabs(u1[i]) / scale[i]);
    if (!(umax > 0) || !isfinite(umax)) {
        st = ANCF_ERR_INVALID;
        goto done;
    }
    const double t = BUCKLING_FD_REL / umax;
    r->fd_step = t;
    /* K_sigma by central differences along (u1, 1) */
    for (int i = 0; i < n; i++) rv[i] = t * u1[i];
    ancf_model_expand(m, rv, q);
    ancf_system_assemble(m, &s, q, t, f, NULL, 1);
    memcpy(ks, s.values, (size_t)s.nnz * sizeof *ks);
    for (int i = 0; i < n; i++) rv[i] = -t * u1[i];
    ancf_model_expand(m, rv, q);
    ancf_system_assemble(m, &s, q, -t, f, NULL, 1);
    /* A = -K_sigma = (K_T(-) - K_T(+)) / 2t, into s.values */
    for (int p = 0; p < s.nnz; p++) s.values[p] = (s.values[p] - ks[p]) / (2.0 * t);
    const ancf_csc A = {s.n, s.nnz, s.colptr, s.rowind, s.values};
    int k = modes < n - 2 ? modes : n - 2;
    if (k < 1) k = 1;
    st = ancf_eigen_pencil(&A, &K0, k, ANCF_EIGEN_MAGNITUDE, eo, &er);
    if (st != ANCF_OK && !(st == ANCF_ERR_MAX_ITER && er.k > 0)) goto done;
    st = ANCF_OK;
    r->used = er.used;
    r->neq = n;
    /* mu of either sign, largest |mu| = smallest |load factor|. mu = 0 (within round-off) are
       directions the load does not stress (axial modes of a column: K_sigma vanishes there up
       to the finite-difference noise, ~1e-10 relative): no buckling, dropped. */
    double mu_max = 0.0;
    for (int j = 0; j < er.k; j++) mu_max = fmax(mu_max, fabs(er.values[j]));
    r->load_factors = ancf_malloc(((size_t)er.k + 1) * sizeof *r->load_factors);
    r->reversed_load_factors = ancf_malloc(((size_t)er.k + 1) * sizeof *r->reversed_load_factors);
    r->vectors = ancf_malloc(((size_t)er.k + 1) * (size_t)n * sizeof *r->vectors);
    if (!r->load_factors || !r->reversed_load_factors || !r->vectors) {
        st = ANCF_ERR_NOMEM;
        goto done;
    }
    /* ascending mu: the positive ones from the end give ascending load factors */
    for (int j = er.k - 1; j >= 0; j--) {
        if (!(er.values[j] > BUCKLING_MU_RTOL * mu_max)) break;
        r->load_factors[r->n] = 1.0 / er.values[j];
        memcpy(r->vectors + (size_t)r->n * (size_t)n, er.vectors + (size_t)j * (size_t)n, (size_t)n * sizeof *r->vectors);
        r->n++;
    }
    for (int j = 0; j < er.k; j++) {
        if (!(er.values[j] < -BUCKLING_MU_RTOL * mu_max)) break;
        r->reversed_load_factors[r->n_reversed++] = -1.0 / er.values[j];
    }
done:
    if (lctx) ops->free(lctx);
    ancf_eigen_result_free(&er);
    ancf_free(k0);
    ancf_free(ks);
    ancf_free(f);
    ancf_free(rv);
    ancf_free(u1);
    ancf_free(q);
    ancf_free(scale);
    ancf_system_free(&s);
    if (st != ANCF_OK) ancf_buckling_result_free(r);
    else r->time_s = ancf_now() - t_start;
    return st;
}

/* Newton from the current u to load factor target, in 1, 2, 4, ... 32 equal sub-steps. */
static ancf_status step_to(ancf_newton *nw, const ancf_static_options *so, double *u, double *u_save,
                           double from, double target)
{
    const int n = nw->model->neq;
    memcpy(u_save, u, (size_t)n * sizeof *u);
    ancf_status st = ANCF_OK;
    for (int sub = 1; sub <= 32; sub *= 2) {
        memcpy(u, u_save, (size_t)n * sizeof *u);
        st = ANCF_OK;
        for (int i = 1; i <= sub && st == ANCF_OK; i++) {
            ancf_newton_report rep;
            const double lam = i == sub ? target : from + (target - from) * i / sub;
            st = ancf_newton_solve(nw, u, lam, so->tolerance, so->max_iterations, &rep);
        }
        if (st == ANCF_OK || st == ANCF_ERR_NOMEM || st == ANCF_ERR_INVALID) break;
    }
    if (st != ANCF_OK) memcpy(u, u_save, (size_t)n * sizeof *u);
    return st;
}

ancf_status ancf_modal_load_path(ancf_newton *nw, const ancf_load_path_options *o, double *u,
                                 ancf_load_path_result *r)
{
    memset(r, 0, sizeof *r);
    const ancf_model *m = nw->model;
    if (!o || o->steps < 1 || !(o->max_load_factor > 0) || o->modes < 1 || m->neq < 1) return ANCF_ERR_INVALID;
    const double t_start = ancf_now();
    const int n = m->neq, k = o->modes < n ? o->modes : n;
    ancf_system *s = &nw->sys;
    double *mv = ancf_malloc(((size_t)s->nnz + 1) * sizeof *mv);
    double *u_save = ancf_malloc(((size_t)n + 1) * sizeof *u_save);
    r->load_factor = ancf_malloc(((size_t)o->steps + 1) * sizeof *r->load_factor);
    r->lowest = ancf_malloc(((size_t)o->steps + 1) * (size_t)k * sizeof *r->lowest);
    ancf_status st = ANCF_OK;
    if (!mv || !u_save || !r->load_factor || !r->lowest) {
        st = ANCF_ERR_NOMEM;
        goto done;
    }
    r->modes = k;
    if (m->rhoA > 0) {
        ancf_system_assemble_mass(m, s, mv);
    } else {
        for (int j = 0; j < s->n; j++)
            for (int p = s->colptr[j]; p < s->colptr[j + 1]; p++) mv[p] = s->rowind[p] == j ? 1.0 : 0.0;
    }
    const ancf_csc M = {s->n, s->nnz, s->colptr, s->rowind, mv};
    const double shift = o->modal.shift < 0 ? o->modal.shift : ancf_modal_auto_shift(m, m->rhoA > 0);
    double lam = 0.0;
    for (int i = 0; i <= o->steps; i++) {
        const double target = o->max_load_factor * i / o->steps;
        if (i > 0) {
            const ancf_status ns = step_to(nw, &o->statics, u, u_save, lam, target);
            if (ns != ANCF_OK) {
                r->status = ns;
                if (ns == ANCF_ERR_NOMEM) st = ns;
                break;
            }
        }
        lam = target;
        ancf_model_expand(m, u, nw->q);
        ancf_system_assemble(m, s, nw->q, lam, nw->r, NULL, 1);
        const ancf_csc K = {s->n, s->nnz, s->colptr, s->rowind, s->values};
        ancf_eigen_result er;
        st = ancf_eigen_lowest(&K, &M, k, shift, &o->modal.eig, &er);
        if (st != ANCF_OK || er.k < k) {
            ancf_eigen_result_free(&er);
            if (st == ANCF_OK) st = ANCF_ERR_MAX_ITER;
            break;
        }
        r->load_factor[r->n_states] = lam;
        memcpy(r->lowest + (size_t)r->n_states * (size_t)k, er.values, (size_t)k * sizeof *er.values);
        r->n_states++;
        ancf_eigen_result_free(&er);
    }
    /* zero of the lowest eigenvalue */
    r->critical_load_factor = NAN;
    for (int i = 1; i < r->n_states; i++) {
        const double a = r->lowest[(size_t)(i - 1) * (size_t)k], b = r->lowest[(size_t)i * (size_t)k];
        if (a > 0 && b <= 0) {
            r->crossed = 1;
            const double la = r->load_factor[i - 1], lb = r->load_factor[i];
            r->critical_load_factor = la + (lb - la) * a / (a - b);
            break;
        }
    }
    if (!r->crossed && r->n_states >= 2) {
        const int i = r->n_states - 1;
        const double a = r->lowest[(size_t)(i - 1) * (size_t)k], b = r->lowest[(size_t)i * (size_t)k];
        const double la = r->load_factor[i - 1], lb = r->load_factor[i];
        if (b < a && b > 0) r->critical_load_factor = lb + (lb - la) * b / (a - b);
    }
done:
    ancf_free(mv);
    ancf_free(u_save);
    if (st != ANCF_OK) ancf_load_path_result_free(r);
    else r->time_s = ancf_now() - t_start;
    return st;
}
