/* The dynamics map of `ancf study stability`: per integrator and mesh, the largest fixed time
   step that runs to t_end stably (geometric bisection), 2 / omega_max for comparison, and the
   tip error at t_end at dt_max / 2^k against a Richardson reference of the trapezoidal rule. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "fem/sampling.h"
#include "linalg/eigen.h"
#include "progress.h"
#include "solve/dynamics.h"
#include "study_stability.h"

const char *dy_class_name(dy_class c)
{
    static const char *const names[] = {"stable", "explicit blow-up", "energy growth", "Newton failure"};
    return names[c];
}

/* What the runs of one model share. */
typedef struct {
    const ancf_model *model;
    const ancf_linsolver_ops *ops;
    ancf_dynamic_options base; /* the scene's options, t_end set, fixed steps */
    const double *vfull;       /* initial velocity (full coordinates), NULL: at rest */
    long steps;                /* steps taken by all runs (for the progress bar) */
} dy_ctx;

typedef struct {
    const ancf_model *m;
    double t, tip[2];
} dy_capture;

static void on_output(void *user, const ancf_dyn_state *st)
{
    dy_capture *c = user;
    const ancf_at_def end = {ANCF_AT_END, 0, 0};
    ancf_sample smp;
    ancf_sample_at(c->m, st->q, &end, &smp);
    c->t = st->t;
    c->tip[0] = smp.x;
    c->tip[1] = smp.y;
}

/* Runs integrator with step dt to t_end and classifies the run into *out. Returns APP_OK,
   APP_BAD_INPUT (options rejected) or APP_FAILED (set-up failed, interrupted). */
static int run_once(app_ctx *ctx, const char *cmd, dy_ctx *c, int integrator, double dt, dy_run *out)
{
    memset(out, 0, sizeof *out);
    ancf_dynamic_options o = c->base;
    o.integrator = integrator;
    o.dt = dt;
    o.output_every = o.t_end;
    ancf_dynamics d;
    ancf_status st = ancf_dynamics_init(&d, c->model, c->ops, &o);
    if (st != ANCF_OK) {
        char err[256] = "";
        if (st == ANCF_ERR_INVALID) ancf_dynamic_options_check(&o, err, sizeof err);
        fprintf(ctx->err, "%s: cannot set up the time integration (dt = %.6g s): %s\n", cmd, dt,
                err[0] ? err : ancf_status_str(st));
        return st == ANCF_ERR_INVALID ? APP_BAD_INPUT : APP_FAILED;
    }
    if (c->vfull) ancf_dynamics_set_velocity(&d, c->vfull);
    dy_capture cap = {c->model, 0, {NAN, NAN}};
    const ancf_dyn_callbacks cb = {on_output, NULL, 0, &cap};
    ancf_dynamic_result res;
    st = ancf_dynamics_run(&d, &cb, &res);
    ancf_dynamics_free(&d);
    c->steps += res.steps;
    if (st == ANCF_ERR_INTERRUPTED || st == ANCF_ERR_NOMEM) {
        fprintf(ctx->err, "%s: %s\n", cmd, ancf_status_str(st));
        return APP_FAILED;
    }
    out->t = res.t;
    out->tip[0] = cap.tip[0];
    out->tip[1] = cap.tip[1];
    out->completed = res.completed;
    const ancf_dyn_energy *e = &res.e0;
    const double scale = res.max_kinetic + fabs(e->strain) + fabs(e->gravity) + fabs(e->work);
    out->rise = scale > 0 ? res.max_rise / scale : 0;
    if (res.completed) {
        if (integrator != ANCF_DYN_EXPLICIT && out->rise > STAB_ENERGY_RISE) {
            out->cls = DY_ENERGY;
            snprintf(out->why, sizeof out->why, "E - E0 rose to %.3g of the energy scale %.4g J", out->rise, scale);
        } else {
            out->cls = DY_STABLE;
        }
    } else if (res.blowup || integrator == ANCF_DYN_EXPLICIT) {
        out->cls = integrator == ANCF_DYN_EXPLICIT ? DY_BLOWUP : DY_ENERGY;
        snprintf(out->why, sizeof out->why, "at t = %.6g s: %.200s", res.t, res.message);
    } else {
        out->cls = DY_NEWTON;
        snprintf(out->why, sizeof out->why, "at t = %.6g s: %.200s", res.t, res.message);
    }
    return APP_OK;
}

