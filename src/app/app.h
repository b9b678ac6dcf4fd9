/* Application layer: the command table shared by the CLI and the REPL. */
#ifndef ANCF_APP_H
#define ANCF_APP_H

#include <stdio.h>

#include "fem/scene_def.h"

/* Exit statuses of every command. */
enum { APP_OK = 0, APP_FAILED = 1, APP_BAD_INPUT = 2 };

struct app_session; /* the REPL's state (session.h) */

typedef struct {
    FILE *out; /* results */
    FILE *err; /* diagnostics */
    struct app_session *session; /* the REPL's session; NULL for a batch command */
} app_ctx;

typedef int (*app_cmd_fn)(app_ctx *ctx, int argc, char **argv);

typedef struct {
    const char *name;
    const char *usage;
    const char *summary;
    app_cmd_fn fn;
} app_command;

/* Runs argv[0] as a command with its arguments; returns the exit status. Unknown commands get
   a "did you mean" suggestion and APP_BAD_INPUT. */
int app_dispatch(app_ctx *ctx, int argc, char **argv);

/* The command table (NULL-name terminated). */
const app_command *app_commands(void);

int cmd_run(app_ctx *ctx, int argc, char **argv);
int cmd_bench(app_ctx *ctx, int argc, char **argv);
int cmd_reference(app_ctx *ctx, int argc, char **argv);
int cmd_help(app_ctx *ctx, int argc, char **argv);

/* REPL commands on the session (cmd_session.c; in batch mode they say they need the REPL). */
int cmd_load(app_ctx *ctx, int argc, char **argv);
int cmd_reload(app_ctx *ctx, int argc, char **argv);
int cmd_show(app_ctx *ctx, int argc, char **argv);
int cmd_set(app_ctx *ctx, int argc, char **argv);
int cmd_unset(app_ctx *ctx, int argc, char **argv);
int cmd_reset(app_ctx *ctx, int argc, char **argv);
int cmd_solve(app_ctx *ctx, int argc, char **argv);
int cmd_step(app_ctx *ctx, int argc, char **argv);
int cmd_print(app_ctx *ctx, int argc, char **argv);
int cmd_probe(app_ctx *ctx, int argc, char **argv);
int cmd_export(app_ctx *ctx, int argc, char **argv);
int cmd_save(app_ctx *ctx, int argc, char **argv);
int cmd_quit(app_ctx *ctx, int argc, char **argv);
/* cmd_session_studies.c: studies on the session's scene; they report and leave the state. */
int cmd_eigen(app_ctx *ctx, int argc, char **argv);
int cmd_path(app_ctx *ctx, int argc, char **argv);
/* `run`: in the REPL on a dynamic scene without SCENE, `run [until T]` integrates the session's
   scene (to T); otherwise cmd_run. */
int cmd_run_session(app_ctx *ctx, int argc, char **argv);
int cmd_render(app_ctx *ctx, int argc, char **argv); /* cmd_render.c: draw a scene's result */
int cmd_plot(app_ctx *ctx, int argc, char **argv);   /* cmd_plot.c: line charts of results */
int cmd_study(app_ctx *ctx, int argc, char **argv);  /* cmd_study.c: convergence, work-precision, stability */

/* The embedded default scene (scenes/cantilever-tip-load.json). */
extern const char ancf_default_scene_json[];

#endif
