/* Quantities of interest: parsing, measurement with timing, built-in references. */
#include "quantity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/timer.h"
#include "fem/sampling.h"
#include "reference/circle_bending.h"
#include "reference/elastica.h"
#include "reference/euler_bernoulli.h"
#include "reference/ring.h"
#include "scene_solve.h"
#include "solve/modal.h"
#include "solve/path.h"
#include "study.h"

static const double k_pi = 3.14159265358979323846;

const char *app_quantity_unit(const app_quantity *q, const ancf_scene_def *def)
{
    if (q->kind == ANCF_Q_FREQUENCY) return "Hz";
    if (q->kind == ANCF_Q_CRITICAL_LOAD)
        return def->n_loads > 0 && def->loads[0].type == ANCF_LOAD_TORQUE ? "N m" : "N";
    return "m";
}

int app_quantity_dim(const app_quantity *q) { return q->kind == ANCF_Q_TIP ? 2 : 1; }

int app_quantity_fits(const app_quantity *q, const ancf_scene_def *def, char *why, size_t n)
{
    const char *need;
    char nb[32];
    if (ancf_quantity_fits(q, (int)def->study.type, def->study.eigen.vibration, &need)) return 1;
    snprintf(why, n, "quantity '%s' needs %s", ancf_quantity_name(q, nb, sizeof nb), need);
    return 0;
}

double app_quantity_distance(const app_quantity *q, const double *a, const double *b)
{
    if (q->kind == ANCF_Q_TIP) return hypot(a[0] - b[0], a[1] - b[1]);
    return fabs(a[0] - b[0]);
}

/* --- references ---------------------------------------------------------------------------------- */

static int only_load_is(const ancf_scene_def *d, ancf_load_type t)
{
    return d->n_loads == 1 && d->loads[0].type == t && d->loads[0].at.kind == ANCF_AT_END;
}

static int clamped_at_start_only(const ancf_scene_def *d)
{
    return d->n_supports == 1 && d->supports[0].type == ANCF_SUPPORT_CLAMPED &&
           d->supports[0].at.kind == ANCF_AT_START;
}

/* Start point, start tangent angle, reference curvature and length of a line or arc. */
static int open_beam_geometry(const ancf_geometry_def *g, double p0[2], double *th0, double *k0, double *L)
{
    if (g->type == ANCF_GEOM_LINE) {
        p0[0] = g->start[0];
        p0[1] = g->start[1];
        *th0 = atan2(g->end[1] - g->start[1], g->end[0] - g->start[0]);
        *k0 = 0;
        *L = hypot(g->end[0] - g->start[0], g->end[1] - g->start[1]);
        return 1;
    }
    if (g->type != ANCF_GEOM_ARC) return 0;
    const double a = g->start_angle_deg * k_pi / 180, sw = g->sweep_deg * k_pi / 180;
    p0[0] = g->center[0] + g->radius * cos(a);
    p0[1] = g->center[1] + g->radius * sin(a);
    *th0 = a + (sw > 0 ? k_pi / 2 : -k_pi / 2);
    *k0 = (sw > 0 ? 1 : -1) / g->radius;
    *L = g->radius * fabs(sw);
    return 1;
}

/* Frequency of the k-th elastic mode of a straight, unloaded, clamped-free or free-free
   Euler-Bernoulli beam, when it is a bending mode below the first axial one; else 0. */
static double beam_frequency(const ancf_scene_def *d, int k)
{
    if (d->geometry.type != ANCF_GEOM_LINE || d->n_loads != 0 || d->section.rhoA <= 0) return 0;
    const double L = hypot(d->geometry.end[0] - d->geometry.start[0], d->geometry.end[1] - d->geometry.start[1]);
    const double EI = d->section.EI, EA = d->section.EA, rhoA = d->section.rhoA;
    double root, axial;
    if (d->n_supports == 0) {
        root = ancf_eb_free_free_root(k);
        axial = sqrt(EA / rhoA) / (2 * L); /* free-free rod: j c / (2 L) */
    } else if (clamped_at_start_only(d)) {
        root = ancf_eb_cantilever_root(k);
        axial = sqrt(EA / rhoA) / (4 * L); /* clamped-free rod: (2 j - 1) c / (4 L) */
    } else {
        return 0;
    }
    const double f = root * root * sqrt(EI / (rhoA * L * L * L * L)) / (2 * k_pi);
    return f < 0.9 * axial ? f : 0;
}

