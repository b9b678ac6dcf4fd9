/* The statics map of `ancf study stability`: per formulation and mesh, the largest single load
   increment Delta in (0, 1] from the unloaded reference with which one Newton solve (the
   scene's tolerance and max_iterations, no step cutting) converges. */
#include <math.h>
#include <string.h>

#include <stdlib.h>

#include "core/alloc.h"
#include "describe.h"
#include "json_writer.h"
#include "progress.h"
#include "scene_solve.h"
#include "study_stability.h"

/* Grid Delta = 1, 0.99, ..., 0.01, scanned before the bisection: convergence within
   max_iterations need not be monotone in Delta (Berzeri-Shabana on the half circle, 40
   elements, tolerance 1e-6: converges at 0.75, fails at 0.70, 0.71, 0.73, 0.74 and 0.76),
   and a grid of 0.1 would stop at the first converging 0.6. */
#define GRID 100

/* One formulation (variant) at one mesh. */
typedef struct {
    int elements;
    int ok;                /* a converging increment was found */
    double delta;          /* largest converging increment found (lower end of the bracket) */
    double delta_fail;     /* smallest failing increment above it (upper end; NaN when delta = 1) */
    int iterations;        /* Newton iterations of the solve at delta */
    ancf_status fail_status; /* of the solve at delta_fail */
    int solves;            /* Newton solves made */
    int grid_fail_below;   /* grid points below delta that failed (non-monotone convergence) */
    double grid_fail_max;  /* the largest of them */
} st_row;

typedef struct {
    sweep_args *s;
    sweep_variant v[SWEEP_MAX_VARIANTS];
    int nv, n_el;
    int elements[SWEEP_MAX_RES];
    double tol;            /* Newton tolerance and iteration limit of the base scene */
    int max_it;
    char form_buf[40];
    const char *form;      /* the scene's formulation name, for variants that keep it */
    st_row r[SWEEP_MAX_VARIANTS][SWEEP_MAX_RES];
} st_job;

/* One Newton solve from the reference to load factor delta; its iterations in *its. */
static ancf_status try_increment(app_solved *m, double tol, int max_it, double delta, int *its, int *solves)
{
    memset(m->u, 0, (size_t)m->model->neq * sizeof *m->u);
    ancf_newton_report rep;
    const ancf_status st = ancf_newton_solve(&m->nw, m->u, delta, tol, max_it, &rep);
    *its = rep.iterations;
    (*solves)++;
    return st;
}

/* The search of one row on model m: the grid from above, then bisection between its first
   success and the failure above it (or a halving search below 0.1). */
static void search(app_solved *m, double tol, int max_it, st_row *r)
{
    ancf_status st[GRID + 1];
    int its[GRID + 1], first = 0; /* first success from above: grid index, 0 = none */
    for (int g = GRID; g >= 1; g--) {
        st[g] = try_increment(m, tol, max_it, (double)g / GRID, &its[g], &r->solves);
        if (st[g] == ANCF_OK && !first) first = g;
        if (first == GRID) break; /* the whole load in one increment: nothing below to learn */
    }
    r->grid_fail_below = 0;
    r->grid_fail_max = NAN;
    if (first == GRID) {
        r->ok = 1;
        r->delta = 1;
        r->delta_fail = NAN;
        r->iterations = its[GRID];
        r->fail_status = ANCF_OK;
        return;
    }
    for (int g = first - 1; g >= 1; g--)
        if (st[g] != ANCF_OK) {
            if (!r->grid_fail_below) r->grid_fail_max = (double)g / GRID;
            r->grid_fail_below++;
        }
    double lo, hi;
    int it_lo = 0;
    ancf_status st_hi;
    if (first) {
        lo = (double)first / GRID;
        hi = (double)(first + 1) / GRID;
        it_lo = its[first];
        st_hi = st[first + 1];
    } else {
        hi = 1.0 / GRID;
        st_hi = st[1];
        lo = 0;
        for (double d = hi / 2; d >= STAB_DELTA_MIN; d /= 2) {
            int it;
            const ancf_status s = try_increment(m, tol, max_it, d, &it, &r->solves);
            if (s == ANCF_OK) {
                lo = d;
                it_lo = it;
                break;
            }
            hi = d;
            st_hi = s;
        }
        if (lo == 0) {
            r->ok = 0;
            r->delta = 0;
            r->delta_fail = hi;
            r->fail_status = st_hi;
            return;
        }
    }
    while (hi - lo > STAB_DELTA_RTOL * lo) {
        const double mid = 0.5 * (lo + hi);
        int it;
        const ancf_status s = try_increment(m, tol, max_it, mid, &it, &r->solves);
        if (s == ANCF_OK) {
            lo = mid;
            it_lo = it;
        } else {
            hi = mid;
            st_hi = s;
        }
    }
    r->ok = 1;
    r->delta = lo;
    r->delta_fail = hi;
    r->iterations = it_lo;
    r->fail_status = st_hi;
}

