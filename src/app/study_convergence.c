/* `ancf study convergence` and `ancf study work-precision`: a scene swept over meshes (or
   time steps) and variants; the quantity's error against the built-in reference or else a
   Richardson extrapolation, the observed order, the cost; a CSV table and a log-log chart. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "conv_fit.h"
#include "core/alloc.h"
#include "json_writer.h"
#include "study_commands.h"
#include "study_sweep.h"

#define MAX_CURVES 16

/* One curve: a variant (and, for a time-step sweep, an element count) over the resolutions. */
typedef struct {
    char label[128];
    const sweep_variant *v;
    int elements;                      /* fixed element count of a time-step sweep (0: scene's) */
    app_measurement m[SWEEP_MAX_RES];
    double err[SWEEP_MAX_RES];         /* NaN where the run failed or no reference exists */
    double ref[2];                     /* the value errors are measured against */
    int has_ref;
    double rich_order;                 /* Richardson: the order of the triple used */
    int fitted, i0, i1;
    double order, log_c;
} conv_curve;

typedef struct {
    sweep_args s;
    int work;                          /* work-precision */
    int by_dt;                         /* the resolutions are time steps */
    int n_res;
    double res[SWEEP_MAX_RES];         /* elements, or 1 / dt: ascending */
    int elements[SWEEP_MAX_RES];
    double dt[SWEEP_MAX_RES];
    sweep_variant v[SWEEP_MAX_VARIANTS];
    int n_curves;
    conv_curve c[MAX_CURVES];
    char ref_name[96];                 /* built-in reference, or "" */
    double scale;                      /* size of the quantity (round-off floor, asymptotic range) */
    double targets[8];
    int n_targets;
} conv_job;

static int cmp_int(const void *a, const void *b) { return *(const int *)a - *(const int *)b; }
static int cmp_desc(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x < y) - (x > y);
}

/* The resolutions: --dt (descending steps) or --elements (ascending), else a default mesh
   sequence: 1..1024 doubling for statics, 2..128 for the other studies. */
static void setup_resolutions(conv_job *j)
{
    sweep_args *s = &j->s;
    j->by_dt = s->n_dt > 0;
    if (j->by_dt) {
        j->n_res = s->n_dt;
        memcpy(j->dt, s->dt, sizeof j->dt);
        qsort(j->dt, (size_t)j->n_res, sizeof *j->dt, cmp_desc);
        for (int i = 0; i < j->n_res; i++) j->res[i] = 1 / j->dt[i];
        return;
    }
    if (s->n_elements) {
        j->n_res = s->n_elements;
        memcpy(j->elements, s->elements, sizeof j->elements);
        qsort(j->elements, (size_t)j->n_res, sizeof *j->elements, cmp_int);
    } else {
        const int static_study = s->base.study.type == ANCF_STUDY_STATIC;
        for (int n = static_study ? 1 : 2; n <= (static_study ? 1024 : 128); n *= 2) j->elements[j->n_res++] = n;
    }
    for (int i = 0; i < j->n_res; i++) j->res[i] = j->elements[i];
}

static void setup_curves(conv_job *j)
{
    const int nv = sweep_variants(&j->s, j->v, SWEEP_MAX_VARIANTS);
    const int ne = j->by_dt && j->s.n_elements ? j->s.n_elements : 1;
    for (int e = 0; e < ne; e++)
        for (int k = 0; k < nv && j->n_curves < MAX_CURVES; k++) {
            conv_curve *c = &j->c[j->n_curves++];
            c->v = &j->v[k];
            c->elements = j->by_dt && j->s.n_elements ? j->s.elements[e] : 0;
            if (c->elements) snprintf(c->label, sizeof c->label, "%s, %d el.", c->v->label, c->elements);
            else snprintf(c->label, sizeof c->label, "%s", c->v->label);
        }
}

/* Runs every curve at every resolution. */
static int run_all(conv_job *j)
{
    const int repeats = j->work ? (j->s.repeat ? j->s.repeat : 3) : 1;
    const double min_time = j->work ? j->s.min_time : 0;
    for (int k = 0; k < j->n_curves; k++) {
        conv_curve *c = &j->c[k];
        for (int i = 0; i < j->n_res; i++) {
            ancf_scene_def def;
            const int n = j->by_dt ? c->elements : j->elements[i];
            int rc = sweep_load(&j->s, c->v, n, j->by_dt ? j->dt[i] : 0, &def);
            if (rc != APP_OK) return rc;
            rc = app_measure(&def, &j->s.q, repeats, min_time, &c->m[i]);
            if (rc == APP_BAD_INPUT) {
                fprintf(j->s.ctx->err, "%s: %s: %s\n", j->s.cmd, c->label, c->m[i].why);
                return rc;
            }
            const double mag = app_quantity_dim(&j->s.q) == 2 ? hypot(c->m[i].value[0], c->m[i].value[1])
                                                               : fabs(c->m[i].value[0]);
            if (c->m[i].ok && isfinite(mag)) j->scale = fmax(j->scale, mag);
        }
    }
    return APP_OK;
}

