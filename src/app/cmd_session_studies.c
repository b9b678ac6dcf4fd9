/* REPL commands that run a whole study on the session's scene: eigen [K] [reference|static],
   path, run [until T], and `solve` for path, eigen and dynamic scenes. Each builds the
   session's scene with its settings (plus the command's own study keys) into a model of its
   own and reports through the batch study runners (study.h). The session's state (what
   print, probe, export and save use) stays the static state of solve/step: these studies
   only report. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "fem/model.h"
#include "scene_args.h"
#include "session.h"
#include "study.h"

#define ERRLEN 1024

typedef int (*study_fn)(app_ctx *ctx, const scene_args *a, ancf_model *m);

static const char *type_name(ancf_study_type t)
{
    switch (t) {
    case ANCF_STUDY_STATIC: return "static";
    case ANCF_STUDY_PATH: return "path";
    case ANCF_STUDY_EIGEN: return "eigen";
    case ANCF_STUDY_DYNAMIC: return "dynamic";
    }
    return "?";
}

/* Runs fn on a model built from the session's scene with its settings and then extra[0..n)
   ("json.path=value"). Returns fn's status, or APP_BAD_INPUT when the scene with the extra
   keys does not validate or build (the message on ctx->err, prefixed with cmd). */
static int run_on_session(app_ctx *ctx, app_session *s, const char *cmd, const char *const *extra, int n,
                          study_fn fn)
{
    char err[ERRLEN];
    ancf_scene_def def;
    if (session_def_with(s, extra, n, &def, err, sizeof err) != APP_OK) {
        fprintf(ctx->err, "%s: %s\n", cmd, err);
        return APP_BAD_INPUT;
    }
    ancf_model *m = NULL;
    if (ancf_model_build(&def, &m, err, sizeof err) != ANCF_OK) {
        fprintf(ctx->err, "%s: %s\n", cmd, err);
        return APP_BAD_INPUT;
    }
    scene_args a;
    memset(&a, 0, sizeof a);
    const int rc = fn(ctx, &a, m);
    ancf_model_free(m);
    return rc;
}

int session_solve_study(app_ctx *ctx, app_session *s)
{
    switch (s->def.study.type) {
    case ANCF_STUDY_PATH: return run_on_session(ctx, s, "solve", NULL, 0, study_run_path);
    case ANCF_STUDY_EIGEN: return run_on_session(ctx, s, "solve", NULL, 0, study_run_eigen);
    case ANCF_STUDY_DYNAMIC: return run_on_session(ctx, s, "solve", NULL, 0, study_run_dynamic);
    case ANCF_STUDY_STATIC: break;
    }
    fprintf(ctx->err, "solve: the scene's study is '%s'\n", type_name(s->def.study.type));
    return APP_BAD_INPUT;
}

/* 1 when the session's state is the converged static solution at load factor 1. */
static int at_static_solution(const app_session *s)
{
    return s->has_result && s->result.converged && fabs(s->lambda - 1.0) < 1e-12;
}