/* omega_max of K x = omega^2 M x about the reference: the power iteration of the integrator,
   then the largest eigenvalue of the pencil (dense up to 600 unknowns, else ARPACK). */
static int omega_max(app_ctx *ctx, const char *cmd, dy_ctx *c, dy_model *mm)
{
    ancf_dynamic_options o = c->base;
    o.integrator = ANCF_DYN_EXPLICIT;
    o.output_every = 0;
    ancf_dynamics d;
    const ancf_status st = ancf_dynamics_init(&d, c->model, c->ops, &o);
    if (st != ANCF_OK) {
        fprintf(ctx->err, "%s: cannot set up the time integration: %s\n", cmd, ancf_status_str(st));
        return st == ANCF_ERR_INVALID ? APP_BAD_INPUT : APP_FAILED;
    }
    mm->omega_power = ancf_dynamics_omega_max(&d, 20000); /* leaves K at the reference in sys */
    mm->omega_max = mm->omega_power;
    mm->omega_method = "power iteration";
    const ancf_csc K = {d.sys.n, d.sys.nnz, d.sys.colptr, d.sys.rowind, d.sys.values};
    ancf_eigen_options eo;
    ancf_eigen_options_default(&eo);
    eo.method = d.sys.n <= 600 ? ANCF_EIGEN_DENSE : ANCF_EIGEN_SPARSE;
    ancf_eigen_result er;
    memset(&er, 0, sizeof er);
    if (mm->omega_power > 0 && ancf_eigen_pencil(&K, &d.Mcsc, 1, ANCF_EIGEN_LARGEST, &eo, &er) == ANCF_OK &&
        er.k == 1 && er.values[0] > 0) {
        mm->omega_max = sqrt(er.values[0]);
        mm->omega_method = eo.method == ANCF_EIGEN_DENSE ? "dense LAPACK" : "ARPACK";
    }
    ancf_eigen_result_free(&er);
    ancf_dynamics_free(&d);
    mm->dt_lin = mm->omega_max > 0 ? 2 / mm->omega_max : NAN;
    return APP_OK;
}

/* The largest stable step of row r: from 0.75 x 2/omega_max (capped at t_end) up or down by 4 until
   the stability changes, then geometric bisection to STAB_DT_RATIO. */
static int find_limit(const dy_job *j, dy_ctx *c, const dy_model *mm, dy_row *r)
{
    app_ctx *ctx = j->s->ctx;
    const char *cmd = j->s->cmd;
    const double cap = j->t_end;
    /* below the linear limit, so that the bisection is not anchored at 2/omega_max itself */
    const double start = fmin(isfinite(mm->dt_lin) ? 0.75 * mm->dt_lin : c->base.dt, cap);
    double lo = 0, hi = 0;
    dy_run run;
    int rc = run_once(ctx, cmd, c, r->integrator, start, &run);
    r->runs++;
    if (rc != APP_OK) return rc;
    if (run.cls == DY_STABLE) {
        lo = start;
        r->last_ok = run;
        while (lo < cap) {
            const double d = fmin(4 * lo, cap);
            if ((rc = run_once(ctx, cmd, c, r->integrator, d, &run)) != APP_OK) return rc;
            r->runs++;
            if (run.cls != DY_STABLE) {
                hi = d;
                r->fail = run;
                break;
            }
            lo = d;
            r->last_ok = run;
        }
    } else {
        hi = start;
        r->fail = run;
        while (hi > 1e-6 * start) {
            const double d = hi / 4;
            if ((rc = run_once(ctx, cmd, c, r->integrator, d, &run)) != APP_OK) return rc;
            r->runs++;
            if (run.cls == DY_STABLE) {
                lo = d;
                r->last_ok = run;
                break;
            }
            hi = d;
            r->fail = run;
        }
    }
    if (lo == 0 || hi == 0) {
        r->found = lo == 0 ? -1 : 0;
        r->dt_max = lo == 0 ? NAN : lo;
        r->dt_unstable = hi == 0 ? NAN : hi;
        return APP_OK;
    }
    while (hi / lo > STAB_DT_RATIO) {
        const double mid = sqrt(lo * hi);
        if ((rc = run_once(ctx, cmd, c, r->integrator, mid, &run)) != APP_OK) return rc;
        r->runs++;
        if (run.cls == DY_STABLE) {
            lo = mid;
            r->last_ok = run;
        } else {
            hi = mid;
            r->fail = run;
        }
    }
    r->found = 1;
    r->dt_max = lo;
    r->dt_unstable = hi;
    return APP_OK;
}

