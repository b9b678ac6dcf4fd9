/* Common scene arguments of batch commands: SCENE [--set path=value]... [--json] [--samples K]. */
#ifndef ANCF_SCENE_ARGS_H
#define ANCF_SCENE_ARGS_H

#include "app.h"
#include "fem/scene_def.h"

#define APP_MAX_OVERRIDES 64

typedef struct {
    const char *scene;   /* path, or NULL for the embedded default scene */
    const char *overrides[APP_MAX_OVERRIDES];
    int n_overrides;
    int json;
    int samples;         /* 0 = no fields */
} scene_args;

/* Parses the arguments after the command name; unknown options are errors (reported on
   ctx->err). Returns APP_OK or APP_BAD_INPUT. */
int scene_args_parse(app_ctx *ctx, const char *cmd, int argc, char **argv, scene_args *a);

/* Loads the scene of a (file or embedded default; in the REPL without a SCENE, the session's
   scene with its settings) with its overrides; errors are reported on
   ctx->err in the "file:line: path: message" form. Returns APP_OK or APP_BAD_INPUT. */
int scene_args_load(app_ctx *ctx, const scene_args *a, ancf_scene_def *def);

#endif
