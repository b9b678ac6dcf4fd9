/* The REPL's session commands: load, reload, show, set, unset, reset, solve, step, print,
   probe, export, save, quit (the table rows are in commands.c; the state in session.h). */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app.h"
#include "atomic_file.h"
#include "core/alloc.h"
#include "describe.h"
#include "fem/sampling.h"
#include "progress.h"
#include "session.h"

#define PI 3.14159265358979323846
#define MAX_SAMPLES 1000001L
#define ERRLEN 1024

/* ---- argument helpers ---- */

static int parse_number(const char *s, double *v)
{
    char *end = NULL;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && errno != ERANGE && isfinite(*v);
}

static int parse_long(const char *s, long lo, long hi, long *v)
{
    char *end = NULL;
    errno = 0;
    const long x = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE || x < lo || x > hi) return 0;
    *v = x;
    return 1;
}

static int no_args(app_ctx *ctx, const char *cmd, int argc, char **argv)
{
    if (argc == 0) return 1;
    fprintf(ctx->err, "%s: takes no arguments, got '%s' (see 'help %.*s')\n", cmd, argv[0], (int)strcspn(cmd, " "),
            cmd);
    return 0;
}

static const char *study_name(ancf_study_type t)
{
    switch (t) {
    case ANCF_STUDY_STATIC: return "static";
    case ANCF_STUDY_PATH: return "path";
    case ANCF_STUDY_EIGEN: return "eigen";
    case ANCF_STUDY_DYNAMIC: return "dynamic";
    }
    return "?";
}

/* Parses one point "start" | "end" | "middle" | "node I" | "s S" | "S" (arc length, m) from
   argv; returns the number of words used, or 0 after reporting the problem. */
static int parse_at(app_ctx *ctx, const char *cmd, const ancf_model *m, int argc, char **argv, ancf_at_def *at,
                    char *label, size_t n)
{
    memset(at, 0, sizeof *at);
    const int last_node = m->n_nodes - 1;
    const char *w = argv[0];
    double v;
    long k;
    if (strcmp(w, "start") == 0 || strcmp(w, "end") == 0 || strcmp(w, "middle") == 0) {
        at->kind = w[0] == 's' ? ANCF_AT_START : w[0] == 'e' ? ANCF_AT_END : ANCF_AT_MIDDLE;
        snprintf(label, n, "%s", w);
        return 1;
    }
    if (strcmp(w, "node") == 0) {
        if (argc < 2 || !parse_long(argv[1], 0, last_node, &k)) {
            fprintf(ctx->err, "%s: node needs an integer from 0 to %d, got '%s'\n", cmd, last_node,
                    argc < 2 ? "" : argv[1]);
            return 0;
        }
        at->kind = ANCF_AT_NODE;
        at->node = (int)k;
        snprintf(label, n, "node %ld", k);
        return 2;
    }
    int words = 1;
    const char *num = w;
    if (strcmp(w, "s") == 0) {
        if (argc < 2) {
            fprintf(ctx->err, "%s: s needs an arc length in m (0 to %.10g)\n", cmd, m->length);
            return 0;
        }
        num = argv[1];
        words = 2;
    }
    if (!parse_number(num, &v)) {
        fprintf(ctx->err, "%s: unknown point '%s' (expected start, end, middle, node I, s S or an arc length in m)\n",
                cmd, num);
        return 0;
    }
    if (!(v >= 0 && v <= m->length * (1 + 1e-12))) {
        fprintf(ctx->err, "%s: s = %.10g m is off the beam (expected 0 to %.10g m)\n", cmd, v, m->length);
        return 0;
    }
    at->kind = ANCF_AT_S;
    at->s = v > m->length ? m->length : v;
    snprintf(label, n, "s = %.10g m", at->s);
    return words;
}

/* ---- output helpers ---- */

/* Where the scene came from, for sentences: the file, or "the embedded default scene". */
static const char *origin(const app_session *s) { return s->path ? s->path : "the embedded default scene"; }