static double tip_error(const app_quantity *q, const double *a, const double *b)
{
    if (q->kind == ANCF_Q_TIP_X) return fabs(a[0] - b[0]);
    if (q->kind == ANCF_Q_TIP_Y) return fabs(a[1] - b[1]);
    return hypot(a[0] - b[0], a[1] - b[1]);
}

/* The reference (Richardson of the trapezoidal rule at the smallest error step / 2 and / 4)
   and the error runs at dt_max / 2^k. */
static int errors(const dy_job *j, dy_ctx *c, dy_model *mm)
{
    app_ctx *ctx = j->s->ctx;
    double dt_s = INFINITY;
    for (int i = 0; i < mm->n_rows; i++)
        if (isfinite(mm->row[i].dt_max)) dt_s = fmin(dt_s, ldexp(mm->row[i].dt_max, -(STAB_ERROR_STEPS - 1)));
    for (int i = 0; i < mm->n_rows; i++)
        for (int k = 0; k < STAB_ERROR_STEPS; k++) mm->row[i].err[k] = NAN;
    if (!isfinite(dt_s)) {
        snprintf(mm->ref_why, sizeof mm->ref_why, "no integrator has a stable step");
        return APP_OK;
    }
    dy_run ref[2];
    for (int h = 0; h < 2; h++) {
        mm->ref_dt[h] = ldexp(dt_s, -(h + 1));
        const int rc = run_once(ctx, j->s->cmd, c, ANCF_DYN_TRAPEZOIDAL, mm->ref_dt[h], &ref[h]);
        if (rc != APP_OK) return rc;
    }
    mm->has_ref = ref[0].cls == DY_STABLE && ref[1].cls == DY_STABLE;
    if (mm->has_ref) {
        for (int d = 0; d < 2; d++) mm->ref[d] = ref[1].tip[d] + (ref[1].tip[d] - ref[0].tip[d]) / 3;
        mm->ref_est = tip_error(&j->s->q, ref[1].tip, ref[0].tip) / 3;
    } else {
        snprintf(mm->ref_why, sizeof mm->ref_why, "the trapezoidal reference run at dt = %.6g s failed: %s",
                 mm->ref_dt[ref[0].cls == DY_STABLE], ref[ref[0].cls == DY_STABLE].why);
    }
    for (int i = 0; i < mm->n_rows; i++) {
        dy_row *r = &mm->row[i];
        if (!isfinite(r->dt_max)) continue;
        for (int k = 0; k < STAB_ERROR_STEPS; k++) {
            r->err_dt[k] = ldexp(r->dt_max, -k);
            const int rc = run_once(ctx, j->s->cmd, c, r->integrator, r->err_dt[k], &r->err_run[k]);
            if (rc != APP_OK) return rc;
            if (mm->has_ref && r->err_run[k].completed) r->err[k] = tip_error(&j->s->q, r->err_run[k].tip, mm->ref);
        }
    }
    return APP_OK;
}

