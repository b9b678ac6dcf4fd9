/* `ancf render SCENE --out DIR|FILE [--field F] [--frames | --overlay K] [--steps K]
   [--mode K] [--time T] [--size WxH] [--backend B] [--png-level L] [--range MIN:MAX]`: solve
   the scene's study and draw the result (static: one image, one image per load step, or load
   steps overlaid; path: the equilibria at the reported loads overlaid; eigen: a mode shape;
   dynamic: the final state, the state at T, or a frame per output time). In the REPL,
   without SCENE and --set, a single image shows the session's current state instead. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "core/alloc.h"
#include "describe.h"
#include "progress.h"
#include "render_cli.h"
#include "scene_args.h"
#include "scene_solve.h"
#include "session.h"
#include "solve/modal.h"
#include "solve/path.h"

#define MAX_FRAMES 10000
#define MAX_OVERLAY 12

typedef struct {
    const char *out;
    rd_field field;
    int frames, overlay, steps;
    int mode;    /* eigen: elastic mode to draw (1-based; 0 = 1) */
    double time; /* dynamic: time of the drawn state (< 0 = the final state) */
    int have_range;
    double range[2];
    render_cli cli;
} render_opts;

/* Did-you-mean for field names (case-insensitive match first). */
static void report_bad_field(app_ctx *ctx, const char *v)
{
    static const char *const names[] = {"N", "M", "strain", "curvature", "none"};
    for (int i = 0; i < 5; i++)
        if (strlen(v) == strlen(names[i])) {
            int same = 1;
            for (size_t k = 0; v[k]; k++)
                if ((v[k] | 32) != (names[i][k] | 32)) same = 0;
            if (same) {
                fprintf(ctx->err, "render: unknown field '%s' (did you mean '%s'?); expected N, M, strain, curvature or none\n",
                        v, names[i]);
                return;
            }
        }
    fprintf(ctx->err, "render: unknown field '%s'; expected N, M, strain, curvature or none\n", v);
}

static int parse_int(const char *s, int lo, int hi, int *out)
{
    char *end = NULL;
    const long v = strtol(s, &end, 10);
    if (!end || *end != '\0' || end == s || v < lo || v > hi) return 0;
    *out = (int)v;
    return 1;
}

/* Splits argv into render's own options and the scene arguments (rest). */
static int parse(app_ctx *ctx, int argc, char **argv, render_opts *o, char **rest, int *n_rest)
{
    memset(o, 0, sizeof *o);
    o->field = RD_FIELD_M;
    render_cli_defaults(&o->cli);
    o->time = -1;
    *n_rest = 0;
    for (int i = 0; i < argc; i++) {
        const char *s = argv[i];
        const int r = render_cli_option(ctx, "render", argc, argv, &i, &o->cli);
        if (r < 0) return APP_BAD_INPUT;
        if (r > 0) continue;
        const int has_value = i + 1 < argc;
        if (strcmp(s, "--out") == 0 || strcmp(s, "-o") == 0) {
            if (!has_value) goto need_value;
            o->out = argv[++i];
        } else if (strcmp(s, "--field") == 0) {
            if (!has_value) goto need_value;
            if (!rd_field_parse(argv[++i], &o->field)) {
                report_bad_field(ctx, argv[i]);
                return APP_BAD_INPUT;
            }
        } else if (strcmp(s, "--frames") == 0) {
            o->frames = 1;
        } else if (strcmp(s, "--overlay") == 0) {
            if (!has_value) goto need_value;
            if (!parse_int(argv[++i], 2, MAX_OVERLAY, &o->overlay)) {
                fprintf(ctx->err, "render: --overlay %s: expected a number of load levels from 2 to %d\n", argv[i],
                        MAX_OVERLAY);
                return APP_BAD_INPUT;
            }
        } else if (strcmp(s, "--steps") == 0) {
            if (!has_value) goto need_value;
            if (!parse_int(argv[++i], 1, MAX_FRAMES, &o->steps)) {
                fprintf(ctx->err, "render: --steps %s: expected an integer from 1 to %d\n", argv[i], MAX_FRAMES);
                return APP_BAD_INPUT;
            }
        } else if (strcmp(s, "--mode") == 0) {
            if (!has_value) goto need_value;
            if (!parse_int(argv[++i], 1, 1000, &o->mode)) {
                fprintf(ctx->err, "render: --mode %s: expected a mode number from 1 to 1000\n", argv[i]);
                return APP_BAD_INPUT;
            }
        } else if (strcmp(s, "--time") == 0) {
            if (!has_value) goto need_value;
            char *end = NULL;
            o->time = strtod(argv[++i], &end);
            if (!end || *end != '\0' || end == argv[i] || !isfinite(o->time) || o->time < 0) {
                fprintf(ctx->err, "render: --time %s: expected a time >= 0 in seconds\n", argv[i]);
                return APP_BAD_INPUT;
            }
        } else if (strcmp(s, "--range") == 0) {
            if (!has_value) goto need_value;
            char *end = NULL;
            const char *v = argv[++i];
            o->range[0] = strtod(v, &end);
            if (end && *end == ':') o->range[1] = strtod(end + 1, &end);
            if (!end || *end != '\0' || !isfinite(o->range[0]) || !isfinite(o->range[1]) ||
                !(o->range[1] > o->range[0])) {
                fprintf(ctx->err, "render: --range %s: expected MIN:MAX with MIN < MAX\n", v);
                return APP_BAD_INPUT;
            }
            o->have_range = 1;
        } else if (strcmp(s, "--json") == 0 || strcmp(s, "--samples") == 0) {
            fprintf(ctx->err, "render: unknown option '%s'\n", s);
            return APP_BAD_INPUT;
        } else {
            rest[(*n_rest)++] = argv[i];
        }
        continue;
    need_value:
        fprintf(ctx->err, "render: %s needs a value\n", s);
        return APP_BAD_INPUT;
    }
    if (!o->out) {
        fprintf(ctx->err, "render: --out DIR or --out FILE.png is required\n");
        return APP_BAD_INPUT;
    }
    if (o->frames && o->overlay) {
        fprintf(ctx->err, "render: --frames and --overlay exclude each other\n");
        return APP_BAD_INPUT;
    }
    return APP_OK;
}

