/* The dynamic study: time integration with progress and Ctrl-C, text/JSON/CSV time series. */
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "atomic_file.h"
#include "core/alloc.h"
#include "describe.h"
#include "fem/sampling.h"
#include "json_writer.h"
#include "progress.h"
#include "scene_args.h"
#include "solve/dynamics.h"
#include "study.h"

static const char *const integrator_names[] = {"trapezoidal", "generalized-alpha", "explicit"};

/* One output time: t, energies, and per point (end first) x, y, ux, uy, N, M. */
enum { PT_X, PT_Y, PT_UX, PT_UY, PT_N, PT_M, PT_VALUES };
enum { EN_KINETIC, EN_STRAIN, EN_GRAVITY, EN_WORK, EN_TOTAL, EN_DRIFT, EN_VALUES };

typedef struct {
    app_ctx *ctx;
    const ancf_model *m;
    int n_points;                /* 1 + extra points */
    ancf_at_def points[1 + 8];
    long cap, count;
    double *t, *en, *pt;         /* count x 1, count x EN_VALUES, count x n_points x PT_VALUES */
    int stream;                  /* text mode: print rows while running */
    app_progress bar;            /* on stderr, when it is a terminal */
} series;

static void on_output(void *user, const ancf_dyn_state *s)
{
    series *S = user;
    if (S->count >= S->cap) return; /* cannot happen: cap counts every output time + final */
    const long k = S->count++;
    S->t[k] = s->t;
    double *en = S->en + EN_VALUES * k;
    en[EN_KINETIC] = s->energy.kinetic;
    en[EN_STRAIN] = s->energy.strain;
    en[EN_GRAVITY] = s->energy.gravity;
    en[EN_WORK] = s->energy.work;
    en[EN_TOTAL] = s->energy.total;
    en[EN_DRIFT] = s->energy.drift;
    for (int p = 0; p < S->n_points; p++) {
        ancf_sample smp;
        ancf_sample_at(S->m, s->q, &S->points[p], &smp);
        double *v = S->pt + (size_t)PT_VALUES * ((size_t)k * S->n_points + p);
        v[PT_X] = smp.x;
        v[PT_Y] = smp.y;
        v[PT_UX] = smp.ux;
        v[PT_UY] = smp.uy;
        v[PT_N] = smp.N;
        v[PT_M] = smp.M;
    }
    if (S->stream) {
        FILE *o = S->ctx->out;
        if (S->bar.shown) app_progress_end(&S->bar); /* a row replaces the bar; it comes back */
        const double *v = S->pt + (size_t)PT_VALUES * (size_t)k * S->n_points;
        fprintf(o, "%12.6f %14.9f %14.9f %14.9f %14.9f %13.6g %13.6g %13.6g %13.6g %11.3e\n", s->t, v[PT_X], v[PT_Y],
                v[PT_UX], v[PT_UY], en[EN_KINETIC], en[EN_STRAIN], en[EN_GRAVITY], en[EN_TOTAL], en[EN_DRIFT]);
    }
}

static void on_progress(void *user, const ancf_dyn_state *s, double t_end, double wall)
{
    series *S = user;
    char detail[64];
    (void)wall;
    snprintf(detail, sizeof detail, "t = %.5g s", s->t);
    app_progress_update(&S->bar, t_end > 0 ? s->t / t_end : 1.0, s->step, detail);
}

static const char *point_name(const ancf_at_def *at, char *buf, size_t n)
{
    switch (at->kind) {
    case ANCF_AT_START: return "start";
    case ANCF_AT_END: return "end";
    case ANCF_AT_MIDDLE: return "middle";
    case ANCF_AT_NODE: snprintf(buf, n, "node %d", at->node); return buf;
    default: snprintf(buf, n, "s %.9g", at->s); return buf;
    }
}

