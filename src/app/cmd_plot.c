/* `ancf plot [SCENE] KIND --out FILE.png [--formulations LIST] [--elements LIST] [--steps K]
   [--size WxH] [--backend B] [--png-level L] [--set PATH=VALUE]...`: line charts of results:
   N(x) / M(x) for several formulations against the elastica, convergence against the
   elastica with fitted orders, error against CPU time, load against displacement, energy
   over time of a dynamic study. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "conv_fit.h"
#include "core/alloc.h"
#include "fem/sampling.h"
#include "render_cli.h"
#include "scene_args.h"
#include "scene_solve.h"

#define MAX_FORMS 8
#define MAX_MESHES 16

typedef struct {
    app_ctx *ctx;
    scene_args a;
    ancf_scene_def def; /* the scene with the user's overrides */
    const char *out;
    const char *kind;
    const char *forms[MAX_FORMS];
    int n_forms;
    int meshes[MAX_MESHES];
    int n_meshes;
    int steps;
    render_cli cli;
    rd_renderer *r;
} plot_job;

static const char *form_label(const char *f)
{
    if (strcmp(f, "proposed") == 0) return "proposed";
    if (strcmp(f, "berzeri-shabana") == 0) return "Berzeri-Shabana";
    if (strcmp(f, "st-venant-kirchhoff") == 0) return "St. Venant-Kirchhoff";
    return f;
}

/* Loads the scene with the user's overrides plus extra ones (applied last). */
static int load_with(plot_job *j, const char *const *extra, int n_extra, ancf_scene_def *def)
{
    scene_args b = j->a;
    for (int i = 0; i < n_extra; i++) {
        if (b.n_overrides >= APP_MAX_OVERRIDES) {
            fprintf(j->ctx->err, "plot: too many --set options\n");
            return APP_BAD_INPUT;
        }
        b.overrides[b.n_overrides++] = extra[i];
    }
    return scene_args_load(j->ctx, &b, def);
}

/* Solves the scene for formulation f (and mesh n > 0); fills the solved state. */
static int solve_variant(plot_job *j, const char *f, int n, app_solved *s)
{
    char o1[96], o2[64];
    const char *extra[2];
    int ne = 0;
    snprintf(o1, sizeof o1, "beam.formulation=%s", f);
    extra[ne++] = o1;
    if (n > 0) {
        snprintf(o2, sizeof o2, "beam.elements=%d", n);
        extra[ne++] = o2;
    }
    ancf_scene_def def;
    int rc = load_with(j, extra, ne, &def);
    if (rc != APP_OK) return rc;
    return app_solve_static(j->ctx, "plot", &def, s);
}

typedef struct {
    ancf_elastica_problem p;
    ancf_elastica_solution sol;
    double start[2], t[2];
} elastica_ref;

static int elastica_for(plot_job *j, elastica_ref *e, int required)
{
    const char *why = NULL;
    if (!app_elastica_problem(&j->def, &e->p, e->start, e->t, &why)) {
        if (required) fprintf(j->ctx->err, "plot %s: no elastica reference for scene '%s': %s\n", j->kind, j->def.name, why);
        return 0;
    }
    if (ancf_elastica_solve(&e->p, NULL, &e->sol) != ANCF_OK) {
        fprintf(j->ctx->err, "plot %s: the elastica solve failed\n", j->kind);
        return 0;
    }
    return 1;
}

/* Global position of a local elastica point. */
static void elastica_global(const elastica_ref *e, const double loc[2], double out[2])
{
    out[0] = e->start[0] + e->t[0] * loc[0] - e->t[1] * loc[1];
    out[1] = e->start[1] + e->t[1] * loc[0] + e->t[0] * loc[1];
}

static int draw_write(plot_job *j, const rd_plot *p)
{
    int rc = render_cli_renderer(j->ctx, "plot", &j->cli, &j->r);
    if (rc != APP_OK) return rc;
    char err[512];
    if (rd_draw_plot(j->r, p, err, sizeof err) != ANCF_OK) {
        fprintf(j->ctx->err, "plot: %s\n", err);
        return APP_FAILED;
    }
    const rd_png_text meta[] = {{"Title", p->title ? p->title : j->kind},
                                {"scene", j->def.name},
                                {"source", j->a.scene ? j->a.scene : "(default scene)"},
                                {"study", "static"},
                                {"plot", j->kind}};
    rc = render_cli_write(j->ctx, "plot", j->r, j->out, meta, 5, j->cli.png_level);
    if (rc == APP_OK) fprintf(j->ctx->out, "wrote %s (%dx%d)\n", j->out, j->cli.width, j->cli.height);
    return rc;
}

