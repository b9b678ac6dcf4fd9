/* Sweeps of a scene for the study commands: argument parsing, variants, CSV and chart output. */
#include "study_sweep.h"

#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <unistd.h>

#include "atomic_file.h"
#include "core/alloc.h"

int sweep_list_int(const char *text, int *out, int max, int *n)
{
    *n = 0;
    const char *p = text;
    while (*p) {
        char *end;
        const long v = strtol(p, &end, 10);
        if (end == p || v < 1 || v > 1000000 || *n >= max || (*end != ',' && *end != '\0')) return 0;
        out[(*n)++] = (int)v;
        p = *end == ',' ? end + 1 : end;
        if (*end == ',' && *p == '\0') return 0;
    }
    return *n > 0;
}

int sweep_list_double(const char *text, double *out, int max, int *n)
{
    *n = 0;
    const char *p = text;
    while (*p) {
        char *end;
        const double v = strtod(p, &end);
        if (end == p || !(v > 0) || v > 1e30 || *n >= max || (*end != ',' && *end != '\0')) return 0;
        out[(*n)++] = v;
        p = *end == ',' ? end + 1 : end;
        if (*end == ',' && *p == '\0') return 0;
    }
    return *n > 0;
}

/* Splits a comma-separated list of names from allowed[] into out (pointers into allowed). */
static int name_list(app_ctx *ctx, const char *cmd, const char *opt, const char *text, const char *const *allowed,
                     const char **out, int max, int *n)
{
    *n = 0;
    char buf[256];
    snprintf(buf, sizeof buf, "%s", text);
    char *save = NULL;
    for (char *t = strtok_r(buf, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
        int found = -1;
        for (int k = 0; allowed[k]; k++)
            if (strcmp(t, allowed[k]) == 0) found = k;
        if (found < 0 || *n >= max) {
            fprintf(ctx->err, "%s: %s: %s '%s'; expected a list of:", cmd, opt, found < 0 ? "unknown" : "too many",
                    t);
            for (int k = 0; allowed[k]; k++) fprintf(ctx->err, " %s", allowed[k]);
            fprintf(ctx->err, "\n");
            return 0;
        }
        out[(*n)++] = allowed[found];
    }
    if (*n == 0) fprintf(ctx->err, "%s: %s: expected a comma-separated list\n", cmd, opt);
    return *n > 0;
}

static const char *const k_forms[] = {"proposed", "berzeri-shabana", "st-venant-kirchhoff", NULL};
static const char *const k_integrators[] = {"trapezoidal", "generalized-alpha", "explicit", NULL};
static const char *const k_solvers[] = {"default", "cholmod", "klu", "umfpack", "dense", NULL};

int sweep_parse(app_ctx *ctx, const char *cmd, int argc, char **argv, sweep_args *s)
{
    memset(s, 0, sizeof *s);
    s->ctx = ctx;
    snprintf(s->cmd, sizeof s->cmd, "%s", cmd);
    s->min_time = 0.2;
    render_cli_defaults(&s->cli);
    char **rest = ancf_calloc((size_t)argc + 1, sizeof *rest);
    if (!rest) return APP_FAILED;
    int rc = APP_OK, n_rest = 0;
    for (int i = 0; i < argc && rc == APP_OK; i++) {
        const char *o = argv[i];
        const int r = render_cli_option(ctx, cmd, argc, argv, &i, &s->cli);
        if (r < 0) rc = APP_BAD_INPUT;
        if (r != 0) continue;
        const int has = i + 1 < argc;
        const char *v = has ? argv[i + 1] : NULL;
        int ok = 1;
        if (strcmp(o, "--quantity") == 0 && has) {
            ok = ancf_quantity_parse(v, &s->q);
            if (!ok) fprintf(ctx->err, "%s: --quantity %s: expected one of %s\n", cmd, v, ANCF_QUANTITY_NAMES);
            s->has_quantity = 1;
            i++;
            rc = ok ? APP_OK : APP_BAD_INPUT;
            continue;
        } else if (strcmp(o, "--elements") == 0 && has) {
            ok = sweep_list_int(v, s->elements, SWEEP_MAX_RES, &s->n_elements);
            if (!ok)
                fprintf(ctx->err, "%s: --elements %s: expected a comma-separated list of at most %d positive counts\n",
                        cmd, v, SWEEP_MAX_RES);
        } else if (strcmp(o, "--dt") == 0 && has) {
            ok = sweep_list_double(v, s->dt, SWEEP_MAX_RES, &s->n_dt);
            if (!ok)
                fprintf(ctx->err, "%s: --dt %s: expected a comma-separated list of at most %d positive steps (s)\n",
                        cmd, v, SWEEP_MAX_RES);
        } else if (strcmp(o, "--targets") == 0 && has) {
            ok = sweep_list_double(v, s->targets, 8, &s->n_targets);
            if (!ok) fprintf(ctx->err, "%s: --targets %s: expected a comma-separated list of at most 8 errors\n", cmd, v);
        } else if (strcmp(o, "--formulations") == 0 && has) {
            ok = name_list(ctx, cmd, o, v, k_forms, s->forms, 3, &s->n_forms);
        } else if (strcmp(o, "--integrators") == 0 && has) {
            ok = name_list(ctx, cmd, o, v, k_integrators, s->integrators, 3, &s->n_integrators);
        } else if (strcmp(o, "--solvers") == 0 && has) {
            ok = name_list(ctx, cmd, o, v, k_solvers, s->solvers, 5, &s->n_solvers);
        } else if ((strcmp(o, "--time") == 0 || strcmp(o, "--min-time") == 0) && has) {
            char *end;
            const double t = strtod(v, &end);
            ok = end != v && *end == '\0' && t > 0 && t < 1e9;
            if (!ok) fprintf(ctx->err, "%s: %s %s: expected a positive number of seconds\n", cmd, o, v);
            if (strcmp(o, "--time") == 0) s->t_end = t;
            else s->min_time = t;
        } else if (strcmp(o, "--repeat") == 0 && has) {
            char *end;
            const long k = strtol(v, &end, 10);
            ok = end != v && *end == '\0' && k >= 1 && k <= 50;
            if (!ok) fprintf(ctx->err, "%s: --repeat %s: expected an integer from 1 to 50\n", cmd, v);
            s->repeat = (int)k;
        } else if ((strcmp(o, "--out") == 0 || strcmp(o, "-o") == 0) && has) {
            snprintf(s->out_buf, sizeof s->out_buf, "%s", v);
            const size_t len = strlen(s->out_buf);
            if (len > 4 && (strcmp(s->out_buf + len - 4, ".png") == 0 || strcmp(s->out_buf + len - 4, ".csv") == 0))
                s->out_buf[len - 4] = '\0';
            s->out = s->out_buf;
        } else if (strcmp(o, "--json") == 0) {
            s->json = 1;
            continue;
        } else if (strcmp(o, "--set") == 0 || strcmp(o, "-s") == 0 || strncmp(o, "--set=", 6) == 0 || o[0] != '-') {
            rest[n_rest++] = argv[i];
            if ((strcmp(o, "--set") == 0 || strcmp(o, "-s") == 0) && has) rest[n_rest++] = argv[++i];
            continue;
        } else {
            fprintf(ctx->err, "%s: unknown option '%s' (or it lacks its value)\n", cmd, o);
            ok = 0;
        }
        if (!ok) rc = APP_BAD_INPUT;
        i++; /* the option's value */
    }
    if (rc == APP_OK) rc = scene_args_parse(ctx, cmd, n_rest, rest, &s->a);
    ancf_free(rest);
    if (rc == APP_OK && s->out) {
        char png[4096];
        snprintf(png, sizeof png, "%s.png", s->out);
        rc = render_cli_check_out(ctx, cmd, png);
    }
    if (rc == APP_OK) rc = scene_args_load(ctx, &s->a, &s->base);
    if (rc == APP_OK && s->has_quantity) {
        char why[160];
        if (!app_quantity_fits(&s->q, &s->base, why, sizeof why)) {
            fprintf(ctx->err, "%s: --quantity: %s; the scene's study is %s\n", cmd, why,
                    (const char *[]){"static", "path", "eigen", "dynamic"}[s->base.study.type]);
            rc = APP_BAD_INPUT;
        }
    }
    if (rc == APP_OK && s->n_integrators && s->base.study.type != ANCF_STUDY_DYNAMIC) {
        fprintf(ctx->err, "%s: --integrators needs a dynamic scene\n", cmd);
        rc = APP_BAD_INPUT;
    }
    if (rc == APP_OK && (s->n_dt || s->t_end > 0) && s->base.study.type != ANCF_STUDY_DYNAMIC) {
        fprintf(ctx->err, "%s: --dt and --time need a dynamic scene\n", cmd);
        rc = APP_BAD_INPUT;
    }
    return rc;
}

int sweep_variants(const sweep_args *s, sweep_variant *v, int max)
{
    int n = 0;
    const int nf = s->n_forms ? s->n_forms : 1, ni = s->n_integrators ? s->n_integrators : 1,
              ns = s->n_solvers ? s->n_solvers : 1;
    for (int f = 0; f < nf; f++)
        for (int i = 0; i < ni; i++)
            for (int k = 0; k < ns && n < max; k++) {
                sweep_variant *x = &v[n++];
                x->formulation = s->n_forms ? s->forms[f] : NULL;
                x->integrator = s->n_integrators ? s->integrators[i] : NULL;
                x->solver = s->n_solvers ? s->solvers[k] : NULL;
                x->label[0] = '\0';
                const char *parts[3] = {x->formulation, x->integrator, x->solver};
                for (int j = 0; j < 3; j++)
                    if (parts[j]) {
                        const size_t len = strlen(x->label);
                        snprintf(x->label + len, sizeof x->label - len, "%s%s", len ? ", " : "", parts[j]);
                    }
                if (!x->label[0]) snprintf(x->label, sizeof x->label, "%.80s", s->base.name);
            }
    return n;
}

int sweep_load(const sweep_args *s, const sweep_variant *v, int elements, double dt, ancf_scene_def *def)
{
    scene_args b = s->a;
    char buf[7][96];
    int k = 0;
    if (v && v->formulation) snprintf(buf[k++], sizeof buf[0], "beam.formulation=%s", v->formulation);
    if (v && v->integrator) snprintf(buf[k++], sizeof buf[0], "study.integrator=%s", v->integrator);
    if (v && v->solver) snprintf(buf[k++], sizeof buf[0], "study.linear_solver=%s", v->solver);
    if (elements > 0) snprintf(buf[k++], sizeof buf[0], "beam.elements=%d", elements);
    if (dt > 0) snprintf(buf[k++], sizeof buf[0], "study.dt=%.17g", dt);
    if (s->t_end > 0) snprintf(buf[k++], sizeof buf[0], "study.t_end=%.17g", s->t_end);
    if (s->base.accuracy.given || s->base.accuracy.unused) snprintf(buf[k++], sizeof buf[0], "accuracy=null");
    if (b.n_overrides + k > APP_MAX_OVERRIDES) {
        fprintf(s->ctx->err, "%s: too many --set options\n", s->cmd);
        return APP_BAD_INPUT;
    }
    for (int i = 0; i < k; i++) b.overrides[b.n_overrides++] = buf[i];
    return scene_args_load(s->ctx, &b, def);
}

typedef struct {
    int (*writer)(FILE *f, const void *user);
    const void *user;
} csv_job;

static int csv_relay(FILE *f, const void *user)
{
    const csv_job *j = user;
    return j->writer(f, j->user);
}

int sweep_write_csv(const sweep_args *s, int (*writer)(FILE *f, const void *user), const void *user)
{
    if (!s->out) return APP_OK;
    char path[4096], err[4200];
    snprintf(path, sizeof path, "%s.csv", s->out);
    const csv_job j = {writer, user};
    if (!app_write_atomic(path, csv_relay, &j, err, sizeof err)) {
        fprintf(s->ctx->err, "%s: %s\n", s->cmd, err);
        return APP_FAILED;
    }
    fprintf(s->json ? s->ctx->err : s->ctx->out, "wrote %s\n", path);
    return APP_OK;
}

int sweep_write_chart(const sweep_args *s, const char *kind, const rd_plot *p)
{
    if (!s->out) return APP_OK;
    char path[4096];
    snprintf(path, sizeof path, "%s.png", s->out);
    rd_renderer *r = NULL;
    int rc = render_cli_renderer(s->ctx, s->cmd, &s->cli, &r);
    if (rc != APP_OK) return rc;
    char err[512];
    if (rd_draw_plot(r, p, err, sizeof err) != ANCF_OK) {
        fprintf(s->ctx->err, "%s: %s\n", s->cmd, err);
        rd_renderer_free(r);
        return APP_FAILED;
    }
    const rd_png_text meta[] = {{"Title", p->title},
                                {"scene", s->base.name},
                                {"source", s->a.scene ? s->a.scene : "(default scene)"},
                                {"study", kind}};
    rc = render_cli_write(s->ctx, s->cmd, r, path, meta, 4, s->cli.png_level);
    if (rc == APP_OK) fprintf(s->json ? s->ctx->err : s->ctx->out, "wrote %s (%dx%d)\n", path, s->cli.width, s->cli.height);
    rd_renderer_free(r);
    return rc;
}

void sweep_machine(char *buf, size_t n)
{
    char model[128] = "unknown CPU";
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (f) {
        char line[256];
        while (fgets(line, sizeof line, f))
            if (strncmp(line, "model name", 10) == 0) {
                const char *c = strchr(line, ':');
                if (c) {
                    c++;
                    while (*c == ' ') c++;
                    snprintf(model, sizeof model, "%.*s", (int)strcspn(c, "\n"), c);
                }
                break;
            }
        fclose(f);
    }
    struct utsname u;
    const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    if (uname(&u) == 0) snprintf(buf, n, "%s, %ld CPUs, %s %s", model, cpus, u.sysname, u.release);
    else snprintf(buf, n, "%s, %ld CPUs", model, cpus);
}