static int csv_rows(FILE *f, const void *user)
{
    const series *S = user;
    static const char *const pn[PT_VALUES] = {"x", "y", "ux", "uy", "N", "M"};
    fprintf(f, "t,kinetic,strain,gravity,work,total,drift");
    for (int p = 0; p < S->n_points; p++) {
        char nb[48];
        const char *name = point_name(&S->points[p], nb, sizeof nb);
        for (int c = 0; c < PT_VALUES; c++) fprintf(f, ",%s %s", name, pn[c]);
    }
    fprintf(f, "\n");
    for (long k = 0; k < S->count; k++) {
        fprintf(f, "%.17g", S->t[k]);
        for (int c = 0; c < EN_VALUES; c++) fprintf(f, ",%.17g", S->en[EN_VALUES * k + c]);
        for (int p = 0; p < S->n_points; p++)
            for (int c = 0; c < PT_VALUES; c++)
                fprintf(f, ",%.17g", S->pt[(size_t)PT_VALUES * ((size_t)k * S->n_points + p) + c]);
        fprintf(f, "\n");
    }
    return ferror(f) == 0;
}

/* The series as CSV, written atomically (a failed write leaves any previous file intact). */
static int write_csv(const series *S, const char *file, app_ctx *ctx)
{
    char err[4400];
    if (!app_write_atomic(file, csv_rows, S, err, sizeof err)) {
        fprintf(ctx->err, "run: %s\n", err);
        return 0;
    }
    return 1;
}

static void json_point_series(json_writer *w, const series *S, int p)
{
    jw_array(w, "position");
    for (long k = 0; k < S->count; k++) {
        const double *v = S->pt + (size_t)PT_VALUES * ((size_t)k * S->n_points + p);
        jw_vec2(w, NULL, v[PT_X], v[PT_Y]);
    }
    jw_end(w, ']');
    jw_array(w, "displacement");
    for (long k = 0; k < S->count; k++) {
        const double *v = S->pt + (size_t)PT_VALUES * ((size_t)k * S->n_points + p);
        jw_vec2(w, NULL, v[PT_UX], v[PT_UY]);
    }
    jw_end(w, ']');
    static const char *const rn[2] = {"N", "M"};
    for (int c = 0; c < 2; c++) {
        jw_array(w, rn[c]);
        for (long k = 0; k < S->count; k++) jw_number(w, NULL, S->pt[(size_t)PT_VALUES * ((size_t)k * S->n_points + p) + PT_N + c]);
        jw_end(w, ']');
    }
}

