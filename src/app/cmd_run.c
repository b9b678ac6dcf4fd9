/* `ancf run SCENE [--set path=value]... [--json] [--samples K]`: solve the scene's study. */
#include "app.h"
#include "fem/model.h"
#include "scene_args.h"
#include "study.h"

int cmd_run(app_ctx *ctx, int argc, char **argv)
{
    scene_args a;
    ancf_scene_def def;
    if (scene_args_parse(ctx, "run", argc, argv, &a) != APP_OK) return APP_BAD_INPUT;
    if (scene_args_load(ctx, &a, &def) != APP_OK) return APP_BAD_INPUT;
    char err[512];
    ancf_model *m = NULL;
    if (ancf_model_build(&def, &m, err, sizeof err) != ANCF_OK) {
        fprintf(ctx->err, "%s: %s\n", a.scene ? a.scene : "(default scene)", err);
        return APP_BAD_INPUT;
    }
    int rc;
    switch (def.study.type) {
    case ANCF_STUDY_STATIC: rc = study_run_static(ctx, &a, m); break;
    case ANCF_STUDY_PATH: rc = study_run_path(ctx, &a, m); break;
    case ANCF_STUDY_DYNAMIC: rc = study_run_dynamic(ctx, &a, m); break;
    case ANCF_STUDY_EIGEN: rc = study_run_eigen(ctx, &a, m); break;
    default:
        fprintf(ctx->err, "run: this study type is not supported yet\n");
        rc = APP_BAD_INPUT;
        break;
    }
    ancf_model_free(m);
    return rc;
}