static int run_all(st_job *j)
{
    sweep_args *s = j->s;
    app_progress bar;
    app_progress_begin(&bar, s->ctx->err, "meshes");
    const int total = j->nv * j->n_el;
    int rc = APP_OK;
    for (int k = 0; k < j->nv && rc == APP_OK; k++)
        for (int i = 0; i < j->n_el && rc == APP_OK; i++) {
            st_row *r = &j->r[k][i];
            r->elements = j->elements[i];
            ancf_scene_def def;
            rc = sweep_load(s, &j->v[k], r->elements, 0, &def);
            if (rc != APP_OK) break;
            app_solved m;
            rc = app_solved_init(s->ctx, s->cmd, &def, &m);
            if (rc == APP_OK) search(&m, def.study.tolerance > 0 ? def.study.tolerance : 1e-10,
                                     def.study.max_iterations > 0 ? def.study.max_iterations : 25, r);
            app_solved_free(&m);
            if (rc == APP_OK && app_interrupted()) {
                fprintf(s->ctx->err, "%s: interrupted\n", s->cmd);
                rc = APP_FAILED;
            }
            char detail[64];
            snprintf(detail, sizeof detail, "%d elements", r->elements);
            app_progress_update(&bar, (double)(k * j->n_el + i + 1) / total, k * j->n_el + i + 1, detail);
        }
    app_progress_end(&bar);
    return rc;
}

/* --- output ------------------------------------------------------------------------------------- */

static const char *fail_text(const st_row *r) { return r->fail_status == ANCF_OK ? "" : ancf_status_str(r->fail_status); }

static void print_text(const st_job *j)
{
    FILE *o = j->s->ctx->out;
    fprintf(o, "%s: %s, statics: largest single load increment Delta in (0, 1] from the unloaded reference\n"
               "with which one Newton solve converges (tolerance %g, at most %d iterations, no step cutting);\n"
               "grid Delta = 1, 0.99, ..., 0.01 from above, then bisection to (hi - lo) / lo <= %g\n",
            j->s->cmd, j->s->base.name, j->tol, j->max_it, STAB_DELTA_RTOL);
    for (int k = 0; k < j->nv; k++) {
        fprintf(o, "\n%s\n%9s %12s %12s %6s %7s  %s\n", j->v[k].label, "elements", "Delta", "fails at", "its", "solves",
                "failure above Delta");
        for (int i = 0; i < j->n_el; i++) {
            const st_row *r = &j->r[k][i];
            if (!r->ok) {
                fprintf(o, "%9d %12s %12.6g %6s %7d  no converging increment down to %g: %s\n", r->elements, "-",
                        r->delta_fail, "-", r->solves, STAB_DELTA_MIN, fail_text(r));
                continue;
            }
            if (r->delta == 1) fprintf(o, "%9d %12.6g %12s %6d %7d  (converges in one increment)", r->elements, 1.0, "-",
                                       r->iterations, r->solves);
            else fprintf(o, "%9d %12.6g %12.6g %6d %7d  %s", r->elements, r->delta, r->delta_fail, r->iterations,
                         r->solves, fail_text(r));
            if (r->grid_fail_below)
                fprintf(o, "; non-monotone: %d grid point%s below fail%s (largest %g)", r->grid_fail_below,
                        r->grid_fail_below > 1 ? "s" : "", r->grid_fail_below > 1 ? "" : "s", r->grid_fail_max);
            fputc('\n', o);
        }
    }
}

static void print_json(const st_job *j)
{
    json_writer w;
    jw_init(&w, j->s->ctx->out);
    jw_object(&w, NULL);
    jw_string(&w, "study", "stability");
    jw_string(&w, "kind", "static");
    jw_string(&w, "scene", j->s->base.name);
    jw_number(&w, "tolerance", j->tol);
    jw_int(&w, "max_iterations", j->max_it);
    jw_number(&w, "bracket_rtol", STAB_DELTA_RTOL);
    jw_array(&w, "curves");
    for (int k = 0; k < j->nv; k++) {
        jw_object(&w, NULL);
        jw_string(&w, "label", j->v[k].label);
        if (j->v[k].formulation) jw_string(&w, "formulation", j->v[k].formulation);
        else jw_string(&w, "formulation", j->form);
        if (j->v[k].solver) jw_string(&w, "linear_solver", j->v[k].solver);
        jw_array(&w, "runs");
        for (int i = 0; i < j->n_el; i++) {
            const st_row *r = &j->r[k][i];
            jw_object(&w, NULL);
            jw_int(&w, "elements", r->elements);
            jw_bool(&w, "ok", r->ok);
            jw_number(&w, "delta", r->ok ? r->delta : NAN);
            jw_number(&w, "delta_fails", r->delta_fail);
            if (r->ok) jw_int(&w, "iterations", r->iterations);
            if (r->fail_status != ANCF_OK) jw_string(&w, "failure", fail_text(r));
            jw_int(&w, "solves", r->solves);
            jw_int(&w, "grid_failures_below", r->grid_fail_below);
            jw_end(&w, '}');
        }
        jw_end(&w, ']');
        jw_end(&w, '}');
    }
    jw_end(&w, ']');
    jw_end(&w, '}');
    fputc('\n', j->s->ctx->out);
}