/* --- N(x), M(x) ------------------------------------------------------------------------------ */

static int plot_resultant(plot_job *j, int moment)
{
    const int nf = j->n_forms;
    rd_series ser[MAX_FORMS + 1];
    double *buf[2 * (MAX_FORMS + 1)] = {0};
    int ns = 0, rc = APP_OK, ne = 0;
    double lambda = 1;
    for (int i = 0; i < nf && rc == APP_OK; i++) {
        app_solved s;
        rc = solve_variant(j, j->forms[i], 0, &s);
        if (rc == APP_OK) {
            ne = s.model->n_elements;
            lambda = s.res.lambda;
            const int k = ne * 8 + 1 > 401 ? ne * 8 + 1 : 401;
            ancf_sample *smp = ancf_calloc((size_t)k, sizeof *smp);
            double *x = ancf_calloc((size_t)k, sizeof *x), *y = ancf_calloc((size_t)k, sizeof *y);
            buf[2 * ns] = x;
            buf[2 * ns + 1] = y;
            if (!smp || !x || !y) {
                rc = APP_FAILED;
            } else {
                ancf_sample_uniform(s.model, s.q, k, smp);
                for (int p = 0; p < k; p++) {
                    x[p] = smp[p].s;
                    y[p] = moment ? smp[p].M : smp[p].N;
                }
                /* wide to narrow, so that coinciding curves stay visible */
                ser[ns] = (rd_series){x, y, k, form_label(j->forms[i]), i, RD_LINE_SOLID, RD_MARK_NONE,
                                      fmax(1.5, 5.0 - 1.5 * i)};
                ns++;
            }
            ancf_free(smp);
        }
        app_solved_free(&s);
    }
    elastica_ref e;
    int have_el = rc == APP_OK && elastica_for(j, &e, 0);
    if (have_el) {
        const int k = 401;
        ancf_elastica_point *pt = ancf_calloc((size_t)k, sizeof *pt);
        double *x = ancf_calloc((size_t)k, sizeof *x), *y = ancf_calloc((size_t)k, sizeof *y);
        buf[2 * ns] = x;
        buf[2 * ns + 1] = y;
        if (pt && x && y && ancf_elastica_sample_uniform(&e.sol, (size_t)k, pt) == ANCF_OK) {
            for (int p = 0; p < k; p++) {
                x[p] = pt[p].x;
                y[p] = moment ? pt[p].M : pt[p].N;
            }
            ser[ns++] = (rd_series){x, y, k, "extensible elastica", -1, RD_LINE_DASHED, RD_MARK_NONE, 0};
        }
        ancf_free(pt);
    }
    if (rc == APP_OK) {
        char title[256], sub[256];
        snprintf(title, sizeof title, "%s: %s along the beam", j->def.name, moment ? "bending moment M" : "normal force N");
        snprintf(sub, sizeof sub, "%d elements, load factor %.4g; x is the reference arc length%s", ne, lambda,
                 have_el ? "; dashed: extensible elastica" : "");
        const rd_plot p = {title, sub, "x", "m", moment ? "M" : "N", moment ? "N m" : "N", 0, 0, ser, ns, NULL, 0};
        rc = draw_write(j, &p);
    }
    for (int i = 0; i < 2 * (MAX_FORMS + 1); i++) ancf_free(buf[i]);
    return rc;
}

static int plot_N(plot_job *j) { return plot_resultant(j, 0); }
static int plot_M(plot_job *j) { return plot_resultant(j, 1); }

/* --- convergence and error against CPU time ---------------------------------------------------- */

typedef struct {
    double err[MAX_FORMS][MAX_MESHES];
    double time[MAX_FORMS][MAX_MESHES];
    double n[MAX_MESHES];
} conv_data;

