/* Newton-Raphson with residual-and-increment convergence judged against the round-off floor. */
#include "solve/newton.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "core/alloc.h"
#include "core/timer.h"

ancf_status ancf_newton_init(ancf_newton *nw, const ancf_model *m, const ancf_linsolver_ops *ops)
{
    memset(nw, 0, sizeof *nw);
    nw->model = m;
    nw->ops = ops ? ops : ancf_linsolver_default();
    ancf_status st = ancf_system_init(m, &nw->sys);
    if (st != ANCF_OK) return st;
    const size_t n = (size_t)m->neq + 1;
    nw->q = ancf_calloc((size_t)m->ndof, sizeof *nw->q);
    nw->r = ancf_calloc(n, sizeof *nw->r);
    nw->rabs = ancf_calloc(n, sizeof *nw->rabs);
    nw->du = ancf_calloc(n, sizeof *nw->du);
    nw->scale = ancf_calloc(n, sizeof *nw->scale);
    nw->qabs = ancf_calloc(n, sizeof *nw->qabs);
    if (!nw->q || !nw->r || !nw->rabs || !nw->du || !nw->scale || !nw->qabs) {
        ancf_newton_free(nw);
        return ANCF_ERR_NOMEM;
    }
    for (int c = 0; c < m->ndof; c++) {
        const int e = m->eq[c];
        if (e >= 0) nw->scale[e] = (c % ANCF_NODE_DOFS) < 2 ? m->length : 1.0;
    }
    nw->A = (ancf_csc){nw->sys.n, nw->sys.nnz, nw->sys.colptr, nw->sys.rowind, nw->sys.values};
    if (m->neq > 0) {
        st = nw->ops->analyze(&nw->lctx, &nw->A);
        if (st != ANCF_OK) {
            ancf_newton_free(nw);
            return st;
        }
    }
    return ANCF_OK;
}

void ancf_newton_free(ancf_newton *nw)
{
    if (nw->ops && nw->lctx) nw->ops->free(nw->lctx);
    ancf_system_free(&nw->sys);
    ancf_free(nw->q);
    ancf_free(nw->r);
    ancf_free(nw->rabs);
    ancf_free(nw->du);
    ancf_free(nw->scale);
    ancf_free(nw->qabs);
    memset(nw, 0, sizeof *nw);
}

static double norm2(const double *v, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += v[i] * v[i];
    return sqrt(s);
}

/* Assembles at u; returns ||r||_2 and sets *floor (needs the tangent values). */
static double assemble_at(ancf_newton *nw, const double *u, double lambda, int tangent, double *floor)
{
    const ancf_model *m = nw->model;
    const double t0 = ancf_now();
    ancf_model_expand(m, u, nw->q);
    ancf_system_assemble(m, &nw->sys, nw->q, lambda, nw->r, nw->rabs, tangent);
    nw->stats.assemblies++;
    nw->stats.time_assembly += ancf_now() - t0;
    const int n = m->neq;
    if (floor) {
        /* Round-off floor: the residual changes by about |K| |q| eps when q is rounded to
           double, and the element sums carry eps * sum |f_e|. Below this, r is noise. */
        for (int c = 0; c < m->ndof; c++)
            if (m->eq[c] >= 0) nw->qabs[m->eq[c]] = fabs(nw->q[c]);
        double kq2 = 0.0;
        const ancf_system *s = &nw->sys;
        for (int j = 0; j < n; j++) nw->du[j] = 0.0;
        for (int j = 0; j < n; j++)
            for (int k = s->colptr[j]; k < s->colptr[j + 1]; k++)
                nw->du[s->rowind[k]] += fabs(s->values[k]) * nw->qabs[j];
        kq2 = norm2(nw->du, n);
        *floor = 8.0 * DBL_EPSILON * (kq2 + norm2(nw->rabs, n));
    }
    return norm2(nw->r, n);
}

void ancf_newton_residual(ancf_newton *nw, const double *u, double lambda, double *norm, double *floor)
{
    *norm = assemble_at(nw, u, lambda, 1, floor);
}

ancf_status ancf_newton_solve(ancf_newton *nw, double *u, double lambda, double tol, int max_iter,
                              ancf_newton_report *rep)
{
    const ancf_model *m = nw->model;
    const int n = m->neq;
    memset(rep, 0, sizeof *rep);
    /* load scale ||lambda p(q)||, p = f_ext + f_torque(q), at the starting point (du as scratch) */
    ancf_model_expand(m, u, nw->q);
    ancf_system_load(m, &nw->sys, nw->q, nw->du);
    const double fref = fabs(lambda) * norm2(nw->du, n);
    double floor = 0.0, r0 = 0.0, inc = INFINITY;
    for (int it = 0;; it++) {
        const double rn = assemble_at(nw, u, lambda, 1, &floor);
        rep->residual = rn;
        rep->residual_floor = floor;
        if (!isfinite(rn)) return ANCF_ERR_NOT_FINITE;
        if (it == 0) r0 = rn;
        const int res_ok = rn <= fmax(tol * fref, floor);
        /* Without a Newton update only an exactly balanced state is accepted: the floor is a
           bound, far above the actual round-off on fine meshes, and a load increment can
           fall below it. */
        if (res_ok && (it == 0 ? rn == 0.0 : inc <= tol)) return ANCF_OK;
        if (it > 0 && rn > 1e8 * fmax(r0, floor)) return ANCF_ERR_DIVERGED;
        if (it >= max_iter) return ANCF_ERR_MAX_ITER;
        double t0 = ancf_now();
        ancf_status st = nw->ops->factor(nw->lctx, &nw->A);
        nw->stats.factorizations++;
        nw->stats.time_factor += ancf_now() - t0;
        if (st != ANCF_OK) return st;
        t0 = ancf_now();
        st = nw->ops->solve(nw->lctx, nw->r, nw->du);
        nw->stats.time_solve += ancf_now() - t0;
        if (st != ANCF_OK) return st;
        nw->stats.iterations++;
        rep->iterations++;
        inc = 0.0;
        for (int i = 0; i < n; i++) {
            u[i] -= nw->du[i];
            const double d = fabs(nw->du[i]) / nw->scale[i];
            if (d > inc || isnan(d)) inc = d;
        }
        rep->increment = inc;
        if (!isfinite(inc)) return ANCF_ERR_NOT_FINITE;
        if (inc > 1e3) return ANCF_ERR_DIVERGED;
    }
}