int app_quantity_reference(const app_quantity *q, const ancf_scene_def *def, double value[2], char *name,
                           size_t n)
{
    if (q->kind == ANCF_Q_FREQUENCY) {
        if (def->study.eigen.about_static) return 0;
        if (def->geometry.type == ANCF_GEOM_CIRCLE) {
            if (def->n_supports != 0 || def->n_loads != 0) return 0;
            value[0] = ancf_ring_frequency_hz(q->mode + 1, def->section.EI, def->section.rhoA, def->geometry.radius);
            snprintf(name, n, "inextensible ring (Hoppe)");
            return value[0] > 0;
        }
        value[0] = beam_frequency(def, q->mode);
        snprintf(name, n, "Euler-Bernoulli beam");
        return value[0] > 0;
    }
    if (q->kind == ANCF_Q_CRITICAL_LOAD || def->study.type != ANCF_STUDY_STATIC) return 0;
    double tip[2];
    ancf_elastica_problem p;
    double start[2], t[2];
    const char *why;
    if (app_elastica_problem(def, &p, start, t, &why)) {
        ancf_elastica_solution sol;
        if (ancf_elastica_solve(&p, NULL, &sol) != ANCF_OK) return 0;
        const double *r = sol.tip_position;
        tip[0] = start[0] + r[0] * t[0] - r[1] * t[1];
        tip[1] = start[1] + r[0] * t[1] + r[1] * t[0];
        snprintf(name, n, "extensible elastica");
    } else if (clamped_at_start_only(def) && only_load_is(def, ANCF_LOAD_TORQUE)) {
        double p0[2], th0, k0, L;
        if (!open_beam_geometry(&def->geometry, p0, &th0, &k0, &L)) return 0;
        ancf_circle_bending_tip(L, th0, k0, def->section.EI, def->loads[0].value[0], p0, tip);
        snprintf(name, n, "exact circular arc");
    } else {
        return 0;
    }
    if (q->kind == ANCF_Q_TIP) {
        value[0] = tip[0];
        value[1] = tip[1];
    } else {
        value[0] = tip[q->kind == ANCF_Q_TIP_Y];
    }
    return 1;
}

/* --- measurement --------------------------------------------------------------------------------- */

/* Reads q's value off the end point of state qfull. */
static void tip_value(const app_quantity *q, const ancf_model *m, const double *qfull, double v[2])
{
    const ancf_at_def end = {ANCF_AT_END, 0, 0};
    ancf_sample s;
    ancf_sample_at(m, qfull, &end, &s);
    if (q->kind == ANCF_Q_TIP) {
        v[0] = s.x;
        v[1] = s.y;
    } else {
        v[0] = q->kind == ANCF_Q_TIP_X ? s.x : s.y;
    }
}

/* The dynamic run's state at its last output (the final state). */
typedef struct {
    const app_quantity *q;
    const ancf_model *m;
    double v[2];
    long steps;
} dyn_capture;

static void dyn_output(void *user, const ancf_dyn_state *s)
{
    dyn_capture *c = user;
    c->steps = s->step;
    tip_value(c->q, c->m, s->q, c->v);
}

static int measure_path(app_ctx *c, const ancf_scene_def *def, app_measurement *out)
{
    app_solved s;
    int rc = app_solved_init(c, "measure", def, &s);
    if (rc != APP_OK) {
        app_solved_free(&s);
        return rc;
    }
    const double ref = ancf_path_reference_load(def);
    ancf_path_options o;
    ancf_path_options_from_def(&def->study, ref, &o);
    o.detect = 1;
    if (o.stop_after_critical <= 0) o.stop_after_critical = 1;
    ancf_path ps;
    char err[200];
    ancf_status st = ancf_path_init(&ps, &s.nw, &o, err, sizeof err);
    if (st != ANCF_OK) {
        snprintf(out->why, sizeof out->why, "path: %s", st == ANCF_ERR_INVALID ? err : ancf_status_str(st));
        app_solved_free(&s);
        return st == ANCF_ERR_INVALID ? APP_BAD_INPUT : APP_FAILED;
    }
    ancf_path_result r;
    st = ancf_path_run(&ps, s.u, &r);
    if (r.n_critical > 0) {
        out->value[0] = fabs(r.critical[0].lambda) * ref;
        out->iterations = r.iterations;
        rc = APP_OK;
    } else {
        snprintf(out->why, sizeof out->why, "no critical point on the traced path (stop: %s)", r.stop_reason);
        rc = APP_FAILED;
    }
    ancf_path_free(&ps);
    app_solved_free(&s);
    return rc;
}