/* Errors against the built-in reference, else each curve's own Richardson limit; the fit. */
static void evaluate(conv_job *j)
{
    const app_quantity *q = &j->s.q;
    const int dim = app_quantity_dim(q);
    double ref[2] = {0, 0};
    ancf_scene_def def;
    int builtin = 0;
    if (!j->by_dt && sweep_load(&j->s, NULL, j->elements[0], 0, &def) == APP_OK)
        builtin = app_quantity_reference(q, &def, ref, j->ref_name, sizeof j->ref_name);
    if (!builtin) j->ref_name[0] = '\0';
    const double noise = 1e-12 * j->scale;
    for (int k = 0; k < j->n_curves; k++) {
        conv_curve *c = &j->c[k];
        if (builtin) {
            c->ref[0] = ref[0];
            c->ref[1] = ref[1];
            c->has_ref = 1;
        } else {
            /* Richardson over the successful runs only */
            double r[SWEEP_MAX_RES], v[SWEEP_MAX_RES][2];
            int n = 0;
            for (int i = 0; i < j->n_res; i++)
                if (c->m[i].ok) {
                    r[n] = j->res[i];
                    v[n][0] = c->m[i].value[0];
                    v[n][1] = c->m[i].value[1];
                    n++;
                }
            c->has_ref = conv_richardson(r, (const double(*)[2])v, dim, n, noise, c->ref, &c->rich_order) >= 0;
        }
        for (int i = 0; i < j->n_res; i++)
            c->err[i] = c->m[i].ok && c->has_ref ? app_quantity_distance(q, c->m[i].value, c->ref) : NAN;
        c->fitted = conv_fit_order(j->res, c->err, j->n_res, 1e-11 * j->scale, 1e-2 * j->scale, &c->order, &c->log_c,
                                   &c->i0, &c->i1);
    }
}

/* The cheapest run of curve c whose error is at most target (-1: none). */
static int cheapest_reaching(const conv_job *j, const conv_curve *c, double target)
{
    int best = -1;
    for (int i = 0; i < j->n_res; i++)
        if (c->err[i] <= target && (best < 0 || c->m[i].time_s < c->m[best].time_s)) best = i;
    return best;
}

static double local_order(const conv_job *j, const conv_curve *c, int i)
{
    if (i == 0 || !(c->err[i] > 0) || !(c->err[i - 1] > 0)) return NAN;
    return log(c->err[i - 1] / c->err[i]) / log(j->res[i] / j->res[i - 1]);
}

/* --- output ------------------------------------------------------------------------------------- */

static void resolution_text(const conv_job *j, int i, char *buf, size_t n)
{
    if (j->by_dt) snprintf(buf, n, "%.6g", j->dt[i]);
    else snprintf(buf, n, "%d", j->elements[i]);
}

