/* Sizing a scene to its accuracy key: doubling runs, Richardson estimate, predicted and confirmed choice. */
#include "accuracy.h"

#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "conv_fit.h"
#include "core/timer.h"
#include "progress.h"
#include "quantity.h"

/* Doubling stops once the finest run's estimate is below tolerance / SAFETY: the
   extrapolated value is then off by a small fraction of the tolerance even when the
   observed order still drifts (pre-asymptotic), so the estimates of the meshes near the
   choice can be trusted to a few per cent of the tolerance. */
#define SAFETY 10.0
/* Differences below this, relative to the size of the values, count as round-off. */
#define NOISE_REL 1e-13
/* Give up before the limit when two consecutive triples agree on the order (within 25 %)
   and predict more than EARLY_FACTOR times the allowed resolution. */
#define EARLY_FACTOR 4.0
#define MAX_STEPS 1000000000.0

typedef struct {
    const ancf_scene_def *base;
    const app_quantity *q;
    app_accuracy_report *r;
    int nmin, nmax; /* resolution bounds (elements, or time steps) */
    double t_end;
} sizer;

static double dist(const sizer *S, const double *a, const double *b) { return app_quantity_distance(S->q, a, b); }

/* "17 elements" or "dt 0.0025 s (80 steps)". */
static const char *describe(const app_accuracy_report *r, double t_end, int n, char *buf, size_t len)
{
    if (r->size_dt) snprintf(buf, len, "dt %.6g s (%d steps)", t_end / n, n);
    else snprintf(buf, len, "%d element%s", n, n == 1 ? "" : "s");
    return buf;
}

static int fail(app_accuracy_report *r, int rc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->why, sizeof r->why, fmt, ap);
    va_end(ap);
    r->reached = 0;
    return rc;
}

/* Index in r->runs of the run at resolution n, made now unless it was made before; -1 when a
   run cannot be made (*rc and r->why set). */
static int run_at(sizer *S, int n, int *rc)
{
    app_accuracy_report *r = S->r;
    for (int i = 0; i < r->n_runs; i++)
        if (r->runs[i].n == n) return i;
    if (r->n_runs >= APP_ACCURACY_MAX_RUNS) {
        *rc = fail(r, APP_FAILED, "more than %d sizing runs were needed", APP_ACCURACY_MAX_RUNS);
        return -1;
    }
    ancf_scene_def d = *S->base;
    if (r->size_dt) d.study.dynamic.dt = S->t_end / n;
    else d.elements = n;
    if (d.study.type == ANCF_STUDY_DYNAMIC) { /* only the final state is measured */
        ancf_dynamic_def *dd = &d.study.dynamic;
        dd->output_every = fmax(dd->t_end, dd->dt);
        dd->csv[0] = '\0';
        dd->n_points = 0;
    }
    app_measurement m;
    const double t0 = ancf_now();
    const int mrc = app_measure(&d, S->q, 1, 0.0, &m);
    app_accuracy_run *run = &r->runs[r->n_runs++];
    memset(run, 0, sizeof *run);
    run->n = n;
    run->ok = m.ok;
    run->value[0] = m.value[0];
    run->value[1] = m.value[1];
    run->estimate = NAN;
    run->time_s = ancf_now() - t0;
    snprintf(run->why, sizeof run->why, "%s", m.ok ? "" : m.why);
    r->time_s += run->time_s;
    if (app_interrupted()) { /* Ctrl-C (where a handler is installed: the REPL) stops the sizing */
        *rc = fail(r, APP_FAILED, "interrupted after %d sizing run%s", r->n_runs, r->n_runs == 1 ? "" : "s");
        return -1;
    }
    if (mrc == APP_BAD_INPUT) {
        char nb[64];
        *rc = fail(r, APP_BAD_INPUT, "the run at %s cannot be made: %s", describe(r, S->t_end, n, nb, sizeof nb),
                   m.why);
        return -1;
    }
    return r->n_runs - 1;
}

