/* Quiet static solves and load-step sequences for render and plot; the elastica recogniser. */
#include "scene_solve.h"

#include <math.h>
#include <string.h>

#include "core/alloc.h"
#include "progress.h"
#include "solve/path.h"

int app_solved_init(app_ctx *ctx, const char *cmd, const ancf_scene_def *def, app_solved *out)
{
    memset(out, 0, sizeof *out);
    char err[512];
    if (ancf_model_build(def, &out->model, err, sizeof err) != ANCF_OK) {
        fprintf(ctx->err, "%s: %s\n", cmd, err);
        return APP_BAD_INPUT;
    }
    const ancf_status st = ancf_newton_init(&out->nw, out->model, ancf_linsolver_find(def->study.linear_solver));
    if (st != ANCF_OK) {
        fprintf(ctx->err, "%s: cannot set up the solver: %s\n", cmd, ancf_status_str(st));
        ancf_model_free(out->model);
        out->model = NULL;
        return APP_FAILED;
    }
    out->u = ancf_calloc((size_t)out->model->neq + 1, sizeof *out->u);
    if (!out->u) {
        fprintf(ctx->err, "%s: out of memory\n", cmd);
        app_solved_free(out);
        return APP_FAILED;
    }
    out->q = out->nw.q;
    ancf_model_expand(out->model, out->u, out->q);
    return APP_OK;
}

int app_solve_static(app_ctx *ctx, const char *cmd, const ancf_scene_def *def, app_solved *out)
{
    int rc = app_solved_init(ctx, cmd, def, out);
    if (rc != APP_OK) return rc;
    ancf_static_options opt;
    ancf_static_options_from_def(&def->study, &opt);
    const ancf_status st = ancf_static_solve(&out->nw, &opt, out->u, &out->res);
    ancf_model_expand(out->model, out->u, out->q);
    if (!out->res.converged) {
        fprintf(ctx->err, "%s: static solve failed: %s (last converged load factor %.6g)\n", cmd,
                ancf_status_str(st), out->res.lambda);
        return APP_FAILED;
    }
    return APP_OK;
}

/* Newton from the converged state u at l0 to l1, bisecting on failure. */
static ancf_status solve_to(app_solved *s, double *u_save, double l0, double l1, int depth)
{
    const ancf_study_def *d = &s->model->def.study;
    const double tol = d->tolerance > 0 ? d->tolerance : 1e-10;
    const int maxit = d->max_iterations > 0 ? d->max_iterations : 25;
    const size_t n = (size_t)s->model->neq;
    memcpy(u_save, s->u, n * sizeof *u_save);
    ancf_newton_report rep;
    ancf_status st = ancf_newton_solve(&s->nw, s->u, l1, tol, maxit, &rep);
    if (st == ANCF_OK) return st;
    memcpy(s->u, u_save, n * sizeof *u_save);
    if (depth >= 20 || st == ANCF_ERR_NOMEM) return st;
    const double mid = 0.5 * (l0 + l1);
    st = solve_to(s, u_save, l0, mid, depth + 1);
    if (st != ANCF_OK) return st;
    return solve_to(s, u_save, mid, l1, depth + 1);
}

int app_static_steps(app_ctx *ctx, const char *cmd, app_solved *s, int steps, app_step_fn fn, void *user)
{
    double *u_save = ancf_calloc((size_t)s->model->neq + 1, sizeof *u_save);
    if (!u_save) {
        fprintf(ctx->err, "%s: out of memory\n", cmd);
        return APP_FAILED;
    }
    double lambda = 0;
    int rc = APP_OK;
    for (int k = 1; k <= steps; k++) {
        const double target = (double)k / steps;
        const ancf_status st = solve_to(s, u_save, lambda, target, 0);
        if (st != ANCF_OK) {
            fprintf(ctx->err, "%s: load step %d (load factor %.6g) failed: %s\n", cmd, k, target, ancf_status_str(st));
            rc = APP_FAILED;
            break;
        }
        lambda = target;
        ancf_model_expand(s->model, s->u, s->q);
        s->res.lambda = lambda;
        s->res.converged = k == steps;
        if (fn && fn(user, k, lambda, s->q)) {
            rc = APP_FAILED;
            break;
        }
    }
    ancf_model_expand(s->model, s->u, s->q);
    ancf_free(u_save);
    return rc;
}