static void print_json(app_ctx *ctx, const ancf_model *m, const ancf_dynamics *d, const ancf_dynamic_result *r,
                       const series *S, const ancf_sample *end)
{
    const ancf_scene_def *def = &m->def;
    const ancf_dynamic_options *o = &d->opt;
    char fb[64];
    json_writer w;
    jw_init(&w, ctx->out);
    jw_object(&w, NULL);
    jw_string(&w, "scene", def->name);
    jw_string(&w, "study", "dynamic");
    jw_int(&w, "elements", m->n_elements);
    jw_string(&w, "formulation", describe_formulation(&def->formulation, fb, sizeof fb));
    jw_string(&w, "integrator", integrator_names[o->integrator]);
    if (o->integrator == ANCF_DYN_GENERALIZED_ALPHA) jw_number(&w, "rho_inf", o->rho_inf);
    if (o->integrator != ANCF_DYN_EXPLICIT) jw_string(&w, "newton", o->newton == ANCF_DYN_NEWTON_FULL ? "full" : "modified");
    jw_string(&w, "linear_solver", d->ops->name);
    jw_number(&w, "dt", o->dt);
    jw_number(&w, "t_end", o->t_end);
    jw_number(&w, "output_every", o->output_every);
    jw_bool(&w, "adaptive", o->adaptive);
    if (d->omega_max > 0) {
        jw_number(&w, "omega_max", d->omega_max);
        jw_number(&w, "dt_critical", 2.0 / d->omega_max);
    }
    jw_bool(&w, "completed", r->completed);
    jw_string(&w, "status", r->blowup ? "energy blow-up" : ancf_status_str(r->status));
    jw_string(&w, "message", r->message);
    jw_number(&w, "t", r->t);
    jw_int(&w, "steps", r->steps);
    jw_int(&w, "rejected_steps", r->rejected_steps);
    jw_int(&w, "iterations", r->iterations);
    jw_int(&w, "factorizations", r->factorizations);
    jw_int(&w, "assemblies", r->assemblies);
    jw_int(&w, "tangent_assemblies", r->tangent_assemblies);
    const double ns = r->steps > 0 ? (double)r->steps : 1.0;
    jw_number(&w, "iterations_per_step", (double)r->iterations / ns);
    jw_number(&w, "factorizations_per_step", (double)r->factorizations / ns);
    jw_int(&w, "max_step_iterations", r->max_step_iterations);
    jw_number(&w, "dt_min_used", r->dt_min_used);
    jw_number(&w, "dt_max_used", r->dt_max_used);
    jw_number(&w, "time_s", r->time_s);
    jw_number(&w, "time_per_step_s", r->time_s / ns);
    jw_number(&w, "time_assembly_s", r->time_assembly);
    jw_number(&w, "time_factor_s", r->time_factor);
    jw_number(&w, "time_solve_s", r->time_solve);
    jw_object(&w, "energy_summary");
    jw_number(&w, "initial_total", r->e0.total);
    jw_number(&w, "final_total", r->e_end.total);
    jw_number(&w, "drift", r->e_end.total - r->e0.total);
    jw_number(&w, "max_abs_drift", r->max_drift);
    jw_number(&w, "max_rise", r->max_rise);
    jw_number(&w, "max_kinetic", r->max_kinetic);
    jw_number(&w, "relative_drift", r->max_kinetic > 0 ? r->max_drift / r->max_kinetic : 0.0);
    jw_end(&w, '}');
    jw_object(&w, "end");
    jw_vec2(&w, "position", end->x, end->y);
    jw_vec2(&w, "displacement", end->ux, end->uy);
    jw_number(&w, "rotation", end->rotation);
    jw_number(&w, "N", end->N);
    jw_number(&w, "M", end->M);
    jw_end(&w, '}');
    jw_object(&w, "series");
    jw_array(&w, "t");
    for (long k = 0; k < S->count; k++) jw_number(&w, NULL, S->t[k]);
    jw_end(&w, ']');
    jw_object(&w, "end");
    json_point_series(&w, S, 0);
    jw_end(&w, '}');
    if (S->n_points > 1) {
        jw_array(&w, "points");
        for (int p = 1; p < S->n_points; p++) {
            char nb[48];
            jw_object(&w, NULL);
            jw_string(&w, "at", point_name(&S->points[p], nb, sizeof nb));
            json_point_series(&w, S, p);
            jw_end(&w, '}');
        }
        jw_end(&w, ']');
    }
    static const char *const en[EN_VALUES] = {"kinetic", "strain", "gravity", "work", "total", "drift"};
    jw_object(&w, "energy");
    for (int c = 0; c < EN_VALUES; c++) {
        jw_array(&w, en[c]);
        for (long k = 0; k < S->count; k++) jw_number(&w, NULL, S->en[EN_VALUES * k + c]);
        jw_end(&w, ']');
    }
    jw_end(&w, '}');
    jw_end(&w, '}');
    jw_end(&w, '}');
}