static void print_point(FILE *o, const char *label, const ancf_sample *p)
{
    if (strncmp(label, "s = ", 4) == 0)
        fprintf(o, "%s:\n", label);
    else
        fprintf(o, "%s (s = %.10g m):\n", label, p->s);
    fprintf(o, "  position      [%.12g, %.12g] m\n", p->x, p->y);
    fprintf(o, "  displacement  [%.12g, %.12g] m\n", p->ux, p->uy);
    fprintf(o, "  rotation      %.12g rad (%.8g deg)\n", p->rotation, p->rotation * 180 / PI);
    fprintf(o, "  N             %.10g N\n", p->N);
    fprintf(o, "  M             %.10g N m\n", p->M);
    fprintf(o, "  strain        %.10g\n", p->strain);
    fprintf(o, "  curvature     %.10g 1/m\n", p->curvature);
}

static void print_end_line(FILE *o, const app_session *s)
{
    const ancf_at_def end = {ANCF_AT_END, s->model->closed ? 0 : s->model->n_nodes - 1, s->model->length};
    ancf_sample p;
    ancf_sample_at(s->model, s->q, &end, &p);
    fprintf(o, "  end displacement [%.12g, %.12g] m, rotation %.10g rad\n", p.ux, p.uy, p.rotation);
}

/* Strain energy of the state (sum over the elements). */
static double strain_energy(const app_session *s)
{
    const ancf_model *m = s->model;
    double U = 0;
    for (int e = 0; e < m->n_elements; e++) {
        double qe[8];
        ancf_model_gather(m, e, s->q, qe);
        U += ancf_element_internal(&m->params, &m->refs[e], qe, NULL, NULL);
    }
    return U;
}

static void print_energy(FILE *o, const app_session *s)
{
    const ancf_model *m = s->model;
    const double U = strain_energy(s);
    double fu = 0;
    for (int i = 0; i < m->neq; i++) fu += m->fext[i] * s->u[i];
    const double W = s->lambda * fu;
    fprintf(o, "  strain energy %.12g J\n", U);
    if (m->n_torques == 0) {
        fprintf(o, "  work of the loads %.12g J (load factor %.10g times the dead loads' work)\n", W, s->lambda);
        fprintf(o, "  potential energy %.12g J\n", U - W);
    } else {
        fprintf(o, "  work of the dead forces %.12g J (torque loads not included: their work needs the rotation's "
                   "history)\n",
                W);
    }
}

static void print_state(FILE *o, const app_session *s)
{
    fprintf(o, "state: %s\n", s->state);
}

static void print_static_result(app_ctx *ctx, const app_session *s, const ancf_static_result *r)
{
    FILE *o = ctx->out;
    if (r->converged)
        fprintf(o, "static: converged in %d load steps (%d rejected), %d Newton iterations, %.3f ms\n",
                r->load_steps, r->rejected_steps, r->iterations, 1e3 * r->time_s);
    else
        fprintf(o, "static: stopped at load factor %.10g after %d load steps (%d rejected), %d Newton iterations\n",
                r->lambda, r->load_steps, r->rejected_steps, r->iterations);
    fprintf(o, "  load factor %.10g, residual %.3g N (round-off floor %.3g N), strain energy %.12g J\n", r->lambda,
            r->residual, r->residual_floor, r->energy);
    print_end_line(o, s);
}


typedef struct {
    const app_session *s;
    const ancf_sample *p;
    long k;
} fields_out;

static int write_csv(FILE *f, const void *user)
{
    const fields_out *d = user;
    fprintf(f, "s_m,x_m,y_m,ux_m,uy_m,rotation_rad,N_N,M_Nm,strain,curvature_1pm\n");
    for (long i = 0; i < d->k; i++) {
        const ancf_sample *p = &d->p[i];
        fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p->s, p->x, p->y, p->ux, p->uy,
                p->rotation, p->N, p->M, p->strain, p->curvature);
    }
    return !ferror(f);
}

static void vtk_scalars(FILE *f, const char *name, const fields_out *d, size_t offset)
{
    fprintf(f, "SCALARS %s double 1\nLOOKUP_TABLE default\n", name);
    for (long i = 0; i < d->k; i++) fprintf(f, "%.17g\n", *(const double *)((const char *)&d->p[i] + offset));
}