void app_solved_free(app_solved *s)
{
    if (s->model) ancf_newton_free(&s->nw);
    ancf_free(s->u);
    ancf_model_free(s->model);
    memset(s, 0, sizeof *s);
}

int app_elastica_problem(const ancf_scene_def *d, ancf_elastica_problem *p, double start[2], double t[2],
                         const char **why)
{
    if (d->geometry.type != ANCF_GEOM_LINE) {
        *why = "the elastica reference needs a straight (line) beam";
        return 0;
    }
    if (d->n_supports != 1 || d->supports[0].type != ANCF_SUPPORT_CLAMPED || d->supports[0].at.kind != ANCF_AT_START) {
        *why = "the elastica reference needs exactly one support: clamped at the start";
        return 0;
    }
    if (d->n_loads != 1 || d->loads[0].type != ANCF_LOAD_FORCE || d->loads[0].at.kind != ANCF_AT_END) {
        *why = "the elastica reference needs exactly one load: a force at the end";
        return 0;
    }
    const double dx = d->geometry.end[0] - d->geometry.start[0], dy = d->geometry.end[1] - d->geometry.start[1];
    const double L = hypot(dx, dy);
    t[0] = dx / L;
    t[1] = dy / L;
    start[0] = d->geometry.start[0];
    start[1] = d->geometry.start[1];
    const double *F = d->loads[0].value;
    p->length = L;
    p->EA = d->section.EA;
    p->EI = d->section.EI;
    p->force[0] = F[0] * t[0] + F[1] * t[1];
    p->force[1] = -F[0] * t[1] + F[1] * t[0];
    return 1;
}

/* Traces the path of opt from the reference for max_steps accepted steps (u ends at the
   last point). */
static ancf_status trace(app_solved *s, const ancf_path_options *opt, int max_steps, ancf_path_result *res,
                         ancf_path_equilibrium *eq, int max_eq, int *n_eq, char *err, size_t errlen)
{
    ancf_path_options o = *opt;
    if (max_steps > 0) o.max_steps = max_steps;
    ancf_path ps;
    ancf_status st = ancf_path_init(&ps, &s->nw, &o, err, errlen);
    if (st != ANCF_OK) return st;
    memset(s->u, 0, (size_t)s->model->neq * sizeof *s->u);
    st = ancf_path_run(&ps, s->u, res);
    if (eq) {
        *n_eq = res->n_equilibria < max_eq ? res->n_equilibria : max_eq;
        memcpy(eq, res->equilibria, (size_t)*n_eq * sizeof *eq);
    }
    ancf_path_free(&ps);
    return st;
}