static int write_rows(FILE *f, const void *user)
{
    const st_job *j = user;
    fprintf(f, "curve,formulation,linear_solver,elements,delta,delta_fails,bracket_rtol,iterations,solves,failure,"
               "grid_failures_below\n");
    for (int k = 0; k < j->nv; k++)
        for (int i = 0; i < j->n_el; i++) {
            const st_row *r = &j->r[k][i];
            fprintf(f, "\"%s\",%s,%s,%d,", j->v[k].label,
                    j->v[k].formulation ? j->v[k].formulation : j->form,
                    j->v[k].solver ? j->v[k].solver : "", r->elements);
            if (r->ok) fprintf(f, "%.9g", r->delta);
            fprintf(f, ",");
            if (isfinite(r->delta_fail)) fprintf(f, "%.9g", r->delta_fail);
            fprintf(f, ",%g,", STAB_DELTA_RTOL);
            if (r->ok) fprintf(f, "%d", r->iterations);
            fprintf(f, ",%d,%s,%d\n", r->solves, fail_text(r), r->grid_fail_below);
        }
    return !ferror(f);
}

static int chart(const st_job *j)
{
    if (!j->s->out) return APP_OK;
    static const rd_marker marks[4] = {RD_MARK_CIRCLE, RD_MARK_SQUARE, RD_MARK_TRIANGLE, RD_MARK_DIAMOND};
    static double x[SWEEP_MAX_VARIANTS][SWEEP_MAX_RES], y[SWEEP_MAX_VARIANTS][SWEEP_MAX_RES];
    rd_series ser[SWEEP_MAX_VARIANTS + 1];
    /* an invisible series holds the y axis at [0, 1.05]: Delta is a fraction of the load */
    static double fx[2], fy[2] = {0, 1.05};
    fx[0] = fx[1] = j->elements[0];
    ser[j->nv] = (rd_series){fx, fy, 2, NULL, -1, RD_LINE_NONE, RD_MARK_NONE, 0};
    for (int k = 0; k < j->nv; k++) {
        for (int i = 0; i < j->n_el; i++) {
            x[k][i] = j->r[k][i].elements;
            y[k][i] = j->r[k][i].ok ? j->r[k][i].delta : NAN;
        }
        ser[k] = (rd_series){x[k], y[k], j->n_el, j->v[k].label, k, RD_LINE_SOLID, marks[k % 4], 0};
    }
    char title[200], sub[300], n0[120];
    snprintf(title, sizeof title, "%s: largest single load increment Newton converges with", j->s->base.name);
    snprintf(sub, sizeof sub, "one Newton solve from the unloaded reference to load factor Delta; tolerance %g, %d iterations;"
                              " bisection bracket %g",
             j->tol, j->max_it, STAB_DELTA_RTOL);
    snprintf(n0, sizeof n0, "Delta = 1: the full load in one increment");
    const char *notes[1] = {n0};
    const rd_plot p = {title, sub, "elements", "", "largest load increment Delta", "", 1, 0, ser, j->nv + 1, notes, 1};
    return sweep_write_chart(j->s, "stability", &p);
}

static int cmp_int(const void *a, const void *b) { return *(const int *)a - *(const int *)b; }

int stab_static(sweep_args *s)
{
    st_job *j = ancf_calloc(1, sizeof *j);
    if (!j) {
        fprintf(s->ctx->err, "%s: out of memory\n", s->cmd);
        return APP_FAILED;
    }
    j->s = s;
    j->nv = sweep_variants(s, j->v, SWEEP_MAX_VARIANTS);
    if (s->n_elements) {
        j->n_el = s->n_elements;
        memcpy(j->elements, s->elements, sizeof j->elements);
    } else {
        for (int n = 2; n <= 64; n *= 2) j->elements[j->n_el++] = n;
    }
    qsort(j->elements, (size_t)j->n_el, sizeof *j->elements, cmp_int);
    j->form = describe_formulation(&s->base.formulation, j->form_buf, (int)sizeof j->form_buf);
    j->tol = s->base.study.tolerance > 0 ? s->base.study.tolerance : 1e-10;
    j->max_it = s->base.study.max_iterations > 0 ? s->base.study.max_iterations : 25;
    int rc = run_all(j);
    if (rc == APP_OK) {
        if (s->json) print_json(j);
        else print_text(j);
        rc = sweep_write_csv(s, write_rows, j);
        if (rc == APP_OK) rc = chart(j);
    }
    ancf_free(j);
    return rc;
}