typedef struct {
    app_ctx *ctx;
    const scene_args *a;
    const render_opts *o;
    const ancf_scene_def *def;
    rd_renderer *r;
    const char *study; /* PNG metadata: "static", "path", "eigen", "dynamic" */
    char time[32];     /* PNG metadata of a dynamic state ("" = none) */
    int out_is_file;   /* --out names the file (prefix + ".png") rather than a directory */
    char prefix[4096]; /* output path without ".png" */
} render_job;

/* Draws configurations and writes them to path with the scene's metadata. */
/* The colour range shared by n configurations: --range if given, else their common field
   range, symmetric about zero for a signed field; NULL (automatic) for field none or a flat
   field. common receives the computed range. */
static const double *shared_range(const render_opts *o, const rd_config *cfg, int n, double common[2])
{
    if (o->have_range) return o->range;
    if (o->field == RD_FIELD_NONE) return NULL;
    rd_beam_view v;
    rd_beam_view_defaults(&v);
    v.configs = cfg;
    v.n_configs = n;
    v.field = o->field;
    rd_beam_field_range(&v, &common[0], &common[1]);
    if (!(common[1] > common[0])) return NULL;
    const double big = fmax(fabs(common[0]), fabs(common[1]));
    if (rd_field_is_signed(common[0], common[1])) common[0] = -(common[1] = big);
    return common;
}

static int draw_and_write(render_job *j, const rd_config *cfg, int n, const double *range, const double *box,
                          const char *path, const char *title, const char *subtitle, rd_beam_info *info)
{
    rd_beam_view v;
    rd_beam_view_defaults(&v);
    v.configs = cfg;
    v.n_configs = n;
    v.field = j->o->field;
    v.title = title;
    v.subtitle = subtitle;
    if (box) {
        v.fixed_box = 1;
        memcpy(v.box, box, sizeof v.box);
    }
    if (range) {
        v.fixed_range = 1;
        v.range[0] = range[0];
        v.range[1] = range[1];
    }
    char err[512];
    if (rd_draw_beam(j->r, &v, info, err, sizeof err) != ANCF_OK) {
        fprintf(j->ctx->err, "render: %s\n", err);
        return APP_FAILED;
    }
    char lf[64], el[32], fb[64], tt[300];
    snprintf(lf, sizeof lf, "%.15g", cfg[n - 1].load_factor);
    if (!title) {
        snprintf(tt, sizeof tt, "%s: %s, load factor %s", j->def->name, rd_field_title(j->o->field), lf);
        title = tt;
    }
    snprintf(el, sizeof el, "%d", cfg[n - 1].model->n_elements);
    const rd_png_text meta[] = {
        {"Title", title},
        {"scene", j->def->name},
        {"source", j->a->scene ? j->a->scene : "(default scene)"},
        {"study", j->study},
        {j->time[0] ? "time" : "load_factor", j->time[0] ? j->time : lf},
        {"field", rd_field_name(j->o->field)},
        {"formulation", describe_formulation(&j->def->formulation, fb, sizeof fb)},
        {"elements", el},
    };
    return render_cli_write(j->ctx, "render", j->r, path, meta, (int)(sizeof meta / sizeof meta[0]),
                            j->o->cli.png_level);
}