static int convergence_runs(plot_job *j, elastica_ref *e, conv_data *d, int repeat)
{
    double tip[2];
    elastica_global(e, e->sol.tip_position, tip);
    const ancf_at_def end = {ANCF_AT_END, 0, 0};
    for (int m = 0; m < j->n_meshes; m++) d->n[m] = j->meshes[m];
    for (int f = 0; f < j->n_forms; f++)
        for (int m = 0; m < j->n_meshes; m++) {
            d->err[f][m] = d->time[f][m] = NAN;
            double best = INFINITY;
            for (int r = 0; r < repeat; r++) {
                app_solved s;
                const int rc = solve_variant(j, j->forms[f], j->meshes[m], &s);
                if (rc == APP_BAD_INPUT) {
                    app_solved_free(&s);
                    return rc;
                }
                if (rc == APP_OK) {
                    ancf_sample smp;
                    ancf_sample_at(s.model, s.q, &end, &smp);
                    d->err[f][m] = hypot(smp.x - tip[0], smp.y - tip[1]);
                    best = fmin(best, s.res.time_s);
                } else {
                    fprintf(j->ctx->err, "plot: (%s, %d elements left out)\n", j->forms[f], j->meshes[m]);
                }
                app_solved_free(&s);
                if (rc != APP_OK) break;
            }
            if (isfinite(best)) d->time[f][m] = best;
        }
    return APP_OK;
}

static const rd_marker k_marks[4] = {RD_MARK_CIRCLE, RD_MARK_SQUARE, RD_MARK_TRIANGLE, RD_MARK_DIAMOND};

static int plot_convergence_kind(plot_job *j, int vs_time)
{
    elastica_ref e;
    if (!elastica_for(j, &e, 1)) return APP_BAD_INPUT;
    conv_data *d = ancf_calloc(1, sizeof *d);
    if (!d) return APP_FAILED;
    int rc = convergence_runs(j, &e, d, vs_time ? 3 : 1);
    rd_series ser[2 * MAX_FORMS];
    double fitx[MAX_FORMS][2], fity[MAX_FORMS][2];
    char notes_buf[MAX_FORMS + 1][128];
    const char *notes[MAX_FORMS + 1];
    int ns = 0, nn = 0;
    const double floor_err = 1e-11 * e.p.length;
    if (rc == APP_OK) {
        if (!vs_time) {
            snprintf(notes_buf[nn], sizeof notes_buf[nn],
                     "fitted order p (error \xe2\x88\x9d n^\xe2\x88\x92p, errors below 1 %% of L):");
            notes[nn] = notes_buf[nn];
            nn++;
        }
        for (int f = 0; f < j->n_forms; f++) {
            ser[ns++] = (rd_series){vs_time ? d->time[f] : d->n, d->err[f], j->n_meshes, form_label(j->forms[f]), f,
                                    RD_LINE_SOLID, k_marks[f % 4], 0};
            if (vs_time) continue;
            double p;
            int i0, i1;
            double log_c;
            if (conv_fit_order(d->n, d->err[f], j->n_meshes, floor_err, 1e-2 * e.p.length, &p, &log_c, &i0, &i1)) {
                /* the fitted power law through the mean of the fitted points, dotted */
                double mx = 0, my = 0;
                for (int i = i0; i <= i1; i++) {
                    mx += log(d->n[i]);
                    my += log(d->err[f][i]);
                }
                mx /= i1 - i0 + 1;
                my /= i1 - i0 + 1;
                fitx[f][0] = d->n[i0];
                fitx[f][1] = d->n[i1];
                for (int k = 0; k < 2; k++) fity[f][k] = exp(my - p * (log(fitx[f][k]) - mx));
                ser[ns++] = (rd_series){fitx[f], fity[f], 2, NULL, f, RD_LINE_DOTTED, RD_MARK_NONE, 1.5};
                snprintf(notes_buf[nn], sizeof notes_buf[nn], "  %s: p = %.2f (%g to %g elements)",
                         form_label(j->forms[f]), p, d->n[i0], d->n[i1]);
            } else {
                double lo = INFINITY;
                for (int i = 0; i < j->n_meshes; i++)
                    if (isfinite(d->err[f][i])) lo = fmin(lo, d->err[f][i]);
                snprintf(notes_buf[nn], sizeof notes_buf[nn], "  %s: levels off at %.2g m", form_label(j->forms[f]), lo);
            }
            notes[nn] = notes_buf[nn];
            nn++;
        }
        char title[256], sub[256];
        snprintf(title, sizeof title, "%s: %s", j->def.name,
                 vs_time ? "tip error against solve time" : "convergence to the extensible elastica");
        snprintf(sub, sizeof sub, "error = |r(L) - r_elastica(L)|%s",
                 vs_time ? "; wall time of the static solve, best of 3" : "");
        const rd_plot p = {title, sub, vs_time ? "solve time" : "elements", vs_time ? "s" : "", "tip position error", "m",
                           1, 1, ser, ns, notes, nn};
        rc = draw_write(j, &p);
    }
    ancf_free(d);
    return rc;
}