static int write_vtk(FILE *f, const void *user)
{
    const fields_out *d = user;
    fprintf(f, "# vtk DataFile Version 3.0\n");
    fprintf(f, "ancf %s: %s; SI units (m, rad, N, N m)\n", d->s->def.name, d->s->state);
    fprintf(f, "ASCII\nDATASET POLYDATA\nPOINTS %ld double\n", d->k);
    for (long i = 0; i < d->k; i++) fprintf(f, "%.17g %.17g 0\n", d->p[i].x, d->p[i].y);
    fprintf(f, "LINES 1 %ld\n%ld", d->k + 1, d->k);
    for (long i = 0; i < d->k; i++) fprintf(f, " %ld", i);
    fprintf(f, "\nPOINT_DATA %ld\n", d->k);
    vtk_scalars(f, "N", d, offsetof(ancf_sample, N));
    vtk_scalars(f, "M", d, offsetof(ancf_sample, M));
    vtk_scalars(f, "s", d, offsetof(ancf_sample, s));
    vtk_scalars(f, "rotation", d, offsetof(ancf_sample, rotation));
    vtk_scalars(f, "strain", d, offsetof(ancf_sample, strain));
    vtk_scalars(f, "curvature", d, offsetof(ancf_sample, curvature));
    fprintf(f, "VECTORS displacement double\n");
    for (long i = 0; i < d->k; i++) fprintf(f, "%.17g %.17g 0\n", d->p[i].ux, d->p[i].uy);
    return !ferror(f);
}

static int write_text(FILE *f, const void *user)
{
    fputs(user, f);
    return !ferror(f);
}

/* ---- load, reload ---- */

static void print_loaded(app_ctx *ctx, const char *verb, const app_session *s)
{
    fprintf(ctx->out, "%s %s: scene %s, %d elements, %d equations", verb, origin(s), s->def.name,
            s->model->n_elements, s->model->neq);
    if (s->n_settings) fprintf(ctx->out, " (%d setting%s applied)", s->n_settings, s->n_settings == 1 ? "" : "s");
    fputc('\n', ctx->out);
    if (s->sizing[0]) fprintf(ctx->out, "%s\n", s->sizing);
}

int cmd_load(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "load");
    if (!s) return APP_BAD_INPUT;
    if (argc > 1) {
        fprintf(ctx->err, "load: one scene file at a time (got %d arguments)\n", argc);
        return APP_BAD_INPUT;
    }
    char err[ERRLEN];
    if (session_load(s, argc ? argv[0] : NULL, err, sizeof err) != APP_OK) {
        fprintf(ctx->err, "load: %s\n", err);
        return APP_BAD_INPUT;
    }
    print_loaded(ctx, "loaded", s);
    return APP_OK;
}

int cmd_reload(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "reload");
    if (!s || !no_args(ctx, "reload", argc, argv)) return APP_BAD_INPUT;
    char err[ERRLEN];
    if (session_reload(s, err, sizeof err) != APP_OK) {
        fprintf(ctx->err, "reload: %s (the previous scene is kept)\n", err);
        return APP_BAD_INPUT;
    }
    print_loaded(ctx, "reloaded", s);
    return APP_OK;
}

/* ---- show ---- */