/* Saved states of a load-step sequence. */
typedef struct {
    int n, ndof, every, count;
    double *q;      /* n * ndof */
    double *lambda; /* n */
} step_store;

static int store_step(void *user, int k, double lambda, const double *q)
{
    step_store *s = user;
    if (k % s->every != 0 || s->count >= s->n) return 0;
    memcpy(s->q + (size_t)s->count * (size_t)s->ndof, q, (size_t)s->ndof * sizeof *q);
    s->lambda[s->count++] = lambda;
    return 0;
}

static int render_static(render_job *j)
{
    app_ctx *ctx = j->ctx;
    const render_opts *o = j->o;
    app_solved s;
    int rc;
    const double *range = o->have_range ? o->range : NULL;
    if (!o->frames && !o->overlay && ctx->session && !j->a->scene && j->a->n_overrides == 0) {
        /* In the REPL: draw the session's current state (after solve, step, ...) as it is. */
        const app_session *ss = ctx->session;
        rc = render_cli_renderer(ctx, "render", &o->cli, &j->r);
        if (rc != APP_OK) return rc;
        const rd_config cfg = {ss->model, ss->q, ss->lambda, NULL};
        char path[4200];
        snprintf(path, sizeof path, "%s.png", j->prefix);
        rc = draw_and_write(j, &cfg, 1, range, NULL, path, NULL, NULL, NULL);
        if (rc == APP_OK) fprintf(ctx->out, "wrote %s (%dx%d, state: %s)\n", path, o->cli.width, o->cli.height, ss->state);
        return rc;
    }
    if (!o->frames && !o->overlay) {
        rc = app_solve_static(ctx, "render", j->def, &s);
        if (rc != APP_OK) {
            if (rc == APP_FAILED) fprintf(ctx->err, "render: nothing written\n");
            app_solved_free(&s);
            return rc;
        }
        rc = render_cli_renderer(ctx, "render", &o->cli, &j->r);
        if (rc == APP_OK) {
            const rd_config cfg = {s.model, s.q, s.res.lambda, NULL};
            char path[4200];
            snprintf(path, sizeof path, "%s.png", j->prefix);
            rc = draw_and_write(j, &cfg, 1, range, NULL, path, NULL, NULL, NULL);
            if (rc == APP_OK) fprintf(ctx->out, "wrote %s (%dx%d)\n", path, o->cli.width, o->cli.height);
        }
        app_solved_free(&s);
        return rc;
    }
    /* Load steps: --frames writes one image per step, --overlay K draws K levels in one. */
    rc = app_solved_init(ctx, "render", j->def, &s);
    if (rc != APP_OK) return rc;
    const int steps = o->steps > 0 ? o->steps : (o->overlay ? o->overlay : (j->def->study.load_steps > 0 ? j->def->study.load_steps : 10));
    step_store st = {0, s.model->ndof, 1, 0, NULL, NULL};
    if (o->overlay) {
        if (steps % o->overlay != 0) {
            fprintf(ctx->err, "render: --steps %d must be a multiple of --overlay %d\n", steps, o->overlay);
            app_solved_free(&s);
            return APP_BAD_INPUT;
        }
        st.every = steps / o->overlay;
    }
    st.n = steps / st.every;
    st.q = ancf_calloc((size_t)st.n * (size_t)st.ndof, sizeof *st.q);
    st.lambda = ancf_calloc((size_t)st.n, sizeof *st.lambda);
    rd_config *cfg = ancf_calloc((size_t)st.n, sizeof *cfg);
    char(*labels)[48] = ancf_calloc((size_t)st.n, sizeof *labels);
    if (!st.q || !st.lambda || !cfg || !labels) {
        fprintf(ctx->err, "render: out of memory for %d states\n", st.n);
        rc = APP_FAILED;
        goto done;
    }
    rc = app_static_steps(ctx, "render", &s, steps, store_step, &st);
    if (rc != APP_OK) {
        fprintf(ctx->err, "render: nothing written\n");
        goto done;
    }
    rc = render_cli_renderer(ctx, "render", &o->cli, &j->r);
    if (rc != APP_OK) goto done;
    for (int i = 0; i < st.n; i++) {
        cfg[i] = (rd_config){s.model, st.q + (size_t)i * (size_t)st.ndof, st.lambda[i], NULL};
        snprintf(labels[i], sizeof labels[i], "load factor %.3g", st.lambda[i]);
    }
    /* One colour bar for the whole sequence. */
    double common[2] = {0, 0};
    range = shared_range(o, cfg, st.n, common);
    char path[4200];
    if (o->overlay) {
        for (int i = 0; i < st.n; i++) cfg[i].label = labels[i];
        char title[256];
        snprintf(title, sizeof title, "%s: %d load levels%s%s", j->def->name, st.n,
                 o->field != RD_FIELD_NONE ? ", " : "", o->field != RD_FIELD_NONE ? rd_field_title(o->field) : "");
        char sub[512], fb[64];
        int len = snprintf(sub, sizeof sub, "%s, %d elements; load factors",
                           describe_formulation(&j->def->formulation, fb, sizeof fb), s.model->n_elements);
        for (int i = 0; i < st.n && len > 0 && (size_t)len < sizeof sub; i++)
            len += snprintf(sub + len, sizeof sub - (size_t)len, "%s %.3g", i ? "," : "", st.lambda[i]);
        snprintf(path, sizeof path, "%s.png", j->prefix);
        rc = draw_and_write(j, cfg, st.n, range, NULL, path, title, sub, NULL);
        if (rc == APP_OK) fprintf(ctx->out, "wrote %s (%d load levels, %dx%d)\n", path, st.n, o->cli.width, o->cli.height);
    } else {
        /* One view for the whole sequence. */
        rd_beam_view all;
        rd_beam_view_defaults(&all);
        all.configs = cfg;
        all.n_configs = st.n;
        double box[4];
        rd_beam_bounds(&all, box);
        app_progress bar;
        app_progress_begin(&bar, ctx->err, "frames");
        for (int i = 0; i < st.n && rc == APP_OK; i++) {
            if (app_interrupted()) { /* the frames written so far stay; each one is complete */
                fprintf(ctx->err, "render: interrupted after %d of %d frames\n", i, st.n);
                rc = APP_FAILED;
                break;
            }
            snprintf(path, sizeof path, "%s_%06d.png", j->prefix, i + 1);
            rc = draw_and_write(j, &cfg[i], 1, range, box, path, NULL, NULL, NULL);
            app_progress_update(&bar, (double)(i + 1) / st.n, i + 1, NULL);
        }
        app_progress_end(&bar);
        if (rc == APP_OK)
            fprintf(ctx->out, "wrote %d frames %s_%06d.png .. %s_%06d.png (%dx%d)\n", st.n, j->prefix, 1, j->prefix,
                    st.n, o->cli.width, o->cli.height);
    }
done:
    ancf_free(labels);
    ancf_free(cfg);
    ancf_free(st.lambda);
    ancf_free(st.q);
    app_solved_free(&s);
    return rc;
}