static int measure_eigen(app_ctx *c, const ancf_scene_def *def, const app_quantity *q, app_measurement *out)
{
    app_solved s;
    int rc = def->study.eigen.about_static ? app_solve_static(c, "measure", def, &s)
                                           : app_solved_init(c, "measure", def, &s);
    if (rc != APP_OK) {
        app_solved_free(&s);
        return rc;
    }
    ancf_modal_options mo;
    study_modal_options(&def->study.eigen, &mo);
    mo.modes = q->mode;
    ancf_modal_result mr;
    memset(&mr, 0, sizeof mr);
    const int about = def->study.eigen.about_static;
    const ancf_status st = ancf_modal_solve(s.model, about ? s.q : NULL, about ? 1.0 : 0.0, &mo, &mr);
    if (st != ANCF_OK) {
        snprintf(out->why, sizeof out->why, "eigen: %s", ancf_status_str(st));
        rc = APP_FAILED;
    } else if (mr.n_modes < q->mode) {
        snprintf(out->why, sizeof out->why, "the model has only %d elastic modes", mr.n_modes);
        rc = APP_FAILED;
    } else {
        out->value[0] = mr.modes[q->mode - 1].frequency_hz;
    }
    ancf_modal_result_free(&mr);
    app_solved_free(&s);
    return rc;
}

/* One build + solve + measurement into out (value, iterations, why). */
static int measure_once(app_ctx *c, const ancf_scene_def *def, const app_quantity *q, app_measurement *out)
{
    switch (def->study.type) {
    case ANCF_STUDY_PATH: return measure_path(c, def, out);
    case ANCF_STUDY_EIGEN: return measure_eigen(c, def, q, out);
    case ANCF_STUDY_DYNAMIC: {
        ancf_model *m;
        char err[256];
        if (ancf_model_build(def, &m, err, sizeof err) != ANCF_OK) {
            snprintf(out->why, sizeof out->why, "%s", err);
            return APP_BAD_INPUT;
        }
        dyn_capture cap = {q, m, {0, 0}, 0};
        const int rc = app_run_dynamic(c, "measure", m, 0, dyn_output, &cap);
        out->value[0] = cap.v[0];
        out->value[1] = cap.v[1];
        out->iterations = (int)cap.steps;
        ancf_model_free(m);
        return rc;
    }
    default: {
        app_solved s;
        const int rc = app_solve_static(c, "measure", def, &s);
        if (rc == APP_OK) {
            tip_value(q, s.model, s.q, out->value);
            out->iterations = s.res.iterations;
        }
        app_solved_free(&s);
        return rc;
    }
    }
}

/* The last non-empty line of text (the solver's final message), without "measure: ". */
static void last_line(const char *text, char *dst, size_t n)
{
    const char *end = text + strlen(text);
    while (end > text && end[-1] == '\n') end--;
    const char *start = end;
    while (start > text && start[-1] != '\n') start--;
    if (strncmp(start, "measure: ", 9) == 0) start += 9;
    snprintf(dst, n, "%.*s", (int)(end - start), start);
}

int app_measure(const ancf_scene_def *def, const app_quantity *q, int min_repeats, double min_time_s,
                app_measurement *out)
{
    memset(out, 0, sizeof *out);
    if (!app_quantity_fits(q, def, out->why, sizeof out->why)) return APP_BAD_INPUT;
    char *text = NULL;
    size_t len = 0;
    FILE *log = open_memstream(&text, &len);
    if (!log) {
        snprintf(out->why, sizeof out->why, "out of memory");
        return APP_FAILED;
    }
    app_ctx c = {log, log, NULL};
    double best = INFINITY, total = 0;
    int rc = APP_OK;
    while (out->repeats < 50 && (out->repeats < min_repeats || total < min_time_s)) {
        const double t0 = ancf_now();
        rc = measure_once(&c, def, q, out);
        const double dt = ancf_now() - t0;
        if (rc != APP_OK) break;
        out->repeats++;
        total += dt;
        best = fmin(best, dt);
    }
    fclose(log);
    if (rc == APP_OK) {
        out->ok = 1;
        out->time_s = best;
    } else if (out->why[0] == '\0') {
        last_line(text ? text : "", out->why, sizeof out->why);
    }
    free(text);
    return rc;
}