static int plot_convergence(plot_job *j) { return plot_convergence_kind(j, 0); }
static int plot_error_time(plot_job *j) { return plot_convergence_kind(j, 1); }

/* --- load against displacement ------------------------------------------------------------------- */

typedef struct {
    const ancf_model *m;
    ancf_at_def at;
    int n;
    double *ux, *uy, *load;
    double scale; /* load per unit load factor */
} ld_store;

static int ld_step(void *user, int k, double lambda, const double *q)
{
    ld_store *s = user;
    ancf_sample smp;
    ancf_sample_at(s->m, q, &s->at, &smp);
    s->ux[k] = smp.ux;
    s->uy[k] = smp.uy;
    s->load[k] = lambda * s->scale;
    s->n = k + 1;
    return 0;
}

static int plot_load_displacement(plot_job *j)
{
    app_solved s;
    int rc = app_solved_init(j->ctx, "plot", &j->def, &s);
    if (rc != APP_OK) return rc;
    const int steps = j->steps > 0 ? j->steps : 20;
    ld_store st = {s.model, {ANCF_AT_END, 0, 0}, 1, NULL, NULL, NULL, 1};
    const char *y_q = "load factor", *y_u = "";
    for (int i = 0; i < j->def.n_loads; i++)
        if (j->def.loads[i].type == ANCF_LOAD_FORCE) {
            st.at = j->def.loads[i].at;
            st.scale = hypot(j->def.loads[i].value[0], j->def.loads[i].value[1]);
            y_q = "load |F|";
            y_u = "N";
            break;
        }
    double *mem = ancf_calloc(6 * ((size_t)steps + 1), sizeof *mem);
    if (!mem) {
        app_solved_free(&s);
        return APP_FAILED;
    }
    st.ux = mem;
    st.uy = mem + steps + 1;
    st.load = mem + 2 * (steps + 1);
    rc = app_static_steps(j->ctx, "plot", &s, steps, ld_step, &st);
    rd_series ser[4];
    int ns = 0;
    if (rc == APP_OK) {
        ser[ns++] = (rd_series){st.ux, st.load, st.n, "u_x", 0, RD_LINE_SOLID, RD_MARK_NONE, 0};
        ser[ns++] = (rd_series){st.uy, st.load, st.n, "u_y", 1, RD_LINE_SOLID, RD_MARK_NONE, 0};
        elastica_ref e;
        if (elastica_for(j, &e, 0)) {
            double *ex = mem + 3 * (steps + 1), *ey = mem + 4 * (steps + 1), *el = mem + 5 * (steps + 1);
            int ne = 0;
            for (int k = 0; k <= steps; k += (steps > 10 ? 2 : 1)) {
                ancf_elastica_problem p = e.p;
                p.force[0] *= (double)k / steps;
                p.force[1] *= (double)k / steps;
                ancf_elastica_solution sol;
                if (ancf_elastica_solve(&p, NULL, &sol) != ANCF_OK) continue;
                double d[2];
                const double loc[2] = {sol.tip_displacement[0], sol.tip_displacement[1]};
                d[0] = e.t[0] * loc[0] - e.t[1] * loc[1];
                d[1] = e.t[1] * loc[0] + e.t[0] * loc[1];
                ex[ne] = d[0];
                ey[ne] = d[1];
                el[ne] = st.scale * k / steps;
                ne++;
            }
            ser[ns++] = (rd_series){ex, el, ne, "elastica u_x", -1, RD_LINE_NONE, RD_MARK_CIRCLE, 0};
            ser[ns++] = (rd_series){ey, el, ne, "elastica u_y", -1, RD_LINE_NONE, RD_MARK_SQUARE, 0};
        }
        char title[256], sub[256];
        snprintf(title, sizeof title, "%s: load against displacement", j->def.name);
        snprintf(sub, sizeof sub, "%d elements, %d equal load steps; displacement of the loaded point", s.model->n_elements,
                 steps);
        const rd_plot p = {title, sub, "displacement", "m", y_q, y_u, 0, 0, ser, ns, NULL, 0};
        rc = draw_write(j, &p);
    }
    ancf_free(mem);
    app_solved_free(&s);
    return rc;
}