#define MODE_FRAMES 24 /* frames per period of an eigenmode animation */

/* Eigenmode animation: MODE_FRAMES frames PREFIX_000001.png ... over one period,
   q = base + amp sin(2 pi k / MODE_FRAMES) phi, with the view and the (symmetric) colour range
   of the two extreme shapes so every frame is drawn alike. work/q are scratch (neq/ndof). */
static int animate_mode(render_job *j, const ancf_model *m, const double *base_u, const double *phi, double amp,
                        double load_factor, double *work, double *q, const char *title, const char *sub)
{
    app_ctx *ctx = j->ctx;
    const render_opts *o = j->o;
    double *ext = ancf_calloc(2 * (size_t)m->ndof, sizeof *ext);
    if (!ext) {
        fprintf(ctx->err, "render: out of memory\n");
        return APP_FAILED;
    }
    ancf_modal_shape(m, base_u, phi, amp, work, ext);
    ancf_modal_shape(m, base_u, phi, -amp, work, ext + m->ndof);
    const rd_config two[2] = {{m, ext, load_factor, NULL}, {m, ext + m->ndof, load_factor, NULL}};
    rd_beam_view v;
    rd_beam_view_defaults(&v);
    v.configs = two;
    v.n_configs = 2;
    v.field = o->field;
    double box[4], common[2];
    rd_beam_bounds(&v, box);
    const double *range = shared_range(o, two, 2, common);
    int rc = APP_OK;
    char path[4200], ftitle[300];
    app_progress bar;
    app_progress_begin(&bar, ctx->err, "frames");
    for (int k = 0; k < MODE_FRAMES && rc == APP_OK; k++) {
        if (app_interrupted()) {
            fprintf(ctx->err, "render: interrupted after %d of %d frames\n", k, MODE_FRAMES);
            rc = APP_FAILED;
            break;
        }
        const double phase = 2.0 * 3.14159265358979323846 * k / MODE_FRAMES;
        ancf_modal_shape(m, base_u, phi, amp * sin(phase), work, q);
        const rd_config cfg = {m, q, load_factor, NULL};
        snprintf(ftitle, sizeof ftitle, "%s, phase %d/%d", title, k, MODE_FRAMES);
        snprintf(path, sizeof path, "%s_%06d.png", j->prefix, k + 1);
        rc = draw_and_write(j, &cfg, 1, range, box, path, ftitle, sub, NULL);
        app_progress_update(&bar, (double)(k + 1) / MODE_FRAMES, k + 1, NULL);
    }
    app_progress_end(&bar);
    if (rc == APP_OK)
        fprintf(ctx->out, "wrote %d frames %s_%06d.png .. %s_%06d.png (%dx%d)\n", MODE_FRAMES, j->prefix, 1, j->prefix,
                MODE_FRAMES, o->cli.width, o->cli.height);
    ancf_free(ext);
    return rc;
}

