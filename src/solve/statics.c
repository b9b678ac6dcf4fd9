/* Load stepping: equal increments, halving on failure, growth after easy steps. */
#include "solve/statics.h"

#include <string.h>

#include "core/alloc.h"
#include "core/log.h"
#include "core/timer.h"

void ancf_static_options_from_def(const ancf_study_def *d, ancf_static_options *o)
{
    o->load_steps = d->load_steps > 0 ? d->load_steps : 10;
    o->tolerance = d->tolerance > 0 ? d->tolerance : 1e-10;
    o->max_iterations = d->max_iterations > 0 ? d->max_iterations : 25;
    o->min_increment = 1e-6;
    o->allow_growth = 1;
    o->progress = NULL;
    o->progress_user = NULL;
}

ancf_status ancf_static_solve(ancf_newton *nw, const ancf_static_options *o, double *u, ancf_static_result *res)
{
    const ancf_model *m = nw->model;
    const int n = m->neq;
    const double t_start = ancf_now();
    const ancf_newton_stats s0 = nw->stats;
    memset(res, 0, sizeof *res);
    double *u_conv = ancf_malloc(((size_t)n + 1) * sizeof *u_conv);
    if (!u_conv) return ANCF_ERR_NOMEM;
    memcpy(u_conv, u, (size_t)n * sizeof *u);

    double lambda = 0.0, dl = 1.0 / o->load_steps;
    ancf_status st = ANCF_OK;
    while (lambda < 1.0) {
        if (o->progress && o->progress(o->progress_user, lambda, res->load_steps)) {
            st = ANCF_ERR_INTERRUPTED;
            break;
        }
        if (dl > 1.0 - lambda || 1.0 - lambda - dl < 1e-12) dl = 1.0 - lambda;
        const double target = lambda + dl;
        ancf_newton_report rep;
        st = ancf_newton_solve(nw, u, target, o->tolerance, o->max_iterations, &rep);
        res->residual = rep.residual;
        res->residual_floor = rep.residual_floor;
        res->increment = rep.increment;
        if (st == ANCF_OK) {
            lambda = target;
            res->load_steps++;
            memcpy(u_conv, u, (size_t)n * sizeof *u);
            if (o->allow_growth && rep.iterations <= 4) dl *= 1.5;
            continue;
        }
        memcpy(u, u_conv, (size_t)n * sizeof *u);
        if (st == ANCF_ERR_SINGULAR && lambda == 0.0 && res->rejected_steps == 0) {
            /* The tangent at (or right next to) the reference is singular: nothing holds the
               structure. Cutting the load cannot help. */
            break;
        }
        if (st == ANCF_ERR_NOMEM || st == ANCF_ERR_INVALID) break;
        res->rejected_steps++;
        ancf_log(ANCF_LOG_DEBUG, "load step to %.6g failed (%s); halving the increment", target, ancf_status_str(st));
        dl *= 0.5;
        if (dl < o->min_increment) {
            st = ANCF_ERR_STEP_TOO_SMALL;
            break;
        }
        st = ANCF_OK;
    }
    ancf_free(u_conv);
    res->status = st;
    res->lambda = lambda;
    res->converged = st == ANCF_OK && lambda >= 1.0;
    res->iterations = nw->stats.iterations - s0.iterations;
    res->factorizations = nw->stats.factorizations - s0.factorizations;
    res->time_assembly = nw->stats.time_assembly - s0.time_assembly;
    res->time_factor = nw->stats.time_factor - s0.time_factor;
    res->time_solve = nw->stats.time_solve - s0.time_solve;
    ancf_model_expand(m, u, nw->q);
    res->energy = ancf_system_assemble(m, &nw->sys, nw->q, lambda, nw->r, NULL, 0);
    res->time_s = ancf_now() - t_start;
    return st;
}