/* The last (up to 4) successive differences of the series, for a message:
   "..., |v(16) - v(32)| = 1.16e-06, |v(32) - v(64)| = 3.69e-08". */
static void differences(const sizer *S, const int *series, int k, char *buf, size_t len)
{
    size_t used = 0;
    const int first = k > 5 ? k - 5 : 0;
    buf[0] = '\0';
    for (int i = first; i + 1 < k && used < len; i++) {
        const app_accuracy_run *a = &S->r->runs[series[i]], *b = &S->r->runs[series[i + 1]];
        const int w = snprintf(buf + used, len - used, "%s|v(%d) - v(%d)| = %.3g",
                               i > first ? ", " : first > 0 ? "..., " : "", a->n, b->n, dist(S, a->value, b->value));
        if (w < 0) break;
        used += (size_t)w;
    }
}

/* The smallest estimate of the runs ("1.2e-06 m at 16 elements"), or "none". */
static const char *best_estimate(const sizer *S, const char *unit, char *buf, size_t len)
{
    const app_accuracy_report *r = S->r;
    int best = -1;
    for (int i = 0; i < r->n_runs; i++)
        if (r->runs[i].ok && isfinite(r->runs[i].estimate) && (best < 0 || r->runs[i].estimate < r->runs[best].estimate))
            best = i;
    if (best < 0) return snprintf(buf, len, "none"), buf;
    char nb[64];
    snprintf(buf, len, "%.3g %s at %s", r->runs[best].estimate, unit, describe(r, S->t_end, r->runs[best].n, nb, sizeof nb));
    return buf;
}

/* Estimates of every successful run against the extrapolated value. */
static void estimate_all(const sizer *S)
{
    app_accuracy_report *r = S->r;
    for (int i = 0; i < r->n_runs; i++)
        r->runs[i].estimate = r->runs[i].ok ? dist(S, r->runs[i].value, r->v_inf) : NAN;
}

