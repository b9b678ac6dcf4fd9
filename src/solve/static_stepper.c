/* One load step at a time: the loop body of ancf_static_solve (statics.c) behind an API. */
#include "solve/static_stepper.h"

#include <string.h>

#include "core/alloc.h"
#include "core/log.h"
#include "core/timer.h"

ancf_status ancf_static_stepper_init(ancf_static_stepper *s, ancf_newton *nw, const ancf_static_options *o,
                                     double *u, double lambda)
{
    memset(s, 0, sizeof *s);
    if (!(lambda >= 0.0 && lambda <= 1.0) || o->load_steps < 1) return ANCF_ERR_INVALID;
    const int n = nw->model->neq;
    s->u_conv = ancf_malloc(((size_t)n + 1) * sizeof *s->u_conv);
    if (!s->u_conv) return ANCF_ERR_NOMEM;
    memcpy(s->u_conv, u, (size_t)n * sizeof *u);
    s->nw = nw;
    s->opt = *o;
    s->u = u;
    s->lambda = lambda;
    s->dl = 1.0 / o->load_steps;
    s->s0 = nw->stats;
    return ANCF_OK;
}

int ancf_static_stepper_done(const ancf_static_stepper *s) { return s->lambda >= 1.0; }

ancf_status ancf_static_stepper_step(ancf_static_stepper *s)
{
    if (ancf_static_stepper_done(s)) return ANCF_ERR_INVALID;
    const ancf_static_options *o = &s->opt;
    const size_t bytes = (size_t)s->nw->model->neq * sizeof *s->u;
    const double t0 = ancf_now();
    ancf_status st = ANCF_OK;
    for (;;) {
        if (o->progress && o->progress(o->progress_user, s->lambda, s->load_steps)) {
            st = ANCF_ERR_INTERRUPTED;
            break;
        }
        double dl = s->dl;
        if (dl > 1.0 - s->lambda || 1.0 - s->lambda - dl < 1e-12) dl = 1.0 - s->lambda;
        s->dl = dl;
        const double target = s->lambda + dl;
        st = ancf_newton_solve(s->nw, s->u, target, o->tolerance, o->max_iterations, &s->last);
        if (st == ANCF_OK) {
            s->lambda = target;
            s->load_steps++;
            s->last_iterations = s->last.iterations;
            memcpy(s->u_conv, s->u, bytes);
            if (o->allow_growth && s->last.iterations <= 4) s->dl *= 1.5;
            break;
        }
        memcpy(s->u, s->u_conv, bytes);
        /* A singular tangent at the unloaded reference: nothing holds the structure. */
        if (st == ANCF_ERR_SINGULAR && s->lambda == 0.0 && s->rejected_steps == 0) break;
        if (st == ANCF_ERR_NOMEM || st == ANCF_ERR_INVALID) break;
        s->rejected_steps++;
        ancf_log(ANCF_LOG_DEBUG, "load step to %.6g failed (%s); halving the increment", target,
                 ancf_status_str(st));
        s->dl *= 0.5;
        if (s->dl < o->min_increment) {
            st = ANCF_ERR_STEP_TOO_SMALL;
            break;
        }
    }
    s->time_s += ancf_now() - t0;
    return st;
}

void ancf_static_stepper_result(ancf_static_stepper *s, ancf_status st, ancf_static_result *res)
{
    ancf_newton *nw = s->nw;
    const ancf_model *m = nw->model;
    memset(res, 0, sizeof *res);
    res->status = st;
    res->lambda = s->lambda;
    res->converged = st == ANCF_OK && s->lambda >= 1.0;
    res->load_steps = s->load_steps;
    res->rejected_steps = s->rejected_steps;
    res->iterations = nw->stats.iterations - s->s0.iterations;
    res->factorizations = nw->stats.factorizations - s->s0.factorizations;
    res->time_assembly = nw->stats.time_assembly - s->s0.time_assembly;
    res->time_factor = nw->stats.time_factor - s->s0.time_factor;
    res->time_solve = nw->stats.time_solve - s->s0.time_solve;
    res->time_s = s->time_s;
    res->residual = s->last.residual;
    res->residual_floor = s->last.residual_floor;
    res->increment = s->last.increment;
    ancf_model_expand(m, s->u, nw->q);
    res->energy = ancf_system_assemble(m, &nw->sys, nw->q, s->lambda, nw->r, NULL, 0);
}

void ancf_static_stepper_free(ancf_static_stepper *s)
{
    ancf_free(s->u_conv);
    s->u_conv = NULL;
}