static void print_summary(app_ctx *ctx, const ancf_dynamics *d, const ancf_dynamic_result *r, const ancf_sample *end)
{
    FILE *o = ctx->out;
    const double ns = r->steps > 0 ? (double)r->steps : 1.0;
    if (r->completed)
        fprintf(o, "dynamic: reached t = %.9g s in %ld steps (%ld rejected), %.3f s (%.2f us per step)\n", r->t,
                r->steps, r->rejected_steps, r->time_s, 1e6 * r->time_s / ns);
    else
        fprintf(o, "dynamic: STOPPED at t = %.9g s after %ld steps: %s\n", r->t, r->steps, r->message);
    if (d->opt.integrator != ANCF_DYN_EXPLICIT)
        fprintf(o, "newton (%s): %ld iterations (%.3f per step, at most %d), %ld factorizations (%.3f per step)\n",
                d->opt.newton == ANCF_DYN_NEWTON_FULL ? "full" : "modified", r->iterations,
                (double)r->iterations / ns, r->max_step_iterations, r->factorizations, (double)r->factorizations / ns);
    fprintf(o, "time: assembly %.3f s, factor %.3f s, solve %.3f s\n", r->time_assembly, r->time_factor,
            r->time_solve);
    fprintf(o, "energy: total %.9g J -> %.9g J, max |drift| %.3e J = %.3e of the max kinetic energy %.6g J\n",
            r->e0.total, r->e_end.total, r->max_drift, r->max_kinetic > 0 ? r->max_drift / r->max_kinetic : 0.0,
            r->max_kinetic);
    fprintf(o, "end   position [%.12f, %.12f] m  displacement [%.12f, %.12f] m  rotation %.9f rad  N %.6g N  M %.6g N m\n",
            end->x, end->y, end->ux, end->uy, end->rotation, end->N, end->M);
}