int app_accuracy_size(ancf_scene_def *def, app_accuracy_report *r)
{
    const double wall0 = ancf_now();
    const ancf_accuracy_def *acc = &def->accuracy;
    const app_quantity *q = &acc->quantity;
    const double tol = acc->tolerance;
    const char *unit = app_quantity_unit(q, def);
    sizer S = {def, q, r, 1, 1, 0};
    char nb[64], nb2[64], diffs[320], qn[32], best[128];
    int start, rc = APP_OK;
    ancf_quantity_name(q, qn, sizeof qn);

    memset(r, 0, sizeof *r);
    app_interrupt_clear();
    r->size_dt = acc->size_dt;
    r->dim = app_quantity_dim(q);
    r->order = r->estimate = r->actual_error = r->dt = NAN;
    if (r->size_dt) {
        S.t_end = def->study.dynamic.t_end;
        start = (int)fmax(1, ceil(S.t_end / acc->start_dt - 1e-9));
        S.nmax = (int)fmin(MAX_STEPS, floor(S.t_end / acc->min_dt + 1e-9));
    } else {
        start = acc->start_elements;
        S.nmin = def->geometry.type == ANCF_GEOM_CIRCLE ? 3 : 1;
        S.nmax = acc->max_elements;
    }
    {
        ancf_scene_def d = *def; /* the reference does not depend on the discretisation */
        if (d.elements == 0) d.elements = start;
        r->has_reference = app_quantity_reference(q, &d, r->reference_value, r->reference, sizeof r->reference);
    }

    /* 1. doubling until the finest run's estimate is well below the tolerance */
    int series[APP_ACCURACY_MAX_RUNS], k = 0, n = start;
    double ns[APP_ACCURACY_MAX_RUNS], vs[APP_ACCURACY_MAX_RUNS][2], scale = 0, prev_order = NAN, est_f = NAN;
    int top_ok = 0; /* the last extrapolation used the finest run */
    for (;;) {
        const int i = run_at(&S, n, &rc);
        if (i < 0) goto done;
        const app_accuracy_run *run = &r->runs[i];
        top_ok = 0;
        if (run->ok) {
            series[k] = i;
            ns[k] = n;
            vs[k][0] = run->value[0];
            vs[k][1] = r->dim == 2 ? run->value[1] : 0;
            scale = fmax(scale, fmax(fabs(vs[k][0]), fabs(vs[k][1])));
            k++;
        }
        if (run->ok && k >= 3) {
            double v_inf[2] = {0, 0}, p = NAN;
            const int top = conv_richardson(ns, (const double (*)[2])vs, r->dim, k,
                                            NOISE_REL * (scale > 0 ? scale : 1), v_inf, &p);
            if (top == k - 1) {
                top_ok = 1;
                r->have_extrapolation = 1;
                r->v_inf[0] = v_inf[0];
                r->v_inf[1] = v_inf[1];
                r->order = p;
                est_f = dist(&S, run->value, v_inf);
                if (est_f < tol / SAFETY) break;
                const double pred = n * pow(est_f / tol, 1 / p);
                if (isfinite(prev_order) && fabs(p - prev_order) <= 0.25 * p && pred > EARLY_FACTOR * S.nmax) {
                    estimate_all(&S);
                    rc = fail(r, APP_FAILED,
                              "tolerance %.3g %s on %s out of reach: about %.3g %s would be needed (predicted "
                              "from the observed order %.3g at %s), more than the limit of %s; the best "
                              "estimate reached is %s",
                              tol, unit, qn, pred, r->size_dt ? "steps" : "elements", p,
                              describe(r, S.t_end, n, nb, sizeof nb), describe(r, S.t_end, S.nmax, nb2, sizeof nb2),
                              best_estimate(&S, unit, best, sizeof best));
                    goto done;
                }
                prev_order = p;
            } else {
                prev_order = NAN;
            }
        }
        const int next = n > S.nmax / 2 ? S.nmax : 2 * n;
        if (next > n) {
            n = next;
            continue;
        }
        /* at the limit */
        if (top_ok && est_f < tol) break; /* reached, with less than the usual margin */
        estimate_all(&S);
        differences(&S, series, k, diffs, sizeof diffs);
        best_estimate(&S, unit, best, sizeof best);
        if (k < 3) {
            rc = fail(r, APP_FAILED, "fewer than three runs succeeded up to the limit of %s (the last: %s)",
                      describe(r, S.t_end, S.nmax, nb, sizeof nb), run->why[0] ? run->why : "no message");
        } else if (top_ok) {
            const double pred = n * pow(est_f / tol, 1 / r->order);
            rc = fail(r, APP_FAILED,
                      "tolerance %.3g %s on %s not reached with at most %s (accuracy.%s): the best estimate is %s "
                      "(observed order %.3g); about %.3g %s would be needed",
                      tol, unit, qn, describe(r, S.t_end, S.nmax, nb, sizeof nb),
                      r->size_dt ? "min_dt" : "max_elements", best, r->order, pred,
                      r->size_dt ? "steps" : "elements");
        } else if (r->have_extrapolation) {
            rc = fail(r, APP_FAILED,
                      "tolerance %.3g %s on %s not reached: the runs stop converging before the limit of %s (%s): "
                      "round-off or a model error limits the accuracy; the best estimate is %s",
                      tol, unit, qn, describe(r, S.t_end, S.nmax, nb, sizeof nb), diffs, best);
        } else {
            rc = fail(r, APP_FAILED,
                      "the runs do not converge up to the limit of %s: the differences do not shrink by 1.5x "
                      "per refinement (%s), so no error can be estimated",
                      describe(r, S.t_end, S.nmax, nb, sizeof nb), diffs);
        }
        goto done;
    }
    estimate_all(&S);

    /* 2. predicted smallest resolution with C n^-p below the tolerance, C from the finest run */
    const app_accuracy_run *fin = &r->runs[series[k - 1]];
    int hi = fin->n, lo = S.nmin - 1;
    /* hi: the smallest run from which on every run is below the tolerance; lo: the run below it */
    {
        int order_n[APP_ACCURACY_MAX_RUNS], m = 0;
        for (int j = 0; j < r->n_runs; j++) order_n[m++] = j;
        for (int a = 1; a < m; a++) /* sort by n, descending */
            for (int b = a; b > 0 && r->runs[order_n[b]].n > r->runs[order_n[b - 1]].n; b--) {
                const int t = order_n[b];
                order_n[b] = order_n[b - 1];
                order_n[b - 1] = t;
            }
        int j = 0;
        while (j < m && r->runs[order_n[j]].n > fin->n) j++;
        for (; j < m; j++) {
            const app_accuracy_run *x = &r->runs[order_n[j]];
            if (x->ok && x->estimate < tol) {
                hi = x->n;
            } else {
                lo = x->n;
                break;
            }
        }
    }
    const double pred = fin->n * pow(fin->estimate / tol, 1 / r->order);
    int probe = (int)ceil(fmin(pred, (double)hi) - 1e-9);

    /* 3. confirmation: n below the tolerance, n - 1 above it. Steps by one from the
       prediction (the stride doubling after two steps the same way), bisecting once the
       bracket [lo, hi] is found. */
    int stride = 1, last_dir = 0, same = 0, bracketed = 0;
    while (hi - lo > 1) {
        if (probe <= lo) probe = lo + 1;
        if (probe >= hi) probe = hi - 1;
        const int i = run_at(&S, probe, &rc);
        if (i < 0) goto done;
        app_accuracy_run *x = &r->runs[i];
        x->estimate = x->ok ? dist(&S, x->value, r->v_inf) : NAN;
        const int dir = x->ok && x->estimate < tol ? -1 : 1;
        if (dir < 0) hi = probe;
        else lo = probe;
        if (last_dir != 0 && dir != last_dir) bracketed = 1;
        if (dir == last_dir && ++same >= 2) stride *= 2;
        last_dir = dir;
        probe = bracketed ? lo + (hi - lo) / 2 : probe + dir * stride;
    }
    for (int i = 0; i < r->n_runs; i++) {
        if (r->runs[i].n != hi) continue;
        r->reached = 1;
        r->chosen = hi;
        r->estimate = r->runs[i].estimate;
        if (r->has_reference) r->actual_error = dist(&S, r->runs[i].value, r->reference_value);
    }
    if (fin->estimate >= tol / SAFETY)
        snprintf(r->note, sizeof r->note,
                 "the finest run allowed (%s) is only %.2gx below the tolerance: the estimate has less margin",
                 describe(r, S.t_end, fin->n, nb, sizeof nb), tol / fin->estimate);
    if (r->size_dt) {
        ancf_dynamic_def *dd = &def->study.dynamic;
        r->dt = dd->dt = S.t_end / hi;
        if (dd->output_every < dd->dt) dd->output_every = dd->dt;
    } else {
        def->elements = hi;
    }
done:
    r->wall_s = ancf_now() - wall0;
    return rc;
}