int app_path_equilibria(app_ctx *ctx, const char *cmd, app_solved *s, int max, double *q, double *lambda, int *n)
{
    const ancf_model *m = s->model;
    const ancf_scene_def *def = &m->def;
    *n = 0;
    ancf_path_options opt;
    ancf_path_options_from_def(&def->study, ancf_path_reference_load(def), &opt);
    ancf_path_equilibrium eq[ANCF_PATH_MAX_EQUILIBRIA];
    int n_eq = 0;
    char err[512];
    ancf_path_result res;
    ancf_status st = trace(s, &opt, 0, &res, eq, max < ANCF_PATH_MAX_EQUILIBRIA ? max : ANCF_PATH_MAX_EQUILIBRIA,
                           &n_eq, err, sizeof err);
    if (st == ANCF_ERR_INVALID) {
        fprintf(ctx->err, "%s: %s\n", cmd, err);
        return APP_BAD_INPUT;
    }
    if (st != ANCF_OK && n_eq == 0) {
        fprintf(ctx->err, "%s: path following stopped: %s\n", cmd, res.stop_reason ? res.stop_reason : ancf_status_str(st));
        return APP_FAILED;
    }
    double *g = ancf_calloc((size_t)m->neq + 1, sizeof *g);
    if (!g) {
        fprintf(ctx->err, "%s: out of memory\n", cmd);
        return APP_FAILED;
    }
    ancf_path_control_vector(m, &opt.control, opt.component, g);
    const double tol = def->study.tolerance > 0 ? def->study.tolerance : 1e-10;
    const int maxit = def->study.max_iterations > 0 ? def->study.max_iterations : 25;
    int rc = APP_OK;
    for (int i = 0; i < n_eq && rc == APP_OK; i++) {
        int found = 0;
        for (int k = eq[i].after_point; k <= eq[i].after_point + 1 && !found; k++) {
            if (k == 0) memset(s->u, 0, (size_t)m->neq * sizeof *s->u);
            else if (trace(s, &opt, k, &res, NULL, 0, NULL, err, sizeof err) != ANCF_OK || res.n_points != k + 1)
                continue;
            ancf_newton_report rep;
            if (ancf_newton_solve(&s->nw, s->u, eq[i].lambda, tol, maxit, &rep) != ANCF_OK) continue;
            double c = 0;
            for (int e = 0; e < m->neq; e++) c += g[e] * s->u[e];
            if (fabs(c - eq[i].control) <= 1e-6 * (fabs(eq[i].control) + m->length)) found = 1;
        }
        if (!found) {
            fprintf(ctx->err, "%s: could not recover the state of the equilibrium at load factor %.6g\n", cmd,
                    eq[i].lambda);
            rc = APP_FAILED;
            break;
        }
        ancf_model_expand(m, s->u, q + (size_t)*n * (size_t)m->ndof);
        lambda[(*n)++] = eq[i].lambda;
    }
    ancf_model_expand(m, s->u, s->q);
    ancf_free(g);
    return rc;
}

typedef struct {
    app_dyn_fn fn;
    void *user;
} dyn_relay;

static void relay_output(void *user, const ancf_dyn_state *st)
{
    const dyn_relay *r = user;
    r->fn(r->user, st);
}

int app_run_dynamic(app_ctx *ctx, const char *cmd, const ancf_model *m, double t_end, app_dyn_fn fn, void *user)
{
    const ancf_scene_def *def = &m->def;
    const ancf_dynamic_def *dd = &def->study.dynamic;
    ancf_dynamic_options opt;
    ancf_dynamic_options_from_def(dd, &opt);
    if (t_end > 0) opt.t_end = t_end;
    opt.interrupt = app_interrupt_flag();
    char err[512];
    if (ancf_dynamic_options_check(&opt, err, sizeof err) != ANCF_OK) {
        fprintf(ctx->err, "%s: study.%s\n", cmd, err);
        return APP_BAD_INPUT;
    }
    ancf_dynamics d;
    ancf_status st = ancf_dynamics_init(&d, m, ancf_linsolver_find(def->study.linear_solver), &opt);
    if (st != ANCF_OK) {
        fprintf(ctx->err, "%s: cannot set up the time integration: %s\n", cmd, ancf_status_str(st));
        return st == ANCF_ERR_INVALID ? APP_BAD_INPUT : APP_FAILED;
    }
    if (dd->has_velocity) {
        double *vfull = ancf_calloc((size_t)m->ndof + 1, sizeof *vfull);
        if (!vfull) {
            ancf_dynamics_free(&d);
            fprintf(ctx->err, "%s: out of memory\n", cmd);
            return APP_FAILED;
        }
        ancf_dynamics_rigid_velocity(m, dd->velocity, dd->angular_velocity, dd->center, vfull);
        ancf_dynamics_set_velocity(&d, vfull);
        ancf_free(vfull);
    }
    dyn_relay relay = {fn, user};
    ancf_dyn_callbacks cb = {relay_output, NULL, 0, &relay};
    app_interrupt_clear();
    ancf_dynamic_result res;
    ancf_dynamics_run(&d, &cb, &res);
    const int rc = res.completed ? APP_OK : APP_FAILED;
    if (!res.completed) fprintf(ctx->err, "%s: dynamic run stopped at t = %.9g s: %s\n", cmd, res.t, res.message);
    ancf_dynamics_free(&d);
    return rc;
}