/* Eigen scene: the elastic mode o->mode (1 by default), amplitude-scaled (study.amplitude x
   the beam length), over the ghosted reference (or the static state it vibrates about). */
static int render_eigen(render_job *j)
{
    app_ctx *ctx = j->ctx;
    const render_opts *o = j->o;
    const ancf_eigen_def *e = &j->def->study.eigen;
    app_solved s;
    int rc = e->about_static ? app_solve_static(ctx, "render", j->def, &s) : app_solved_init(ctx, "render", j->def, &s);
    if (rc != APP_OK) {
        app_solved_free(&s);
        return rc;
    }
    const ancf_model *m = s.model;
    ancf_modal_options mo;
    ancf_modal_options_default(&mo);
    const int want = o->mode > 0 ? o->mode : 1;
    mo.modes = want > e->modes ? want : (e->modes > 0 ? e->modes : 1);
    if (strcmp(e->solver, "dense") == 0) mo.eig.method = ANCF_EIGEN_DENSE;
    else if (strcmp(e->solver, "sparse") == 0) mo.eig.method = ANCF_EIGEN_SPARSE;
    if (e->shift < 0) mo.shift = e->shift;
    if (e->rigid_tolerance > 0) mo.rigid_rtol = e->rigid_tolerance;
    if (e->degenerate_tolerance > 0) mo.degenerate_rtol = e->degenerate_tolerance;
    ancf_modal_result mr;
    memset(&mr, 0, sizeof mr);
    double *q = ancf_calloc((size_t)m->ndof + 1, sizeof *q);
    double *work = ancf_calloc((size_t)m->neq + 1, sizeof *work);
    if (!q || !work) {
        fprintf(ctx->err, "render: out of memory\n");
        rc = APP_FAILED;
        goto done;
    }
    const ancf_status st = ancf_modal_solve(m, e->about_static ? s.q : NULL, e->about_static ? 1.0 : 0.0, &mo, &mr);
    if (st != ANCF_OK) {
        fprintf(ctx->err, "render: vibration modes failed: %s; nothing written\n", ancf_status_str(st));
        rc = APP_FAILED;
        goto done;
    }
    if (want > mr.n_modes) {
        fprintf(ctx->err, "render: --mode %d: the scene has %d elastic modes\n", want, mr.n_modes);
        rc = APP_BAD_INPUT;
        goto done;
    }
    const ancf_modal_mode *g = &mr.modes[want - 1];
    const double *phi = mr.vectors + (size_t)g->first * (size_t)m->neq;
    const double amp = (e->amplitude > 0 ? e->amplitude : 0.05) * m->length;
    ancf_modal_shape(m, e->about_static ? s.u : NULL, phi, amp, work, q);
    rc = render_cli_renderer(ctx, "render", &o->cli, &j->r);
    if (rc != APP_OK) goto done;
    char title[256], sub[512], fb[64], path[4200];
    snprintf(title, sizeof title, "%s: elastic mode %d, %.6g Hz%s", j->def->name, want, g->frequency_hz,
             g->multiplicity > 1 ? " (degenerate pair)" : "");
    snprintf(sub, sizeof sub, "%s, %d elements; about the %s; shape scaled to a largest nodal displacement of %.3g m%s%s",
             describe_formulation(&j->def->formulation, fb, sizeof fb), m->n_elements,
             e->about_static ? "static state" : "reference", amp, o->field != RD_FIELD_NONE ? "; " : "",
             o->field != RD_FIELD_NONE ? rd_field_title(o->field) : "");
    const rd_config cfg = {m, q, e->about_static ? 1.0 : 0.0, NULL};
    if (o->frames) {
        rc = animate_mode(j, m, e->about_static ? s.u : NULL, phi, amp, cfg.load_factor, work, q, title, sub);
        goto done;
    }
    if (j->out_is_file) snprintf(path, sizeof path, "%s.png", j->prefix);
    else snprintf(path, sizeof path, "%s_mode%d.png", j->prefix, want);
    rc = draw_and_write(j, &cfg, 1, o->have_range ? o->range : NULL, NULL, path, title, sub, NULL);
    if (rc == APP_OK) fprintf(ctx->out, "wrote %s (mode %d, %.6g Hz, %dx%d)\n", path, want, g->frequency_hz, o->cli.width, o->cli.height);
done:
    ancf_modal_result_free(&mr);
    ancf_free(work);
    ancf_free(q);
    app_solved_free(&s);
    return rc;
}