int study_run_dynamic(app_ctx *ctx, const scene_args *a, ancf_model *m)
{
    const ancf_scene_def *def = &m->def;
    const ancf_dynamic_def *dd = &def->study.dynamic;
    ancf_dynamic_options opt;
    char err[256];
    ancf_dynamic_options_from_def(dd, &opt);
    opt.interrupt = app_interrupt_flag();
    if (ancf_dynamic_options_check(&opt, err, sizeof err) != ANCF_OK) {
        fprintf(ctx->err, "%s: study.%s\n", a->scene ? a->scene : "(default scene)", err);
        return APP_BAD_INPUT;
    }
    if (a->samples) fprintf(ctx->err, "run: --samples is ignored by the dynamic study (use study.points)\n");
    ancf_dynamics d;
    ancf_status st = ancf_dynamics_init(&d, m, ancf_linsolver_find(def->study.linear_solver), &opt);
    if (st != ANCF_OK) {
        fprintf(ctx->err, "run: cannot set up the time integration: %s\n", ancf_status_str(st));
        return APP_FAILED;
    }
    double *vfull = NULL;
    if (dd->has_velocity) {
        vfull = ancf_calloc((size_t)m->ndof + 1, sizeof *vfull);
        if (!vfull) {
            ancf_dynamics_free(&d);
            fprintf(ctx->err, "run: out of memory\n");
            return APP_FAILED;
        }
        ancf_dynamics_rigid_velocity(m, dd->velocity, dd->angular_velocity, dd->center, vfull);
        const double dropped = ancf_dynamics_set_velocity(&d, vfull);
        const double vscale = fabs(dd->velocity[0]) + fabs(dd->velocity[1]) + fabs(dd->angular_velocity) * m->length;
        if (dropped > 1e-12 * vscale)
            fprintf(ctx->err,
                    "warning: the initial velocity field moves supported coordinates (up to %.3g); they keep zero velocity\n",
                    dropped);
        ancf_free(vfull);
    }
    if (opt.integrator == ANCF_DYN_EXPLICIT) {
        const double w = ancf_dynamics_omega_max(&d, 5000);
        if (w > 0 && opt.dt > 2.0 / w)
            fprintf(ctx->err,
                    "warning: dt = %.6g s is above the explicit stability limit 2/omega_max = %.6g s (omega_max = "
                    "%.6g rad/s at the initial state, power iteration); expect the run to blow up\n",
                    opt.dt, 2.0 / w, w);
    }

    series S;
    memset(&S, 0, sizeof S);
    S.ctx = ctx;
    S.m = m;
    S.points[0] = (ancf_at_def){ANCF_AT_END, 0, 0};
    for (int i = 0; i < dd->n_points; i++) S.points[1 + i] = dd->points[i];
    S.n_points = 1 + dd->n_points;
    const double oe = opt.output_every > 0 ? opt.output_every : opt.dt;
    const double n_out = floor(opt.t_end / oe * (1 + 1e-12)) + 3;
    if (n_out > 5e7) {
        fprintf(ctx->err, "run: %.3g output times are too many; raise study.output_every\n", n_out);
        ancf_dynamics_free(&d);
        return APP_BAD_INPUT;
    }
    S.cap = (long)n_out;
    S.t = ancf_calloc((size_t)S.cap, sizeof *S.t);
    S.en = ancf_calloc((size_t)S.cap * EN_VALUES, sizeof *S.en);
    S.pt = ancf_calloc((size_t)S.cap * (size_t)S.n_points * PT_VALUES, sizeof *S.pt);
    if (!S.t || !S.en || !S.pt) {
        fprintf(ctx->err, "run: out of memory for %ld output times\n", S.cap);
        ancf_free(S.t);
        ancf_free(S.en);
        ancf_free(S.pt);
        ancf_dynamics_free(&d);
        return APP_FAILED;
    }
    char fb[64];
    if (!a->json) {
        fprintf(ctx->out, "scene %s: %d elements, %s, %d coordinates, %d equations\n", def->name, m->n_elements,
                describe_formulation(&def->formulation, fb, sizeof fb), m->ndof, m->neq);
        fprintf(ctx->out, "dynamic: %s", integrator_names[opt.integrator]);
        if (opt.integrator == ANCF_DYN_GENERALIZED_ALPHA) fprintf(ctx->out, " (rho_inf %.3g)", opt.rho_inf);
        fprintf(ctx->out, ", dt %.6g s%s, t_end %.6g s, output every %.6g s", opt.dt, opt.adaptive ? " (adaptive)" : "",
                opt.t_end, oe);
        if (d.omega_max > 0)
            fprintf(ctx->out, ", stability limit 2/omega_max = %.6g s", 2.0 / d.omega_max);
        fprintf(ctx->out, "\n%12s %14s %14s %14s %14s %13s %13s %13s %13s %11s\n", "t [s]", "end x [m]", "end y [m]",
                "end ux [m]", "end uy [m]", "kinetic [J]", "strain [J]", "gravity [J]", "total [J]", "drift [J]");
        S.stream = 1;
    }
    ancf_dyn_callbacks cb = {on_output, on_progress, 0.1, &S};
    app_progress_begin(&S.bar, ctx->err, "steps");
    /* Ctrl-C stops the run at the last completed step (also in batch mode, where the
       default action is restored afterwards) */
    struct sigaction old_action;
    sigaction(SIGINT, NULL, &old_action);
    app_interrupt_install();
    app_interrupt_clear();
    ancf_dynamic_result res;
    st = ancf_dynamics_run(&d, &cb, &res);
    sigaction(SIGINT, &old_action, NULL);
    app_progress_end(&S.bar);

    ancf_sample end;
    const ancf_at_def at_end = {ANCF_AT_END, 0, 0};
    ancf_sample_at(m, d.q, &at_end, &end);
    if (a->json) print_json(ctx, m, &d, &res, &S, &end);
    else print_summary(ctx, &d, &res, &end);
    int rc = res.completed ? APP_OK : APP_FAILED;
    if (dd->csv[0] && !write_csv(&S, dd->csv, ctx)) rc = APP_FAILED;
    if (!res.completed)
        fprintf(ctx->err, "run: dynamic study stopped: %s; the series ends at the last completed step (t = %.9g s)\n",
                res.message, res.t);
    (void)st;
    ancf_free(S.t);
    ancf_free(S.en);
    ancf_free(S.pt);
    ancf_dynamics_free(&d);
    return rc;
}