static void show_model(FILE *o, const app_session *s)
{
    const ancf_scene_def *d = &s->def;
    const ancf_model *m = s->model;
    char fb[64];
    fprintf(o, "scene %s from %s%s%s\n", d->name, origin(s), d->description[0] ? ": " : "", d->description);
    const ancf_geometry_def *g = &d->geometry;
    if (g->type == ANCF_GEOM_LINE)
        fprintf(o, "  beam: line from [%.10g, %.10g] to [%.10g, %.10g] m", g->start[0], g->start[1], g->end[0],
                g->end[1]);
    else if (g->type == ANCF_GEOM_ARC)
        fprintf(o, "  beam: arc about [%.10g, %.10g] m, radius %.10g m, from %.10g deg, sweep %.10g deg",
                g->center[0], g->center[1], g->radius, g->start_angle_deg, g->sweep_deg);
    else
        fprintf(o, "  beam: circle about [%.10g, %.10g] m, radius %.10g m", g->center[0], g->center[1], g->radius);
    fprintf(o, ", length %.10g m\n", m->length);
    fprintf(o, "  mesh: %d elements, %d nodes, %d coordinates, %d equations (%d fixed)\n", m->n_elements,
            m->n_nodes, m->ndof, m->neq, m->ndof - m->neq);
    fprintf(o, "  formulation %s, Gauss points: axial %d, bending %d\n", describe_formulation(&d->formulation, fb,
            sizeof fb), d->formulation.quad_axial, d->formulation.quad_bending);
    fprintf(o, "  section: EA %.10g N, EI %.10g N m^2", d->section.EA, d->section.EI);
    if (d->section.rhoA > 0) fprintf(o, ", rhoA %.10g kg/m", d->section.rhoA);
    fputc('\n', o);
    fprintf(o, "  %d support%s, %d load%s\n", d->n_supports, d->n_supports == 1 ? "" : "s", d->n_loads,
            d->n_loads == 1 ? "" : "s");
    fprintf(o, "  study %s", study_name(d->study.type));
    if (d->study.type == ANCF_STUDY_STATIC)
        fprintf(o, ": %d load steps, tolerance %.3g, at most %d iterations per step, linear solver %s",
                d->study.load_steps, d->study.tolerance, d->study.max_iterations,
                d->study.linear_solver[0] ? d->study.linear_solver : "default");
    fputc('\n', o);
}

static void show_settings(FILE *o, const app_session *s)
{
    if (s->n_settings == 0) {
        fprintf(o, "no settings: the scene as loaded from %s\n", origin(s));
        return;
    }
    fprintf(o, "%d setting%s, applied in order on top of %s:\n", s->n_settings, s->n_settings == 1 ? "" : "s",
            origin(s));
    for (int i = 0; i < s->n_settings; i++) fprintf(o, "  %s\n", s->settings[i]);
}

int cmd_show(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "show");
    if (!s) return APP_BAD_INPUT;
    FILE *o = ctx->out;
    if (argc > 1) {
        fprintf(ctx->err, "show: one thing at a time: scene, model, settings, state or a scene key (see 'help show')\n");
        return APP_BAD_INPUT;
    }
    const char *what = argc ? argv[0] : "";
    char err[ERRLEN];
    if (!what[0]) {
        fprintf(o, "scene %s from %s, %d setting%s\n", s->def.name, origin(s), s->n_settings,
                s->n_settings == 1 ? "" : "s");
        fprintf(o, "model: %d elements, %d equations, length %.10g m; study %s\n", s->model->n_elements,
                s->model->neq, s->model->length, study_name(s->def.study.type));
        print_state(o, s);
        return APP_OK;
    }
    if (strcmp(what, "model") == 0) {
        show_model(o, s);
        return APP_OK;
    }
    if (strcmp(what, "settings") == 0) {
        show_settings(o, s);
        return APP_OK;
    }
    if (strcmp(what, "state") == 0) {
        print_state(o, s);
        return APP_OK;
    }
    char *json = session_emit(s, strcmp(what, "scene") == 0 ? NULL : what, err, sizeof err);
    if (!json) {
        fprintf(ctx->err, "show: %s\n", err);
        return APP_BAD_INPUT;
    }
    fputs(json, o);
    ancf_free(json);
    return APP_OK;
}

/* ---- set, unset, reset ---- */

static void print_value(app_ctx *ctx, const app_session *s, const char *path, int was_solved)
{
    char err[ERRLEN];
    char *json = session_emit(s, path, err, sizeof err);
    if (json) {
        fprintf(ctx->out, "%s = %s", path, json);
        ancf_free(json);
    } else {
        fprintf(ctx->out, "%s: not in the scene (the default applies)\n", path);
    }
    if (s->sizing[0]) fprintf(ctx->out, "%s\n", s->sizing);
    if (was_solved) fprintf(ctx->out, "state: back to the reference\n");
}