/* Path scene: the equilibria at the reported loads overlaid on the ghosted reference. */
static int render_path(render_job *j)
{
    app_ctx *ctx = j->ctx;
    const render_opts *o = j->o;
    app_solved s;
    int rc = app_solved_init(ctx, "render", j->def, &s);
    if (rc != APP_OK) return rc;
    const ancf_model *m = s.model;
    double *q = ancf_calloc((size_t)MAX_OVERLAY * (size_t)m->ndof, sizeof *q);
    double lambda[MAX_OVERLAY];
    rd_config cfg[MAX_OVERLAY];
    char labels[MAX_OVERLAY][64];
    int n = 0;
    if (!q) {
        fprintf(ctx->err, "render: out of memory\n");
        app_solved_free(&s);
        return APP_FAILED;
    }
    rc = app_path_equilibria(ctx, "render", &s, MAX_OVERLAY, q, lambda, &n);
    if (rc == APP_OK && n == 0) {
        fprintf(ctx->err, "render: the path passes none of the loads in study.report_loads; nothing to draw\n");
        rc = APP_FAILED;
    }
    if (rc != APP_OK) {
        fprintf(ctx->err, "render: nothing written\n");
        goto done;
    }
    const double ref = ancf_path_reference_load(j->def);
    for (int i = 0; i < n; i++) {
        snprintf(labels[i], sizeof labels[i], "equilibrium %d at %.4g N", i + 1, lambda[i] * ref);
        cfg[i] = (rd_config){m, q + (size_t)i * (size_t)m->ndof, lambda[i], labels[i]};
    }
    rc = render_cli_renderer(ctx, "render", &o->cli, &j->r);
    if (rc != APP_OK) goto done;
    double common[2];
    const double *range = shared_range(o, cfg, n, common);
    char title[256], sub[512], fb[64], path[4200];
    snprintf(title, sizeof title, "%s: %d equilibria at %.4g N%s%s", j->def->name, n, lambda[0] * ref,
             o->field != RD_FIELD_NONE ? ", " : "", o->field != RD_FIELD_NONE ? rd_field_title(o->field) : "");
    snprintf(sub, sizeof sub, "%s, %d elements; path following (study.report_loads), reference ghosted",
             describe_formulation(&j->def->formulation, fb, sizeof fb), m->n_elements);
    snprintf(path, sizeof path, "%s.png", j->prefix);
    rc = draw_and_write(j, cfg, n, range, NULL, path, title, sub, NULL);
    if (rc == APP_OK) fprintf(ctx->out, "wrote %s (%d equilibria, %dx%d)\n", path, n, o->cli.width, o->cli.height);
done:
    ancf_free(q);
    app_solved_free(&s);
    return rc;
}

/* States of a dynamic run kept for drawing: all output times (frames) or the one closest
   to the requested time (or the last one). */
typedef struct {
    int ndof, all;
    double want;     /* < 0: the last state */
    long n, cap;
    double *q, *t;   /* cap x ndof, cap */
    int failed;      /* out of memory */
} dyn_store;

