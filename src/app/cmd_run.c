/* `ancf run SCENE [--set path=value]... [--json] [--samples K]`: solve the scene's study. */
#include <stdlib.h>
#include <string.h>

#include "accuracy.h"
#include "app.h"
#include "core/alloc.h"
#include "fem/model.h"
#include "json_writer.h"
#include "scene_args.h"
#include "study.h"

static int run_study(app_ctx *ctx, const scene_args *a, ancf_model *m)
{
    switch (m->def.study.type) {
    case ANCF_STUDY_STATIC: return study_run_static(ctx, a, m);
    case ANCF_STUDY_PATH: return study_run_path(ctx, a, m);
    case ANCF_STUDY_DYNAMIC: return study_run_dynamic(ctx, a, m);
    case ANCF_STUDY_EIGEN: return study_run_eigen(ctx, a, m);
    default:
        fprintf(ctx->err, "run: this study type is not supported yet\n");
        return APP_BAD_INPUT;
    }
}

/* Writes {"accuracy": {...}, <the members of the study's object>} from the study's JSON text
   (one object; empty when the study printed none). */
static void splice_json(FILE *out, const ancf_scene_def *def, const app_accuracy_report *r, const char *study)
{
    json_writer w;
    jw_init(&w, out);
    jw_object(&w, NULL);
    app_accuracy_json(&w, def, r);
    if (study && study[0] == '{' && study[1] != '}') fprintf(out, ",%s", study + 1);
    else fputs("}\n", out);
}

int cmd_run(app_ctx *ctx, int argc, char **argv)
{
    scene_args a;
    ancf_scene_def def;
    if (scene_args_parse(ctx, "run", argc, argv, &a) != APP_OK) return APP_BAD_INPUT;
    if (scene_args_load(ctx, &a, &def) != APP_OK) return APP_BAD_INPUT;
    const char *source = a.scene ? a.scene : "(default scene)";
    app_accuracy_report *acc = NULL;
    if (def.accuracy.unused)
        fprintf(ctx->err, "%s: accuracy: not used: the scene fixes beam.elements%s\n", source,
                def.study.type == ANCF_STUDY_DYNAMIC ? " and study.dt" : "");
    if (def.accuracy.given) { /* choose beam.elements (or study.dt) first */
        acc = ancf_malloc(sizeof *acc);
        if (!acc) {
            fprintf(ctx->err, "run: out of memory\n");
            return APP_FAILED;
        }
        const int rc = app_accuracy_size(&def, acc);
        if (rc != APP_OK) {
            if (a.json) splice_json(ctx->out, &def, acc, NULL);
            else if (acc->n_runs > 0) app_accuracy_print(ctx->out, &def, acc);
            fprintf(ctx->err, "%s: accuracy: %s%s\n", source, acc->why,
                    rc == APP_FAILED ? " (the study was not run)" : "");
            ancf_free(acc);
            return rc;
        }
    }
    char err[512];
    ancf_model *m = NULL;
    if (ancf_model_build(&def, &m, err, sizeof err) != ANCF_OK) {
        fprintf(ctx->err, "%s: %s\n", source, err);
        ancf_free(acc);
        return APP_BAD_INPUT;
    }
    int rc;
    if (acc && a.json) { /* the study's object gets the accuracy report as its first member */
        char *text = NULL;
        size_t len = 0;
        FILE *mem = open_memstream(&text, &len);
        if (!mem) {
            fprintf(ctx->err, "run: out of memory\n");
            rc = APP_FAILED;
        } else {
            app_ctx sub = *ctx;
            sub.out = mem;
            rc = run_study(&sub, &a, m);
            fclose(mem);
            splice_json(ctx->out, &def, acc, text);
            free(text);
        }
    } else {
        if (acc) app_accuracy_print(ctx->out, &def, acc);
        rc = run_study(ctx, &a, m);
    }
    ancf_model_free(m);
    ancf_free(acc);
    return rc;
}