static void print_text(const conv_job *j)
{
    FILE *out = j->s.ctx->out;
    char qn[32];
    const char *unit = app_quantity_unit(&j->s.q, &j->s.base);
    fprintf(out, "%s: %s, quantity %s [%s], error against %s\n", j->s.cmd, j->s.base.name,
            ancf_quantity_name(&j->s.q, qn, sizeof qn), unit,
            j->ref_name[0] ? j->ref_name : "each curve's Richardson extrapolation");
    const int dim = app_quantity_dim(&j->s.q);
    for (int k = 0; k < j->n_curves; k++) {
        const conv_curve *c = &j->c[k];
        fprintf(out, "\n%s", c->label);
        if (c->has_ref) {
            if (dim == 2) fprintf(out, "  (reference [%.15g, %.15g])", c->ref[0], c->ref[1]);
            else fprintf(out, "  (reference %.15g)", c->ref[0]);
            if (!j->ref_name[0]) fprintf(out, " Richardson order %.3g", c->rich_order);
        } else {
            fprintf(out, "  (no converging triple of runs: no Richardson estimate)");
        }
        fprintf(out, "\n%10s %*s %12s %7s %12s %6s\n", j->by_dt ? "dt [s]" : "elements", dim == 2 ? 37 : 18, "value",
                "error", "order", "time [s]", "its");
        for (int i = 0; i < j->n_res; i++) {
            const app_measurement *m = &c->m[i];
            char rb[32];
            resolution_text(j, i, rb, sizeof rb);
            if (!m->ok) {
                fprintf(out, "%10s  failed: %s\n", rb, m->why);
                continue;
            }
            if (dim == 2) fprintf(out, "%10s %18.12g %18.12g", rb, m->value[0], m->value[1]);
            else fprintf(out, "%10s %18.12g", rb, m->value[0]);
            const double lo = local_order(j, c, i);
            if (isfinite(lo)) fprintf(out, " %12.4g %7.3f", c->err[i], lo);
            else fprintf(out, " %12.4g %7s", c->err[i], "-");
            fprintf(out, " %12.4g %6d\n", m->time_s, m->iterations);
        }
        if (c->fitted)
            fprintf(out, "fitted order p = %.3f (%s %g to %g)\n", c->order, j->by_dt ? "1/dt" : "elements",
                    j->res[c->i0], j->res[c->i1]);
        else
            fprintf(out, "no order fitted (fewer than 3 points in the asymptotic range)\n");
        for (int t = 0; t < j->n_targets; t++) {
            const int b = cheapest_reaching(j, c, j->targets[t]);
            char rb[32];
            if (b >= 0) resolution_text(j, b, rb, sizeof rb);
            if (b >= 0)
                fprintf(out, "error <= %g %s: %.4g s (%s %s)\n", j->targets[t], unit, c->m[b].time_s, rb,
                        j->by_dt ? "s step" : "elements");
            else
                fprintf(out, "error <= %g %s: not reached\n", j->targets[t], unit);
        }
    }
}

static void print_json(const conv_job *j)
{
    json_writer w;
    char qn[32];
    jw_init(&w, j->s.ctx->out);
    jw_object(&w, NULL);
    jw_string(&w, "study", j->work ? "work-precision" : "convergence");
    jw_string(&w, "scene", j->s.base.name);
    jw_string(&w, "quantity", ancf_quantity_name(&j->s.q, qn, sizeof qn));
    jw_string(&w, "unit", app_quantity_unit(&j->s.q, &j->s.base));
    jw_string(&w, "reference", j->ref_name[0] ? j->ref_name : "richardson");
    jw_string(&w, "resolution", j->by_dt ? "dt" : "elements");
    jw_array(&w, "curves");
    for (int k = 0; k < j->n_curves; k++) {
        const conv_curve *c = &j->c[k];
        jw_object(&w, NULL);
        jw_string(&w, "label", c->label);
        if (c->v->formulation) jw_string(&w, "formulation", c->v->formulation);
        if (c->v->integrator) jw_string(&w, "integrator", c->v->integrator);
        if (c->v->solver) jw_string(&w, "linear_solver", c->v->solver);
        if (c->elements) jw_int(&w, "elements", c->elements);
        if (c->has_ref) {
            if (app_quantity_dim(&j->s.q) == 2) jw_vec2(&w, "reference_value", c->ref[0], c->ref[1]);
            else jw_number(&w, "reference_value", c->ref[0]);
        }
        if (c->fitted) jw_number(&w, "order", c->order);
        if (j->n_targets) {
            jw_array(&w, "time_to_reach");
            for (int t = 0; t < j->n_targets; t++) {
                const int b = cheapest_reaching(j, c, j->targets[t]);
                jw_object(&w, NULL);
                jw_number(&w, "error", j->targets[t]);
                jw_bool(&w, "reached", b >= 0);
                if (b >= 0) {
                    jw_number(&w, "time_s", c->m[b].time_s);
                    if (j->by_dt) jw_number(&w, "dt", j->dt[b]);
                    else jw_int(&w, "elements", j->elements[b]);
                }
                jw_end(&w, '}');
            }
            jw_end(&w, ']');
        }
        jw_array(&w, "runs");
        for (int i = 0; i < j->n_res; i++) {
            const app_measurement *m = &c->m[i];
            jw_object(&w, NULL);
            if (j->by_dt) jw_number(&w, "dt", j->dt[i]);
            else jw_int(&w, "elements", j->elements[i]);
            jw_bool(&w, "ok", m->ok);
            if (m->ok) {
                if (app_quantity_dim(&j->s.q) == 2) jw_vec2(&w, "value", m->value[0], m->value[1]);
                else jw_number(&w, "value", m->value[0]);
                if (isfinite(c->err[i])) jw_number(&w, "error", c->err[i]);
                jw_number(&w, "time_s", m->time_s);
                jw_int(&w, "repeats", m->repeats);
                jw_int(&w, "iterations", m->iterations);
            } else {
                jw_string(&w, "failure", m->why);
            }
            jw_end(&w, '}');
        }
        jw_end(&w, ']');
        jw_end(&w, '}');
    }
    jw_end(&w, ']');
    jw_end(&w, '}');
    fputc('\n', j->s.ctx->out);
}

