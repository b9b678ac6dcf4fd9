/* REPL session state: loading, settings re-validated as a whole, model, state, static solver. */
#include "session.h"

#include "accuracy.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "io/scene_io.h"
#include "io/scene_save.h"

static char *dup_str(const char *s)
{
    const size_t n = strlen(s) + 1;
    char *d = ancf_malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

/* Reads a whole (already validated) scene file. */
static char *read_text(const char *path, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    size_t len = 0, cap = 16384;
    char *buf = ancf_malloc(cap + 1);
    while (buf) {
        len += fread(buf + len, 1, cap - len, f);
        if (len < cap) break;
        char *grown = ancf_malloc(2 * cap + 1);
        if (grown) memcpy(grown, buf, len);
        ancf_free(buf);
        buf = grown;
        cap *= 2;
    }
    const int bad = ferror(f);
    fclose(f);
    if (!buf || bad) {
        snprintf(err, errlen, "%s: cannot read: %s", path, buf ? strerror(EIO) : "out of memory");
        ancf_free(buf);
        return NULL;
    }
    buf[len] = '\0';
    return buf;
}

const char *session_source(const app_session *s) { return s->path ? s->path : "(default scene)"; }

static void free_solver(app_session *s)
{
    session_stop_stepping(s);
    if (s->nw_ready) ancf_newton_free(&s->nw);
    s->nw_ready = 0;
    s->has_result = 0;
}

/* A candidate scene: everything a commit replaces. */
typedef struct {
    char *path, *text;
    ancf_scene_def def;
    ancf_model *model;
    double *u, *q;
    char sizing[256];
} candidate;

static void candidate_free(candidate *c)
{
    ancf_free(c->path);
    ancf_free(c->text);
    ancf_model_free(c->model);
    ancf_free(c->u);
    ancf_free(c->q);
    memset(c, 0, sizeof *c);
}

/* The scene's accuracy key: chooses beam.elements (or study.dt) as `run` does, silently, and
   notes the choice in c->sizing. 0 with the reason in err when the tolerance is not reached. */
static int size_accuracy(candidate *c, const char *source, char *err, size_t errlen)
{
    app_accuracy_report *r = ancf_malloc(sizeof *r);
    if (!r) {
        snprintf(err, errlen, "%s: out of memory", source);
        return 0;
    }
    const int ok = app_accuracy_size(&c->def, r) == APP_OK;
    char qn[32];
    ancf_quantity_name(&c->def.accuracy.quantity, qn, sizeof qn);
    if (!ok) snprintf(err, errlen, "%s: accuracy: %s", source, r->why);
    else if (r->size_dt)
        snprintf(c->sizing, sizeof c->sizing, "accuracy: dt = %.6g s (estimated %s error %.3g, order %.3g; %d runs, %.3f s)",
                 r->dt, qn, r->estimate, r->order, r->n_runs, r->wall_s);
    else
        snprintf(c->sizing, sizeof c->sizing, "accuracy: %d elements (estimated %s error %.3g, order %.3g; %d runs, %.3f s)",
                 r->chosen, qn, r->estimate, r->order, r->n_runs, r->wall_s);
    ancf_free(r);
    return ok;
}

/* Validates text (from path, NULL = default) with settings and builds the model into c,
   which takes text over (freed on failure too). */
static int build(candidate *c, const char *path, char *text, const char *const *settings, int n, char *err,
                 size_t errlen)
{
    memset(c, 0, sizeof *c);
    c->text = text;
    const char *source = path ? path : "(default scene)";
    if (path && !(c->path = dup_str(path))) goto nomem;
    if (ancf_scene_load_string(text, source, settings, n, &c->def, err, errlen) != ANCF_OK) goto fail;
    if (c->def.accuracy.given && !size_accuracy(c, source, err, errlen)) goto fail;
    char merr[512];
    if (ancf_model_build(&c->def, &c->model, merr, sizeof merr) != ANCF_OK) {
        snprintf(err, errlen, "%s: %s", source, merr);
        goto fail;
    }
    c->u = ancf_calloc((size_t)c->model->neq + 1, sizeof *c->u);
    c->q = ancf_calloc((size_t)c->model->ndof + 1, sizeof *c->q);
    if (!c->u || !c->q) goto nomem;
    return APP_OK;
nomem:
    snprintf(err, errlen, "%s: out of memory", source);
fail:
    candidate_free(c);
    return APP_BAD_INPUT;
}

/* Installs c (and the settings list new_settings[0..n), whose strings the session takes). */
static void commit(app_session *s, candidate *c, char **new_settings, int n)
{
    free_solver(s);
    ancf_free(s->path);
    ancf_free(s->text);
    ancf_model_free(s->model);
    ancf_free(s->u);
    ancf_free(s->q);
    for (int i = 0; i < s->n_settings; i++) {
        int kept = 0;
        for (int j = 0; j < n; j++) kept |= new_settings[j] == s->settings[i];
        if (!kept) ancf_free(s->settings[i]);
    }
    for (int j = 0; j < n; j++) s->settings[j] = new_settings[j];
    s->n_settings = n;
    s->path = c->path;
    s->text = c->text;
    s->def = c->def;
    memcpy(s->sizing, c->sizing, sizeof s->sizing);
    s->model = c->model;
    s->u = c->u;
    s->q = c->q;
    memset(c, 0, sizeof *c);
    s->scene_gen++;
    session_reset_state(s);
}

/* The text of the scene at path (NULL: the default), validated first by the loader so that
   file errors read as they do for `ancf run`. */
static char *source_text(const char *path, char *err, size_t errlen)
{
    if (!path) return dup_str(ancf_default_scene_json);
    ancf_scene_def probe;
    if (ancf_scene_load_file(path, NULL, 0, &probe, err, errlen) != ANCF_OK) return NULL;
    return read_text(path, err, errlen);
}

int session_open(app_session *s, const char *path, char *err, size_t errlen)
{
    memset(s, 0, sizeof *s);
    return session_load(s, path, err, errlen);
}

void session_close(app_session *s)
{
    free_solver(s);
    for (int i = 0; i < s->n_settings; i++) ancf_free(s->settings[i]);
    ancf_free(s->path);
    ancf_free(s->text);
    ancf_model_free(s->model);
    ancf_free(s->u);
    ancf_free(s->q);
    memset(s, 0, sizeof *s);
}

int session_load(app_session *s, const char *path, char *err, size_t errlen)
{
    char *text = source_text(path, err, errlen);
    if (!text) return APP_BAD_INPUT;
    candidate c;
    if (build(&c, path, text, NULL, 0, err, errlen) != APP_OK) return APP_BAD_INPUT;
    commit(s, &c, NULL, 0);
    return APP_OK;
}

int session_reload(app_session *s, char *err, size_t errlen)
{
    char *text = source_text(s->path, err, errlen);
    if (!text) return APP_BAD_INPUT;
    candidate c;
    if (build(&c, s->path, text, (const char *const *)s->settings, s->n_settings, err, errlen) != APP_OK)
        return APP_BAD_INPUT;
    char *keep[SESSION_MAX_SETTINGS];
    const int n = s->n_settings;
    memcpy(keep, s->settings, (size_t)n * sizeof *keep);
    commit(s, &c, keep, n);
    return APP_OK;
}

/* 1 when the setting "p=v" is for path or for something below it. */
static int setting_under(const char *setting, const char *path)
{
    const size_t n = strlen(path);
    if (strncmp(setting, path, n) != 0) return 0;
    const char c = setting[n];
    return c == '=' || c == '.' || c == '[';
}

/* The loader says "--set PATH: ..." for a value from an override; the REPL's word is set.
   A problem it finds elsewhere in the scene (one the setting causes) gets "set PATH: " first. */
static void retag(char *err, size_t errlen, const char *path)
{
    const size_t len = strlen(err);
    if (len >= 6 && strncmp(err, "--set ", 6) == 0) {
        memmove(err, err + 2, len - 1); /* the text after "--" and its NUL */
    } else if (strncmp(err, "set", 3) != 0) {
        char copy[1024];
        snprintf(copy, sizeof copy, "%s", err);
        snprintf(err, errlen, "set %s: %s", path, copy);
    }
}

int session_set(app_session *s, const char *path, const char *value, char *err, size_t errlen)
{
    if (!path[0] || strchr(path, '=')) {
        snprintf(err, errlen, "set: '%s' is not a JSON path (e.g. beam.elements, loads[0].value)", path);
        return APP_BAD_INPUT;
    }
    char *list[SESSION_MAX_SETTINGS];
    int n = 0;
    for (int i = 0; i < s->n_settings; i++)
        if (!setting_under(s->settings[i], path)) list[n++] = s->settings[i];
    if (n >= SESSION_MAX_SETTINGS) {
        snprintf(err, errlen, "set: too many settings (at most %d); 'save' the scene and 'load' it",
                 SESSION_MAX_SETTINGS);
        return APP_BAD_INPUT;
    }
    const size_t len = strlen(path) + strlen(value) + 2;
    char *setting = ancf_malloc(len);
    if (!setting) {
        snprintf(err, errlen, "set: out of memory");
        return APP_BAD_INPUT;
    }
    snprintf(setting, len, "%s=%s", path, value);
    list[n++] = setting;
    char *text = dup_str(s->text);
    candidate c;
    if (!text || build(&c, s->path, text, (const char *const *)list, n, err, errlen) != APP_OK) {
        if (!text) snprintf(err, errlen, "set: out of memory");
        retag(err, errlen, path);
        ancf_free(setting);
        return APP_BAD_INPUT;
    }
    commit(s, &c, list, n);
    return APP_OK;
}

int session_unset(app_session *s, const char *path, char *err, size_t errlen)
{
    char *list[SESSION_MAX_SETTINGS];
    int n = 0;
    for (int i = 0; i < s->n_settings; i++)
        if (!setting_under(s->settings[i], path)) list[n++] = s->settings[i];
    if (n == s->n_settings) {
        snprintf(err, errlen, "unset: no setting of '%s' (see 'show settings')", path);
        return APP_BAD_INPUT;
    }
    char *text = dup_str(s->text);
    candidate c;
    if (!text || build(&c, s->path, text, (const char *const *)list, n, err, errlen) != APP_OK) {
        if (!text) snprintf(err, errlen, "unset: out of memory");
        retag(err, errlen, path);
        return APP_BAD_INPUT;
    }
    commit(s, &c, list, n);
    return APP_OK;
}

int session_def_with(const app_session *s, const char *const *extra, int n, ancf_scene_def *def, char *err,
                     size_t errlen)
{
    const char *list[2 * SESSION_MAX_SETTINGS];
    int k = 0;
    for (int i = 0; i < s->n_settings; i++) list[k++] = s->settings[i];
    for (int i = 0; i < n && k < 2 * SESSION_MAX_SETTINGS; i++) list[k++] = extra[i];
    return ancf_scene_load_string(s->text, session_source(s), list, k, def, err, errlen) == ANCF_OK ? APP_OK
                                                                                                 : APP_BAD_INPUT;
}

char *session_emit(const app_session *s, const char *path, char *err, size_t errlen)
{
    char *out = NULL;
    if (ancf_scene_emit(s->text, session_source(s), (const char *const *)s->settings, s->n_settings, path, &out, err,
                        errlen) != ANCF_OK)
        return NULL;
    return out;
}

void session_paths(const app_session *s, void (*fn)(void *user, const char *path, int is_container), void *user)
{
    ancf_scene_paths(s->text, (const char *const *)s->settings, s->n_settings, fn, user);
}

ancf_newton *session_newton(app_session *s, char *err, size_t errlen)
{
    if (s->nw_ready) return &s->nw;
    const ancf_linsolver_ops *ops = ancf_linsolver_find(s->def.study.linear_solver);
    ancf_status st = ancf_newton_init(&s->nw, s->model, ops);
    if (st != ANCF_OK) {
        snprintf(err, errlen, "cannot set up the solver: %s", ancf_status_str(st));
        return NULL;
    }
    s->nw_ready = 1;
    return &s->nw;
}

void session_stop_stepping(app_session *s)
{
    if (s->stepping) ancf_static_stepper_free(&s->stepper);
    s->stepping = 0;
}

void session_reset_state(app_session *s)
{
    session_stop_stepping(s);
    s->has_result = 0;
    if (s->model) memset(s->u, 0, (size_t)s->model->neq * sizeof *s->u);
    s->lambda = 0.0;
    session_state_changed(s, "reference");
}

void session_state_changed(app_session *s, const char *label)
{
    if (s->model) ancf_model_expand(s->model, s->u, s->q);
    snprintf(s->state, sizeof s->state, "%s", label);
    s->state_gen++;
}

app_session *session_get(app_ctx *ctx, const char *cmd)
{
    if (ctx->session) return ctx->session;
    fprintf(ctx->err,
            "%s: a REPL command: start the REPL with 'ancf' (or 'ancf SCENE.json') and type it there, or "
            "run 'ancf -c \"%s ...\"'\n",
            cmd, cmd);
    return NULL;
}