int cmd_set(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "set");
    if (!s) return APP_BAD_INPUT;
    if (argc == 0) {
        fprintf(ctx->err, "set: needs a scene key and a value, e.g. 'set beam.elements 32' (see 'show scene')\n");
        return APP_BAD_INPUT;
    }
    char path[512], value[4096];
    const char *eq = strchr(argv[0], '=');
    size_t used = 0;
    value[0] = '\0';
    if (eq) {
        snprintf(path, sizeof path, "%.*s", (int)(eq - argv[0]), argv[0]);
        used = (size_t)snprintf(value, sizeof value, "%s", eq + 1);
    } else {
        snprintf(path, sizeof path, "%s", argv[0]);
    }
    for (int i = 1; i < argc && used < sizeof value; i++)
        used += (size_t)snprintf(value + used, sizeof value - used, "%s%s", used ? " " : "", argv[i]);
    if (used >= sizeof value) {
        fprintf(ctx->err, "set %s: value too long (at most %zu bytes)\n", path, sizeof value - 1);
        return APP_BAD_INPUT;
    }
    if (!value[0] && !eq) {
        fprintf(ctx->err, "set %s: needs a value, e.g. 'set beam.elements 32'\n", path);
        return APP_BAD_INPUT;
    }
    const int was_solved = s->lambda != 0.0;
    char err[ERRLEN];
    if (session_set(s, path, value, err, sizeof err) != APP_OK) {
        fprintf(ctx->err, "%s\n", err);
        return APP_BAD_INPUT;
    }
    print_value(ctx, s, path, was_solved);
    return APP_OK;
}

int cmd_unset(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "unset");
    if (!s) return APP_BAD_INPUT;
    if (argc != 1) {
        fprintf(ctx->err, "unset: needs one scene key whose settings to drop (see 'show settings')\n");
        return APP_BAD_INPUT;
    }
    const int was_solved = s->lambda != 0.0;
    char err[ERRLEN];
    if (session_unset(s, argv[0], err, sizeof err) != APP_OK) {
        fprintf(ctx->err, "%s\n", err);
        return APP_BAD_INPUT;
    }
    print_value(ctx, s, argv[0], was_solved);
    return APP_OK;
}

int cmd_reset(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "reset");
    if (!s || !no_args(ctx, "reset", argc, argv)) return APP_BAD_INPUT;
    session_reset_state(s);
    print_state(ctx->out, s);
    return APP_OK;
}

/* ---- solve, step ---- */

typedef struct {
    app_progress bar;
    double from, span; /* the bar's fraction: (lambda - from) / span */
    long base;
} static_progress;

static int on_static_progress(void *user, double lambda, int load_steps)
{
    static_progress *p = user;
    char detail[48];
    snprintf(detail, sizeof detail, "load factor %.4f", lambda);
    app_progress_update(&p->bar, p->span > 0 ? (lambda - p->from) / p->span : 0, p->base + load_steps, detail);
    return app_interrupted();
}

static void state_label(app_session *s, ancf_status st, int converged)
{
    char label[128];
    if (converged)
        snprintf(label, sizeof label, "static, load factor 1, converged");
    else if (st == ANCF_ERR_INTERRUPTED)
        snprintf(label, sizeof label, "static, load factor %.10g, interrupted", s->lambda);
    else if (st == ANCF_OK)
        snprintf(label, sizeof label, "static, load factor %.10g, stepping", s->lambda);
    else
        snprintf(label, sizeof label, "static, load factor %.10g, the last converged (the next step failed)",
                 s->lambda);
    session_state_changed(s, label);
}

static void report_stop(app_ctx *ctx, const char *cmd, ancf_status st, double lambda)
{
    if (st == ANCF_ERR_INTERRUPTED)
        fprintf(ctx->err, "%s: interrupted; kept the last converged state at load factor %.10g ('step' goes on "
                          "from it)\n",
                cmd, lambda);
    else
        fprintf(ctx->err, "%s: the static solve failed: %s; kept the last converged state at load factor %.10g\n",
                cmd, ancf_status_str(st), lambda);
}

static int solve_static(app_ctx *ctx, app_session *s)
{
    char err[ERRLEN];
    ancf_newton *nw = session_newton(s, err, sizeof err);
    if (!nw) {
        fprintf(ctx->err, "solve: %s\n", err);
        return APP_FAILED;
    }
    session_reset_state(s);
    static_progress p = {.from = 0, .span = 1};
    ancf_static_options opt;
    ancf_static_options_from_def(&s->def.study, &opt);
    opt.progress = on_static_progress;
    opt.progress_user = &p;
    app_progress_begin(&p.bar, ctx->err, "steps");
    const ancf_status st = ancf_static_solve(nw, &opt, s->u, &s->result);
    app_progress_end(&p.bar);
    s->has_result = 1;
    s->lambda = s->result.lambda;
    state_label(s, st, s->result.converged);
    print_static_result(ctx, s, &s->result);
    if (s->result.converged) return APP_OK;
    report_stop(ctx, "solve", st, s->lambda);
    return APP_FAILED;
}

