/* Parsing of the scene arguments shared by run, reference and bench. */
#include "scene_args.h"

#include <stdlib.h>
#include <string.h>

#include "io/scene_io.h"
#include "session.h"

int scene_args_parse(app_ctx *ctx, const char *cmd, int argc, char **argv, scene_args *a)
{
    memset(a, 0, sizeof *a);
    for (int i = 0; i < argc; i++) {
        const char *s = argv[i];
        const char *val = NULL;
        if (strcmp(s, "--set") == 0 || strcmp(s, "-s") == 0) {
            if (i + 1 >= argc) {
                fprintf(ctx->err, "%s: --set needs PATH=VALUE\n", cmd);
                return APP_BAD_INPUT;
            }
            val = argv[++i];
        } else if (strncmp(s, "--set=", 6) == 0) {
            val = s + 6;
        }
        if (val) {
            if (a->n_overrides >= APP_MAX_OVERRIDES) {
                fprintf(ctx->err, "%s: too many --set options (at most %d)\n", cmd, APP_MAX_OVERRIDES);
                return APP_BAD_INPUT;
            }
            a->overrides[a->n_overrides++] = val;
        } else if (strcmp(s, "--json") == 0) {
            a->json = 1;
        } else if (strcmp(s, "--samples") == 0) {
            char *end = NULL;
            long k = i + 1 < argc ? strtol(argv[i + 1], &end, 10) : 0;
            if (i + 1 >= argc || *end != '\0' || k < 2 || k > 1000000) {
                fprintf(ctx->err, "%s: --samples needs an integer from 2 to 1000000\n", cmd);
                return APP_BAD_INPUT;
            }
            a->samples = (int)k;
            i++;
        } else if (s[0] == '-' && s[1] != '\0') {
            fprintf(ctx->err, "%s: unknown option '%s'\n", cmd, s);
            return APP_BAD_INPUT;
        } else if (!a->scene) {
            a->scene = s;
        } else {
            fprintf(ctx->err, "%s: more than one scene given ('%s' and '%s')\n", cmd, a->scene, s);
            return APP_BAD_INPUT;
        }
    }
    return APP_OK;
}

int scene_args_load(app_ctx *ctx, const scene_args *a, ancf_scene_def *def)
{
    char err[1024];
    ancf_status st;
    if (!a->scene && ctx->session) { /* in the REPL: the session's scene with its settings */
        if (session_def_with(ctx->session, a->overrides, a->n_overrides, def, err, sizeof err) == APP_OK)
            return APP_OK;
        fprintf(ctx->err, "%s\n", err);
        return APP_BAD_INPUT;
    }
    if (a->scene)
        st = ancf_scene_load_file(a->scene, a->overrides, a->n_overrides, def, err, sizeof err);
    else
        st = ancf_scene_load_string(ancf_default_scene_json, "(default scene)", a->overrides, a->n_overrides, def,
                                    err, sizeof err);
    if (st != ANCF_OK) {
        fprintf(ctx->err, "%s\n", err);
        return APP_BAD_INPUT;
    }
    return APP_OK;
}