static void dyn_keep(void *user, const ancf_dyn_state *st)
{
    dyn_store *d = user;
    long k = 0;
    if (d->all) {
        if (d->n >= d->cap) {
            const long cap = d->cap ? 2 * d->cap : 64;
            double *q = ancf_malloc((size_t)cap * (size_t)d->ndof * sizeof *q);
            double *t = ancf_malloc((size_t)cap * sizeof *t);
            if (!q || !t) {
                ancf_free(q);
                ancf_free(t);
                d->failed = 1;
                return;
            }
            if (d->n > 0) {
                memcpy(q, d->q, (size_t)d->n * (size_t)d->ndof * sizeof *q);
                memcpy(t, d->t, (size_t)d->n * sizeof *t);
            }
            ancf_free(d->q);
            ancf_free(d->t);
            d->q = q;
            d->t = t;
            d->cap = cap;
        }
        k = d->n++;
    } else {
        if (d->n > 0 && d->want >= 0 && fabs(st->t - d->want) >= fabs(d->t[0] - d->want)) return;
        d->n = 1;
    }
    memcpy(d->q + (size_t)k * (size_t)d->ndof, st->q, (size_t)d->ndof * sizeof *st->q);
    d->t[k] = st->t;
}

/* Dynamic scene: --frames writes a frame per output time (one view and colour bar for all);
   otherwise the state at --time T (the output time closest to it) or the final state. */
static int render_dynamic(render_job *j)
{
    app_ctx *ctx = j->ctx;
    const render_opts *o = j->o;
    char err[512];
    ancf_model *m = NULL;
    if (ancf_model_build(j->def, &m, err, sizeof err) != ANCF_OK) {
        fprintf(ctx->err, "render: %s\n", err);
        return APP_BAD_INPUT;
    }
    dyn_store d = {m->ndof, o->frames, o->time, 0, 0, NULL, NULL, 0};
    if (!o->frames) {
        d.cap = 1;
        d.q = ancf_calloc((size_t)m->ndof, sizeof *d.q);
        d.t = ancf_calloc(1, sizeof *d.t);
        if (!d.q || !d.t) d.failed = 1;
    }
    int rc = d.failed ? APP_FAILED : APP_OK;
    if (rc == APP_OK) {
        const double t_end = o->time >= 0 ? o->time : 0;
        if (o->time >= 0 && o->time == 0) {
            memcpy(d.q, m->q0, (size_t)m->ndof * sizeof *d.q);
            d.n = 1;
        } else {
            rc = app_run_dynamic(ctx, "render", m, t_end, dyn_keep, &d);
        }
    }
    if (d.failed) {
        fprintf(ctx->err, "render: out of memory for the states\n");
        rc = APP_FAILED;
    }
    if (rc != APP_OK || d.n == 0) {
        fprintf(ctx->err, "render: nothing written\n");
        rc = rc == APP_OK ? APP_FAILED : rc;
        goto done;
    }
    rc = render_cli_renderer(ctx, "render", &o->cli, &j->r);
    if (rc != APP_OK) goto done;
    rd_config *cfg = ancf_calloc((size_t)d.n, sizeof *cfg);
    if (!cfg) {
        fprintf(ctx->err, "render: out of memory\n");
        rc = APP_FAILED;
        goto done;
    }
    for (long i = 0; i < d.n; i++) cfg[i] = (rd_config){m, d.q + (size_t)i * (size_t)m->ndof, 1.0, NULL};
    double common[2], box[4];
    const double *range = o->have_range ? o->range : NULL;
    const double *fbox = NULL;
    if (o->frames) { /* one view and one colour bar for the whole animation */
        rd_beam_view v;
        rd_beam_view_defaults(&v);
        v.configs = cfg;
        v.n_configs = (int)d.n;
        v.field = o->field;
        rd_beam_bounds(&v, box);
        fbox = box;
        range = shared_range(o, cfg, (int)d.n, common);
    }
    char title[256], sub[512], fb[64], path[4200];
    const ancf_dynamic_def *dd = &j->def->study.dynamic;
    static const char *const integ[] = {"trapezoidal", "generalized-alpha", "explicit"};
    snprintf(sub, sizeof sub, "%s, %d elements; %s, dt %.3g s%s%s",
             describe_formulation(&j->def->formulation, fb, sizeof fb), m->n_elements,
             integ[dd->integrator >= 0 && dd->integrator < 3 ? dd->integrator : 0], dd->dt,
             o->field != RD_FIELD_NONE ? "; " : "", o->field != RD_FIELD_NONE ? rd_field_title(o->field) : "");
    app_progress bar;
    if (o->frames) app_progress_begin(&bar, ctx->err, "frames");
    for (long i = 0; i < d.n && rc == APP_OK; i++) {
        if (o->frames && app_interrupted()) {
            fprintf(ctx->err, "render: interrupted after %ld of %ld frames\n", i, d.n);
            rc = APP_FAILED;
            break;
        }
        snprintf(j->time, sizeof j->time, "%.9g", d.t[i]);
        snprintf(title, sizeof title, "%s: t = %.4f s", j->def->name, d.t[i]);
        if (o->frames) snprintf(path, sizeof path, "%s_%06ld.png", j->prefix, i + 1);
        else snprintf(path, sizeof path, "%s.png", j->prefix);
        rc = draw_and_write(j, &cfg[i], 1, range, fbox, path, title, sub, NULL);
        if (o->frames) app_progress_update(&bar, (double)(i + 1) / (double)d.n, i + 1, NULL);
    }
    if (o->frames) app_progress_end(&bar);
    if (rc == APP_OK) {
        if (o->frames)
            fprintf(ctx->out, "wrote %ld frames %s_%06d.png .. %s_%06ld.png (%dx%d)\n", d.n, j->prefix, 1, j->prefix,
                    d.n, o->cli.width, o->cli.height);
        else
            fprintf(ctx->out, "wrote %s (t = %.6g s, %dx%d)\n", path, d.t[0], o->cli.width, o->cli.height);
    }
    ancf_free(cfg);
done:
    ancf_free(d.q);
    ancf_free(d.t);
    ancf_model_free(m);
    return rc;
}