int cmd_solve(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "solve");
    if (!s || !no_args(ctx, "solve", argc, argv)) return APP_BAD_INPUT;
    if (s->def.study.type == ANCF_STUDY_STATIC) return solve_static(ctx, s);
    return session_solve_study(ctx, s); /* path, eigen, dynamic: cmd_session_studies.c */
}

int cmd_step(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "step");
    if (!s) return APP_BAD_INPUT;
    long n = 1;
    if (argc > 1) {
        fprintf(ctx->err, "step: takes one number of load steps, got '%s' and '%s'\n", argv[0], argv[1]);
        return APP_BAD_INPUT;
    }
    if (argc == 1 && !parse_long(argv[0], 1, 1000000, &n)) {
        fprintf(ctx->err, "step: expected a number of load steps from 1 to 1000000, got '%s'\n", argv[0]);
        return APP_BAD_INPUT;
    }
    if (s->def.study.type != ANCF_STUDY_STATIC) {
        fprintf(ctx->err, "step: steps static studies; this scene's study is '%s'\n", study_name(s->def.study.type));
        return APP_BAD_INPUT;
    }
    if (s->lambda >= 1.0) {
        fprintf(ctx->err, "step: the load factor is already 1 ('reset' goes back to the reference)\n");
        return APP_BAD_INPUT;
    }
    char err[ERRLEN];
    ancf_newton *nw = session_newton(s, err, sizeof err);
    if (!nw) {
        fprintf(ctx->err, "step: %s\n", err);
        return APP_FAILED;
    }
    static_progress p = {.from = s->lambda, .span = 1.0 - s->lambda};
    ancf_static_options opt;
    ancf_static_options_from_def(&s->def.study, &opt);
    opt.progress = on_static_progress;
    opt.progress_user = &p;
    if (!s->stepping) {
        memset(&s->before, 0, sizeof s->before);
        if (s->has_result) s->before = s->result; /* going on from an interrupted solve */
        const ancf_status st = ancf_static_stepper_init(&s->stepper, nw, &opt, s->u, s->lambda);
        if (st != ANCF_OK) {
            fprintf(ctx->err, "step: %s\n", ancf_status_str(st));
            return APP_FAILED;
        }
        s->stepping = 1;
    }
    s->stepper.opt.progress = on_static_progress;
    s->stepper.opt.progress_user = &p;
    p.base = s->before.load_steps + s->stepper.load_steps;
    app_progress_begin(&p.bar, ctx->err, "steps");
    ancf_status st = ANCF_OK;
    for (long i = 0; i < n && st == ANCF_OK && !ancf_static_stepper_done(&s->stepper); i++) {
        const double before = s->stepper.lambda;
        const int rejected = s->stepper.rejected_steps;
        st = ancf_static_stepper_step(&s->stepper);
        if (st != ANCF_OK) break;
        s->lambda = s->stepper.lambda;
        session_state_changed(s, "static");
        const ancf_at_def end = {ANCF_AT_END, s->model->closed ? 0 : s->model->n_nodes - 1, s->model->length};
        ancf_sample e;
        ancf_sample_at(s->model, s->q, &end, &e);
        app_progress_end(&p.bar);
        fprintf(ctx->out, "step %d: load factor %.10g (+%.6g), %d iterations",
                s->before.load_steps + s->stepper.load_steps,
                s->lambda, s->lambda - before, s->stepper.last_iterations);
        if (s->stepper.rejected_steps > rejected)
            fprintf(ctx->out, " (%d attempt%s cut back)", s->stepper.rejected_steps - rejected,
                    s->stepper.rejected_steps - rejected == 1 ? "" : "s");
        fprintf(ctx->out, "; end displacement [%.9g, %.9g] m, rotation %.9g rad\n", e.ux, e.uy, e.rotation);
    }
    app_progress_end(&p.bar);
    s->stepper.opt.progress = NULL;
    ancf_static_stepper_result(&s->stepper, st, &s->result);
    s->result.load_steps += s->before.load_steps;
    s->result.rejected_steps += s->before.rejected_steps;
    s->result.iterations += s->before.iterations;
    s->result.factorizations += s->before.factorizations;
    s->result.time_s += s->before.time_s;
    s->has_result = 1;
    s->lambda = s->stepper.lambda;
    const int done = ancf_static_stepper_done(&s->stepper);
    state_label(s, st, done && st == ANCF_OK);
    if (st != ANCF_OK) {
        report_stop(ctx, "step", st, s->lambda);
        if (st != ANCF_ERR_INTERRUPTED) session_stop_stepping(s);
        return APP_FAILED;
    }
    if (done) {
        const ancf_static_result *r = &s->result;
        fprintf(ctx->out, "static: load factor 1 reached: %d load steps (%d rejected), %d Newton iterations\n",
                r->load_steps, r->rejected_steps, r->iterations);
        session_stop_stepping(s);
    }
    return APP_OK;
}