/* --- report -------------------------------------------------------------------------------------- */

static void print_value(FILE *out, const app_accuracy_report *r, const double *v)
{
    if (r->dim == 2) fprintf(out, "[%.12g, %.12g]", v[0], v[1]);
    else fprintf(out, "%.12g", v[0]);
}

void app_accuracy_print(FILE *out, const ancf_scene_def *def, const app_accuracy_report *r)
{
    const ancf_accuracy_def *acc = &def->accuracy;
    const char *unit = app_quantity_unit(&acc->quantity, def);
    const double t_end = def->study.dynamic.t_end;
    char qn[32], nb[64];
    ancf_quantity_name(&acc->quantity, qn, sizeof qn);
    if (r->reached)
        fprintf(out, "accuracy: %s within %.3g %s: %s, estimated error %.3g %s, observed order %.3g\n", qn,
                acc->tolerance, unit, describe(r, t_end, r->chosen, nb, sizeof nb), r->estimate, unit, r->order);
    else
        fprintf(out, "accuracy: %s within %.3g %s: NOT reached\n", qn, acc->tolerance, unit);
    fprintf(out, "accuracy: %d sizing run%s, %.3f s of solving (%.3f s in all)\n", r->n_runs, r->n_runs == 1 ? "" : "s",
            r->time_s, r->wall_s);
    fprintf(out, "  %10s  %-36s %12s %10s\n", r->size_dt ? "steps" : "elements", "value", "estimate", "time [s]");
    for (int i = 0; i < r->n_runs; i++) {
        const app_accuracy_run *x = &r->runs[i];
        char val[96];
        if (!x->ok) snprintf(val, sizeof val, "failed");
        else if (r->dim == 2) snprintf(val, sizeof val, "[%.12g, %.12g]", x->value[0], x->value[1]);
        else snprintf(val, sizeof val, "%.12g", x->value[0]);
        fprintf(out, "  %10d  %-36s %12.3e %10.4f%s\n", x->n, val, x->estimate, x->time_s,
                r->reached && x->n == r->chosen ? "  <- chosen" : "");
    }
    if (r->have_extrapolation) {
        fprintf(out, "accuracy: extrapolated value ");
        print_value(out, r, r->v_inf);
        fprintf(out, " %s\n", unit);
    }
    if (r->reached && r->has_reference)
        fprintf(out, "accuracy: actual error against the %s: %.3g %s (a check; the choice uses only the estimate)\n",
                r->reference, r->actual_error, unit);
    if (r->note[0]) fprintf(out, "accuracy: note: %s\n", r->note);
}