int cmd_render(app_ctx *ctx, int argc, char **argv)
{
    render_opts o;
    char **rest = ancf_calloc((size_t)argc + 1, sizeof *rest);
    if (!rest) return APP_FAILED;
    int n_rest = 0;
    scene_args a;
    ancf_scene_def def;
    int rc = parse(ctx, argc, argv, &o, rest, &n_rest);
    if (rc == APP_OK) rc = scene_args_parse(ctx, "render", n_rest, rest, &a);
    if (rc == APP_OK) rc = render_cli_check_out(ctx, "render", o.out);
    if (rc == APP_OK) rc = scene_args_load(ctx, &a, &def);
    if (rc != APP_OK) {
        ancf_free(rest);
        return rc;
    }
    render_job j;
    memset(&j, 0, sizeof j);
    j.ctx = ctx;
    j.a = &a;
    j.o = &o;
    j.def = &def;
    j.out_is_file = render_cli_is_file(o.out);
    if (j.out_is_file) {
        snprintf(j.prefix, sizeof j.prefix, "%.*s", (int)(strlen(o.out) - 4), o.out);
    } else {
        char name[ANCF_NAME_MAX];
        render_cli_safe_name(def.name, name, sizeof name);
        const size_t len = strlen(o.out);
        snprintf(j.prefix, sizeof j.prefix, "%s%s%s%s%s", o.out, len && o.out[len - 1] == '/' ? "" : "/", name,
                 o.overlay ? "_overlay" : "", o.field != RD_FIELD_NONE ? "_" : "");
        if (o.field != RD_FIELD_NONE) {
            const size_t pl = strlen(j.prefix);
            snprintf(j.prefix + pl, sizeof j.prefix - pl, "%s", rd_field_name(o.field));
        }
    }
    const ancf_study_type ty = def.study.type;
    if (o.mode && ty != ANCF_STUDY_EIGEN) {
        fprintf(ctx->err, "render: --mode is for eigen studies\n");
        rc = APP_BAD_INPUT;
    } else if (o.time >= 0 && ty != ANCF_STUDY_DYNAMIC) {
        fprintf(ctx->err, "render: --time is for dynamic studies\n");
        rc = APP_BAD_INPUT;
    } else if ((o.frames && ty == ANCF_STUDY_PATH) || (o.overlay && ty == ANCF_STUDY_EIGEN)) {
        fprintf(ctx->err, "render: --frames is for static, dynamic and eigen studies, --overlay for static ones\n");
        rc = APP_BAD_INPUT;
    } else if (o.overlay && ty == ANCF_STUDY_DYNAMIC) {
        fprintf(ctx->err, "render: --overlay is for static studies (use --frames or --time)\n");
        rc = APP_BAD_INPUT;
    }
    if (rc != APP_OK) {
        ancf_free(rest);
        return rc;
    }
    switch (ty) {
    case ANCF_STUDY_STATIC: j.study = "static"; rc = render_static(&j); break;
    case ANCF_STUDY_PATH: j.study = "path"; rc = render_path(&j); break;
    case ANCF_STUDY_EIGEN: j.study = "eigen"; rc = render_eigen(&j); break;
    case ANCF_STUDY_DYNAMIC: j.study = "dynamic"; rc = render_dynamic(&j); break;
    default:
        fprintf(ctx->err, "render: unknown study type\n");
        rc = APP_BAD_INPUT;
        break;
    }
    rd_renderer_free(j.r);
    ancf_free(rest);
    return rc;
}