/* ---- print, probe ---- */

static int probe_points(app_ctx *ctx, const char *cmd, const app_session *s, int argc, char **argv)
{
    if (argc == 0) {
        fprintf(ctx->err, "%s: needs a point: start, end, middle, node I, s S or an arc length in m\n", cmd);
        return APP_BAD_INPUT;
    }
    ancf_at_def at[64];
    char labels[64][48];
    int n = 0;
    for (int i = 0; i < argc;) {
        if (n == 64) {
            fprintf(ctx->err, "%s: at most 64 points at a time\n", cmd);
            return APP_BAD_INPUT;
        }
        const int used = parse_at(ctx, cmd, s->model, argc - i, argv + i, &at[n], labels[n], sizeof labels[n]);
        if (!used) return APP_BAD_INPUT;
        i += used;
        n++;
    }
    for (int i = 0; i < n; i++) {
        ancf_sample p;
        if (!ancf_sample_at(s->model, s->q, &at[i], &p)) {
            fprintf(ctx->err, "%s: %s is not on the beam\n", cmd, labels[i]);
            return APP_BAD_INPUT;
        }
        print_point(ctx->out, labels[i], &p);
    }
    return APP_OK;
}

int cmd_probe(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "probe");
    if (!s) return APP_BAD_INPUT;
    return probe_points(ctx, "probe", s, argc, argv);
}

static int print_fields(app_ctx *ctx, const app_session *s, int argc, char **argv)
{
    long k = 11;
    if (argc > 1 || (argc == 1 && !parse_long(argv[0], 2, 100000, &k))) {
        fprintf(ctx->err, "print fields: expected one number of points from 2 to 100000, got '%s'\n",
                argv[argc > 1]);
        return APP_BAD_INPUT;
    }
    ancf_sample *p = ancf_calloc((size_t)k, sizeof *p);
    if (!p) {
        fprintf(ctx->err, "print fields: out of memory\n");
        return APP_FAILED;
    }
    ancf_sample_uniform(s->model, s->q, (int)k, p);
    FILE *o = ctx->out;
    fprintf(o, "%14s %14s %14s %14s %14s %14s %14s\n", "s [m]", "x [m]", "y [m]", "N [N]", "M [N m]", "strain",
            "curv. [1/m]");
    for (long i = 0; i < k; i++)
        fprintf(o, "%14.8g %14.8g %14.8g %14.8g %14.8g %14.8g %14.8g\n", p[i].s, p[i].x, p[i].y, p[i].N, p[i].M,
                p[i].strain, p[i].curvature);
    ancf_free(p);
    return APP_OK;
}