void app_accuracy_json(json_writer *w, const ancf_scene_def *def, const app_accuracy_report *r)
{
    const ancf_accuracy_def *acc = &def->accuracy;
    char qn[32];
    jw_object(w, "accuracy");
    jw_string(w, "quantity", ancf_quantity_name(&acc->quantity, qn, sizeof qn));
    jw_string(w, "unit", app_quantity_unit(&acc->quantity, def));
    jw_number(w, "tolerance", acc->tolerance);
    jw_string(w, "sized", r->size_dt ? "dt" : "elements");
    jw_bool(w, "reached", r->reached);
    if (r->reached) {
        if (r->size_dt) {
            jw_number(w, "dt", r->dt);
            jw_int(w, "steps", r->chosen);
        } else {
            jw_int(w, "elements", r->chosen);
        }
        jw_number(w, "estimated_error", r->estimate);
    } else {
        jw_string(w, "why", r->why);
    }
    jw_number(w, "order", r->order);
    if (r->have_extrapolation) {
        if (r->dim == 2) jw_vec2(w, "extrapolated", r->v_inf[0], r->v_inf[1]);
        else jw_number(w, "extrapolated", r->v_inf[0]);
    }
    jw_int(w, "n_runs", r->n_runs);
    jw_number(w, "time_s", r->time_s);
    jw_number(w, "wall_s", r->wall_s);
    jw_array(w, "runs");
    for (int i = 0; i < r->n_runs; i++) {
        const app_accuracy_run *x = &r->runs[i];
        jw_object(w, NULL);
        jw_int(w, r->size_dt ? "steps" : "elements", x->n);
        if (r->size_dt) jw_number(w, "dt", def->study.dynamic.t_end / x->n);
        jw_bool(w, "ok", x->ok);
        if (x->ok) {
            if (r->dim == 2) jw_vec2(w, "value", x->value[0], x->value[1]);
            else jw_number(w, "value", x->value[0]);
        } else {
            jw_string(w, "why", x->why);
        }
        jw_number(w, "estimate", x->estimate);
        jw_number(w, "time_s", x->time_s);
        jw_end(w, '}');
    }
    jw_end(w, ']');
    if (r->has_reference) {
        jw_string(w, "reference", r->reference);
        if (r->dim == 2) jw_vec2(w, "reference_value", r->reference_value[0], r->reference_value[1]);
        else jw_number(w, "reference_value", r->reference_value[0]);
        if (r->reached) jw_number(w, "actual_error", r->actual_error);
    }
    if (r->note[0]) jw_string(w, "note", r->note);
    jw_end(w, '}');
}