/* Energies of a dynamic run at its output times. */
typedef struct {
    long n, cap;
    double *mem; /* 6 x cap: t, kinetic, strain, gravity, work, total */
    int failed;
} en_store;

static void en_keep(void *user, const ancf_dyn_state *s)
{
    en_store *e = user;
    if (e->n >= e->cap) {
        const long cap = e->cap ? 2 * e->cap : 256;
        double *mem = ancf_malloc(6 * (size_t)cap * sizeof *mem);
        if (!mem) {
            e->failed = 1;
            return;
        }
        for (int c = 0; c < 6 && e->n > 0; c++)
            memcpy(mem + (size_t)c * (size_t)cap, e->mem + (size_t)c * (size_t)e->cap, (size_t)e->n * sizeof *mem);
        ancf_free(e->mem);
        e->mem = mem;
        e->cap = cap;
    }
    const double v[6] = {s->t, s->energy.kinetic, s->energy.strain, s->energy.gravity, s->energy.work, s->energy.total};
    for (int c = 0; c < 6; c++) e->mem[(size_t)c * (size_t)e->cap + (size_t)e->n] = v[c];
    e->n++;
}

/* Kinetic, strain, gravity (and external work when there is any) and total energy over the
   time of the scene's dynamic study. */
static int plot_energy(plot_job *j)
{
    if (j->def.study.type != ANCF_STUDY_DYNAMIC) {
        fprintf(j->ctx->err, "plot energy: scene '%s' has no dynamic study (study.type \"dynamic\")\n", j->def.name);
        return APP_BAD_INPUT;
    }
    char err[512];
    ancf_model *m = NULL;
    if (ancf_model_build(&j->def, &m, err, sizeof err) != ANCF_OK) {
        fprintf(j->ctx->err, "plot: %s\n", err);
        return APP_BAD_INPUT;
    }
    en_store e = {0, 0, NULL, 0};
    int rc = app_run_dynamic(j->ctx, "plot", m, 0, en_keep, &e);
    if (e.failed) {
        fprintf(j->ctx->err, "plot: out of memory for the energy series\n");
        rc = APP_FAILED;
    }
    if (rc == APP_OK && e.n < 2) {
        fprintf(j->ctx->err, "plot energy: the run has fewer than two output times\n");
        rc = APP_FAILED;
    }
    if (rc == APP_OK) {
        const size_t c = (size_t)e.cap;
        const double *t = e.mem;
        int has_work = 0;
        for (long i = 0; i < e.n; i++)
            if (e.mem[4 * c + (size_t)i] != 0) has_work = 1;
        rd_series ser[5];
        int ns = 0;
        ser[ns++] = (rd_series){t, e.mem + 5 * c, (int)e.n, "total", -1, RD_LINE_SOLID, RD_MARK_NONE, 3};
        ser[ns++] = (rd_series){t, e.mem + 1 * c, (int)e.n, "kinetic", 0, RD_LINE_SOLID, RD_MARK_NONE, 0};
        ser[ns++] = (rd_series){t, e.mem + 2 * c, (int)e.n, "strain", 1, RD_LINE_SOLID, RD_MARK_NONE, 0};
        ser[ns++] = (rd_series){t, e.mem + 3 * c, (int)e.n, "gravity", 2, RD_LINE_SOLID, RD_MARK_NONE, 0};
        if (has_work) ser[ns++] = (rd_series){t, e.mem + 4 * c, (int)e.n, "work of loads", 3, RD_LINE_DASHED, RD_MARK_NONE, 0};
        const ancf_dynamic_def *dd = &j->def.study.dynamic;
        static const char *const integ[] = {"trapezoidal", "generalized-alpha", "explicit"};
        char title[256], sub[256], note[128];
        snprintf(title, sizeof title, "%s: energy over time", j->def.name);
        snprintf(sub, sizeof sub, "%d elements, %s, dt %.3g s; total = kinetic + strain + gravity%s", m->n_elements,
                 integ[dd->integrator >= 0 && dd->integrator < 3 ? dd->integrator : 0], dd->dt,
                 has_work ? " - work" : "");
        snprintf(note, sizeof note, "total drift %.3g J", e.mem[5 * c + (size_t)e.n - 1] - e.mem[5 * c]);
        const char *notes[1] = {note};
        const rd_plot p = {title, sub, "time", "s", "energy", "J", 0, 0, ser, ns, notes, 1};
        rc = draw_write(j, &p);
    }
    ancf_free(e.mem);
    ancf_model_free(m);
    return rc;
}