int cmd_print(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "print");
    if (!s) return APP_BAD_INPUT;
    FILE *o = ctx->out;
    if (argc == 0 || strcmp(argv[0], "state") == 0) {
        if (argc > 1) return no_args(ctx, "print state", argc - 1, argv + 1) ? APP_OK : APP_BAD_INPUT;
        print_state(o, s);
        if (s->has_result)
            fprintf(o, "  %d load steps (%d rejected), %d Newton iterations, residual %.3g N\n", s->result.load_steps,
                    s->result.rejected_steps, s->result.iterations, s->result.residual);
        print_energy(o, s);
        print_end_line(o, s);
        return APP_OK;
    }
    if (strcmp(argv[0], "energy") == 0) {
        if (!no_args(ctx, "print energy", argc - 1, argv + 1)) return APP_BAD_INPUT;
        fprintf(o, "energies at load factor %.10g:\n", s->lambda);
        print_energy(o, s);
        return APP_OK;
    }
    if (strcmp(argv[0], "fields") == 0) return print_fields(ctx, s, argc - 1, argv + 1);
    return probe_points(ctx, "print", s, argc, argv);
}

/* ---- export, save ---- */

int cmd_export(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "export");
    if (!s) return APP_BAD_INPUT;
    if (argc == 1 && (strcmp(argv[0], "csv") == 0 || strcmp(argv[0], "vtk") == 0)) {
        fprintf(ctx->err, "export %s: needs a file name: export %s FILE [--samples K]\n", argv[0], argv[0]);
        return APP_BAD_INPUT;
    }
    if (argc < 2 || (strcmp(argv[0], "csv") != 0 && strcmp(argv[0], "vtk") != 0)) {
        fprintf(ctx->err, "export: expected 'export csv FILE' or 'export vtk FILE' [--samples K]%s%s%s\n",
                argc ? ", got '" : "", argc ? argv[0] : "", argc ? "'" : "");
        return APP_BAD_INPUT;
    }
    long k = 4L * s->model->n_elements + 1;
    if (k > MAX_SAMPLES) k = MAX_SAMPLES;
    for (int i = 2; i < argc; i++) {
        if (strcmp(argv[i], "--samples") == 0 && i + 1 < argc && parse_long(argv[i + 1], 2, MAX_SAMPLES, &k)) {
            i++;
            continue;
        }
        if (strcmp(argv[i], "--samples") == 0)
            fprintf(ctx->err, "export: --samples needs an integer from 2 to %ld\n", MAX_SAMPLES);
        else
            fprintf(ctx->err, "export: unexpected '%s' (expected --samples K)\n", argv[i]);
        return APP_BAD_INPUT;
    }
    ancf_sample *p = ancf_calloc((size_t)k, sizeof *p);
    if (!p) {
        fprintf(ctx->err, "export: out of memory\n");
        return APP_FAILED;
    }
    ancf_sample_uniform(s->model, s->q, (int)k, p);
    fields_out d = {s, p, k};
    char err[ERRLEN];
    const int vtk = argv[0][0] == 'v';
    const int ok = app_write_atomic(argv[1], vtk ? write_vtk : write_csv, &d, err, sizeof err);
    ancf_free(p);
    if (!ok) {
        fprintf(ctx->err, "export: %s\n", err);
        return APP_FAILED;
    }
    fprintf(ctx->out, "exported %ld points of the centreline (%s) to %s (%s)\n", k, s->state, argv[1],
            vtk ? "VTK polydata with N, M point data" : "CSV, SI units");
    return APP_OK;
}

int cmd_save(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "save");
    if (!s) return APP_BAD_INPUT;
    if (argc != 1) {
        fprintf(ctx->err, "save: needs one file name: save FILE.json (the scene with the current settings)\n");
        return APP_BAD_INPUT;
    }
    char err[ERRLEN];
    char *json = session_emit(s, NULL, err, sizeof err);
    if (!json) {
        fprintf(ctx->err, "save: %s\n", err);
        return APP_FAILED;
    }
    const int ok = app_write_atomic(argv[0], write_text, json, err, sizeof err);
    ancf_free(json);
    if (!ok) {
        fprintf(ctx->err, "save: %s\n", err);
        return APP_FAILED;
    }
    fprintf(ctx->out, "saved the scene with %d setting%s to %s\n", s->n_settings, s->n_settings == 1 ? "" : "s",
            argv[0]);
    return APP_OK;
}

int cmd_quit(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "quit");
    if (!s || !no_args(ctx, "quit", argc, argv)) return APP_BAD_INPUT;
    s->quit = 1;
    return APP_OK;
}