int cmd_eigen(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "eigen");
    if (!s) return APP_BAD_INPUT;
    long k = 0;
    int about = -1; /* -1: as the state says; 0 reference; 1 static */
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "reference") == 0 && about < 0) {
            about = 0;
        } else if (strcmp(argv[i], "static") == 0 && about < 0) {
            about = 1;
        } else if (k == 0 && strchr("0123456789+-.", argv[i][0]) && argv[i][0] != '\0') {
            char *end = NULL;
            errno = 0;
            k = strtol(argv[i], &end, 10);
            if (*end != '\0' || errno == ERANGE || k < 1 || k > 200) {
                fprintf(ctx->err, "eigen: K must be an integer from 1 to 200, got '%s'\n", argv[i]);
                return APP_BAD_INPUT;
            }
        } else {
            fprintf(ctx->err, "eigen: unexpected '%s' (usage: eigen [K] [reference|static])\n", argv[i]);
            return APP_BAD_INPUT;
        }
    }
    if (about < 0) /* the eigen scene's own choice; else about the current state if it is the static solution */
        about = s->def.study.type == ANCF_STUDY_EIGEN ? s->def.study.eigen.about_static : at_static_solution(s);
    char study[320], modes[64];
    const char *extra[3];
    int n = 0;
    const ancf_study_def *sd = &s->def.study;
    if (sd->type == ANCF_STUDY_STATIC) { /* the static keys serve the static solution (about static) */
        snprintf(study, sizeof study,
                 "study={\"type\": \"eigen\", \"load_steps\": %d, \"tolerance\": %.17g, \"max_iterations\": %d, "
                 "\"linear_solver\": \"%s\"}",
                 sd->load_steps, sd->tolerance, sd->max_iterations, sd->linear_solver);
        extra[n++] = study;
    } else if (sd->type != ANCF_STUDY_EIGEN) { /* a path or dynamic study's keys do not apply */
        snprintf(study, sizeof study, "study={\"type\": \"eigen\", \"linear_solver\": \"%s\"}", sd->linear_solver);
        extra[n++] = study;
    }
    extra[n++] = about ? "study.about=static" : "study.about=reference";
    if (k > 0) {
        snprintf(modes, sizeof modes, "study.modes=%ld", k);
        extra[n++] = modes;
    }
    return run_on_session(ctx, s, "eigen", extra, n, study_run_eigen);
}

int cmd_path(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = session_get(ctx, "path");
    if (!s) return APP_BAD_INPUT;
    if (argc > 0) {
        fprintf(ctx->err, "path: takes no arguments, got '%s' (see 'help path')\n", argv[0]);
        return APP_BAD_INPUT;
    }
    const ancf_study_type t = s->def.study.type;
    if (t == ANCF_STUDY_PATH) return run_on_session(ctx, s, "path", NULL, 0, study_run_path);
    if (t != ANCF_STUDY_STATIC) {
        fprintf(ctx->err, "path: needs a static or path study; this scene's study is '%s' (try 'solve')\n",
                type_name(t));
        return APP_BAD_INPUT;
    }
    /* The static study's keys do not belong to a path study: replace it, keeping its Newton
       settings, up to the scene's loads (load factor 1). */
    const ancf_study_def *sd = &s->def.study;
    char study[256];
    snprintf(study, sizeof study,
             "study={\"type\": \"path\", \"tolerance\": %.17g, \"max_iterations\": %d, \"linear_solver\": \"%s\", "
             "\"max_load_factor\": 1}",
             sd->tolerance, sd->max_iterations, sd->linear_solver);
    const char *extra[] = {study};
    fprintf(ctx->out, "path study of the static scene: arc length up to load factor 1 (the scene's loads)\n");
    return run_on_session(ctx, s, "path", extra, 1, study_run_path);
}

int cmd_run_session(app_ctx *ctx, int argc, char **argv)
{
    app_session *s = ctx->session;
    /* Batch form (or a SCENE / options in the REPL): the scene's study, as before. */
    if (!s || (argc > 0 && strcmp(argv[0], "until") != 0)) return cmd_run(ctx, argc, argv);
    if (argc == 0 && s->def.study.type != ANCF_STUDY_DYNAMIC) return cmd_run(ctx, argc, argv);
    if (s->def.study.type != ANCF_STUDY_DYNAMIC) {
        fprintf(ctx->err, "run until: needs a dynamic study; this scene's study is '%s'\n",
                type_name(s->def.study.type));
        return APP_BAD_INPUT;
    }
    char tend[64];
    const char *extra[1];
    int n = 0;
    if (argc > 0) {
        if (argc != 2) {
            fprintf(ctx->err, "run: usage: run until T (T the end time in s)\n");
            return APP_BAD_INPUT;
        }
        char *end = NULL;
        errno = 0;
        const double T = strtod(argv[1], &end);
        if (end == argv[1] || *end != '\0' || errno == ERANGE || !isfinite(T) || T <= 0) {
            fprintf(ctx->err, "run until: T must be a time > 0 s, got '%s'\n", argv[1]);
            return APP_BAD_INPUT;
        }
        snprintf(tend, sizeof tend, "study.t_end=%.17g", T);
        extra[n++] = tend;
    }
    return run_on_session(ctx, s, "run", extra, n, study_run_dynamic);
}