/* Everything for one model (variant v at `elements`). */
static int run_model(dy_job *j, dy_model *mm, app_progress *bar, long *steps)
{
    sweep_args *s = j->s;
    ancf_scene_def def;
    int rc = sweep_load(s, mm->v, mm->elements, 0, &def);
    if (rc != APP_OK) return rc;
    ancf_model *model;
    char err[512];
    if (ancf_model_build(&def, &model, err, sizeof err) != ANCF_OK) {
        fprintf(s->ctx->err, "%s: %s\n", s->cmd, err);
        return APP_BAD_INPUT;
    }
    mm->neq = model->neq;
    dy_ctx c = {model, ancf_linsolver_find(def.study.linear_solver), {0}, NULL, 0};
    ancf_dynamic_options_from_def(&def.study.dynamic, &c.base);
    c.base.t_end = j->t_end;
    c.base.adaptive = 0;
    c.base.interrupt = app_interrupt_flag();
    j->tol = c.base.tolerance;
    j->max_it = c.base.max_iterations;
    double *vfull = NULL;
    if (def.study.dynamic.has_velocity) {
        vfull = ancf_calloc((size_t)model->ndof + 1, sizeof *vfull);
        if (!vfull) rc = APP_FAILED;
        else ancf_dynamics_rigid_velocity(model, def.study.dynamic.velocity, def.study.dynamic.angular_velocity,
                                          def.study.dynamic.center, vfull);
        c.vfull = vfull;
    }
    if (rc == APP_OK) rc = omega_max(s->ctx, s->cmd, &c, mm);
    for (int i = 0; i < mm->n_rows && rc == APP_OK; i++) {
        rc = find_limit(j, &c, mm, &mm->row[i]);
        char detail[96];
        snprintf(detail, sizeof detail, "%d elements, %s", mm->elements,
                 (const char *[]){"trapezoidal", "generalized-alpha", "explicit"}[mm->row[i].integrator]);
        app_progress_update(bar, (double)(mm - j->m) / j->n_models, *steps + c.steps, detail);
    }
    if (rc == APP_OK) rc = errors(j, &c, mm);
    *steps += c.steps;
    ancf_free(vfull);
    ancf_model_free(model);
    return rc;
}

static int cmp_int(const void *a, const void *b) { return *(const int *)a - *(const int *)b; }

int stab_dynamic(sweep_args *s)
{
    dy_job *j = ancf_calloc(1, sizeof *j);
    if (!j) {
        fprintf(s->ctx->err, "%s: out of memory\n", s->cmd);
        return APP_FAILED;
    }
    j->s = s;
    /* the variants of the model (formulation x solver); the integrators are looped here */
    const int n_integ_given = s->n_integrators;
    s->n_integrators = 0;
    j->nv = sweep_variants(s, j->v, SWEEP_MAX_VARIANTS);
    s->n_integrators = n_integ_given;
    static const char *const names[3] = {"trapezoidal", "generalized-alpha", "explicit"};
    if (n_integ_given) {
        for (int i = 0; i < n_integ_given; i++)
            for (int k = 0; k < 3; k++)
                if (strcmp(s->integrators[i], names[k]) == 0) j->integ[j->n_integ++] = k;
    } else {
        for (int k = 0; k < 3; k++) j->integ[j->n_integ++] = k;
    }
    if (s->n_elements) {
        j->n_el = s->n_elements;
        memcpy(j->elements, s->elements, sizeof j->elements);
        qsort(j->elements, (size_t)j->n_el, sizeof *j->elements, cmp_int);
    } else {
        j->elements[j->n_el++] = s->base.elements;
    }
    j->t_end = s->t_end > 0 ? s->t_end : s->base.study.dynamic.t_end;
    int rc = APP_OK;
    if (!(j->t_end > 0)) {
        fprintf(s->ctx->err, "%s: the scene's t_end is 0: give --time T\n", s->cmd);
        rc = APP_BAD_INPUT;
    }
    for (int k = 0; k < j->nv; k++)
        for (int i = 0; i < j->n_el; i++) {
            dy_model *mm = &j->m[j->n_models++];
            mm->v = &j->v[k];
            mm->elements = j->elements[i];
            mm->n_rows = j->n_integ;
            for (int r = 0; r < j->n_integ; r++) mm->row[r].integrator = j->integ[r];
        }
    app_progress bar;
    app_progress_begin(&bar, s->ctx->err, "steps");
    long steps = 0;
    for (int m = 0; m < j->n_models && rc == APP_OK; m++) rc = run_model(j, &j->m[m], &bar, &steps);
    app_progress_end(&bar);
    if (rc == APP_OK) rc = dy_output(j);
    ancf_free(j);
    return rc;
}