/* --- command ---------------------------------------------------------------------------------------- */

typedef struct {
    const char *name;
    int (*fn)(plot_job *j);
    const char *summary;
} plot_kind;

static const plot_kind k_kinds[] = {
    {"N", plot_N, "normal force along the beam, per formulation, with the elastica"},
    {"M", plot_M, "bending moment along the beam, per formulation, with the elastica"},
    {"convergence", plot_convergence, "tip error against the elastica over elements (log-log), fitted orders"},
    {"error-time", plot_error_time, "tip error against the solve's wall time (log-log)"},
    {"load-displacement", plot_load_displacement, "load against the loaded point's displacement, equal load steps"},
    {"energy", plot_energy, "kinetic, strain, gravity and total energy over time (dynamic study)"},
    {NULL, NULL, NULL},
};

static int parse_list_int(const char *s, int *out, int max, int *n)
{
    *n = 0;
    while (*s) {
        char *end = NULL;
        const long v = strtol(s, &end, 10);
        if (end == s || v < 1 || v > 100000 || *n >= max) return 0;
        out[(*n)++] = (int)v;
        s = end;
        if (*s == ',') s++;
        else if (*s) return 0;
    }
    return *n > 0;
}

int cmd_plot(app_ctx *ctx, int argc, char **argv)
{
    plot_job *j = ancf_calloc(1, sizeof *j);
    char **rest = ancf_calloc((size_t)argc + 1, sizeof *rest);
    if (!j || !rest) {
        ancf_free(j);
        ancf_free(rest);
        return APP_FAILED;
    }
    j->ctx = ctx;
    render_cli_defaults(&j->cli);
    static const char *const all_forms[] = {"proposed", "berzeri-shabana", "st-venant-kirchhoff"};
    char forms_buf[512] = "";
    int rc = APP_OK, n_rest = 0, n_pos = 0;
    const char *pos[2] = {NULL, NULL};
    for (int i = 0; i < argc && rc == APP_OK; i++) {
        const char *s = argv[i];
        const int r = render_cli_option(ctx, "plot", argc, argv, &i, &j->cli);
        if (r < 0) rc = APP_BAD_INPUT;
        if (r != 0) continue;
        const int has = i + 1 < argc;
        if ((strcmp(s, "--out") == 0 || strcmp(s, "-o") == 0) && has) {
            j->out = argv[++i];
        } else if (strcmp(s, "--formulations") == 0 && has) {
            snprintf(forms_buf, sizeof forms_buf, "%s", argv[++i]);
        } else if (strcmp(s, "--elements") == 0 && has) {
            if (!parse_list_int(argv[++i], j->meshes, MAX_MESHES, &j->n_meshes)) {
                fprintf(ctx->err, "plot: --elements %s: expected a comma-separated list of at most %d counts\n", argv[i],
                        MAX_MESHES);
                rc = APP_BAD_INPUT;
            }
        } else if (strcmp(s, "--steps") == 0 && has) {
            char *end = NULL;
            const long v = strtol(argv[++i], &end, 10);
            if (!end || *end || v < 1 || v > 10000) {
                fprintf(ctx->err, "plot: --steps %s: expected an integer from 1 to 10000\n", argv[i]);
                rc = APP_BAD_INPUT;
            }
            j->steps = (int)v;
        } else if (strcmp(s, "--set") == 0 || strcmp(s, "-s") == 0) {
            rest[n_rest++] = argv[i];
            if (has) rest[n_rest++] = argv[++i];
        } else if (s[0] == '-' && s[1] != '\0' && strncmp(s, "--set=", 6) != 0) {
            fprintf(ctx->err, "plot: unknown option '%s' (or it lacks its value)\n", s);
            rc = APP_BAD_INPUT;
        } else if (s[0] == '-') {
            rest[n_rest++] = argv[i];
        } else if (n_pos < 2) {
            pos[n_pos++] = s;
        } else {
            fprintf(ctx->err, "plot: unexpected argument '%s'\n", s);
            rc = APP_BAD_INPUT;
        }
    }
    const plot_kind *kind = NULL;
    if (rc == APP_OK) {
        if (n_pos == 0) {
            fprintf(ctx->err, "plot: which plot? KIND is one of:");
            for (const plot_kind *k = k_kinds; k->name; k++) fprintf(ctx->err, " %s", k->name);
            fprintf(ctx->err, "\n");
            rc = APP_BAD_INPUT;
        } else {
            j->kind = pos[n_pos - 1];
            if (n_pos == 2) rest[n_rest++] = (char *)pos[0];
            for (const plot_kind *k = k_kinds; k->name; k++)
                if (strcmp(k->name, j->kind) == 0) kind = k;
            if (!kind) {
                fprintf(ctx->err, "plot: unknown plot kind '%s'; expected:", j->kind);
                for (const plot_kind *k = k_kinds; k->name; k++) fprintf(ctx->err, " %s", k->name);
                fprintf(ctx->err, "\n");
                rc = APP_BAD_INPUT;
            }
        }
    }
    if (rc == APP_OK && !j->out) {
        fprintf(ctx->err, "plot: --out FILE.png is required\n");
        rc = APP_BAD_INPUT;
    }
    if (rc == APP_OK && !render_cli_is_file(j->out)) {
        fprintf(ctx->err, "plot: --out %s: a plot is one file; give a name ending in .png\n", j->out);
        rc = APP_BAD_INPUT;
    }
    if (rc == APP_OK) rc = render_cli_check_out(ctx, "plot", j->out);
    if (rc == APP_OK) rc = scene_args_parse(ctx, "plot", n_rest, rest, &j->a);
    if (rc == APP_OK && (j->a.json || j->a.samples)) {
        fprintf(ctx->err, "plot: --json and --samples are options of run, not plot\n");
        rc = APP_BAD_INPUT;
    }
    if (rc == APP_OK) rc = scene_args_load(ctx, &j->a, &j->def);
    if (rc == APP_OK) {
        if (forms_buf[0]) {
            char *save = NULL;
            for (char *t = strtok_r(forms_buf, ",", &save); t && rc == APP_OK; t = strtok_r(NULL, ",", &save)) {
                int ok = 0;
                for (int k = 0; k < 3; k++)
                    if (strcmp(t, all_forms[k]) == 0) {
                        if (j->n_forms < MAX_FORMS) j->forms[j->n_forms++] = all_forms[k];
                        ok = 1;
                    }
                if (!ok) {
                    fprintf(ctx->err, "plot: --formulations: unknown '%s' (proposed, berzeri-shabana, st-venant-kirchhoff)\n", t);
                    rc = APP_BAD_INPUT;
                }
            }
        } else {
            for (int k = 0; k < 3; k++) j->forms[j->n_forms++] = all_forms[k];
        }
        if (!j->n_meshes)
            for (int n = 1; n <= 256; n *= 2) j->meshes[j->n_meshes++] = n;
    }
    if (rc == APP_OK) rc = kind->fn(j);
    rd_renderer_free(j->r);
    ancf_free(rest);
    ancf_free(j);
    return rc;
}