static int write_rows(FILE *f, const void *user)
{
    const conv_job *j = user;
    fprintf(f, "curve,formulation,integrator,linear_solver,elements,dt,value,value_y,error,local_order,time_s,repeats,"
               "iterations,status\n");
    for (int k = 0; k < j->n_curves; k++) {
        const conv_curve *c = &j->c[k];
        for (int i = 0; i < j->n_res; i++) {
            const app_measurement *m = &c->m[i];
            const int n = j->by_dt ? c->elements : j->elements[i];
            fprintf(f, "\"%s\",%s,%s,%s,", c->label, c->v->formulation ? c->v->formulation : "",
                    c->v->integrator ? c->v->integrator : "", c->v->solver ? c->v->solver : "");
            if (n > 0) fprintf(f, "%d", n);
            fprintf(f, ",");
            if (j->by_dt) fprintf(f, "%.17g", j->dt[i]);
            if (!m->ok) {
                fprintf(f, ",,,,,,,,failed\n");
                continue;
            }
            fprintf(f, ",%.17g,", m->value[0]);
            if (app_quantity_dim(&j->s.q) == 2) fprintf(f, "%.17g", m->value[1]);
            fprintf(f, ",");
            if (isfinite(c->err[i])) fprintf(f, "%.6e", c->err[i]);
            fprintf(f, ",");
            const double lo = local_order(j, c, i);
            if (isfinite(lo)) fprintf(f, "%.4f", lo);
            fprintf(f, ",%.6e,%d,%d,ok\n", m->time_s, m->repeats, m->iterations);
        }
    }
    return !ferror(f);
}

static const rd_marker k_marks[4] = {RD_MARK_CIRCLE, RD_MARK_SQUARE, RD_MARK_TRIANGLE, RD_MARK_DIAMOND};

static int chart(conv_job *j)
{
    if (!j->s.out) return APP_OK;
    static double x[MAX_CURVES][SWEEP_MAX_RES], fitx[MAX_CURVES][2], fity[MAX_CURVES][2];
    rd_series ser[2 * MAX_CURVES];
    char notes_buf[MAX_CURVES * 3 + 4][160];
    const char *notes[MAX_CURVES * 3 + 4];
    int ns = 0, nn = 0;
    const char *unit = app_quantity_unit(&j->s.q, &j->s.base);
    for (int k = 0; k < j->n_curves; k++) {
        conv_curve *c = &j->c[k];
        for (int i = 0; i < j->n_res; i++) x[k][i] = j->work ? c->m[i].time_s : j->by_dt ? j->dt[i] : j->res[i];
        ser[ns++] = (rd_series){x[k], c->err, j->n_res, c->label, k, RD_LINE_SOLID, k_marks[k % 4], 0};
        if (!j->work && c->fitted) {
            for (int e = 0; e < 2; e++) {
                const int i = e ? c->i1 : c->i0;
                fitx[k][e] = x[k][i];
                fity[k][e] = exp(c->log_c - c->order * log(j->res[i]));
            }
            ser[ns++] = (rd_series){fitx[k], fity[k], 2, NULL, k, RD_LINE_DOTTED, RD_MARK_NONE, 1.5};
        }
    }
    if (!j->work) {
        snprintf(notes_buf[nn], sizeof notes_buf[nn], "fitted order p (error \xe2\x88\x9d %s):",
                 j->by_dt ? "dt^p" : "n^\xe2\x88\x92p");
        notes[nn] = notes_buf[nn];
        nn++;
    }
    for (int k = 0; k < j->n_curves && nn < MAX_CURVES * 3; k++) {
        const conv_curve *c = &j->c[k];
        if (!j->work) {
            if (c->fitted) snprintf(notes_buf[nn], sizeof notes_buf[nn], "  %s: p = %.2f", c->label, c->order);
            else {
                double last = NAN; /* the finest mesh's error */
                for (int i = 0; i < j->n_res; i++)
                    if (c->err[i] > 0) last = c->err[i];
                snprintf(notes_buf[nn], sizeof notes_buf[nn], "  %s: no asymptotic range; levels off at %.3g %s",
                         c->label, last, unit);
            }
            notes[nn] = notes_buf[nn];
            nn++;
            continue;
        }
        char line[160] = "";
        for (int t = 0; t < j->n_targets; t++) {
            const int b = cheapest_reaching(j, c, j->targets[t]);
            const size_t len = strlen(line);
            if (b >= 0) snprintf(line + len, sizeof line - len, "%s%g: %.3g s", t ? ", " : "", j->targets[t], c->m[b].time_s);
            else snprintf(line + len, sizeof line - len, "%s%g: -", t ? ", " : "", j->targets[t]);
        }
        snprintf(notes_buf[nn], sizeof notes_buf[nn], "  %s: %s", c->label, line);
        notes[nn] = notes_buf[nn];
        nn++;
    }
    char title[256], sub[400], qn[32], machine[200], ylab[48];
    ancf_quantity_name(&j->s.q, qn, sizeof qn);
    snprintf(ylab, sizeof ylab, "%s error", qn);
    if (j->work) {
        sweep_machine(machine, sizeof machine);
        snprintf(notes_buf[nn], sizeof notes_buf[nn], "time to reach the error (%s):", unit);
        notes[nn] = notes_buf[nn];
        /* the heading goes before the per-curve lines */
        memmove(notes + 1, notes, (size_t)nn * sizeof *notes);
        notes[0] = notes_buf[nn];
        nn++;
        snprintf(title, sizeof title, "%s: %s error against solve time", j->s.base.name, qn);
        char fixed[64] = "";
        if (j->by_dt && !j->s.n_elements) snprintf(fixed, sizeof fixed, "%d elements, ", j->s.base.elements);
        snprintf(sub, sizeof sub, "%serror against %s; wall time of build + solve, best of >= %d runs; %s", fixed,
                 j->ref_name[0] ? j->ref_name : "Richardson extrapolation", j->s.repeat ? j->s.repeat : 3, machine);
    } else {
        snprintf(title, sizeof title, "%s: convergence of %s", j->s.base.name, qn);
        snprintf(sub, sizeof sub, "error against %s", j->ref_name[0] ? j->ref_name : "each curve's Richardson extrapolation");
    }
    const rd_plot p = {title, sub, j->work ? "solve time" : j->by_dt ? "time step" : "elements",
                       j->work || j->by_dt ? "s" : "", ylab, unit, 1, 1, ser, ns, notes, nn};
    return sweep_write_chart(&j->s, j->work ? "work-precision" : "convergence", &p);
}

static int default_quantity(sweep_args *s)
{
    if (s->has_quantity) return 1;
    const ancf_study_type t = s->base.study.type;
    s->q.kind = t == ANCF_STUDY_PATH ? ANCF_Q_CRITICAL_LOAD : t == ANCF_STUDY_EIGEN ? ANCF_Q_FREQUENCY : ANCF_Q_TIP;
    s->q.mode = 1;
    s->has_quantity = 1;
    return 1;
}

static int run_study(app_ctx *ctx, int argc, char **argv, int work)
{
    conv_job *j = ancf_calloc(1, sizeof *j);
    if (!j) return APP_FAILED;
    j->work = work;
    int rc = sweep_parse(ctx, work ? "study work-precision" : "study convergence", argc, argv, &j->s);
    if (rc == APP_OK) {
        default_quantity(&j->s);
        setup_resolutions(j);
        setup_curves(j);
        j->n_targets = j->s.n_targets;
        memcpy(j->targets, j->s.targets, sizeof j->targets);
        if (work && !j->n_targets) {
            j->n_targets = 3;
            j->targets[0] = 1e-4;
            j->targets[1] = 1e-8;
            j->targets[2] = 1e-12;
        }
        rc = run_all(j);
    }
    if (rc == APP_OK) {
        evaluate(j);
        if (j->s.json) print_json(j);
        else print_text(j);
        rc = sweep_write_csv(&j->s, write_rows, j);
        if (rc == APP_OK) rc = chart(j);
    }
    ancf_free(j);
    return rc;
}

int study_convergence(app_ctx *ctx, int argc, char **argv) { return run_study(ctx, argc, argv, 0); }
int study_work_precision(app_ctx *ctx, int argc, char **argv) { return run_study(ctx, argc, argv, 1); }
